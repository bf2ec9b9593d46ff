#include "runner/web/web_study.h"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "facestudy/common/ascii.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/common/version.h"
#include "runner/schedule/schedule.h"
#include "runner/session/admission.h"
#include "runner/session/refreshes_per_movie_frame.h"
#include "runner/session/stored_session.h"
#include "runner/store/record_study.h"
#include "runner/web/crypto.h"
#include "runner/web/page_json.h"
#include "runner/web/rating_answers.h"
#include "runner/web/request_schema.h"

namespace facestudy::web {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The longest response time a trial's answer may report, s (the first question's and
// every further one's, each from its own onset).
constexpr double kMaxResponseSeconds = 3600;

// The largest sound offset from frame 0 a trial may report, ms (either way).
constexpr double kMaxAudioOffsetMs = 1e4;

// What sessions.audio keeps of a browser session's sound: the page's audio context, as
// the client object `sent` describes it (its audio* entries: sample rate, output and base
// latency, ms, the clock used), in JSON; empty when the page described none.
std::string SessionAudio(const json& sent) {
  json audio = {{"output", "Web Audio"}};
  for (const auto& [key, value] : sent.items())
    if (key.rfind("audio", 0) == 0) audio[key] = value;
  if (audio.size() == 1) return "";
  return audio.dump(-1, ' ', false, json::error_handler_t::replace);
}

// The questionnaire's answers as text, each at most 64 characters; the session checks
// them against the protocol.
std::map<std::string, std::string> AnswerTexts(const json& a) {
  if (!a.is_object()) throw WebError(400, "field 'answers' must be an object");
  if (a.size() > 256) throw WebError(400, "answers: more items than any protocol asks");
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : a.items()) {
    if (k.size() > 64) throw WebError(400, "answers: an item id longer than 64 characters");
    out[k] = TextField(a, k.c_str(), 64);
  }
  return out;
}

// Whether a trial's answer `key` of `j` names the left clip: "left" or "right", else 400.
bool ResponseLeft(const json& j, const char* key) {
  const std::string response = TextField(j, key, 8);
  if (response != "left" && response != "right")
    throw WebError(400, std::string("field '") + key + "' must be \"left\" or \"right\"");
  return response == "left";
}

