#pragma once
// Each participant's consistency over repeated blocks (a rating design's blocks show every
// clip again): per question, the item x condition cells a participant rated at least
// twice, its first and second rating of each (by block, then in the table's order);
// Pearson's r between them over the cells, and their mean absolute difference (the
// rating's unit). What `analyze --ratings` writes as consistency.csv and a section of
// ratings.md when any participant rated a clip twice.

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/study/ratings.h"

namespace facestudy::study {

struct Consistency {
  std::string question, participant;
  int cells = 0;                   // clips rated at least twice
  double r = 0;                    // NaN for fewer than 3 cells or ratings without spread
  double mean_abs_difference = 0;  // the rating's unit
};

// Per question of `t`, every participant who rated a cell twice, in the order first named.
std::vector<Consistency> RatingConsistency(const RatingsTable& t);

// Writes consistency.csv (question, participant, cells, r, mean_abs_difference) into `dir`
// and returns ratings.md's section; writes nothing and returns "" for none.
std::string WriteConsistency(const std::vector<Consistency>& c, const std::filesystem::path& dir);

// For the console: "consistency over repeated blocks: median r 0.81 over 24 participants"
// (per question in a study of several: "quality median r 0.81 over 24 participants; ...");
// "" for none.
std::string ConsistencySummary(const std::vector<Consistency>& c);

}  // namespace facestudy::study
