#include "stimuli/actors/dataset.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <sstream>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/progress.h"
#include "facestudy/common/version.h"
#include "facestudy/formats/ground_truth.h"
#include "stimuli/actors/facs_table.h"
#include "stimuli/actors/gaze_script.h"
#include "stimuli/actors/mocap_actor.h"
#include "stimuli/actors/scan_actor.h"
#include "stimuli/mocap/c3d.h"
#include "stimuli/model/obj.h"
#include "stimuli/retarget/retarget.h"

namespace facestudy::actors {

namespace fs = std::filesystem;

namespace {
double Round(double v, double q = 1e5) {
  return std::round(v * q) / q;
}

std::map<std::string, std::vector<double>> Rounded(
    const std::map<std::string, std::vector<double>>& m) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [au, c] : m) {
    std::vector<double>& course = out[au];
    for (double v : c) course.push_back(Round(v));
  }
  return out;
}

// The head's rotation since frame 0 in the model frame, per frame.
std::vector<Eigen::Matrix3d> HeadInModel(const std::vector<Eigen::Isometry3d>& head_to_lab) {
  const Eigen::Matrix3d l = retarget::DefaultLabToModel();
  std::vector<Eigen::Matrix3d> out;
  for (const auto& h : head_to_lab)
    out.push_back(l * h.linear() * head_to_lab.front().linear().transpose() * l.transpose());
  return out;
}

std::vector<std::array<double, 4>> RoundedGaze(std::vector<std::array<double, 4>> g) {
  for (auto& q : g)
    for (double& v : q) v = Round(v, 1e4);
  return g;
}

formats::GroundTruthRecording RecordingTruth(const Recording& r, const std::string& file,
                                             const std::string& recipe) {
  formats::GroundTruthRecording g;
  g.name = r.name;
  g.file = file;
  g.single_au = r.single_au;
  g.frames = r.markers.frames();
  g.duration_s = Round(r.markers.duration_s());
  g.recipe = recipe;
  g.weights = Rounded(r.weights);
  g.unmodelled = Rounded(r.unmodelled);
  for (const auto& h : r.head_to_lab) {
    const Eigen::AngleAxisd aa(h.linear());
    const Eigen::Vector3d v = aa.axis() * aa.angle();
    g.head_rotation_vector_rad.push_back({Round(v.x(), 1e6), Round(v.y(), 1e6), Round(v.z(), 1e6)});
    g.head_translation_mm.push_back({Round(h.translation().x(), 1e4),
                                     Round(h.translation().y(), 1e4),
                                     Round(h.translation().z(), 1e4)});
  }
  for (const auto& d : r.dropped)
    g.dropped.push_back({r.markers.labels[d.marker], d.first, d.length});
  return g;
}

const char* kReadme = R"(# facestudy built-in data set

Written by `facestudy actors`. Two virtual actors of different identities, as in
Curio et al. 2006, which had one actor in a 3D scanner and another in a Vicon system.
Both are people of the ICT-FaceKit light-stage head (USC ICT, MIT licence; see
stimuli/assets/ict_face/PROVENANCE.md in the facestudy sources).

- `scan/`: the scan actor, an OBJ folder (millimetres; x to the viewer's right, y up,
  z towards the viewer): `neutral.obj` (face, ears, neck, mouth socket, gums and
  tongue, teeth, eye sockets, eyeballs and lashes, as OBJ groups) plus one OBJ per FACS
  Action Unit shape, named by its label (`AU12.obj`, `AU12L.obj` = actor's left side;
  shape files repeat positions and triangles, their UVs are neutral.obj's), and
  `texture.png` (RGBA; alpha is the transparency map that fades neck, scalp and the back
  of the head into the background).
- `mocap/basis/`: the mocap actor's single-AU recordings, one C3D each (69 face markers
  + 3 head-target markers HEADL, HEADR, HEADF; 120 Hz; mm; lab frame with z up).
- `mocap/takes/`: the 12 complex expressions of the paper's Table 1, one C3D each.
- `ground_truth.json`: per recording the AU time courses (on the scale of the actor's
  own single-AU peaks: 1 = as strong as in that AU's single recording), actions the
  mocap basis lacks (`unmodelled_intensity`), the head pose per frame (head frame ->
  lab frame, rotation vector in radians and translation in mm), and the dropped samples.
  Marker noise is Gaussian, 0.2 mm sd per coordinate.
- `markers.csv`: each face marker's skin vertex on the mocap actor's head (ICT
  topology, 0-based index into the built-in head's vertices) and its neutral position.
)";
// label,vertex,x_mm,y_mm,z_mm per marker (vertex empty for the head target).
std::string MarkerTable(const MocapActor& actor) {
  std::string o = "label,vertex,x_mm,y_mm,z_mm\n";
  char buf[160];
  for (size_t m = 0; m < actor.sites.size(); ++m) {
    const auto& s = actor.sites[m];
    const Eigen::Vector3d p = actor.neutral.col(static_cast<Eigen::Index>(m));
    std::snprintf(buf, sizeof buf, "%s,%s,%.3f,%.3f,%.3f\n", s.label.c_str(),
                  s.head_target ? "" : std::to_string(s.vertex).c_str(), p.x(), p.y(), p.z());
    o += buf;
  }
  return o;
}
}  // namespace

