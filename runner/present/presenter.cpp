#include "runner/present/presenter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>

#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/version.h"
#include "runner/playback/clip_stream.h"
#include "runner/present/glfw_display.h"
#include "runner/present/host.h"
#include "runner/present/text_screens.h"
#include "runner/present/trial_loop.h"
#include "runner/schedule/schedule.h"
#include "stimuli/video/h264_writer.h"
#include "stimuli/video/movie_reader.h"

namespace facestudy::present {

namespace {

constexpr int kRingFrames = 12;  // movie frames decoded ahead of display, per clip
constexpr int kMaxRepeats = 2;   // repeats of one trial for dropped refreshes, at most

// A clip decoding ahead of display, as the trial loop takes it.
class StreamSource final : public FrameSource {
 public:
  explicit StreamSource(std::unique_ptr<playback::ClipStream> s) : stream(std::move(s)) {}
  const std::vector<uint8_t>& Pop() override { return stream->Pop(); }
  std::unique_ptr<playback::ClipStream> stream;
};

// The two clips of a trial, decoding ahead of display.
struct PairStreams {
  std::string expression;
  bool a_left = false;
  std::unique_ptr<StreamSource> left, right;
};

// Every stimulus opened and probed before anything is shown; all clips must have one
// size, so both sides of every pair are drawn at the same scale, and the protocol's
// movie_fps, so each frame is held for the refreshes it should. Returns movie -> frames.
std::map<std::string, int> ProbeMovies(const protocol::Protocol& p, int* clip_w, int* clip_h) {
  std::map<std::string, int> frames;
  *clip_w = 0, *clip_h = 0;
  for (const auto& pair : p.pairs)
    for (const auto& m : {pair.movie_a, pair.movie_b}) {
      const video::MovieInfo info = video::ProbeMovie(p.stimuli / m);
      if (info.frames < 1) throw InputError((p.stimuli / m).string(), 0, "has no decodable frames");
      if (!(std::abs(info.fps - p.movie_fps) <= 1e-3 * p.movie_fps))
        throw InputError((p.stimuli / m).string(), 0,
                         "is " + NumberText("%g", info.fps) + " fps, and " + p.file.string() +
                             " has movie_fps = " + std::to_string(p.movie_fps));
      if (*clip_w == 0) *clip_w = info.width, *clip_h = info.height;
      if (info.width != *clip_w || info.height != *clip_h)
        throw InputError((p.stimuli / m).string(), 0,
                         "is " + std::to_string(info.width) + " x " + std::to_string(info.height) +
                             " pixels; the other clips are " + std::to_string(*clip_w) + " x " +
                             std::to_string(*clip_h));
      frames[m] = info.frames;
    }
  return frames;
}

// The clips of a planned trial, opened (decoding starts at once on two threads). Both
// loop over the shorter clip's frames, so they stay frame-locked; the clips of one trial
// pass their frame buffers on to those of the next through `pool`.
std::unique_ptr<PairStreams> OpenPair(const protocol::Protocol& p,
                                      const std::map<std::string, int>& movie_frames,
                                      const Display& display,
                                      const std::shared_ptr<playback::FramePool>& pool,
                                      const schedule::PlannedTrial& tr) {
  const protocol::Pair* pair = nullptr;
  for (const auto& q : p.pairs)
    if (q.expression == tr.expression) pair = &q;
  if (!pair) throw InputError(p.file.string(), 0, "no pair for expression " + tr.expression);
  const int n = std::min(movie_frames.at(pair->movie_a), movie_frames.at(pair->movie_b));
  auto streams = std::make_unique<PairStreams>();
  streams->expression = tr.expression, streams->a_left = tr.a_left;
  auto open = [&](const std::string& movie) {
    return std::make_unique<StreamSource>(std::make_unique<playback::ClipStream>(
        p.stimuli / movie, n, kRingFrames, display.shown_width(), display.shown_height(),
        video::MovieReader::Pixels::kBgraBottomUp, pool));
  };
  streams->left = open(tr.a_left ? pair->movie_a : pair->movie_b);
  streams->right = open(tr.a_left ? pair->movie_b : pair->movie_a);
  return streams;
}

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
  rec.timing = {work[work.size() / 2], work.back(), 1e3 * run.interval_max_s,
                streams.left->stream->underruns() + streams.right->stream->underruns(),
                fresh[fresh.size() / 2]};
  rec.repeat_of = tr.repeat_of;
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
                         " ms) and the timing policy is \"vsync\" (the protocol's [timing] "
                         "policy, or --strict): refusing to run the study; --timing-policy "
                         "paced-ok runs it with paced timing, recorded as such");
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
  std::map<std::string, int> movie_frames;
  std::shared_ptr<playback::FramePool> pool;
  long long id = 0;  // the session's row
  std::vector<schedule::PlannedTrial> plan;
  SessionSummary& sum;

