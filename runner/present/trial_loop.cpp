#include "runner/present/trial_loop.h"

#include <algorithm>

#include "runner/present/swap_clock.h"
#include "runner/present/trial_sound.h"

namespace facestudy::present {

namespace {

double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// The first response key (or ESCAPE) pressed at or after `onset`; "" for none yet.
input::KeyEvent TakeResponse(input::InputQueue& in, Clock::time_point onset,
                             const std::vector<std::string>& accepted) {
  while (!in.keys.empty()) {
    const input::KeyEvent k = in.keys.front();
    in.keys.pop_front();
    if (k.time < onset) continue;  // pressed before the first frame was shown
    if (k.key == "ESCAPE" || std::find(accepted.begin(), accepted.end(), k.key) != accepted.end())
      return k;
  }
  return {"", {}};
}

}  // namespace

TrialRun PlayTrial(Display& display, Pacer& pacer, FrameSource& left, FrameSource& right,
                   const TrialPlayback& pb) {
  return PlayTrial(display, pacer, std::vector<FrameSource*>{&left, &right}, pb);
}

TrialRun PlayTrial(Display& display, Pacer& pacer, const std::vector<FrameSource*>& clips,
                   const TrialPlayback& pb) {
  const int fpm = std::max(1, pb.refreshes_per_movie_frame);
  const bool kept = pb.kept_back_buffer;
  TrialRun run;
  SwapTime last{};
  int shown_set = 0;  // the texture set on screen
  std::string auto_key = pb.auto_key;
  pacer.Restart();
  display.input().keys.clear();
  if (pb.start_sound) {  // the background alone, until the sound's lead is covered
    run.lead_refreshes = SoundLeadRefreshes(pb.sound_lead_s, pacer.period_s());
    for (int i = 0; i < run.lead_refreshes; ++i) {
      display.DrawBlank();
      display.Finish();
      const SwapTime t = pacer.Swap();
      if (i > 0) continue;
      run.predicted_onset =
          t.time + std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double>(run.lead_refreshes * pacer.period_s()));
      pb.start_sound(run.predicted_onset);
    }
    if (pacer.vsync()) display.Poll();
  }
  auto upload = [&](int set) {  // the next movie frame of every clip, into one set
    for (size_t side = 0; side < clips.size(); ++side) {
      const std::vector<uint8_t>& frame = clips[side]->Pop();
      if (run.refreshes == 0 && side == 0) display.SetClipBackground(frame);
      display.UploadClip(set, static_cast<int>(side), frame);
    }
  };
  while (true) {
    const auto work_start = Clock::now();
    const int phase = run.refreshes % fpm;
    if (run.refreshes == 0 || (phase == 0 && fpm == 1))
      upload(shown_set);
    else if (phase == 0)
      shown_set = 1 - shown_set;
    if (fpm > 1 && phase == 1) upload(1 - shown_set);
    if (phase == 0 || !kept) {
      display.Draw(true, run.refreshes == 0 || !kept, shown_set);
      // The movie frame on screen is the k-th new one: k = refreshes / R.
      if (pb.photodiode) display.DrawPhotodiode((run.refreshes / fpm) % 2 == 0);
    }
    display.Finish();
    const double draw_s = Seconds(Clock::now() - work_start);
    const SwapTime when = pacer.Swap();
    // Work per refresh: upload, draw and, when paced, the swap call (with vsync the swap
    // call includes the wait for the refresh and is left out).
    run.work_ms.push_back(1e3 * (draw_s + (pacer.vsync() ? 0 : pacer.swap_call_s())));
    if (phase == 0) run.new_frame_ms.push_back(run.work_ms.back());
    if (run.refreshes == 0) {
      run.onset = when;
    } else {
      const double dt = Seconds(when.time - last.time);
      run.interval_max_s = std::max(run.interval_max_s, dt);
      if (when.msc >= 0 && last.msc >= 0)
        run.dropped += static_cast<int>(std::max<int64_t>(0, when.msc - last.msc - 1));
      else
        run.dropped += DroppedByInterval(dt, pacer.period_s());
    }
    last = when;
    ++run.refreshes;
    if (pacer.vsync()) display.Poll();  // paced: events were handled while waiting
    if (!auto_key.empty() &&
        when.time >= run.onset.time + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(pb.auto_delay_s))) {
      display.input().keys.push_back({auto_key, Clock::now()});
      auto_key.clear();
    }
    run.key = TakeResponse(display.input(), run.onset.time, pb.response_keys);
    if (run.key.key.empty() && pb.once_frames > 0 && run.refreshes >= pb.once_frames * fpm)
      run.key = {"END", Clock::now()};
    if (display.Closed()) run.key = {"ESCAPE", Clock::now()};
    if (!run.key.key.empty()) return run;
  }
}

}  // namespace facestudy::present
