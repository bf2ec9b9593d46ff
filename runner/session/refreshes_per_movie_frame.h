#pragma once
// How many display refreshes each movie frame is held for: the one rule of the lab window
// (the protocol's refresh_hz, to which the lab display is set) and the page (the rate the
// browser measured, sent with POST /api/session and answered by the server). Pure.
// Not here: the pacing itself (runner/present/trial_loop.h, the page's player.js).

namespace facestudy::session {

// The refreshes per movie frame on a display refreshing at `refresh_hz` (Hz, > 0; a
// measured rate need not be a whole number) for a movie of `movie_fps` frames a second
// (> 0): the nearest whole number of refreshes, at least 1. A rate that is a multiple of
// the movie's gives the exact quotient (60 Hz, 30 fps: 2); another is rounded, so the
// movie runs a little slow or fast (144 Hz, 30 fps: 5, shown at 28.8 fps); a display
// slower than the movie holds each frame for one refresh (24 Hz, 30 fps: 1).
int RefreshesPerMovieFrame(double refresh_hz, double movie_fps);

}  // namespace facestudy::session