  std::unique_ptr<PairStreams> Open(int trial) {  // trial counts from 1
    return OpenPair(p, movie_frames, display, pool, plan[static_cast<size_t>(trial - 1)]);
  }
};

// Records trial `t`'s response; plans its repeat when it dropped refreshes and the
// protocol says so (the plan then changes).
void StoreTrial(Session& s, const schedule::PlannedTrial& tr, const TrialRun& run,
                const PairStreams& streams) {
  const store::TrialRecord rec =
      Record(s.o.participant, tr, run, streams, run.key.key == s.p.key_left);
  const bool repeat = s.p.repeat_dropped_trials && run.dropped > 0 &&
                      s.store.RepeatCount(s.o.participant, tr.index) < kMaxRepeats;
  s.store.RecordTrial(s.id, rec, repeat);
  if (repeat) {
    s.sum.warnings.push_back("trial " + std::to_string(tr.index) + " (" + tr.expression +
                             ") dropped " + std::to_string(run.dropped) +
                             " refresh(es): shown again at the end of block " +
                             std::to_string(tr.block));
    s.plan = s.store.Plan(s.o.participant);
    ++s.sum.repeated_trials;
  }
  s.sum.dropped_refreshes += run.dropped;
  s.sum.max_work_ms = std::max(s.sum.max_work_ms, rec.timing.work_ms_max);
  s.sum.work_ms_medians.push_back(rec.timing.work_ms_median);
  ++s.sum.trials;
}

// The trials from the first unanswered one on; false when the participant quit.
bool RunTrials(Session& s) {
  const int first = s.store.FirstUnanswered(s.o.participant);
  auto count = [&] { return static_cast<int>(s.plan.size()); };
  if (first > count()) return true;
  std::unique_ptr<PairStreams> prefetched = s.Open(first);
  if (s.screens.Ask(
          first == 1 ? s.p.instructions_start : "Welcome back. Press any key to continue.", {},
          "") == "ESCAPE")
    return false;
  TrialPlayback pb;
  pb.refreshes_per_movie_frame = s.p.refreshes_per_movie_frame();
  pb.kept_back_buffer = s.timing.kept;
  pb.photodiode = s.p.photodiode;
  pb.response_keys = {s.p.key_left, s.p.key_right};
  for (int t = first; t <= count(); ++t) {
    const schedule::PlannedTrial tr = s.plan[static_cast<size_t>(t - 1)];  // a copy
    if (t > first && tr.block != s.plan[static_cast<size_t>(t - 2)].block &&
        s.screens.Ask(s.p.instructions_block_break, {}, "") == "ESCAPE")
      return false;
    std::unique_ptr<PairStreams> streams =
        prefetched && prefetched->expression == tr.expression && prefetched->a_left == tr.a_left
            ? std::move(prefetched)
            : s.Open(t);
    prefetched.reset();
    streams->left->stream->WaitFilled(kRingFrames);
    streams->right->stream->WaitFilled(kRingFrames);
    pb.auto_key =
        s.o.autopilot ? s.o.autopilot("trial", tr.a_left, tr.expression, &pb.auto_delay_s) : "";
    const TrialRun run = PlayTrial(s.display, s.pacer, *streams->left, *streams->right, pb);
    if (run.key.key == "ESCAPE") {
      streams.reset();
      if (s.screens.Ask("Paused. Press Escape again to quit (everything so far is saved), any "
                        "other key to repeat this trial.",
                        {}, "") == "ESCAPE")
        return false;
      --t;  // the trial was not answered: show it again
      continue;
    }
    // The next trial's clips start decoding now, while this one is stored.
    if (t < count()) prefetched = s.Open(t + 1);
    const size_t planned = s.plan.size();
    StoreTrial(s, tr, run, *streams);
    if (s.plan.size() != planned) {  // a repeat was planned: the next trial may differ
      prefetched.reset();
      if (t < count()) prefetched = s.Open(t + 1);
    }
  }
  return true;
}

}  // namespace

