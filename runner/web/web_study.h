#pragma once
// The study behind `facestudy serve`, without HTTP: what each request of a participant's
// page does to the study's store. Every body is JSON, checked against its schema (known
// keys only, types, ranges) before anything is stored; a rejection is a WebError with a
// 4xx status and one line. Thread-safe: one store connection behind one mutex, each trial
// one committed transaction before the reply (nothing acknowledged is ever lost).
//
// Identity: a participant arrives with an external id (?participant=ID, or Prolific's
// PROLIFIC_PID). The store holds only the pseudonym "w" + HMAC-SHA-256(secret, id) (20
// hex digits), unless the protocol's [online] store_external_id keeps the raw id too. The
// secret is <study>/web_secret (32 random bytes, mode 0600, made once). The session token
// is "<pseudonym>.<HMAC(secret, pseudonym)>": it survives a server restart, and names one
// participant only. The schedule is MakeSchedule(protocol, pseudonym): what
// `facestudy run --participant <pseudonym>` would show.

#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>

#include "runner/protocol/protocol.h"
#include "runner/schedule/schedule.h"
#include "runner/session/session.h"
#include "runner/store/study_store.h"
#include "runner/web/online_places.h"
#include "runner/web/prolific_ids.h"
#include "runner/web/rate_limiter.h"

namespace facestudy::web {

// The most sessions one participant may start (each reload of the page starts one).
inline constexpr int kMaxSessionsPerParticipant = 200;

struct WebError : std::runtime_error {
  WebError(int http_status, const std::string& line)
      : std::runtime_error(line), status(http_status) {}
  int status;
};

class WebStudy {
 public:
  // `p` with its pairs resolved; `movie_urls[m]` is the URL the page fetches movie m
  // (a path relative to p.stimuli) from. Opens (creates) <study>/study.sqlite for writing
  // and records the protocol in it as `run` does.
  // `problem` is told what an operator should see (a participant's second, different
  // answer to a trial); empty: dropped.
  WebStudy(const protocol::Protocol& p, const std::filesystem::path& study,
           const std::map<std::string, std::string>& movie_urls,
           std::function<void(const std::string&)> problem = {});

  // POST /api/join {participant [, sig] | PROLIFIC_PID, STUDY_ID, SESSION_ID}: plans the
  // participant's schedule (once) and returns {token, participant, protocol, plan, next}.
  // protocol.audio {play, volume_db (dB), headphone_check} is there only when the
  // protocol's trials play sound. A finished participant gets 409.
  std::string Join(const std::string& body);
  // POST /api/session {refresh_hz, client{...} [, pair_width_deg]}: a session row, timing
  // "browser"; returns {session, refreshes_per_movie_frame}: the refreshes each movie frame
  // is held for at the measured refresh_hz (session::RefreshesPerMovieFrame), stored in
  // sessions.client as refreshesPerMovieFrame with the movie rate it gives, movieFpsShown.
  // With sound, the client's audio* entries (the page's AudioContext: rate, latencies, ms,
  // clock) are kept in sessions.audio as well ({"output": "Web Audio", ...}).
  std::string StartSession(const std::string& token, const std::string& body);
  // POST /api/trial {session, trial, expression, a_left, response, rt_s, ..., further}:
  // records the next unanswered trial; the same trial again is acknowledged, not stored
  // twice. response/rt_s answer the design's first question (rt_s: s from the clips' first
  // frame); `further` [{response: "left"|"right", rt_s: s from that question's onset}]
  // answers the others, one each in their order (left out or [] for a design of one
  // question), stored with the question ids in TrialRecord::further. Another count, or a
  // response or rt_s (0 to 3600) that is not one, is 400. audio_offset_ms (optional;
  // null or absent: not measured, NaN, as from an older page): where the sound's first
  // sample left the output against frame 0's presentation, ms, -1e4 to 1e4, stored in
  // timing.audio_offset_ms; out of range, not a number, or sent by a study whose trials
  // play no sound, 400.
  // Returns {recorded, duplicate, repeat, plan, next, step, resume}: `step` the step after
  // the answers (a break names its `then`, a trial its `pause` and the pause its `stop`),
  // `resume` the step after "welcome back" for an
  // answer a page sends again after a reload (the next trial, no break before it).
  std::string Trial(const std::string& token, const std::string& body);
  // POST /api/finish {session, answers{}}: the questionnaire, and the participant is
  // finished; returns {completion_code, completion_url}. Repeating it is harmless.
  std::string Finish(const std::string& token, const std::string& body);
  // POST /api/device {DeviceFindings' fields}: the device check, judged (JudgeDevice),
  // stored with its time (a later check replaces it) and returned as {passed, failed[],
  // reasons[], screen_out_code, screen_out_url} (the code and URL only for a failed one: the
  // protocol's screen_out_code, and Prolific's completion link with it for a Prolific
  // participant). A participant turned away may start no session until a check passes.
  std::string Device(const std::string& token, const std::string& body);
  // POST /api/consent {accepted: true}: consent given, stored with its time. With an
  // [online] consent text a session cannot start before it (403).
  std::string Consent(const std::string& token, const std::string& body);
  // What the experimenter's dashboard shows (admin_state.h), as JSON; the choices made
  // only with `show_results`.
  std::string AdminState(bool show_results);
  // The study's trials so far as the export's derived trials.csv (pseudonyms only).
  std::string ExportTrialsCsv();

