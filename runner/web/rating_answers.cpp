#include "runner/web/rating_answers.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "runner/web/request_schema.h"
#include "runner/web/web_study.h"

namespace facestudy::web {

RatedTrial ParseRatedTrial(const nlohmann::json& j,
                           const std::vector<protocol::Question>& questions, int clips,
                           bool play_through) {
  const size_t per = static_cast<size_t>(std::max(clips, 1)), want = questions.size() * per;
  const bool mushra = clips > 1;
  const nlohmann::json& a =
      mushra ? ObjectArrayField(j, "ratings", protocol::kMaxQuestions * protocol::kMaxHiddenClips,
                                {"value", "first_move_s", "submit_s", "plays", "watched"})
             : ObjectArrayField(j, "ratings", protocol::kMaxQuestions,
                                {"value", "first_move_s", "submit_s"});
  if (a.size() != want)
    throw WebError(400, "field 'ratings' must hold one rating per question" +
                            std::string(mushra ? " and clip, " : ", ") + std::to_string(want) +
                            " (it holds " + std::to_string(a.size()) + ")");
  RatedTrial out;
  for (size_t i = 0; i < a.size(); ++i) {
    try {
      store::RatingRecord r;
      r.question = questions[i / per].id;
      r.value = NumberField(a[i], "value", -1e9, 1e9);
      r.submit_s = NumberField(a[i], "submit_s", 0, 3600);
      if (HasField(a[i], "first_move_s")) {
        r.first_move_s = NumberField(a[i], "first_move_s", 0, 3600);
        if (r.first_move_s > r.submit_s)
          throw WebError(400, "field 'first_move_s' comes after 'submit_s'");
      }
      if (mushra) {
        r.position = static_cast<int>(i % per) + 1;
        r.plays = static_cast<int>(IntField(a[i], "plays", 0, 1000));
        r.watched = NumberField(a[i], "watched", 0, 1);
      }
      out.ratings.push_back(r);
    } catch (const WebError& e) {
      throw WebError(400, "field 'ratings', entry " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  for (const store::RatingRecord& r : out.ratings)
    if (mushra && play_through && r.watched < kPlayedThrough)
      throw WebError(400, "clip " + std::to_string(r.position) +
                              " was rated before it was played through (watched " +
                              std::to_string(r.watched) + ")");
  out.plays = static_cast<int>(IntField(j, "plays", 1, 1000));
  out.watched = NumberField(j, "watched", 0, 1);
  return out;
}

}  // namespace facestudy::web
