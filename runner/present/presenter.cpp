#include "runner/present/presenter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/option_field.h"
#include "facestudy/common/version.h"
#include "media/h264_writer.h"
#include "media/movie_reader.h"
#include "runner/playback/clip_stream.h"
#include "runner/present/further_questions.h"
#include "runner/present/glfw_display.h"
#include "runner/present/host.h"
#include "runner/present/pair_streams.h"
#include "runner/present/rating_window.h"
#include "runner/present/text_screens.h"
#include "runner/present/trial_loop.h"
#include "runner/present/trial_sound.h"
#include "runner/schedule/schedule.h"
#include "runner/session/admission.h"
#include "runner/session/movie_check.h"
#include "runner/session/refreshes_per_movie_frame.h"
#include "runner/session/session.h"
#include "runner/session/stored_session.h"
#include "runner/sound/sound_output.h"

namespace facestudy::present {

namespace {

// The record of an answered trial, with its timing figures.
store::TrialRecord Record(const std::string& participant, const schedule::PlannedTrial& tr,
                          const TrialRun& run, const PairStreams& streams, bool response_left) {
  // Keys pressed before the first frame were left out, so rt >= 0.
  const double rt = std::chrono::duration<double>(run.key.time - run.onset.time).count();
  store::TrialRecord rec{participant,
                         tr.expression,
                         tr.block,
                         tr.index,
                         tr.a_left,
                         response_left,
                         response_left == tr.a_left ? 1 : 0,
                         rt,
                         run.refreshes,
                         run.dropped};
  std::vector<double> work = run.work_ms, fresh = run.new_frame_ms;
  std::sort(work.begin(), work.end());
  std::sort(fresh.begin(), fresh.end());
  rec.timing = {work[work.size() / 2], work.back(), 1e3 * run.interval_max_s, streams.underruns(),
                fresh[fresh.size() / 2]};
  rec.repeat_of = tr.repeat_of;
  rec.timing.audio_offset_ms = run.audio_offset_ms;
  return rec;
}

}  // namespace

namespace {

// The display's timing: the sync test (at least 50 intervals), the timing policy, and
// whether the back buffer is kept over swaps. Refuses a session the policy forbids.
struct DisplayTiming {
  bool vsync = false, kept = false;
};

DisplayTiming CheckTiming(GlfwDisplay& display, const protocol::Protocol& p,
                          const SessionOptions& o, SessionSummary& sum) {
  const double period = 1.0 / p.refresh_hz;
  double mean = 0, sd = 0;
  display.SyncTest(60, &mean, &sd);
  DisplayTiming t;
  t.vsync = std::abs(mean - period) < 0.1 * period && sd < 0.2e-3;
  sum.timing_mode = t.vsync ? "vsync" : "paced";
  sum.measured_refresh_hz = mean > 0 ? 1.0 / mean : 0;
  if (!t.vsync && o.timing_policy == "vsync")
    throw InputError("display", 0,
                     "no real vsync (measured interval " + std::to_string(mean * 1e3) +
                         " ms) and the timing policy is \"vsync\" (strict: the protocol's "
                         "[timing] policy, or " +
                         OptionField("timing_policy") + "): refusing to run the study; " +
                         OptionField("timing_policy") +
                         " paced-ok runs it with paced timing, recorded as such");
  if (!t.vsync) {
    char b[256];
    std::snprintf(b, sizeof b,
                  "no real vsync (measured interval %.3f ms, sd %.3f ms, nominal %.3f ms): "
                  "pacing swaps by the clock; timing = paced",
                  mean * 1e3, sd * 1e3, period * 1e3);
    sum.warnings.push_back(b);
  }
  // Held refreshes swap without drawing where the back buffer is kept (measured);
  // FACESTUDY_REDRAW=1 draws every refresh whole, for comparison.
  t.kept = !std::getenv("FACESTUDY_REDRAW") && display.ProbeKeptBackBuffer();
  sum.back_buffer = t.kept ? "kept" : "redrawn";
  return t;
}

// What the trials of one session share.
struct Session {
  const protocol::Protocol& p;
  store::StudyStore& store;
  const SessionOptions& o;
  Display& display;
  Pacer& pacer;
  TextScreens& screens;
  DisplayTiming timing;
  session::CheckedMovies movies;
  std::shared_ptr<playback::FramePool> pool;
  long long id = 0;  // the session's row
  session::Session core;
  SessionSummary& sum;
  ShowPrompt show_prompt;               // the question band's text (the window's)
  sound::SoundOutput* sound = nullptr;  // the protocol's sound output; null: silent
  const TextRenderer* text = nullptr;   // the window's (a rating trial's screen)

