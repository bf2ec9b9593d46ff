#pragma once
// The BIDS behavioural files of one participant, their one reader and writer:
//   sub-<id>/beh/sub-<id>_task-<task>_beh.tsv   one row per trial shown:
//       expression, block, trial, a_side (left/right: the side of condition_a), response
//       (left/right), chose_a (0/1), response_time (s, %.4f, or n/a), refreshes_dropped,
//       repeat_of (n/a or the trial repeated), superseded (0/1), condition_a, condition_b
//       (the pair's conditions, a its first), left_condition, right_condition,
//       chosen_condition, design (the design's kind: pairs), reference (the design's
//       reference condition, or n/a), focus_lost (times a browser page lost focus or
//       visibility during the trial, or n/a), session (the sitting that answered it,
//       from 1, or n/a), then question (a design of several questions only), catch
//       (only when some row is a catch trial: its kind, frozen or identical, or n/a) and
//       audio_offset_ms (only when some row played a sound: its first sample at the
//       output minus frame 0's presentation, ms, %.6g, or n/a)
//   sub-<id>/beh/sub-<id>_task-<task>_beh.json  TaskName, each column's Description,
//       Levels and Units; Design (kind, pairs, reference, conditions, condition_pairs)
//       and Sessions (one object per sitting: its number, machine, driver, timing,
//       refresh rate, a browser's environment under "client": browser, screen,
//       devicePixelRatio, calibration, as the page reported them, and the sound's
//       output under "audio" for a session that played sound)
// Every trial a participant was shown is a row, repeats and the trials they replace
// included (trials.csv keeps only the valid ones). The reader reads a file of an older
// facestudy, which has the first ten columns only, as A against B in a pairs design.

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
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
  std::string condition_a = "A", condition_b = "B";
  std::string design = "pairs";  // the design's kind
  std::string reference = {};    // the design's reference condition; empty: n/a
  int focus_lost = -1;           // -1: n/a (not a browser session)
  int session = 0;               // the participant's sitting, from 1; 0: n/a
  // The question this row answers (its id); written, as the column `question`, only for a
  // design of several questions, where a trial is one row per question. Empty: n/a.
  std::string question = {};
  // A catch trial's kind ("frozen": the clip against the same clip frozen on its first
  // frame; "identical": a candidate identical to the reference), condition_a its right
  // answer; written, as the column `catch`, only when some row of the file is one.
  // Empty: not a catch trial (n/a).
  std::string catch_kind = {};
  // The trial's sound: its first sample at the output minus frame 0's presentation, ms;
  // written, as the column `audio_offset_ms`, only when some row of the file has one.
  // NaN: no sound (n/a).
  double audio_offset_ms = std::nan("");
  // A rating design's answer to the row's question, on its scale; written, as the column
  // `rating`, only when some row of the file has one (its response and chose_a are then
  // n/a). NaN: not a rating (n/a).
  double rating = std::nan("");
};

// What a study compares, as the sidecar's Design states it.
struct BehDesign {
  std::string kind = "pairs";  // 2AFC between two conditions of one item
  // "all" (every pair), "reference" (every condition against `reference`) or "list".
  std::string pairs = "all";
  std::string reference = {};  // empty: none
  std::vector<std::string> conditions = {"A", "B"};
  std::vector<std::pair<std::string, std::string>> condition_pairs = {{"A", "B"}};
  // The questions of every trial, (id, prompt) in the order asked; in the JSON only for a
  // design of several (a design of one question is described as before they were kept).
  std::vector<std::pair<std::string, std::string>> questions = {};
};

// One sitting of the participant, as the sidecar's Sessions lists it.
struct BehSession {
  int session = 0;  // from 1, the value of the TSV's session column
  std::string machine, driver, timing_mode, timing_policy, timestamp_source, scheduling,
      back_buffer, program_version;
  double measured_refresh_hz = 0;  // Hz (0: not measured)
  double pair_width_deg = 0;       // degrees of visual angle (0: fitted to the window)
  // A browser's environment: the flat JSON object the page sent (userAgent, screenWidth,
  // devicePixelRatio, pxPerMm, viewingDistanceCm, ...); empty for the lab presenter.
  std::string client = {};
  // The sound's output (the lab's device, or the page's audio context) as the store keeps
  // it, JSON or text; empty for a session without sound (then not in the sidecar).
  std::string audio = {};
};

// One participant's files.
struct BehFiles {
  std::string participant, task;  // ids (letters and digits): they name the files
  BehDesign design;
  std::vector<BehSession> sessions;
  std::vector<BehRow> rows;
};

// The files' stem: sub-<participant>_task-<task>_beh.
std::string BehStem(const std::string& participant, const std::string& task);

// The design as the JSON object the sidecar's Design holds (and a study store keeps).
std::string DesignJson(const BehDesign& design);
// Reads DesignJson's text back. Throws InputError(source, 0, problem) for text that is not
// such an object.
BehDesign ParseDesignJson(const std::string& text, const std::string& source);

// Writes <study_dir>/sub-<participant>/beh/<stem>.tsv and .json (each under a temporary
// name, then renamed). Returns the number of files written (2). A session's client that
// is not a JSON object (a store edited by hand) is written as a string.
int WriteBehFiles(const BehFiles& files, const std::filesystem::path& study_dir);

// Reads a _beh.tsv. Throws InputError(file, line, problem) for a missing column, a side
// that is not left/right, a number that is not one, one of condition_a/condition_b
// without the other, shown or chosen conditions that contradict a_side and chose_a, and
// a catch kind that is not frozen, identical or n/a, and an audio_offset_ms that is not
// a number or n/a.
std::vector<BehRow> ReadBehTsv(const std::filesystem::path& path);

}  // namespace facestudy::formats
