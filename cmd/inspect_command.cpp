#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "facestudy/common/input_error.h"
#include "facestudy/common/regular_file.h"
#include "cmd/capture_flags.h"
#include "cmd/commands.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/mocap/c3d.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/gltf_import.h"
#include "stimuli/model/obj.h"

namespace facestudy::cli {

namespace {
using nlohmann::json;
namespace fs = std::filesystem;

json InspectMarkers(const std::string& path) {
  std::vector<std::string> warnings;
  json j;
  mocap::MarkerSequence seq;
  if (mocap::MarkerFormatOf(path) == mocap::MarkerFormat::kC3d) {
    mocap::C3dInfo info;
    seq = mocap::ReadC3d(path, &info);
    warnings = info.warnings;
    const char* proc = info.processor == mocap::C3dProcessor::kIntel ? "intel"
                       : info.processor == mocap::C3dProcessor::kDec ? "dec"
                                                                     : "mips";
    j["c3d"] = {{"processor", proc},
                {"point_format", info.float_data ? "float" : "int16"},
                {"scale", info.scale},
                {"analog_channels", info.analog_channels},
                {"analog_samples_per_frame", info.analog_samples_per_frame},
                {"declared_frames", info.declared_frames}};
    j["units"] = info.units;
  } else {
    seq = mocap::ReadMarkerFile(path);
    warnings = seq.warnings;
    j["units"] = "mm";
  }
  j["file"] = path;
  j["format"] = fs::path(path).extension().string().substr(1);
  j["rate_hz"] = seq.rate_hz;
  j["frames"] = seq.frames();
  j["first_frame"] = seq.first_frame;
  j["duration_s"] = seq.duration_s();
  j["markers"] = seq.markers();
  j["labels"] = seq.labels;
  const auto gaps = mocap::FindGaps(seq);
  json per = json::array();
  int longest = 0;
  for (const auto& g : gaps) longest = std::max(longest, g.length);
  for (int m = 0; m < seq.markers(); ++m) {
    int n = 0, missing = 0;
    for (const auto& g : gaps)
      if (g.marker == m) ++n, missing += g.length;
    if (n) per.push_back({{"label", seq.labels[m]}, {"gaps", n}, {"missing_frames", missing}});
  }
  j["missing_samples"] = mocap::CountMissing(seq);
  j["gaps"] = {{"count", gaps.size()}, {"longest_frames", longest}, {"markers_with_gaps", per}};
  j["warnings"] = warnings;
  return j;
}

// A blendshape capture: its format, frames, AU channels found and missing, head and gaze.
json InspectCapture(const std::string& path, const capture::CaptureOptions& options) {
  const capture::CaptureTake t = capture::ReadCaptureTake(path, options);
  const char* gaze = t.gaze_frame == capture::GazeFrame::kHead     ? "head"
                     : t.gaze_frame == capture::GazeFrame::kCamera ? "camera"
                                                                   : "none";
  int longest = 0;
  for (const auto* list : {&t.gap_report.filled, &t.gap_report.left})
    for (const auto& e : *list) longest = std::max(longest, e.gap.length);
  return {{"file", path},
          {"format", "capture"},
          {"capture_format", capture::CaptureFormatName(t.format)},
          {"rate_hz", t.rate_hz},
          {"frames", t.frames()},
          {"duration_s", t.duration_s()},
          {"au_channels", t.labels},
          {"aus_missing", capture::MissingAus(t)},
          {"mapping", t.mapping},
          {"head_rotation", t.has_head_rotation},
          {"head_translation", t.has_head_translation},
          {"gaze", gaze},
          {"gaps",
           {{"frames", t.gap_frames()},
            {"filled", t.gap_report.filled.size()},
            {"left", t.gap_report.left.size()},
            {"longest_frames", longest}}},
          {"columns_used", t.columns_used.size()},
          {"columns_ignored", t.columns_ignored},
          {"warnings", t.warnings}};
}

void PrintCapture(const json& j) {
  auto list = [](const json& a) {
    std::string s;
    for (const auto& l : a) s += (s.empty() ? "" : " ") + l.get<std::string>();
    return s.empty() ? std::string("(none)") : s;
  };
  std::printf("%s: %s capture\n  rate       %g Hz\n  frames     %d (%.3f s)\n",
              j["file"].get<std::string>().c_str(), j["capture_format"].get<std::string>().c_str(),
              j["rate_hz"].get<double>(), j["frames"].get<int>(), j["duration_s"].get<double>());
  std::printf("  AUs        %s\n  missing    %s\n  mapping    %s\n", list(j["au_channels"]).c_str(),
              list(j["aus_missing"]).c_str(), j["mapping"].get<std::string>().c_str());
  std::printf("  head       %s%s\n  gaze       %s\n",
              j["head_rotation"].get<bool>() ? "rotation" : "none",
              j["head_translation"].get<bool>() ? " and translation" : "",
              j["gaze"].get<std::string>().c_str());
  const auto& g = j["gaps"];
  std::printf("  gaps       %d frames (%zu filled, %zu left; longest %d frames)\n",
              g["frames"].get<int>(), g["filled"].get<size_t>(), g["left"].get<size_t>(),
              g["longest_frames"].get<int>());
  std::printf("  ignored    %s\n", list(j["columns_ignored"]).c_str());
  for (const auto& w : j["warnings"])
    std::printf("  warning    %s\n", w.get<std::string>().c_str());
}

// An OBJ folder (in mm, as written) or a glTF file (in metres, shown in mm), with the AU
// shapes the FACS table makes of it.
json InspectModel(const std::string& path) {
  const bool gltf = model::IsGltfPath(path);
  const auto model =
      gltf ? actors::ReadFaceModel(path, model::LengthUnit::kM) : model::ReadObjFolder(path);
  const std::vector<std::string>& warnings = model.warnings;
  json shapes = json::array();
  for (int i = 0; i < model.shape_count(); ++i)
    shapes.push_back({{"label", model.labels[i]},
                      {"max_displacement_mm", model.deltas[i].colwise().norm().maxCoeff()}});
  json looks = json::array();
  for (size_t i = 0; i < model.look_labels.size(); ++i)
    looks.push_back({{"label", model.look_labels[i]},
                     {"max_displacement_mm", model.look_deltas[i].colwise().norm().maxCoeff()}});
  const auto& v = model.neutral.vertices;
  const Eigen::Vector3d lo = v.rowwise().minCoeff(), hi = v.rowwise().maxCoeff();
  return {
      {"folder", path},
      {"format", gltf ? "gltf" : "obj-folder"},
      {"vertices", model.neutral.vertex_count()},
      {"triangles", model.neutral.face_count()},
      {"uvs", model.neutral.uvs.cols() > 0},
      {"texture", model.texture.empty() ? "" : model.texture.filename().string()},
      {"bounding_box_mm", {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}}},
      {"shapes", shapes},
      {"look_shapes", looks},
      {"warnings", warnings}};
}

void PrintText(const json& j) {
  if (j["format"] == "capture") return PrintCapture(j);
  if (j["format"] == "obj-folder" || j["format"] == "gltf") {
    std::printf("%s: %s\n  vertices   %d\n  triangles  %d\n  texture    %s\n  shapes     %zu\n",
                j["folder"].get<std::string>().c_str(),
                j["format"] == "gltf" ? "glTF face model" : "OBJ folder", j["vertices"].get<int>(),
                j["triangles"].get<int>(),
                j["texture"].get<std::string>().empty() ? "(none)"
                                                        : j["texture"].get<std::string>().c_str(),
                j["shapes"].size());
    for (const auto& s : j["shapes"])
      std::printf("    %-6s max %.2f mm\n", s["label"].get<std::string>().c_str(),
                  s["max_displacement_mm"].get<double>());
    std::printf("  look shapes %zu (the lids follow the eyes)\n", j["look_shapes"].size());
    for (const auto& s : j["look_shapes"])
      std::printf("    %-13s max %.2f mm\n", s["label"].get<std::string>().c_str(),
                  s["max_displacement_mm"].get<double>());
    return;
  }
  std::printf("%s: %s\n", j["file"].get<std::string>().c_str(),
              j["format"].get<std::string>().c_str());
  if (j.contains("c3d")) {
    const auto& c = j["c3d"];
    std::printf("  processor  %s, %s points, %d analog channels (skipped)\n",
                c["processor"].get<std::string>().c_str(),
                c["point_format"].get<std::string>().c_str(), c["analog_channels"].get<int>());
  }
  std::printf(
      "  rate       %g Hz\n  frames     %d (%.3f s)\n  units      %s (read as mm)\n  markers    "
      "%d\n",
      j["rate_hz"].get<double>(), j["frames"].get<int>(), j["duration_s"].get<double>(),
      j["units"].get<std::string>().c_str(), j["markers"].get<int>());
  std::string labels;
  for (const auto& l : j["labels"]) labels += (labels.empty() ? "" : " ") + l.get<std::string>();
  std::printf("  labels     %s\n", labels.c_str());
  std::printf("  missing    %ld samples in %zu gaps (longest %d frames)\n",
              j["missing_samples"].get<long>(), j["gaps"]["count"].get<size_t>(),
              j["gaps"]["longest_frames"].get<int>());
  for (const auto& w : j["warnings"])
    std::printf("  warning    %s\n", w.get<std::string>().c_str());
}
}  // namespace

void AddInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "inspect",
      "Show what a C3D/TRC/CSV file, a blendshape capture (OpenFace, Live Link Face, blendshape "
      "CSV) or an OBJ folder holds");
  auto path = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  cmd->add_option("FILE", *path,
                  "Marker file (C3D, TRC, CSV), blendshape capture (CSV), OBJ folder or glTF "
                  "face (.glb, .gltf)")
      ->required();
  cmd->add_flag("--json", *as_json, "Machine-readable output");
  auto flags = std::make_shared<CaptureFlags>();
  AddCaptureFlags(cmd, *flags, CaptureFlagSet::kFormat);
  cmd->callback([path, as_json, flags] {
    if (!fs::exists(*path)) throw InputError(*path, 0, "does not exist");
    if (!fs::is_directory(*path)) RequireRegularFile(*path);  // a pipe would block for ever
    const json j = fs::is_directory(*path) || model::IsGltfPath(*path) ? InspectModel(*path)
                   : IsCapturePath(*path, *flags) ? InspectCapture(*path, CaptureOptionsOf(*flags))
                                                  : InspectMarkers(*path);
    if (*as_json)
      std::printf("%s\n", j.dump(2).c_str());
    else
      PrintText(j);
  });
}

}  // namespace facestudy::cli
