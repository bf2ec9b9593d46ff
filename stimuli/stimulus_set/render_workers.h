#pragma once
// The render worker processes of a stimulus set: jobs (one movie each) taken in turn by
// forked processes, each with its own EGL display and context. Processes, not threads:
// the contexts of one process share one llvmpipe rasterizer, and two processes each
// rasterizing on its drawing thread (LP_NUM_THREADS=0) finish the same movies sooner than
// two contexts of one process on 2 cores (README, "Speed"). Used by the movies of takes
// (movie_jobs.h) and of vertex sequences (sequence_set.h). Internal to the stimulus-set
// pipeline.

#include <functional>

#include "stimuli/render/offscreen_renderer.h"

namespace facestudy::stimulus_set {

// How one movie came out.
struct MovieResult {
  double coverage = 0;         // face share of the first frame, 0..1
  double mesh_difference = 0;  // mm, technique A's movie only (A against B)
  double residual = 0;         // rms marker residual of the decomposition, mm
  bool touches_border = false;
  double framing_scale = 1;  // the take's face size against the set's camera (FrameTake)
  int pictures_drawn = 0, subframes = 0;  // of the sub-frames there were (mesh_movie.h)
  double seconds_mesh = 0, seconds_render = 0, seconds_encode = 0;
};

// Runs jobs 0 .. n_jobs - 1 (n_jobs >= 1) in min(workers, n_jobs) forked processes (at
// least 1). Each worker makes a renderer with `options` (LP_NUM_THREADS=0, unless set,
// when there are as many workers as cores), calls `start(renderer)` once (it frames the
// camera and sets the mesh, and returns the camera), then `job(renderer, k)` for each job
// k it takes. In the calling process `done(k, result)` is called for each job as it
// finishes, in the order they finish; returns the workers' camera (as `start` returned
// it). The first failure of any worker (InputError kept as such) is rethrown once all
// have stopped; a worker that dies is a runtime_error. The calling process must have one
// thread and must never have used EGL (a fork copies no driver threads and no other
// thread's locks): checked, std::logic_error otherwise, before anything is forked.
render::Camera RunRenderWorkers(
    const render::RendererOptions& options, int n_jobs, int workers,
    const std::function<render::Camera(render::OffscreenRenderer&)>& start,
    const std::function<MovieResult(render::OffscreenRenderer&, int)>& job,
    const std::function<void(int, const MovieResult&)>& done);

}  // namespace facestudy::stimulus_set
