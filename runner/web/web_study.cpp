#include "runner/web/web_study.h"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/common/version.h"
#include "runner/schedule/schedule.h"
#include "runner/store/record_study.h"
#include "runner/web/crypto.h"
#include "runner/web/request_schema.h"

namespace facestudy::web {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kMaxRepeats = 2;  // as the lab presenter: repeats of one trial, at most

// What the page needs of the protocol: texts, keys, rates, colours, questions, [online].
json ProtocolJson(const protocol::Protocol& p) {
  json q = json::array();
  for (const auto& item : p.questionnaire)
    q.push_back({{"id", item.id},
                 {"prompt", item.prompt},
                 {"type", item.type},
                 {"options", item.choices()}});
  return {{"name", p.name},
          {"key_left", p.key_left},
          {"key_right", p.key_right},
          {"refresh_hz", p.refresh_hz},
          {"movie_fps", p.movie_fps},
          {"background", {p.background[0], p.background[1], p.background[2]}},
          {"fullscreen", p.fullscreen},
          {"photodiode", p.photodiode},
          {"pair_width_deg", p.pair_width_deg},
          {"viewing_distance_cm", p.viewing_distance_cm},
          {"instructions_start", p.instructions_start},
          {"instructions_block_break", p.instructions_block_break},
          {"instructions_end", p.instructions_end},
          {"questionnaire", q},
          {"repeat_focus_lost", p.online.repeat_focus_lost},
          {"card_calibration", p.online.card_calibration},
          {"virtual_chinrest", p.online.virtual_chinrest}};
}

const protocol::Pair& PairOf(const protocol::Protocol& p, const std::string& expression) {
  for (const auto& pair : p.pairs)
    if (pair.expression == expression) return pair;
  throw std::runtime_error("no pair for expression " + expression);
}

// The answers of the questionnaire: every item, each a valid option (or a number).
std::map<std::string, std::string> CheckedAnswers(const protocol::Protocol& p, const json& a) {
  if (!a.is_object()) throw WebError(400, "field 'answers' must be an object");
  std::map<std::string, std::string> out;
  for (const auto& item : p.questionnaire) {
    if (!a.contains(item.id)) throw WebError(400, "answers: no answer to '" + item.id + "'");
    const std::string v = TextField(a, item.id.c_str(), 64);
    if (item.type == "number") {
      size_t used = 0;
      double x = 0;
      try {
        x = std::stod(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || !(x >= 0 && x <= 1e6))
        throw WebError(400, "answers: '" + item.id + "' must be a number from 0 to 1000000");
    } else {
      const std::vector<std::string> options = item.choices();
      if (std::find(options.begin(), options.end(), v) == options.end())
        throw WebError(400, "answers: '" + item.id + "' is not one of its options");
    }
    out[item.id] = v;
  }
  if (a.size() != out.size()) throw WebError(400, "answers: an item the protocol does not ask");
  return out;
}

}  // namespace

std::string StudySecret(const fs::path& study) {
  const fs::path file = study / "web_secret";
  if (fs::exists(file)) {
    std::ifstream in(file);
    std::string s;
    in >> s;
    if (s.size() != 64 || s.find_first_not_of("0123456789abcdef") != std::string::npos)
      throw InputError(file.string(), 1, "is not a web secret (64 hex digits)");
    return s;
  }
  const std::string s = RandomHex(32);
  const mode_t old = ::umask(077);  // the secret is readable by its owner only
  try {
    WriteFileAtomically(file, s + "\n");
  } catch (...) {
    ::umask(old);
    throw;
  }
  ::umask(old);
  return s;
}

WebStudy::WebStudy(const protocol::Protocol& p, const fs::path& study,
                   const std::map<std::string, std::string>& movie_urls)
    : p_(p), movie_urls_(movie_urls), store_(study, store::Access::kWrite) {
  store::RecordStudy(store_, p_);
  secret_ = StudySecret(study);
  protocol_json_ = ProtocolJson(p_).dump();
}

std::string WebStudy::Pseudonym(const std::string& external_id) const {
  return "w" + HmacSha256Hex(secret_, "participant:" + external_id).substr(0, 20);
}

std::string WebStudy::TokenFor(const std::string& pseudonym) const {
  return pseudonym + "." + HmacSha256Hex(secret_, "token:" + pseudonym);
}

std::string WebStudy::Participant(const std::string& token) const {
  const size_t dot = token.find('.');
  if (dot == std::string::npos || dot == 0 || dot > kMaxIdLength)
    throw WebError(401, "no valid session token");
  const std::string pseudonym = token.substr(0, dot);
  if (!IsValidId(pseudonym) || !SameSecret(token, TokenFor(pseudonym)))
    throw WebError(401, "no valid session token");
  return pseudonym;
}

std::string WebStudy::CompletionCode(const std::string& participant) const {
  if (!p_.online.completion_code.empty()) return p_.online.completion_code;
  std::string code = HmacSha256Hex(secret_, "complete:" + participant).substr(0, 10);
  for (char& c : code) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return code;
}

std::string WebStudy::PlanJson(const std::vector<schedule::PlannedTrial>& trials) const {
  json plan = json::array();
  for (const auto& t : trials) {
    const protocol::Pair& pair = PairOf(p_, t.expression);
    plan.push_back({{"trial", t.index},
                    {"block", t.block},
                    {"expression", t.expression},
                    {"a_left", t.a_left},
                    {"repeat_of", t.repeat_of},
                    {"left", movie_urls_.at(t.a_left ? pair.movie_a : pair.movie_b)},
                    {"right", movie_urls_.at(t.a_left ? pair.movie_b : pair.movie_a)}});
  }
  return plan.dump();
}

std::string SignLink(const std::string& secret, const std::string& external_id) {
  return HmacSha256Hex(secret, "link:" + external_id).substr(0, 24);
}

std::string WebStudy::LinkSignature(const std::string& external_id) const {
  return SignLink(secret_, external_id);
}

// Whether this join may come in by the link it came by: a Prolific join names the
// protocol's Prolific study; with require_signed_links, a participant link carries the
// signature `facestudy links` wrote, and a Prolific join needs the study id checked.
void WebStudy::CheckLink(const nlohmann::json& j, bool prolific, const std::string& external) const {
  const protocol::OnlineOptions& o = p_.online;
  if (prolific) {
    if (o.prolific_study_id.empty()) {
      if (o.require_signed_links)
        throw WebError(403, "this study takes only signed links, not Prolific ids");
      return;
    }
    if (!HasField(j, "STUDY_ID") || TextField(j, "STUDY_ID", kMaxIdLength) != o.prolific_study_id)
      throw WebError(403, "this link is for another Prolific study (STUDY_ID)");
    return;
  }
  if (!o.require_signed_links) return;
  if (!HasField(j, "sig") || !SameSecret(TextField(j, "sig", 64), LinkSignature(external)))
    throw WebError(403, "this link is not one the study gave out: use the link you were given");
}

std::string WebStudy::Join(const std::string& body) {
  const json j =
      ParseBody(body, {"participant", "PROLIFIC_PID", "STUDY_ID", "SESSION_ID", "sig"});
  const bool prolific = HasField(j, "PROLIFIC_PID");
  const char* key = prolific ? "PROLIFIC_PID" : "participant";
  if (!HasField(j, key)) throw WebError(400, "no participant id (participant or PROLIFIC_PID)");
  const std::string external = TextField(j, key, kMaxIdLength);
  if (!IsValidId(external))
    throw WebError(400, "the participant id must be 1 to 64 letters and digits");
  for (const char* k : {"STUDY_ID", "SESSION_ID"})
    if (HasField(j, k) && !IsValidId(TextField(j, k, kMaxIdLength)))
      throw WebError(400, std::string(k) + " must be 1 to 64 letters and digits");
  CheckLink(j, prolific, external);
  const std::string id = Pseudonym(external);
  if (!joins_per_participant_.Allow(id))
    throw WebError(429, "too many joins for this participant: slow down");
  std::lock_guard<std::mutex> lock(mutex_);
  if (store_.IsFinished(id)) throw WebError(409, "this participant has already finished the study");
  store_.SavePlan(id, schedule::MakeSchedule(p_, id));
  if (p_.online.store_external_id) store_.SetExternalId(id, external);
  return R"({"token":")" + TokenFor(id) + R"(","participant":")" + id + R"(","protocol":)" +
         protocol_json_ + R"(,"plan":)" + PlanJson(store_.Plan(id)) + R"(,"next":)" +
         std::to_string(store_.FirstUnanswered(id)) + "}";
}

std::string WebStudy::StartSession(const std::string& token, const std::string& body) {
  const std::string id = Participant(token);
  const json j = ParseBody(body, {"refresh_hz", "client", "pair_width_deg"});
  store::SessionInfo info;
  info.machine = "browser";
  info.measured_refresh_hz = NumberField(j, "refresh_hz", 10, 1000);
  info.client = FlatObjectField(j, "client", 32);
  const json& client = j.at("client");
  const auto agent = client.find("userAgent");  // any type may come: only a string names it
  info.driver = agent != client.end() && agent->is_string()
                    ? agent->get<std::string>().substr(0, 256)
                    : std::string("unknown browser");
  info.timing_mode = "browser";
  info.program_version = kVersion;
  info.timestamp_source = "requestAnimationFrame + performance.now()";
  info.pair_width_deg =
      HasField(j, "pair_width_deg") ? NumberField(j, "pair_width_deg", 0, 179) : 0;
  info.scheduling = "browser";
  info.timing_policy = p_.timing_policy;
  if (!sessions_per_participant_.Allow(id))
    throw WebError(429, "too many new sessions for this participant: slow down");
  std::lock_guard<std::mutex> lock(mutex_);
  if (store_.IsFinished(id)) throw WebError(409, "this participant has already finished the study");
  if (store_.SessionCount(id) >= kMaxSessionsPerParticipant)
    throw WebError(409, "this participant has started " +
                            std::to_string(kMaxSessionsPerParticipant) +
                            " sessions, the most one may: ask the experimenter");
  return R"({"session":)" + std::to_string(store_.StartSession(id, info)) + "}";
}

std::string WebStudy::Trial(const std::string& token, const std::string& body) {
  const std::string id = Participant(token);
  const json j = ParseBody(
      body, {"session", "trial", "expression", "a_left", "response", "rt_s", "refreshes_shown",
             "refreshes_dropped", "interval_ms_max", "work_ms_median", "focus_lost"});
  const long long session = IntField(j, "session", 1, 1LL << 52);
  store::TrialRecord t;
  t.participant = id;
  t.trial = static_cast<int>(IntField(j, "trial", 1, 1 << 24));
  t.expression = TextField(j, "expression", 64);
  t.a_left = BoolField(j, "a_left");
  const std::string response = TextField(j, "response", 8);
  if (response != "left" && response != "right")
    throw WebError(400, "field 'response' must be \"left\" or \"right\"");
  t.response_left = response == "left";
  t.chose_a = t.response_left == t.a_left ? 1 : 0;
  t.rt_s = NumberField(j, "rt_s", 0, 3600);
  t.refreshes_shown = static_cast<int>(IntField(j, "refreshes_shown", 0, 10000000));
  t.refreshes_dropped = static_cast<int>(IntField(j, "refreshes_dropped", 0, 10000000));
  t.timing.interval_ms_max = NumberField(j, "interval_ms_max", 0, 1e7);
  t.timing.work_ms_median = NumberField(j, "work_ms_median", 0, 1e7);
  t.focus_lost = static_cast<int>(IntField(j, "focus_lost", 0, 1000000));
  std::lock_guard<std::mutex> lock(mutex_);
  if (store_.SessionParticipant(session) != id)
    throw WebError(403, "session " + std::to_string(session) + " is not this participant's");
  std::vector<schedule::PlannedTrial> plan = store_.Plan(id);
  const int next = store_.FirstUnanswered(id);
  if (t.trial > static_cast<int>(plan.size()))
    throw WebError(409, "trial " + std::to_string(t.trial) + " is not planned");
  const schedule::PlannedTrial& planned = plan[static_cast<size_t>(t.trial - 1)];
  if (planned.expression != t.expression || planned.a_left != t.a_left)
    throw WebError(409, "trial " + std::to_string(t.trial) + " is planned as " +
                            planned.expression + (planned.a_left ? " (A left)" : " (A right)"));
  bool duplicate = t.trial < next, repeat = false;
  if (duplicate) {  // a retry: acknowledged again only if it gives the same answer
    const std::optional<bool> stored = store_.ResponseLeft(id, t.trial);
    if (stored && *stored != t.response_left) {
      std::fprintf(stderr,
                   "facestudy: serve: %s sent a different answer to trial %d, which was already "
                   "answered: refused (409), the stored answer kept\n",
                   id.c_str(), t.trial);
      throw WebError(409, "trial " + std::to_string(t.trial) +
                              " was already answered differently: the first answer stands");
    }
  }
  if (!duplicate) {
    if (t.trial != next)
      throw WebError(409, "trial " + std::to_string(t.trial) + " is not the next one (" +
                              std::to_string(next) + ")");
    t.repeat_of = planned.repeat_of;
    const bool bad = (p_.repeat_dropped_trials && t.refreshes_dropped > 0) ||
                     (p_.online.repeat_focus_lost && t.focus_lost > 0);
    repeat = bad && store_.RepeatCount(id, t.trial) < kMaxRepeats;
    store_.RecordTrial(session, t, repeat);
    ++trials_recorded_;
    if (repeat) plan = store_.Plan(id);  // the repeat goes after the block: later trials move
  }
  // Trials are answered in order, and a repeat lands after the one just answered.
  const int next_now = duplicate ? next : next + 1;
  return std::string(R"({"recorded":true,"duplicate":)") + (duplicate ? "true" : "false") +
         R"(,"repeat":)" + (repeat ? "true" : "false") + R"(,"plan":)" + PlanJson(plan) +
         R"(,"next":)" + std::to_string(next_now) + "}";
}

std::string WebStudy::Finish(const std::string& token, const std::string& body) {
  const std::string id = Participant(token);
  const json j = ParseBody(body, {"session", "answers"});
  const long long session = IntField(j, "session", 1, 1LL << 52);
  if (!j.contains("answers")) throw WebError(400, "missing field 'answers'");
  const std::map<std::string, std::string> answers = CheckedAnswers(p_, j.at("answers"));
  std::lock_guard<std::mutex> lock(mutex_);
  if (store_.SessionParticipant(session) != id)
    throw WebError(403, "session " + std::to_string(session) + " is not this participant's");
  if (!store_.IsFinished(id)) {
    if (store_.FirstUnanswered(id) <= static_cast<int>(store_.Plan(id).size()))
      throw WebError(409, "trials remain unanswered");
    store_.SaveAnswers(id, answers);
    store_.Finish(id, session);
  }
  return json{{"completion_code", CompletionCode(id)}, {"completion_url", p_.online.completion_url}}
      .dump();
}

}  // namespace facestudy::web
