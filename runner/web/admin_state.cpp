#include "runner/web/admin_state.h"

#include <chrono>
#include <nlohmann/json.hpp>
#include <regex>

namespace facestudy::web {

using nlohmann::json;

namespace {

std::string UserAgentOf(const std::string& client) {
  const json c = json::parse(client, nullptr, false);
  if (!c.is_object()) return "";
  const auto it = c.find("userAgent");
  return it != c.end() && it->is_string() ? it->get<std::string>() : "";
}

json ParticipantJson(const AdminInputs& in, const store::OnlineParticipant& o) {
  const auto place = in.places.find(o.participant);
  Place p = place != in.places.end() ? place->second : Place{};
  if (place == in.places.end()) p.finished = o.finished, p.screened_out = o.device_passed == 0;
  const PlaceState state = StateOf(p, in.now, in.protocol.online.abandon_after_minutes);
  const auto excluded = in.excluded_by.find(o.participant);
  const double seen_s = std::chrono::duration<double>(in.now - p.last_seen).count();
  return {{"participant", o.participant},
          {"state", StateName(state)},
          {"cell", o.cell},
          {"trials_answered", o.trials_answered},
          {"trials_planned", o.trials_planned},
          {"catch_right", o.catch_right},
          {"catch_answered", o.catch_answered},
          {"browser", BrowserName(UserAgentOf(o.client))},
          {"refresh_hz", o.measured_refresh_hz},
          {"dropped_share", o.refreshes_shown > 0 ? static_cast<double>(o.refreshes_dropped) /
                                                        static_cast<double>(o.refreshes_shown)
                                                  : 0.0},
          {"last_seen_s", place != in.places.end() ? seen_s : -1.0},
          {"consented", !o.consented.empty()},
          {"device", o.device_passed < 0 ? "not checked"
                     : o.device_passed   ? "passed"
                                         : "failed"},
          {"excluded_by",
           excluded != in.excluded_by.end() ? excluded->second : std::vector<std::string>{}}};
}

json ResultsJson(const std::vector<store::TrialRecord>& trials) {
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> pairs;
  for (const store::TrialRecord& t : trials) {
    if (!t.catch_kind.empty() || !t.ratings.empty()) continue;  // a rating is no choice
    auto& [n, a] = pairs[{t.condition_a, t.condition_b}];
    ++n;
    a += t.chose_a;
  }
  json out = json::array();
  for (const auto& [key, counts] : pairs)
    out.push_back({{"condition_a", key.first},
                   {"condition_b", key.second},
                   {"trials", counts.first},
                   {"chose_a", counts.second}});
  return out;
}

}  // namespace

std::string BrowserName(const std::string& ua) {
  // The most specific token first: Edge's and Chrome's agents name Chrome and Safari too.
  static const std::pair<const char*, const char*> kBrands[] = {
      {"Edg", "Edge"}, {"Firefox", "Firefox"}, {"Chrome", "Chrome"}, {"Version", "Safari"}};
  std::string name = ua.substr(0, 40);
  for (const auto& [token, brand] : kBrands) {
    const std::regex version(std::string(token) + R"(/(\d+))");
    std::smatch m;
    if (std::regex_search(ua, m, version)) {
      name = std::string(brand) + " " + m[1].str();
      break;
    }
  }
  if (ua.find("Headless") != std::string::npos) name += " (headless)";
  if (ua.find("Mobile") != std::string::npos) name += " (mobile)";
  return name;
}

std::string AdminStateJson(const AdminInputs& in) {
  const protocol::OnlineOptions& o = in.protocol.online;
  json counts = {{"joined", 0},    {"in progress", 0},  {"finished", 0},
                 {"abandoned", 0}, {"screened out", 0}, {"excluded", 0}};
  json participants = json::array();
  for (const store::OnlineParticipant& p : in.participants) {
    json j = ParticipantJson(in, p);
    counts[j["state"].get<std::string>()] = counts[j["state"].get<std::string>()].get<int>() + 1;
    if (!j["excluded_by"].empty()) counts["excluded"] = counts["excluded"].get<int>() + 1;
    participants.push_back(std::move(j));
  }
  json cells = json::array();
  for (const CellCount& c : CountCells(in.places, o, in.now))
    cells.push_back({{"cell", c.cell},
                     {"quota", o.quota_per_cell},
                     {"finished", c.finished},
                     {"in_progress", c.in_progress},
                     {"abandoned", c.abandoned}});
  const std::time_t now = WallClock::to_time_t(in.now);
  char stamp[32];
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S UTC", &tm);
  json j = {{"study", in.protocol.name},
            {"now", stamp},
            {"abandon_after_minutes", o.abandon_after_minutes},
            {"show_results", in.show_results},
            {"counts", counts},
            {"cells", cells},
            {"participants", participants},
            {"notes", in.notes}};
  if (in.show_results) j["results"] = ResultsJson(in.trials);
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace facestudy::web
