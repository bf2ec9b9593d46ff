#include "runner/present/pair_streams.h"

#include <algorithm>

#include "media/movie_reader.h"
#include "runner/present/trial_sound.h"

namespace facestudy::present {

std::unique_ptr<PairStreams> OpenPair(const protocol::Protocol& p,
                                      const session::CheckedMovies& movies, const Display& display,
                                      const std::shared_ptr<playback::FramePool>& pool,
                                      const schedule::PlannedTrial& tr,
                                      const sound::SoundOutput* output,
                                      std::vector<std::string>* warnings) {
  const session::ShownMovies shown = session::MoviesOf(p, tr);
  int n = movies.movies.at(shown.left).frames;
  if (!shown.right.empty()) n = std::min(n, movies.movies.at(shown.right).frames);
  if (!shown.reference.empty()) n = std::min(n, movies.movies.at(shown.reference).frames);
  auto streams = std::make_unique<PairStreams>();
  streams->shown = shown;
  streams->frames = n;
  auto open = [&](const std::string& movie) {
    return std::make_unique<StreamSource>(std::make_unique<playback::ClipStream>(
        p.stimuli / movie, n, kRingFrames, display.shown_width(), display.shown_height(),
        video::MovieReader::Pixels::kBgraBottomUp, pool));
  };
  streams->left = open(shown.left);
  if (!shown.right.empty()) streams->right = open(shown.right);
  if (!shown.reference.empty()) streams->reference = open(shown.reference);
  if (output)  // the sound of the clip the protocol plays, prepared for the stream
    if (auto heard = MovieSound(p.stimuli, SoundMovie(p.audio, shown), 1.0 / p.movie_fps)) {
      for (const std::string& w : heard->warnings)  // once each, not once a trial
        if (std::find(warnings->begin(), warnings->end(), w) == warnings->end())
          warnings->push_back(w);
      if (p.audio.click) AddClick(*heard);
      streams->sound = std::make_unique<sound::PreparedSound>(output->Prepare(*heard));
    }
  return streams;
}

}  // namespace facestudy::present
