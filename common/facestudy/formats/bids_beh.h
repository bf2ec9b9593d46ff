#pragma once
// The BIDS behavioural files of one participant, their one reader and writer:
//   sub-<id>/beh/sub-<id>_task-<task>_beh.tsv   expression, block, trial, a_side,
//       response, chose_a, response_time (s, %.4f, or n/a), refreshes_dropped,
//       repeat_of (n/a or the trial repeated), superseded (0/1)
//   sub-<id>/beh/sub-<id>_task-<task>_beh.json  the columns' descriptions, levels, units
// Every trial a participant was shown is a row, repeats and the trials they replace
// included (trials.csv keeps only the valid ones).

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::formats {

struct BehRow {
  std::string expression;
  int block = 0, trial = 0;  // from 1
  bool a_left = false, response_left = false;
  int chose_a = 0;
  double rt_s = std::nan("");  // NaN: n/a
  int refreshes_dropped = 0;
  int repeat_of = 0;  // 0: n/a
  bool superseded = false;
};

// The files' stem: sub-<participant>_task-<task>_beh.
std::string BehStem(const std::string& participant, const std::string& task);

// Writes <study_dir>/sub-<participant>/beh/<stem>.tsv and .json (each under a temporary
// name, then renamed). Returns the number of files written (2).
int WriteBehFiles(const std::vector<BehRow>& rows, const std::string& participant,
                  const std::string& task, const std::filesystem::path& study_dir);

// Reads a _beh.tsv. Throws InputError(file, line, problem) for a missing column, a side
// that is not left/right, or a number that is not one.
std::vector<BehRow> ReadBehTsv(const std::filesystem::path& path);

}  // namespace facestudy::formats
