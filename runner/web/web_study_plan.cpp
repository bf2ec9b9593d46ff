// WebStudy's plan as the page gets it, and a MUSHRA trial's ratings named by the clips the
// page showed (web_study.h); apart from web_study.cpp so that each file stays one size.
#include <nlohmann/json.hpp>

#include "runner/schedule/schedule.h"
#include "runner/session/session.h"
#include "runner/web/crypto.h"
#include "runner/web/web_study.h"

namespace facestudy::web {

using json = nlohmann::json;

// Each rating of MUSHRA trial `t` (participant `id`'s planned trial `planned`) given its
// clip's condition, by the order the trial showed them in (schedule::HiddenOrder).
void WebStudy::NameClips(const schedule::PlannedTrial& planned, const std::string& id,
                         store::TrialRecord& t) const {
  const protocol::Pair& pair = session::PairOf(p_, planned);
  const std::vector<int> order =
      schedule::HiddenOrder(p_.seed, id, planned.index, static_cast<int>(pair.hidden.size()));
  for (store::RatingRecord& r : t.ratings) {
    if (r.position < 1 || r.position > static_cast<int>(order.size()))
      throw WebError(400, "field 'ratings': a MUSHRA rating names no clip of the trial");
    r.condition =
        pair.hidden[static_cast<size_t>(order[static_cast<size_t>(r.position - 1)])].first;
  }
}

std::string WebStudy::MovieOfBlindUrl(const std::string& path) const {
  std::lock_guard<std::mutex> lock(blind_mutex_);
  const auto found = blind_urls_.find(path);
  return found == blind_urls_.end() ? std::string() : found->second;
}

std::string WebStudy::PlanJson(const std::vector<schedule::PlannedTrial>& trials,
                               const std::string& participant) const {
  json plan = json::array();
  for (const auto& t : trials) {
    if (p_.design.mushra()) {  // the labelled reference, the hidden clips in their drawn order
      const protocol::Pair& pair = session::PairOf(p_, t);
      json clips = json::array();
      const std::vector<int> order = schedule::HiddenOrder(p_.seed, participant, t.index,
                                                           static_cast<int>(pair.hidden.size()));
      std::lock_guard<std::mutex> lock(blind_mutex_);
      for (size_t k = 0; k < order.size(); ++k) {  // each clip by a URL of its own
        const std::string blind =
            "/movies/b/" +
            HmacSha256Hex(secret_, "clip:" + participant + ":" + std::to_string(t.index) + ":" +
                                       std::to_string(k + 1))
                .substr(0, 24) +
            ".mp4";
        blind_urls_[blind] = movie_urls_.at(pair.hidden[static_cast<size_t>(order[k])].second);
        clips.push_back(blind);
      }
      plan.push_back({{"trial", t.index},
                      {"block", t.block},
                      {"expression", t.expression},
                      {"a_left", t.a_left},
                      {"repeat_of", t.repeat_of},
                      {"reference", movie_urls_.at(pair.movie_a)},
                      {"clips", clips}});
      continue;
    }
    const session::ShownMovies shown = session::MoviesOf(p_, t);
    plan.push_back({{"trial", t.index},
                    {"block", t.block},
                    {"expression", t.expression},
                    {"a_left", t.a_left},
                    {"repeat_of", t.repeat_of},
                    {"left", movie_urls_.at(shown.left)}});
    if (!shown.right.empty()) plan.back()["right"] = movie_urls_.at(shown.right);  // not ACR
    if (!shown.reference.empty()) plan.back()["reference"] = movie_urls_.at(shown.reference);
  }
  return plan.dump();
}

}  // namespace facestudy::web
