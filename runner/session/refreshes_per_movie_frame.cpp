#include "runner/session/refreshes_per_movie_frame.h"

#include <algorithm>
#include <cmath>

namespace facestudy::session {

int RefreshesPerMovieFrame(double refresh_hz, double movie_fps) {
  return std::max(1, static_cast<int>(std::lround(refresh_hz / movie_fps)));
}

}  // namespace facestudy::session
