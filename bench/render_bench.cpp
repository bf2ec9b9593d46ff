// The render stage of the stimulus set, by itself: the scan actor's face as the stimulus
// set draws it (stimulus_set/drawn_face.h: no eyes, transparent faces left out, split at
// UV seams, or Loop-subdivided once for a coarse mesh), posed with changing AU weights and drawn
// 480 x 640 by the offscreen renderer, the way `facestudy stimuli` draws its 120 Hz sub-frames.
// Side by side in one run, in alternating rounds: Render() (draw, wait, read back) against
// Submit()/Collect() (the next sub-frame drawn while the last one is rasterized) and against
// lighting evaluated per vertex, the mesh work alone (pose, subdivision, normals), and the same
// with a single triangle drawn (what a sub-frame costs however coarse the mesh). Prints medians
// over the rounds, ms per sub-frame.
//   render_bench SCAN_FOLDER [SUBFRAMES_PER_ROUND]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include "bench/bench_util.h"
#include "stimuli/model/mesh.h"
#include "stimuli/model/obj.h"
#include "stimuli/model/render_topology.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/stimulus_set/drawn_face.h"
#include "stimuli/stimulus_set/stimulus_set.h"

using facestudy::bench::Clock;
using facestudy::bench::Median;

namespace {

// How far two renderers' images differ: PSNR (dB) over every tenth of n sub-frames.
double LightingPsnr(facestudy::render::OffscreenRenderer& a,
                    facestudy::render::OffscreenRenderer& b,
                    const std::function<void(int, Eigen::Matrix3Xf*, Eigen::Matrix3Xf*)>& mesh,
                    int n, const facestudy::render::Camera& cam) {
  double se = 0;
  long count = 0;
  std::vector<uint8_t> rgb, other;
  Eigen::Matrix3Xf v, nrm;
  for (int f = 0; f < n; f += 10) {
    mesh(f, &v, &nrm);
    a.Render(v, nrm, cam, &rgb);
    b.Render(v, nrm, cam, &other);
    for (size_t i = 0; i < rgb.size(); ++i) {
      const double d = double(rgb[i]) - double(other[i]);
      se += d * d;
    }
    count += static_cast<long>(rgb.size());
  }
  return 10 * std::log10(255.0 * 255.0 / std::max(1e-12, se / count));
}

// The medians of the rounds, ms per sub-frame, with the ratios the README quotes.
void PrintTimes(const std::vector<double>& t_mesh, const std::vector<double>& t_sync,
                const std::vector<double>& t_pipe, const std::vector<double>& t_vertex,
                const std::vector<double>& t_one, double psnr_db) {
  std::printf("mesh only (pose + map + normals):        %.2f ms per sub-frame\n", Median(t_mesh));
  std::printf("mesh + Render (draw, wait, read back):  %.2f ms per sub-frame\n", Median(t_sync));
  std::printf("mesh + Submit/Collect (overlapped):     %.2f ms per sub-frame, %.2fx\n",
              Median(t_pipe), Median(t_sync) / Median(t_pipe));
  std::printf(
      "mesh + Render, lighting per vertex:     %.2f ms per sub-frame, %.2fx; PSNR against "
      "per pixel %.1f dB\n",
      Median(t_vertex), Median(t_sync) / Median(t_vertex), psnr_db);
  std::printf("mesh + Render of one triangle (floor):  %.2f ms per sub-frame\n", Median(t_one));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCAN_FOLDER [SUBFRAMES_PER_ROUND]\n", argv[0]);
    return 2;
  }
  using namespace facestudy;
  try {
    const int n = argc > 2 ? std::atoi(argv[2]) : 120;
    const model::BlendshapeModel scan = model::ReadObjFolder(argv[1]);
    const stimulus_set::Texture texture = stimulus_set::LoadTexture(scan);
    const model::RenderTopology sub =
        stimulus_set::DrawnTopology(scan.neutral, stimulus_set::EyeGeometry::kNone, -1, texture);
    render::RendererOptions ro;
    ro.msaa_samples = 0;
    render::OffscreenRenderer renderer(ro);
    render::RendererOptions ro_vertex = ro;
    ro_vertex.per_vertex_lighting = true;
    const Eigen::Matrix2Xf& uv_sub = sub.uvs;
    const std::vector<uint8_t>& skin = texture.rgba;
    const int tw = texture.width, th = texture.height;
    renderer.SetMesh(sub.faces, uv_sub, skin, tw, th);
    render::OffscreenRenderer gouraud(ro_vertex);
    gouraud.SetMesh(sub.faces, uv_sub, skin, tw, th);
    // The floor: the same vertices with one triangle drawn (clear, upload, draw call, wait,
    // read back), what a sub-frame costs however coarse the mesh.
    render::OffscreenRenderer one(ro);
    one.SetMesh(sub.faces.leftCols(1), uv_sub, skin, tw, th);
    const render::Camera cam = stimulus_set::StimulusCamera();
    auto mesh = [&](int f, Eigen::Matrix3Xf* v, Eigen::Matrix3Xf* nrm) {
      Eigen::Matrix3Xd base = scan.neutral.vertices;
      for (int k = 0; k < scan.shape_count(); ++k)
        base += (0.5 + 0.5 * std::sin(0.05 * f + k)) / scan.shape_count() * scan.deltas[k];
      const Eigen::Matrix3Xf posed = base.cast<float>();
      *v = posed * sub.positions_t;
      *nrm = sub.Normals(posed, *v);
    };
    std::vector<double> t_mesh, t_sync, t_pipe, t_vertex, t_one;
    std::vector<uint8_t> rgb;
    Eigen::Matrix3Xf v, nrm;
    // ms per sub-frame of n sub-frames, each posed and then drawn by `r` (none: posed only).
    auto time_render = [&](render::OffscreenRenderer* r) {
      const auto t0 = Clock::now();
      for (int f = 0; f < n; ++f) {
        mesh(f, &v, &nrm);
        if (r) r->Render(v, nrm, cam, &rgb);
      }
      return std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / n;
    };
    for (int round = 0; round < 5; ++round) {
      t_mesh.push_back(time_render(nullptr));
      t_sync.push_back(time_render(&renderer));
      const auto t0 = Clock::now();
      mesh(0, &v, &nrm);
      renderer.Submit(v, nrm, cam);
      for (int f = 0; f < n; ++f) {
        if (f + 1 < n) {
          mesh(f + 1, &v, &nrm);
          renderer.Submit(v, nrm, cam);
        }
        renderer.Collect(&rgb);
      }
      t_pipe.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / n);
      t_vertex.push_back(time_render(&gouraud));
      t_one.push_back(time_render(&one));
    }
    std::printf("%s; %d x %d, %d vertices and %ld triangles drawn (%s), %d sub-frames x 5 rounds\n",
                renderer.driver().c_str(), renderer.width(), renderer.height(), sub.vertex_count(),
                static_cast<long>(sub.faces.cols()),
                sub.subdivided ? "one Loop step" : "split at UV seams", n);
    PrintTimes(t_mesh, t_sync, t_pipe, t_vertex, t_one,
               LightingPsnr(renderer, gouraud, mesh, n, cam));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