  // The clip the device check decodes (the study's heaviest), by its URL.
  // The movie URL ("/movies/<n>.mp4") a MUSHRA clip's blind URL ("/movies/b/<24 hex>.mp4",
  // one per participant, trial and place, so that neither its name nor its number tells
  // which condition it is) stands for; empty for any other path. Thread-safe.
  std::string MovieOfBlindUrl(const std::string& path) const;
  void SetDeviceClip(const std::string& url) { device_clip_ = url; }
  // The wall clock of last-seen times and abandonment (tests); system_clock::now by default.
  void SetClock(std::function<WallClock::time_point()> now) { now_ = std::move(now); }

  // The pseudonym a token names; WebError 401 for a token this study did not issue.
  std::string Participant(const std::string& token) const;
  std::string Pseudonym(const std::string& external_id) const;
  std::string TokenFor(const std::string& pseudonym) const;
  // The signature of a participant link (?participant=ID&sig=...): 24 hex digits of
  // HMAC-SHA-256(secret, "link:" + ID). What `facestudy links` writes.
  std::string LinkSignature(const std::string& external_id) const;
  int trials_recorded() const { return trials_recorded_; }

 private:
  void CheckLink(const nlohmann::json& join, bool prolific, const std::string& external) const;
  void NameClips(const schedule::PlannedTrial& planned, const std::string& id,
                 store::TrialRecord& t) const;
  std::string PlanJson(const std::vector<schedule::PlannedTrial>& trials,
                       const std::string& participant) const;
  std::string CompletionCode(const std::string& participant) const;
  // Under mutex_ (web_study_online.cpp): the plan of participant `id` (a newcomer of a
  // study with cells gets one, or 409 when all are full); a request seen from `id`; the
  // Prolific ids of a Prolific join kept; the online part of the join's reply.
  std::vector<schedule::PlannedTrial> PlanFor(const std::string& id);
  void Seen(const std::string& id);
  // 403 for a participant the device check turned away, or without the consent asked for
  // (StartSession, Trial and Finish).
  void CheckOnlineGate(const std::string& id) const;
  void KeepProlificId(const std::string& id, const nlohmann::json& join);
  std::string OnlineJoinJson(const std::string& id) const;
  void LoadPlaces();
  std::map<std::string, Place> places_;
  std::map<std::string, ProlificId> prolific_ids_;
  std::function<WallClock::time_point()> now_ = [] { return WallClock::now(); };
  std::string device_clip_;
  std::string admin_cache_;  // AdminState's last reply, its time and whether with results
  WallClock::time_point admin_cache_time_{};
  bool admin_cache_results_ = false;
  protocol::Protocol p_;
  session::SessionRules rules_;
  std::map<std::string, std::string> movie_urls_;
  std::function<void(const std::string&)> problem_;
  std::string secret_, protocol_json_;
  // A MUSHRA trial's hidden clips by their blind URLs (BlindUrl): "/movies/b/<hex>.mp4" ->
  // the movie's own URL; filled as plans are sent, read by the server's GET.
  mutable std::mutex blind_mutex_;
  mutable std::map<std::string, std::string> blind_urls_;
  std::filesystem::path study_;
  mutable std::mutex mutex_;
  store::StudyStore store_;
  int trials_recorded_ = 0;
  // A page joins once per load and starts one session per join: bursts of 10, then one
  // a second, per participant (a reloading page is not slowed; a script is).
  RateLimiter joins_per_participant_{1, 10}, sessions_per_participant_{1, 10};
};

// Reads <study>/web_secret, or makes it (32 random bytes as hex, mode 0600, written to a
// temporary name and renamed). Throws InputError for a file that is not 64 hex digits.
std::string StudySecret(const std::filesystem::path& study);

// The signature of a participant link under `secret` (see WebStudy::LinkSignature).
std::string SignLink(const std::string& secret, const std::string& external_id);

}  // namespace facestudy::web
