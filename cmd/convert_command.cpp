#include <cstdio>
#include <filesystem>

#include "cmd/capture_flags.h"
#include "cmd/commands.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/units.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/capture/capture_file.h"
#include "stimuli/model/gltf_export.h"
#include "stimuli/model/gltf_import.h"

namespace facestudy::cli {

namespace {

// A face model, OBJ folder (mm) <-> glTF (.glb, m): the AU shapes as morph targets named
// by label, the texture embedded; what --model reads back.
void ConvertModel(const std::string& in, const std::string& out, const std::string& units) {
  namespace fs = std::filesystem;
  const LengthUnit u = ParseLengthUnit(units).value_or(LengthUnit::kMm);  // CLI::IsMember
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
      ->check(LengthUnitFlag())
      ->capture_default_str();
  auto flags = std::make_shared<CaptureFlags>();
  AddCaptureFlags(cmd, *flags, CaptureFlagSet::kAll);
  cmd->callback([in, out, units, flags] {
    if (std::filesystem::is_directory(*in) || model::IsGltfPath(*in))
      return ConvertModel(*in, *out, *units);
    // A capture or marker data, the input judged before the output's name.
    const capture::TakeConversion c = capture::ConvertTakeFile(*in, *out, CaptureOptionsOf(*flags));
    PrintWarnings(*in, c.warnings());
    std::printf("%s\n", c.BriefReport().c_str());
  });
}

}  // namespace facestudy::cli
