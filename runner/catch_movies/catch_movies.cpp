#include "runner/catch_movies/catch_movies.h"

namespace facestudy::catch_movies {

std::vector<stimulus_set::FrozenMovie> FrozenMoviesOf(const protocol::Protocol& p) {
  std::vector<stimulus_set::FrozenMovie> out;
  for (const protocol::Pair& pair : p.catch_pairs)
    if (pair.condition_b == protocol::kFrozenCondition)
      out.push_back({pair.movie_a, pair.movie_b, pair.expression, pair.condition_a});
    else if (pair.condition_b == protocol::kOffsetCondition)
      out.push_back({pair.movie_a, pair.movie_b, pair.expression, pair.condition_a,
                     protocol::kCatchOffsetMs});
  return out;
}

std::vector<stimulus_set::FrozenMovie> AnchorMoviesOf(const protocol::Protocol& p) {
  std::vector<stimulus_set::FrozenMovie> out;
  if (!p.design.mushra()) return out;
  for (const protocol::Pair& pair : p.pairs)
    for (const std::string& kind : p.design.anchors)
      out.push_back({pair.movie_a,
                     protocol::AnchorMoviePath(pair.expression, pair.condition_a, kind),
                     pair.expression, pair.condition_a, 0, kind});
  return out;
}

std::vector<std::string> CatchMoviesSummary::Notes() const {
  std::vector<std::string> out;
  if (anchors.made > 0)
    out.push_back("made " + std::to_string(anchors.made) + " MUSHRA anchor" +
                  (anchors.made == 1 ? "" : "s") + " in " + stimuli.string() + " (" +
                  std::to_string(anchors.present) + " already there)");
  if (movies.made == 0) return out;
  out.push_back("made " + std::to_string(movies.made) + " " +
                (kind == protocol::kOffsetCondition ? "offset" : "frozen") + " catch movie" +
                (movies.made == 1 ? "" : "s") + " in " + stimuli.string() + " (" +
                std::to_string(movies.present) + " already there)");
  return out;
}

std::string CatchMoviesSummary::BriefReport() const {
  if (anchors.made + anchors.present > 0) return anchors.BriefReport() + ", in " + stimuli.string();
  if (kind.empty()) return "the protocol has no catch trials: no movies to make";
  if (kind == protocol::kIdenticalCondition)
    return "its catch trials (kind \"" + kind +
           "\") show the stimulus set's own clips: no movies to make";
  return movies.BriefReport() + ", in " + stimuli.string();
}

CatchMoviesSummary MakeCatchMovies(const protocol::Protocol& p, bool quiet) {
  CatchMoviesSummary s;
  s.kind = p.catch_trials.any() ? p.catch_trials.kind : std::string();
  s.stimuli = p.stimuli;
  const std::vector<stimulus_set::FrozenMovie> wanted = FrozenMoviesOf(p);
  if (!wanted.empty()) s.movies = stimulus_set::MakeFrozenMovies(p.stimuli, wanted, quiet);
  const std::vector<stimulus_set::FrozenMovie> anchors = AnchorMoviesOf(p);
  if (!anchors.empty()) s.anchors = stimulus_set::MakeFrozenMovies(p.stimuli, anchors, quiet);
  return s;
}

CatchMoviesSummary MakeCatchMovies(const CatchMoviesOptions& options) {
  protocol::Protocol p = protocol::ReadProtocol(options.protocol);
  protocol::ResolvePairs(p, options.stimuli);
  return MakeCatchMovies(p, options.quiet);
}

}  // namespace facestudy::catch_movies
