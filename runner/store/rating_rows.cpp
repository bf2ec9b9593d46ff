#include "runner/store/rating_rows.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>

#include "runner/store/sqlite_util.h"

namespace facestudy::store {

using sqlite_util::Statement;

void InsertRatings(sqlite3* db, const TrialRecord& t) {
  for (const RatingRecord& r : t.ratings) {
    Statement s(db,
                "INSERT INTO ratings (participant, trial, question, value, first_move_s, submit_s, "
                "plays, watched, condition, position) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    const double watched = r.plays >= 0 ? r.watched : t.watched;
    s.Bind(1, t.participant)
        .Bind(2, static_cast<long long>(t.trial))
        .Bind(3, r.question)
        .Bind(4, r.value)
        .Bind(6, r.submit_s)
        .Bind(7, static_cast<long long>(r.plays >= 0 ? r.plays : t.plays))
        .Bind(10, static_cast<long long>(r.position));
    if (std::isfinite(r.first_move_s)) s.Bind(5, r.first_move_s);
    if (std::isfinite(watched)) s.Bind(8, watched);
    if (!r.condition.empty()) s.Bind(9, r.condition);
    s.Step();
  }
}

std::map<std::pair<std::string, int>, StoredRatings> ReadRatingRows(sqlite3* db) {
  std::map<std::pair<std::string, int>, StoredRatings> out;
  Statement q(db,
              "SELECT participant, trial, question, value, first_move_s, submit_s, plays, watched, "
              "condition, position FROM ratings ORDER BY rowid");
  while (q.Step()) {
    StoredRatings& s = out[{q.Text(0), static_cast<int>(q.Int(1))}];
    RatingRecord r{q.Text(2), q.Double(3), q.DoubleOrNan(4), q.Double(5)};
    r.position = static_cast<int>(q.Int(9));
    if (r.position > 0) {  // a MUSHRA trial's clip: its own plays and watched
      r.condition = q.Text(8);
      r.plays = static_cast<int>(q.Int(6));
      r.watched = q.DoubleOrNan(7);
    }
    const bool first = s.ratings.empty();
    s.ratings.push_back(r);
    // A MUSHRA trial's rows are its clips': the trial's plays and watched are their least.
    const int plays = static_cast<int>(q.Int(6));
    const double watched = q.DoubleOrNan(7);
    s.plays = first ? plays : std::min(s.plays, plays);
    s.watched = first ? watched : std::min(s.watched, watched);
  }
  return out;
}

}  // namespace facestudy::store
