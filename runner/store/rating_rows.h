#pragma once
// The ratings table of the session store (schema 9): a rating design's answers, written in
// RecordTrial's transaction and read back by Trials(). Internal to runner/store.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runner/store/study_store.h"

struct sqlite3;

namespace facestudy::store {

// t.ratings as rows of `db` (inside the caller's transaction).
void InsertRatings(sqlite3* db, const TrialRecord& t);

struct StoredRatings {
  std::vector<RatingRecord> ratings;
  int plays = 0;
  double watched = 0;
};

// Every trial's ratings, by (participant, trial), each trial's in question order as
// recorded.
std::map<std::pair<std::string, int>, StoredRatings> ReadRatingRows(sqlite3* db);

}  // namespace facestudy::store