SessionSummary RunSession(const protocol::Protocol& p, store::StudyStore& store,
                          const SessionOptions& o) {
  if (store.IsFinished(o.participant) && !o.allow_finished)
    throw InputError(o.participant, 0,
                     "has already finished this study (pass --again to run more)");
  return RunSession(
      p, [&store]() -> store::StudyStore& { return store; }, o);
}

SessionSummary RunSession(const protocol::Protocol& p,
                          const std::function<store::StudyStore&()>& open_store,
                          const SessionOptions& o) {
  int clip_w = 0, clip_h = 0;
  std::map<std::string, int> movie_frames = ProbeMovies(p, &clip_w, &clip_h);
  // Real-time priority before the window exists, so the driver's threads inherit it.
  SessionSummary sum;
  const RealtimePriority priority(o.realtime);
  sum.scheduling = priority.scheduling();
  if (!priority.warning().empty()) sum.warnings.push_back(priority.warning());
  GlfwDisplay display(p, clip_w, clip_h, o.monitor);
  const TextRenderer text;
  sum.driver = display.driver();
  sum.timestamp_source = display.timestamp_source();
  sum.pair_width_deg = display.pair_size().shown_deg;
  if (!display.pair_size().note.empty())
    sum.warnings.push_back("pair size: " + display.pair_size().note);
  const DisplayTiming timing = CheckTiming(display, p, o, sum);
  // The store is opened, and the plan stored, only once the display is known to work and
  // the timing allowed.
  store::StudyStore& store = open_store();
  if (store.IsFinished(o.participant) && !o.allow_finished)
    throw InputError(o.participant, 0,
                     "has already finished this study (pass --again to run more)");
  store.SavePlan(o.participant, schedule::MakeSchedule(p, o.participant));
  const long long id = store.StartSession(
      o.participant,
      {MachineName(), sum.driver, sum.timing_mode, kVersion, sum.measured_refresh_hz,
       sum.timestamp_source, sum.pair_width_deg, sum.scheduling, sum.back_buffer, o.timing_policy});
  Pacer pacer(display, timing.vsync, 1.0 / p.refresh_hz);
  TextScreens screens(display, pacer, text, p.background, o.autopilot);
  Session s{p,
            store,
            o,
            display,
            pacer,
            screens,
            timing,
            std::move(movie_frames),
            std::make_shared<playback::FramePool>(),
            id,
            store.Plan(o.participant),
            sum};
  if (!RunTrials(s)) {
    sum.quit_early = true;
    return sum;
  }
  if (!p.instructions_end.empty()) screens.Ask(p.instructions_end, {}, "");
  store.SaveAnswers(o.participant, RunQuestionnaire(screens, p));
  store.Finish(o.participant, id);
  return sum;
}

}  // namespace facestudy::present
