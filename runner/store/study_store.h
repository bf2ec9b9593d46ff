#pragma once
// The session store: one SQLite database per study (<study>/study.sqlite), WAL journal,
// synchronous=FULL, one committed transaction per trial, so a session killed at any
// moment keeps every answered trial and resumes at the first unanswered one; a UNIQUE
// constraint makes recording a trial twice impossible. Schema versioned (schema_version).

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runner/schedule/schedule.h"

struct sqlite3;

namespace facestudy::store {

// 2: planned_trials.repeat_of; per-trial work and interval figures, timestamp source and
// decoder underruns in frame_timing; pair size, timestamp source, scheduling in sessions.
// 3: sessions.back_buffer; frame_timing.work_ms_median_new_frame.
// 4: sessions.timing_policy (the policy asked for, beside timing_mode, the timing got);
//    frame_timing.frames_shown/frames_dropped renamed refreshes_shown/refreshes_dropped
//    (they count display refreshes, not movie frames).
// 5: browser sessions: participants.external_id (the raw id, kept only when the protocol
//    asks), sessions.client (the browser's environment, JSON), frame_timing.focus_lost.
// 6: planned_trials.condition_a/condition_b (designs of N conditions; "A"/"B" before).
// 7: question_responses: the answers to a trial's questions after the first, one row per
//    trial and question (the first's stays in responses); an older store has none and
//    reads as one question. planned_trials.catch_kind: a catch trial's kind, '' for the
//    others (an older store has no catch trials).
// 8: sound: frame_timing.audio_offset_ms (NULL: no sound played, as in every older store)
//    and sessions.audio (the sound device or the page's audio context; NULL: no sound).
// 9: online_participants: a browser participant's counterbalancing cell, consent and
//    device check (online_store.cpp); ratings: a rating design's answers (rating_rows.h).
inline constexpr int kSchemaVersion = 10;

// The problem of a study given as a file (study.sqlite itself, say).
inline constexpr const char* kStudyIsAFolder =
    "is a file, not a study folder: a study is the folder that holds study.sqlite";

struct SessionInfo {
  std::string machine, driver, timing_mode, program_version;
  double measured_refresh_hz = 0;
  std::string timestamp_source = {};  // "GLX_OML_sync_control" or "glFinish + steady clock"
  double pair_width_deg = 0;          // as shown (0: fitted to the window, size unknown)
  std::string scheduling = "normal";  // the presenter's: "normal" or "SCHED_FIFO 10"
  // "kept": the back buffer keeps its content over a swap (measured), so refreshes that
  // hold a movie frame swap without drawing; "redrawn": every refresh is drawn whole.
  std::string back_buffer = "redrawn";
  std::string timing_policy = "paced-ok";  // asked for: "vsync" or "paced-ok"
  // A browser session's environment as JSON (browser, OS, screen, devicePixelRatio,
  // calibration); empty for the lab presenter.
  std::string client = {};
  // The sound's output, small JSON: the lab window's PortAudio device (host API, name,
  // rate, latency) or the page's AudioContext (sample rate, latencies, clock); empty for a
  // session that plays no sound (stored as NULL).
  std::string audio = {};
};

// How the refreshes of one trial went, beyond TrialRecord's refreshes_shown (refreshes from the
// first frame to the response) and refreshes_dropped (intervals > 1.5 periods, or MSC jumps).
struct FrameTiming {
  double work_ms_median = 0;  // upload + draw + swap call per refresh, without waiting
  double work_ms_max = 0;
  double interval_ms_max = 0;  // longest swap-to-swap interval
  int decoder_underruns = 0;   // times a movie frame was not decoded in time
  // The median over the refreshes that show a new movie frame (two uploads and a draw),
  // ms; with a kept back buffer the others are a swap alone.
  double work_ms_median_new_frame = 0;
  // The trial's sound: its first sample at the output minus frame 0's presentation, ms
  // (positive: the sound late), as the lab window (PortAudio's output time against the
  // predicted flip) or the page (Web Audio's output clock) measured it. NaN: the trial
  // played no sound, or the page did not say (stored as NULL).
  double audio_offset_ms = std::nan("");
};

// The answer to one further question of a trial (the design's questions after the first).
struct QuestionResponse {
  std::string question;  // its id (protocol::Question::id)
  bool response_left = false;
  int chose_a = 0;  // 0/1: the pair's first condition chosen
  double rt_s = 0;  // s from the moment the question was shown
};

// A rating design's answer to one question of a trial.
struct RatingRecord {
  std::string question;                              // its id
  double value = 0;                                  // on the question's scale
  double first_move_s = std::nan(""), submit_s = 0;  // s from the rating's onset
  // A MUSHRA trial's clip: its condition, its place (1 ..) in the order shown, how often
  // it was played through and the share of its frames shown while it was the one
  // selected. A one-clip trial's rating: condition empty (the trial's condition_a),
  // position 0, plays -1 and watched NaN (the trial's plays and watched).
  std::string condition = {};
  int position = 0, plays = -1;
  double watched = std::nan("");
};

struct TrialRecord {
  std::string participant, expression;
  int block = 0, trial = 0;
  bool a_left = false, response_left = false;  // a: the pair's first condition, condition_a
  int chose_a = 0;
  double rt_s = 0;
  int refreshes_shown = 0, refreshes_dropped = 0;
  FrameTiming timing = {};  // the presenter's measurements (0 for simulated trials)
  int repeat_of = 0;        // the trial this one repeats (0: an original trial)
  bool superseded = false;  // a later repeat replaces this trial (it dropped frames)
  int focus_lost = -1;      // browser: times the page lost focus or visibility; -1: not known
  std::string condition_a = "A", condition_b = "B";  // the pair's conditions (planned_trials)
  long long session = 0;  // read by Trials(): the session that answered (RecordTrial's own)
  // The answers to the design's further questions, in its order (empty: a design of one
  // question, or a store recorded before several were asked). The first question's is
  // response_left/chose_a/rt_s above.
  std::vector<QuestionResponse> further = {};
  // A catch trial's kind (planned_trials.catch_kind); its right answer is condition_a, so
  // chose_a says whether it was answered right. Empty: not a catch trial.
  std::string catch_kind = {};
  // A rating design's answers, one per question in order (empty otherwise), how often the
  // clip was played and the share of it watched (0 to 1; NaN: not said).
  std::vector<RatingRecord> ratings = {};
  int plays = 0;
  double watched = std::nan("");
};

// A session as the store holds it: Sessions() returns them.
struct StoredSession {
  long long id = 0;  // what StartSession returned
  std::string participant;
  SessionInfo info;
};

// A participant as an online study's dashboard and approvals see them (OnlineParticipants).
struct OnlineParticipant {
  std::string participant;  // the pseudonym
  int cell = 0;             // the counterbalancing cell (0: none)
  bool finished = false;
  // UTC "YYYY-MM-DD HH:MM:SS": joined; consent given and device checked ("" for not yet);
  // the last trial answered, else the last session started, else the join.
  std::string joined, consented, device_checked, last_activity;
  int device_passed = -1;    // the device check: 1 passed, 0 turned away, -1 not done
  std::string device_check;  // its findings (JSON; "" when not done)
  int trials_planned = 0, trials_answered = 0;  // repeats included
  int catch_answered = 0, catch_right = 0;
  long long refreshes_shown = 0, refreshes_dropped = 0;  // over the answered trials
  std::string client;  // the last session's environment (SessionInfo::client; "" for none)
  double measured_refresh_hz = 0;  // the last session's
};

// How a command opens the store: writers (run, simulate, demo) may create and migrate it;
// readers (export, analyze --study) never write, and work on read-only media.
enum class Access { kWrite, kRead };

class StudyStore {
 public:
  // Opens <dir>/study.sqlite; a writer creates it (and dir) when absent. Before anything
  // is written, and for readers too, the file is checked: the SQLite header, PRAGMA
  // quick_check, a facestudy schema_version table (an empty new file excepted, for a
  // writer) of this program's version or older, every table of the schema, and values in
  // the responses and planned trials that a writer stores (store_check.h): a response
  // with chose_a 7 or rt_s -1, or to a trial never planned, is refused as damaged, never
  // read nor repaired. A reader upgrades an older schema in a copy in memory, never in
  // the file. Throws InputError(path) naming the problem (and the table and row), with a
  // hint to restore a damaged file from a copy.
  explicit StudyStore(const std::filesystem::path& dir, Access access = Access::kWrite);
  ~StudyStore();
  StudyStore(const StudyStore&) = delete;
  StudyStore& operator=(const StudyStore&) = delete;