// The answers to the further questions of a trial (`questions` after the first) that body
// `j` holds in `further`: [{response: "left"|"right", rt_s: s from that question's onset,
// 0 to kMaxResponseSeconds}], one per further question in their order (a design of one
// question: none, and the field may be left out). `a_left`: the pair's first condition on
// the left (chose_a). 400 for another count or a bad entry.
std::vector<store::QuestionResponse> FurtherAnswers(
    const json& j, const std::vector<protocol::Question>& questions, bool a_left) {
  static const json kNone = json::array();
  const json& further =
      HasField(j, "further")
          ? ObjectArrayField(j, "further", protocol::kMaxQuestions, {"response", "rt_s"})
          : kNone;
  const size_t expected = questions.size() - 1;
  if (further.size() != expected)
    throw WebError(400, "field 'further' must hold one answer per question after the first, " +
                            std::to_string(expected) + " (it holds " +
                            std::to_string(further.size()) + ")");
  std::vector<store::QuestionResponse> out;
  for (size_t i = 0; i < further.size(); ++i) {
    try {
      store::QuestionResponse r;
      r.question = questions[i + 1].id;
      r.response_left = ResponseLeft(further[i], "response");
      r.chose_a = r.response_left == a_left ? 1 : 0;
      r.rt_s = NumberField(further[i], "rt_s", 0, kMaxResponseSeconds);
      out.push_back(r);
    } catch (const WebError& e) {
      throw WebError(400, "field 'further', entry " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  return out;
}

// 409 unless session::Admit lets the participant in: a page always resumes an interrupted
// session and never runs a finished participant again.
void CheckAdmission(const store::StudyStore& store, const std::string& id) {
  const session::AdmissionDecision d =
      session::Admit(session::StoredParticipant(store, id), {/*resume=*/true, /*again=*/false});
  if (!d.admitted()) throw WebError(409, d.participant_message);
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
                   const std::map<std::string, std::string>& movie_urls,
                   std::function<void(const std::string&)> problem)
    : p_(p),
      rules_(session::SessionRules::Of(p)),
      movie_urls_(movie_urls),
      problem_(std::move(problem)),
      study_(study),
      store_(study, store::Access::kWrite) {
  store::RecordStudy(store_, p_);
  secret_ = StudySecret(study);
  protocol_json_ = ProtocolJson(p_).dump();
  rules_.repeat.max_fraction = p_.online.max_repeat_fraction;
  prolific_ids_ = ReadProlificIds(study);
  LoadPlaces();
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
  return AsciiUpper(HmacSha256Hex(secret_, "complete:" + participant).substr(0, 10));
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
void WebStudy::CheckLink(const nlohmann::json& j, bool prolific,
                         const std::string& external) const {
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
  const json j = ParseBody(body, {"participant", "PROLIFIC_PID", "STUDY_ID", "SESSION_ID", "sig"});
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
  CheckAdmission(store_, id);
  store_.SavePlan(id, PlanFor(id));
  if (places_[id].cell > 0) store_.SetCell(id, places_[id].cell);
  if (p_.online.store_external_id) store_.SetExternalId(id, external);
  if (prolific) KeepProlificId(id, j);
  Seen(id);
  session::Session s = session::StoredSession(store_, id, rules_);
  const session::Step begin = s.Begin();
  const session::Step then = s.Continue();
  return R"({"token":")" + TokenFor(id) + R"(","participant":")" + id + R"(","protocol":)" +
         protocol_json_ + R"(,"plan":)" + PlanJson(s.plan(), id) + R"(,"next":)" +
         std::to_string(s.next_unanswered()) + R"(,"step":)" + StepJson(begin).dump() +
         R"(,"then":)" + StepJson(then).dump() + R"(,"online":)" + OnlineJoinJson(id) + "}";
}

std::string WebStudy::StartSession(const std::string& token, const std::string& body) {
  const std::string id = Participant(token);
  const json j = ParseBody(body, {"refresh_hz", "client", "pair_width_deg"});
  store::SessionInfo info;
  info.machine = "browser";
  info.measured_refresh_hz = NumberField(j, "refresh_hz", 10, 1000);
  const int hold = session::RefreshesPerMovieFrame(info.measured_refresh_hz, p_.movie_fps);
  json client = json::parse(FlatObjectField(j, "client", 32));
  // The hold the page is told, and the movie rate it gives, stored with what the browser
  // said of itself (as the page sent them before the session decided them).
  client["refreshesPerMovieFrame"] = hold;
  client["movieFpsShown"] = info.measured_refresh_hz / hold;
  info.client = client.dump(-1, ' ', false, json::error_handler_t::replace);
  const json& sent = j.at("client");
  const auto agent = sent.find("userAgent");  // any type may come: only a string names it
  info.driver = agent != sent.end() && agent->is_string() ? agent->get<std::string>().substr(0, 256)
                                                          : std::string("unknown browser");
  info.timing_mode = "browser";
  info.program_version = kVersion;
  info.timestamp_source = "requestAnimationFrame + performance.now()";
  info.pair_width_deg =
      HasField(j, "pair_width_deg") ? NumberField(j, "pair_width_deg", 0, 179) : 0;
  info.scheduling = "browser";
  info.timing_policy = p_.timing_policy;
  if (p_.audio.plays()) info.audio = SessionAudio(sent);  // kept in client too
  if (!sessions_per_participant_.Allow(id))
    throw WebError(429, "too many new sessions for this participant: slow down");
  std::lock_guard<std::mutex> lock(mutex_);
  CheckAdmission(store_, id);
  CheckOnlineGate(id);
  Seen(id);
  if (store_.SessionCount(id) >= kMaxSessionsPerParticipant)
    throw WebError(409, "this participant has started " +
                            std::to_string(kMaxSessionsPerParticipant) +
                            " sessions, the most one may: ask the experimenter");
  return json{{"session", store_.StartSession(id, info)}, {"refreshes_per_movie_frame", hold}}
      .dump();
}

std::string WebStudy::Trial(const std::string& token, const std::string& body) {
  const std::string id = Participant(token);
  const bool rating = p_.design.ratings();
  const json j =
      rating
          ? ParseBody(body, {"session", "trial", "expression", "a_left", "ratings", "plays",
                             "watched", "refreshes_shown", "refreshes_dropped", "interval_ms_max",
                             "work_ms_median", "focus_lost", "audio_offset_ms"})
          : ParseBody(body, {"session", "trial", "expression", "a_left", "response", "rt_s",
                             "refreshes_shown", "refreshes_dropped", "interval_ms_max",
                             "work_ms_median", "focus_lost", "further", "audio_offset_ms"});
  const long long session = IntField(j, "session", 1, 1LL << 52);
  store::TrialRecord t;
  t.participant = id;
  t.trial = static_cast<int>(IntField(j, "trial", 1, 1 << 24));
  t.expression = TextField(j, "expression", 64);
  t.a_left = BoolField(j, "a_left");
  if (rating) {  // the answers on the scales; the choice columns hold 0
    const RatedTrial r =
        ParseRatedTrial(j, p_.design.Asked(), rules_.clips_rated, p_.design.play_through);
    t.ratings = r.ratings, t.plays = r.plays, t.watched = r.watched;
    t.rt_s = r.ratings.front().submit_s;
  } else {
    t.response_left = ResponseLeft(j, "response");
    t.chose_a = t.response_left == t.a_left ? 1 : 0;
    t.rt_s = NumberField(j, "rt_s", 0, kMaxResponseSeconds);
    t.further = FurtherAnswers(j, p_.design.Asked(), t.a_left);
  }
  t.refreshes_shown = static_cast<int>(IntField(j, "refreshes_shown", 0, 10000000));
  t.refreshes_dropped = static_cast<int>(IntField(j, "refreshes_dropped", 0, 10000000));
  t.timing.interval_ms_max = NumberField(j, "interval_ms_max", 0, 1e7);
  t.timing.work_ms_median = NumberField(j, "work_ms_median", 0, 1e7);
  t.focus_lost = static_cast<int>(IntField(j, "focus_lost", 0, 1000000));
  if (HasField(j, "audio_offset_ms")) {  // absent (an older page, no sound played): NaN
    if (!p_.audio.plays())
      throw WebError(400, "field 'audio_offset_ms': this study's trials play no sound");
    t.timing.audio_offset_ms =
        NumberField(j, "audio_offset_ms", -kMaxAudioOffsetMs, kMaxAudioOffsetMs);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (store_.SessionParticipant(session) != id)
    throw WebError(403, "session " + std::to_string(session) + " is not this participant's");
  CheckOnlineGate(id);
  session::Session s = session::StoredSession(store_, id, rules_);
  session::TrialAnswer answer{
      t.trial, t.expression, t.a_left, t.response_left, {t.refreshes_dropped, t.focus_lost}};
  for (const store::QuestionResponse& r : t.further) answer.further_left.push_back(r.response_left);
  for (const store::RatingRecord& r : t.ratings) answer.ratings.push_back(r.value);
  const session::AnswerOutcome out = s.Answer(answer);
  if (out.verdict == session::Verdict::kConflict && problem_)
    problem_(id + " sent a different answer to trial " + std::to_string(t.trial) +
             ", which was already answered: refused (409), the stored answer kept");
  const bool duplicate = out.verdict == session::Verdict::kDuplicate;
  if (!duplicate && out.verdict != session::Verdict::kRecord) throw WebError(409, out.message);
  if (!duplicate) {
    if (p_.design.mushra()) NameClips(s.plan()[static_cast<size_t>(t.trial - 1)], id, t);
    t.repeat_of = out.repeat_of;
    store_.RecordTrial(session, t, out.repeat);
    ++trials_recorded_;
    ++places_[id].answered;
  }
  Seen(id);
  return std::string(R"({"recorded":true,"duplicate":)") + (duplicate ? "true" : "false") +
         R"(,"repeat":)" + (out.repeat ? "true" : "false") + R"(,"plan":)" +
         PlanJson(s.plan(), id) + R"(,"next":)" + std::to_string(s.next_unanswered()) +
         R"(,"step":)" + StepJson(s.StepAfterAnswers()).dump() + R"(,"resume":)" +
         StepJson(s.StepAfterInstructions()).dump() + "}";
}

std::string WebStudy::Finish(const std::string& token, const std::string& body) {
  const std::string id = Participant(token);
  const json j = ParseBody(body, {"session", "answers"});
  const long long session = IntField(j, "session", 1, 1LL << 52);
  if (!j.contains("answers")) throw WebError(400, "missing field 'answers'");
  const std::map<std::string, std::string> answers = AnswerTexts(j.at("answers"));
  std::lock_guard<std::mutex> lock(mutex_);
  if (store_.SessionParticipant(session) != id)
    throw WebError(403, "session " + std::to_string(session) + " is not this participant's");
  CheckOnlineGate(id);
  session::Session s = session::StoredSession(store_, id, rules_);
  if (!s.finished()) {
    const std::string problem = s.CheckAnswers(answers);
    if (!problem.empty()) throw WebError(400, "answers: " + problem);
    if (!s.Finish()) throw WebError(409, "trials remain unanswered");
    store_.SaveAnswers(id, answers);
    store_.Finish(id, session);
    places_[id].finished = true;
  }
  return json{{"completion_code", CompletionCode(id)}, {"completion_url", p_.online.completion_url}}
      .dump();
}

}  // namespace facestudy::web
