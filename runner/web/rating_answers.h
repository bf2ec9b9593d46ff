#pragma once
// A rating trial's answers as the page posts them (POST /api/trial of a rating design):
// ratings [{value, first_move_s, submit_s}] one per question in order, plays and watched;
// a MUSHRA trial's ratings [{value, first_move_s, submit_s, plays, watched}] one per
// question and clip.

#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"

namespace facestudy::web {

// The share of a MUSHRA clip's frames shown that counts as played through (a frame or two
// of a loop may be dropped on a slow machine).
inline constexpr double kPlayedThrough = 0.98;

struct RatedTrial {
  std::vector<store::RatingRecord> ratings;  // one per question, with its id
  int plays =
      0;  // times the clip was played (1 to 1000; a MUSHRA clip's, in its rating: 0 to 1000)
  double watched = 0;  // the share of it watched, 0 to 1
};

// The answers of body `j` to `questions`, each asked of `clips` clips (a MUSHRA trial's
// hidden clips in the order shown; 1 otherwise), question by question, each entry a
// MUSHRA clip's with its own plays and watched (its position 1 .. clips set, its
// condition left to the caller); with `play_through`, a clip must have been watched
// whole (kPlayedThrough) before it is rated. WebError 400 for another count of ratings, a
// value not finite, a time out of 0 to 3600 s or before the first move, plays out of 1 to
// 1000, watched out of 0 to 1. Whether each value is on its question's scale is the
// session core's rule (session::Session::Answer).
RatedTrial ParseRatedTrial(const nlohmann::json& j,
                           const std::vector<protocol::Question>& questions, int clips = 1,
                           bool play_through = false);

}  // namespace facestudy::web