std::string ActorDatasetSummary::BriefReport() const {
  std::ostringstream o;
  o << "scan actor: " << scan_vertices << " vertices, " << scan_triangles << " triangles, "
    << scan_shapes << " AU shapes\n"
    << "mocap actor: " << markers << " markers at 120 Hz, " << basis_recordings
    << " single-AU recordings, " << expression_recordings << " complex expressions\n"
    << "frames: " << frames << " in all, " << dropped_samples << " marker samples dropped\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  o << "written in " << buf;
  return o.str();
}

ActorDatasetSummary WriteActorDataset(const fs::path& dir, const ActorDatasetOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  AtomicFolder out(dir, "ground_truth.json");
  const fs::path root = out.staging();
  fs::create_directories(root / "scan");
  fs::create_directories(root / "mocap" / "basis");
  fs::create_directories(root / "mocap" / "takes");

  const auto labels = MocapActorLabels();
  const auto scripts = ComplexExpressions();
  Progress progress("actors", 1 + static_cast<int>(labels.size() + scripts.size()), options.quiet);
  ActorDatasetSummary sum;

  const ScanActor scan = MakeScanActor(options.seed);
  model::WriteObjFolder(scan.model, root / "scan", scan.texture_png);
  sum.scan_vertices = scan.model.neutral.vertex_count();
  sum.scan_triangles = scan.model.neutral.face_count();
  sum.scan_shapes = scan.model.shape_count();
  progress.Step("scan actor");

  const MocapActor actor = MakeMocapActor(options.seed);
  Random rng(options.seed * 1000003 + 7);
  formats::GroundTruth gt;
  auto add = [&](const Recording& r, const std::string& rel, const std::string& recipe) {
    mocap::WriteC3d(r.markers, root / rel);
    gt.recordings.push_back(RecordingTruth(r, rel, recipe));
    sum.frames += r.markers.frames();
    for (const auto& g : r.dropped) sum.dropped_samples += g.length;
    progress.Step(r.name);
  };
  for (const auto& l : labels) {
    add(PerformSingleAu(actor, l, rng), "mocap/basis/" + l + ".c3d", "");
    ++sum.basis_recordings;
  }
  for (size_t k = 0; k < scripts.size(); ++k) {
    const Recording r = PerformExpression(actor, scripts[k], rng);
    add(r, "mocap/takes/" + scripts[k].file_stem + ".c3d", scripts[k].recipe);
    // The gaze from a stream of its own, so that the recordings stay as they were.
    Random gaze_rng(options.seed * 2654435761ull + 101 + k);
    gt.recordings.back().gaze_in_head_deg =
        RoundedGaze(ScriptedGaze(HeadInModel(r.head_to_lab), kMocapRateHz, gaze_rng));
    ++sum.expression_recordings;
  }
  sum.markers = static_cast<int>(actor.sites.size());

  gt.generator = std::string("facestudy actors ") + kVersion;
  gt.seed = options.seed;
  gt.rate_hz = kMocapRateHz;
  gt.marker_noise_mm = kMarkerNoiseMm;
  gt.head_marker_noise_mm = kHeadMarkerNoiseMm;
  for (const auto* table : {&FacsTable(), &MocapOnlyActions()})
    for (const auto& e : *table)
      if (e.label.back() != 'L' && e.label.back() != 'R') gt.au_names[e.label] = e.name;
  gt.scan_vertices = sum.scan_vertices, gt.scan_triangles = sum.scan_triangles;
  gt.scan_shapes = scan.model.labels;
  for (const auto& [au, p] : actor.recorded_peak) gt.recorded_peak_intensity[au] = Round(p);
  for (const auto& [au, g] : actor.gain) gt.gain[au] = Round(g);
  for (const auto& s : actor.sites)
    (s.head_target ? gt.head_markers : gt.face_markers).push_back(s.label);
  gt.actions = labels;
  formats::WriteGroundTruth(gt, root / "ground_truth.json");
  WriteFileAtomically(root / "README.md", kReadme);
  WriteFileAtomically(root / "markers.csv", MarkerTable(actor));
  out.Commit();
  progress.Finish();
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sum;
}

}  // namespace facestudy::actors