  // Study-wide settings (protocol name, stimulus set, seed), set once.
  void SetStudyValue(const std::string& key, const std::string& value);
  std::string StudyValue(const std::string& key) const;

  bool HasParticipant(const std::string& id) const;
  bool IsFinished(const std::string& id) const;
  // Writes the plan (catch trials with their kind) if the participant has none; otherwise
  // checks that the stored plan, without the repeats added during sessions, is identical.
  void SavePlan(const std::string& participant, const std::vector<schedule::PlannedTrial>& plan);
  std::vector<schedule::PlannedTrial> Plan(const std::string& participant) const;
  long long StartSession(const std::string& participant, const SessionInfo& info);
  // One transaction: the response, its frame timing and t.further (one row per further
  // question; all or nothing). Throws if already recorded, or if t.further names a
  // question twice.
  // With `repeat` (what session::Session::Answer planned) the same transaction plans it
  // at repeat->index, and the trials from there on move one place on; the answered trial
  // is then superseded.
  void RecordTrial(long long session, const TrialRecord& t,
                   const std::optional<schedule::PlannedTrial>& repeat = std::nullopt);
  // The stored answers of a participant: trial -> true for the left movie.
  std::map<int, bool> Answers(const std::string& participant) const;
  // How many answered trials the store holds (every participant, superseded included).
  long long ResponseCount() const;
  // How many sessions the participant has started (0 for none).
  int SessionCount(const std::string& participant) const;
  // The participant a session row belongs to ("" when there is no such session).
  std::string SessionParticipant(long long session) const;
  // Keeps the raw external id (a Prolific PID, say) of a pseudonymous participant.
  void SetExternalId(const std::string& participant, const std::string& external_id);
  // Online studies (online_store.cpp): the participant's cell, consent given now, and
  // the device check's verdict and findings (JSON) now. The participant must exist.
  void SetCell(const std::string& participant, int cell);
  void SetConsented(const std::string& participant);
  void SaveDeviceCheck(const std::string& participant, bool passed, const std::string& findings);
  // Every participant, in the order they joined, with what OnlineParticipant holds.
  std::vector<OnlineParticipant> OnlineParticipants() const;
  void SaveAnswers(const std::string& participant,
                   const std::map<std::string, std::string>& answers);
  void Finish(const std::string& participant, long long session);

  // Answered trials in presentation order; superseded ones only when asked for. Each with
  // its further answers (TrialRecord::further) in the order RecordTrial was given them.
  std::vector<TrialRecord> Trials(bool include_superseded = false) const;
  std::vector<std::string> Participants() const;
  // Every session, participants in order, each participant's in the order they started.
  std::vector<StoredSession> Sessions() const;
  std::map<std::string, std::map<std::string, std::string>> Answers() const;
  // <dir>/study.sqlite, for messages.
  const std::string& path() const { return path_; }

 private:
  void Exec(const std::string& sql) const;
  void OpenForWriting(const std::filesystem::path& dir);
  void OpenForReading();
  // quick_check, the schema version (0 when the file has no facestudy schema) and, for a
  // facestudy schema, its tables and rows (store_check.h).
  long long CheckedVersion() const;
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace facestudy::store
