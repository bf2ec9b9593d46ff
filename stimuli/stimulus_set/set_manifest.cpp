#include "stimuli/stimulus_set/set_manifest.h"

#include <cmath>
#include <string>

#include "facestudy/common/version.h"
#include "facestudy/formats/weights_table.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

formats::ManifestExpression ManifestEntry(const TakeJob& tk, const fs::path& path,
                                          const StimulusSetOptions& o,
                                          const std::vector<MovieResult>& results) {
  formats::ManifestExpression e;
  e.name = tk.name;
  e.take = fs::relative(path, o.takes).string();
  e.capture_format = tk.capture_format, e.capture_mapping = tk.capture_mapping;
  e.frames = tk.frames;
  e.duration_s = tk.frames / static_cast<double>(kMovieFps);
  e.head_speed_mm_s = tk.head_speed_mm_s;
  for (size_t i = 0; i < o.techniques.size(); ++i) {
    const std::string t = TechniqueName(o.techniques[i]), file = tk.stem + "_" + t;
    const MovieResult& r = results[i];
    if (o.techniques[i] == Technique::kA) e.mesh_difference_mm = r.mesh_difference;
    e.movies[t] = file + ".mp4";
    e.gltf[t] = "gltf/" + file + ".glb";
    e.weights[t] = "weights/" + file + ".csv";
    if (!std::isnan(r.residual)) e.residual_mm_rms[t] = r.residual;  // NaN: a capture's
    e.face_coverage_start[t] = r.coverage;
    if (tk.sound) e.audio[t] = tk.sound_entry;
    e.touches_border = e.touches_border || r.touches_border;
  }
  if (o.framing == Framing::kPerTake && !results.empty())
    e.covariates["framing_scale"] = results.front().framing_scale;  // A's, the take's camera
  e.peak_frame_120hz = tk.solved.b_basis.peak_frame;
  e.head_pose = formats::HeadPosePathFor(fs::path("weights") / (tk.stem + ".csv")).generic_string();
  return e;
}

formats::StimulusManifest ManifestHeader(const StimulusSetOptions& o, const Inputs& in) {
  formats::StimulusManifest manifest;
  manifest.generator = std::string("facestudy stimuli ") + kVersion;
  manifest.conditions.clear();
  for (const Technique t : o.techniques) manifest.conditions.push_back(TechniqueName(t));
  manifest.fps = kMovieFps, manifest.width = kMovieWidth, manifest.height = kMovieHeight;
  manifest.lighting = o.per_pixel_lighting ? "Blinn per pixel" : "Blinn per vertex";
  manifest.basis = in.basis.aus;
  manifest.motion_blur_subframes = 4;
  return manifest;
}

void KeepFigure5(const formats::StimulusManifest& manifest, const std::vector<TakeJob>& jobs,
                 StimulusSetSummary& sum) {
  sum.plot_item = formats::Figure5Item(manifest);
  for (size_t k = 0; k < jobs.size() && k < manifest.expressions.size(); ++k)
    if (!sum.plot_item.empty() && manifest.expressions[k].name == sum.plot_item) {
      sum.plot_a = jobs[k].solved.a, sum.plot_b = jobs[k].solved.b;
      sum.plot_rate_hz = jobs[k].rate_hz;
      sum.plot_picture = Figure5Picture(manifest);
      return;
    }
}

}  // namespace facestudy::stimulus_set
