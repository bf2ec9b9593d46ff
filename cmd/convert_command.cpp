#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/formats/weights_table.h"
#include "cmd/capture_flags.h"
#include "cmd/commands.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/gltf_export.h"
#include "stimuli/model/gltf_import.h"

namespace facestudy::cli {

namespace {

// A face model, OBJ folder (mm) <-> glTF (.glb, m): the AU shapes as morph targets named
// by label, the texture embedded; what --model reads back.
void ConvertModel(const std::string& in, const std::string& out, const std::string& units) {
  namespace fs = std::filesystem;
  const model::LengthUnit u = units == "m"    ? model::LengthUnit::kM
                              : units == "cm" ? model::LengthUnit::kCm
                                              : model::LengthUnit::kMm;
  if (!model::IsGltfPath(out) && fs::exists(out) && !fs::is_directory(out))
    throw InputError(out, 0, "exists and is not a folder (an OBJ folder or a .glb is written)");
  const model::BlendshapeModel m = actors::ReadFaceModel(in, u);
  for (const auto& w : m.warnings) std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
  if (model::IsGltfPath(out)) {
    if (fs::path(out).extension() != ".glb") throw InputError(out, 0, "write a .glb (binary glTF)");
    // The AU shapes, then the look shapes by their ICT names (which --model reads back).
    std::vector<Eigen::Matrix3Xf> deltas;
    for (const auto& d : m.deltas) deltas.push_back(d.cast<float>());
    for (const auto& d : m.look_deltas) deltas.push_back(d.cast<float>());
    std::vector<std::string> names = m.labels;
    names.insert(names.end(), m.look_labels.begin(), m.look_labels.end());
    model::WriteGlb(out, m.neutral, names, deltas, {}, m.texture_png,
                    fs::path(in).filename().string());
  } else {
    AtomicFolder folder(out, "neutral.obj");
    model::WriteObjFolder(m, folder.staging(), m.texture_png);
    folder.Commit();
  }
  std::printf("%s: %d vertices, %d triangles, %d AU shapes, %zu look shapes\n", out.c_str(),
              m.neutral.vertex_count(), m.neutral.face_count(), m.shape_count(),
              m.look_labels.size());
}

// A blendshape capture -> the weights CSV (its AU channels) and, beside it,
// <stem>_head_pose.csv: the head's rotation from the frontal pose (face frame, unit
// quaternion) and its translation in mm (OpenFace's, from the camera; zeros otherwise).
void ConvertCapture(const std::string& in, const std::string& out,
                    const capture::CaptureOptions& options) {
  namespace fs = std::filesystem;
  if (fs::path(out).extension() != ".csv")
    throw InputError(out, 0, "a capture converts to a weights CSV: name it .csv");
  capture::CaptureTake t = capture::ReadCaptureTake(in, options);
  PrintWarnings(in, t.warnings);
  for (const auto& e : t.gap_report.left)
    std::fprintf(stderr, "facestudy: warning: %s: frames %d-%d left missing (%s): held\n",
                 in.c_str(), e.gap.first, e.gap.first + e.gap.length - 1, e.reason.c_str());
  capture::HoldMissing(t);
  formats::WeightsTable w;
  w.rate_hz = t.rate_hz;
  w.labels = t.labels;
  formats::HeadPoseTable h;
  h.rate_hz = t.rate_hz;
  for (int f = 0; f < t.frames(); ++f) {
    w.weights.emplace_back(t.weights.col(f).data(), t.weights.col(f).data() + t.weights.rows());
    const Eigen::Vector3d a = t.head_rotation_rad.col(f);
    Eigen::Quaterniond q = Eigen::AngleAxisd(a(0), Eigen::Vector3d::UnitX()) *
                           Eigen::AngleAxisd(a(1), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(a(2), Eigen::Vector3d::UnitZ());
    if (q.w() < 0) q.coeffs() *= -1;
    const Eigen::Vector3d x = t.head_translation_mm.col(f);
    h.poses.push_back({q.w(), q.x(), q.y(), q.z(), x(0), x(1), x(2)});
  }
  fs::path pose = out;
  pose.replace_filename(fs::path(out).stem().string() + "_head_pose.csv");
  formats::WriteWeightsCsv(w, out);
  formats::WriteHeadPoseCsv(h, pose);
  std::printf("%s: %s capture, %zu AUs x %d frames at %g Hz, %d gap frames; head pose in %s\n",
              out.c_str(), capture::CaptureFormatName(t.format), t.labels.size(), t.frames(),
              t.rate_hz, t.gap_frames(), pose.string().c_str());
}

}  // namespace

void AddConvertCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "convert",
      "Convert marker data between C3D, TRC and CSV, a blendshape capture to a weights CSV, or a "
      "face model between an OBJ folder and glTF (formats by extension)");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto units = std::make_shared<std::string>("mm");
  cmd->add_option("IN", *in, "Input file (.c3d, .trc, .csv), OBJ folder or .glb/.gltf")->required();
  cmd->add_option("OUT", *out, "Output file (.c3d, .trc, .csv), OBJ folder or .glb")->required();
  cmd->add_option("--model-units", *units, "Length unit of an OBJ folder read")
      ->check(CLI::IsMember({"mm", "cm", "m"}))
      ->capture_default_str();
  auto flags = std::make_shared<CaptureFlags>();
  AddCaptureFlags(cmd, *flags, CaptureFlagSet::kAll);
  cmd->callback([in, out, units, flags] {
    if (std::filesystem::is_directory(*in) || model::IsGltfPath(*in))
      return ConvertModel(*in, *out, *units);
    if (IsCapturePath(*in, *flags)) return ConvertCapture(*in, *out, CaptureOptionsOf(*flags));
    mocap::MarkerFormatOf(*out);  // refuse a bad output name before reading
    const auto seq = mocap::ReadMarkerFile(*in);
    PrintWarnings(*in, seq.warnings);
    mocap::WriteMarkerFile(seq, *out);
    std::printf("%s: %d markers x %d frames at %g Hz, %ld missing samples\n", out->c_str(),
                seq.markers(), seq.frames(), seq.rate_hz, mocap::CountMissing(seq));
  });
}

}  // namespace facestudy::cli