  std::unique_ptr<PairStreams> Open(int trial) {  // trial counts from 1
    return OpenPair(p, movies, display, pool, core.trial(trial), sound, &sum.warnings);
  }
};

// Records trial `tr`'s responses (the first question's `first`, the others' `further`) as
// the session core decides: with its repeat when the trial dropped refreshes (summed over
// its questions) and the protocol says so (the plan then changes).
void StoreTrial(Session& s, const schedule::PlannedTrial& tr, const TrialRun& first,
                const FurtherAnswers& further, const PairStreams& streams) {
  const TrialRun run = WholeTrial(first, further.runs);
  store::TrialRecord rec = Record(s.o.participant, tr, run, streams, run.key.key == s.p.key_left);
  rec.further = FurtherResponses(s.p.design.questions, further, tr.a_left);
  session::TrialAnswer answer{
      tr.index, tr.expression, tr.a_left, rec.response_left, {run.dropped, 0}};
  answer.further_left = further.left;
  const session::AnswerOutcome out = s.core.Answer(answer);
  if (out.verdict != session::Verdict::kRecord)
    throw std::logic_error("presenter: the session refused trial " + std::to_string(tr.index) +
                           ": " + out.message);
  rec.repeat_of = out.repeat_of;
  s.store.RecordTrial(s.id, rec, out.repeat);
  if (out.repeat) {
    s.sum.warnings.push_back("trial " + std::to_string(tr.index) + " (" + tr.expression +
                             ") dropped " + std::to_string(run.dropped) +
                             " refresh(es): shown again at the end of block " +
                             std::to_string(tr.block));
    ++s.sum.repeated_trials;
  }
  s.sum.dropped_refreshes += run.dropped;
  if (s.sound) s.sum.audio_offsets_ms.push_back(first.audio_offset_ms);
  s.sum.max_work_ms = std::max(s.sum.max_work_ms, rec.timing.work_ms_max);
  s.sum.work_ms_medians.push_back(rec.timing.work_ms_median);
  ++s.sum.trials;
}

// Records rating trial `tr`: its clip's play `run`, the ratings of its screen `rated`
// (their times from the screen's onset), as the session core decides.
void StoreRatedTrial(Session& s, const schedule::PlannedTrial& tr, const TrialRun& run,
                     const WindowRating& rated, const PairStreams& streams) {
  store::TrialRecord rec = Record(s.o.participant, tr, run, streams, false);
  rec.response_left = false, rec.chose_a = 0;
  rec.ratings = rated.ratings, rec.plays = 1, rec.watched = 1;  // played to its end, once
  rec.rt_s = rated.ratings.front().submit_s;
  session::TrialAnswer answer{tr.index, tr.expression, tr.a_left, false, {run.dropped, 0}};
  for (const store::RatingRecord& r : rated.ratings) answer.ratings.push_back(r.value);
  const session::AnswerOutcome out = s.core.Answer(answer);
  if (out.verdict != session::Verdict::kRecord)
    throw std::logic_error("presenter: the session refused trial " + std::to_string(tr.index) +
                           ": " + out.message);
  s.store.RecordTrial(s.id, rec, out.repeat);
  s.sum.dropped_refreshes += run.dropped;
  if (s.sound) s.sum.audio_offsets_ms.push_back(run.audio_offset_ms);
  s.sum.work_ms_medians.push_back(rec.timing.work_ms_median);
  ++s.sum.trials;
}

// PlayTrial with the trial's sound, when it has one: scheduled at the predicted flip of its
// first frame, stopped at the answer, and its first sample at the output measured against
// the first frame's flip.
TrialRun PlaySounding(Session& s, PairStreams& streams, TrialPlayback pb) {
  if (!s.sound || !streams.sound) return PlayTrial(s.display, s.pacer, streams.clips(), pb);
  pb.sound_lead_s = s.sound->min_lead_s() + 0.005;
  pb.start_sound = [&](Clock::time_point flip) {
    s.sound->Schedule(std::move(*streams.sound), flip);
  };
  TrialRun run = PlayTrial(s.display, s.pacer, streams.clips(), pb);
  const sound::SoundStart st = s.sound->Status();
  if (st.started)
    run.audio_offset_ms =
        std::chrono::duration<double, std::milli>(st.first_sample - run.onset.time).count();
  s.sound->Stop();
  return run;
}

// The trials, from the first unanswered one on, as the session core steps through them;
// false when the participant quit.
bool RunTrials(Session& s) {
  session::Step step = s.core.Begin();
  const int first = s.core.next_unanswered();
  if (first > static_cast<int>(s.core.plan().size())) return true;  // all answered
  std::unique_ptr<PairStreams> prefetched = s.Open(first);
  if (s.screens.Ask(step.text, {}, "") == "ESCAPE") return false;
  step = s.core.Continue();
  TrialPlayback pb;
  // The lab display runs at the protocol's rate (a multiple of the movie's, checked).
  pb.refreshes_per_movie_frame = session::RefreshesPerMovieFrame(s.p.refresh_hz, s.p.movie_fps);
  pb.kept_back_buffer = s.timing.kept;
  pb.photodiode = s.p.photodiode;
  pb.response_keys = {s.p.key_left, s.p.key_right};
  while (step.kind == session::StepKind::kTrial || step.kind == session::StepKind::kBlockBreak) {
    if (step.kind == session::StepKind::kBlockBreak) {
      if (s.screens.Ask(step.text, {}, "") == "ESCAPE") return false;
      step = s.core.Continue();
    }
    const schedule::PlannedTrial tr = s.core.trial(step.trial);  // a copy
    std::unique_ptr<PairStreams> streams =
        prefetched && prefetched->shown == session::MoviesOf(s.p, tr) ? std::move(prefetched)
                                                                      : s.Open(tr.index);
    prefetched.reset();
    for (FrameSource* clip : streams->clips())
      static_cast<StreamSource*>(clip)->stream->WaitFilled(kRingFrames);
    if (s.o.autopilot) {
      const AutopilotKey a =
          s.o.autopilot(tr.catch_kind.empty() ? ScreenKind::kTrial : ScreenKind::kCatchTrial,
                        tr.a_left, tr.expression);
      pb.auto_key = a.key, pb.auto_delay_s = a.delay_s;
    }
    const bool rating = s.p.design.ratings();  // one clip, played to its end, then rated
    TrialPlayback play = pb;
    if (rating) play.once_frames = streams->frames, play.response_keys.clear();
    TrialRun run = PlaySounding(s, *streams, play);
    FurtherAnswers further;  // the design's later questions, asked while the clips play on
    WindowRating rated;
    if (run.key.key != "ESCAPE" && rating)
      rated = AskRating(s.display, s.pacer, *s.text, s.p.background, s.p.design.Asked());
    else if (run.key.key != "ESCAPE")
      further = AskFurtherQuestions(s.display, s.pacer, streams->clips(), pb, s.p.design.questions,
                                    s.show_prompt, s.o.autopilot, tr.a_left);
    if (run.key.key == "ESCAPE" || further.escaped || rated.escaped) {
      // The session core's pause: the whole trial again (every question), or stopped.
      streams.reset();
      const session::Step pause = session::PauseOf(step);
      step = session::StepAfterPause(pause, s.screens.Ask(pause.text, {}, "") == "ESCAPE");
      if (step.kind == session::StepKind::kStopped) return false;  // the window closes
      continue;  // the trial was not answered: it is shown again
    }
    // The next trial's clips start decoding now, while this one is stored; a repeat
    // planned by the answer may change which trial that is.
    const int count = static_cast<int>(s.core.plan().size());
    if (tr.index < count) prefetched = s.Open(tr.index + 1);
    if (rating)
      StoreRatedTrial(s, tr, run, rated, *streams);
    else
      StoreTrial(s, tr, run, further, *streams);
    if (static_cast<int>(s.core.plan().size()) != count) {
      prefetched.reset();
      if (tr.index < static_cast<int>(s.core.plan().size())) prefetched = s.Open(tr.index + 1);
    }
    step = s.core.current();
  }
  return true;
}

// InputError(participant) unless session::Admit lets the participant in.
void CheckAdmission(const store::StudyStore& store, const SessionOptions& o) {
  const session::AdmissionDecision d = session::Admit(
      session::StoredParticipant(store, o.participant), {o.resume, o.allow_finished});
  if (!d.admitted()) throw InputError(o.participant, 0, d.message);
}

}  // namespace

std::string SessionSummary::BriefReport() const {
  std::vector<double> work = work_ms_medians;
  std::sort(work.begin(), work.end());
  const double median = work.empty() ? 0.0 : work[work.size() / 2];
  auto fixed = [](double v, int digits) {  // printf's %.Nf, whatever the length
    std::string out(static_cast<size_t>(std::snprintf(nullptr, 0, "%.*f", digits, v)), '\0');
    std::snprintf(out.data(), out.size() + 1, "%.*f", digits, v);
    return out;
  };
  return participant + ": " + std::to_string(trials) + " trials recorded, " +
         std::to_string(dropped_refreshes) + " dropped refreshes, " +
         std::to_string(repeated_trials) + " trials repeated, timing " + timing_mode +
         " (measured " + fixed(measured_refresh_hz, 1) + " Hz, " + timestamp_source + ", " +
         scheduling + ", back buffer " + back_buffer + "), work per refresh: median " +
         fixed(median, 2) + " ms, max " + fixed(max_work_ms, 2) + " ms, " + driver +
         SoundOffsetsText(sound_device, audio_offsets_ms) +
         (quit_early ? ", quit early (recorded trials kept)" : "");
}

SessionSummary RunSession(const protocol::Protocol& p, store::StudyStore& store,
                          const SessionOptions& o) {
  CheckAdmission(store, o);
  return RunSession(
      p, [&store]() -> store::StudyStore& { return store; }, o);
}

SessionSummary RunSession(const protocol::Protocol& p,
                          const std::function<store::StudyStore&()>& open_store,
                          const SessionOptions& o) {
  session::CheckedMovies movies = session::CheckMovies(p, session::Viewer::kLab);
  // Real-time priority before the window exists, so the driver's threads inherit it.
  SessionSummary sum;
  sum.participant = o.participant;
  const std::unique_ptr<sound::SoundOutput> output =
      OpenProtocolSound(p, &sum.sound_device, &sum.warnings);
  const RealtimePriority priority(o.realtime);
  sum.scheduling = priority.scheduling();
  if (!priority.warning().empty()) sum.warnings.push_back(priority.warning());
  GlfwDisplay display(DisplayConfig::Of(p), movies.width, movies.height, o.monitor);
  const TextRenderer text;
  const ShowPrompt show_prompt = [&display, &text, &p](const std::string& prompt) {
    display.SetTrialText(text, prompt, p.design.xab() ? "Reference" : "");
  };
  show_prompt(p.design.question);
  sum.driver = display.driver();
  sum.timestamp_source = display.timestamp_source();
  sum.pair_width_deg = display.pair_size().shown_deg;
  if (!display.pair_size().note.empty())
    sum.warnings.push_back("pair size: " + display.pair_size().note);
  const DisplayTiming timing = CheckTiming(display, p, o, sum);
  // The store is opened, and the plan stored, only once the display is known to work and
  // the timing allowed.
  store::StudyStore& store = open_store();
  CheckAdmission(store, o);
  store.SavePlan(o.participant, schedule::MakeSchedule(p, o.participant));
  store::SessionInfo info{
      MachineName(),           sum.driver,           sum.timing_mode,    kVersion,
      sum.measured_refresh_hz, sum.timestamp_source, sum.pair_width_deg, sum.scheduling,
      sum.back_buffer,         o.timing_policy};
  if (output)  // the sound's device and its latency, for the methods section
    info.audio = nlohmann::json{{"api", "PortAudio"},
                                {"device", output->device_name()},
                                {"rate_hz", output->rate_hz()},
                                {"output_latency_ms", 1e3 * output->output_latency_s()}}
                     .dump();
  const long long id = store.StartSession(o.participant, info);
  Pacer pacer(display, timing.vsync, 1.0 / p.refresh_hz);
  TextScreens screens(display, pacer, text, p.background, o.autopilot);
  Session s{p, store, o, display, pacer, screens, timing, std::move(movies),
            std::make_shared<playback::FramePool>(), id,
            // A finished participant runs again only with allow_finished: as one who is not.
            session::Session(session::SessionRules::Of(p), store.Plan(o.participant),
                             store.Answers(o.participant), false),
            sum, show_prompt, output.get(), &text};
  if (!RunTrials(s)) {
    sum.quit_early = true;
    return sum;
  }
  const session::Step end = s.core.StepAfterAnswers();
  if (end.kind == session::StepKind::kEndText) screens.Ask(end.text, {}, "");
  // The questionnaire as the screens took it: a participant may leave items out (Escape
  // twice), and what they gave is kept, as the lab always has.
  const std::map<std::string, std::string> answers = RunQuestionnaire(screens, p.questionnaire);
  if (!s.core.Finish()) throw std::logic_error("presenter: trials remain unanswered at the end");
  store.SaveAnswers(o.participant, answers);
  store.Finish(o.participant, id);
  return sum;
}

}  // namespace facestudy::present
