#pragma once
// A trial's clips decoding ahead of display, as the presenter's trial loop takes them: a
// pair, an XAB trial's candidates and reference, or a rating trial's one clip, each on a
// thread of its own into a ring of kRingFrames movie frames, with the trial's sound.

#include <memory>
#include <string>
#include <vector>

#include "runner/playback/clip_stream.h"
#include "runner/present/trial_loop.h"
#include "runner/protocol/protocol.h"
#include "runner/schedule/schedule.h"
#include "runner/session/movie_check.h"
#include "runner/session/session.h"
#include "runner/sound/sound_output.h"

namespace facestudy::present {

inline constexpr int kRingFrames = 12;  // movie frames decoded ahead of display, per clip

// A clip decoding ahead of display, as the trial loop takes it.
class StreamSource final : public FrameSource {
 public:
  explicit StreamSource(std::unique_ptr<playback::ClipStream> s) : stream(std::move(s)) {}
  const std::vector<uint8_t>& Pop() override { return stream->Pop(); }
  std::unique_ptr<playback::ClipStream> stream;
};

// The clips of a trial (a pair, or an XAB trial's candidates and reference), decoding
// ahead of display.
struct PairStreams {
  session::ShownMovies shown;
  int frames = 0;  // the movie frames every clip loops over (the shortest clip's)
  std::unique_ptr<StreamSource> left, right, reference;  // reference: XAB trials only
  std::unique_ptr<sound::PreparedSound> sound;           // the trial's; null: silent

  // By side, as the trial loop and the display take them (left, right, reference).
  std::vector<FrameSource*> clips() const {
    std::vector<FrameSource*> out{left.get()};
    if (right) out.push_back(right.get());  // a rating trial has one clip
    if (reference) out.push_back(reference.get());
    return out;
  }
  int underruns() const {
    int n = 0;
    for (const StreamSource* s : {left.get(), right.get(), reference.get()})
      if (s) n += s->stream->underruns();
    return n;
  }
};

// The clips of planned trial `tr`, opened (decoding starts at once, a thread per clip).
// All loop over the shortest clip's frames (an XAB trial's three have one count: the movie
// check made sure), so they stay frame-locked; the clips of one trial pass their frame
// buffers on to those of the next through `pool`. `output` (may be null: silent) prepares
// the sound of the clip the protocol plays; its warnings go to `warnings`, once each.
std::unique_ptr<PairStreams> OpenPair(const protocol::Protocol& p,
                                      const session::CheckedMovies& movies, const Display& display,
                                      const std::shared_ptr<playback::FramePool>& pool,
                                      const schedule::PlannedTrial& tr,
                                      const sound::SoundOutput* output,
                                      std::vector<std::string>* warnings);

}  // namespace facestudy::present
