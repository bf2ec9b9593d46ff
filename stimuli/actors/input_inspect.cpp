#include "stimuli/actors/input_inspect.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "facestudy/common/regular_file.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/capture/capture_file.h"
#include "stimuli/capture/capture_inspect.h"
#include "stimuli/model/gltf_import.h"
#include "stimuli/model/obj.h"

namespace facestudy::actors {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Label and largest vertex displacement (mm) of each shape.
json Shapes(const std::vector<std::string>& labels, const std::vector<Eigen::Matrix3Xd>& deltas) {
  json shapes = json::array();
  for (size_t i = 0; i < labels.size(); ++i)
    shapes.push_back(
        {{"label", labels[i]}, {"max_displacement_mm", deltas[i].colwise().norm().maxCoeff()}});
  return shapes;
}

json Inspection(const std::string& path) {
  const bool gltf = model::IsGltfPath(path);
  const auto model = gltf ? ReadFaceModel(path, model::LengthUnit::kM) : model::ReadObjFolder(path);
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
      {"shapes", Shapes(model.labels, model.deltas)},
      {"look_shapes", Shapes(model.look_labels, model.look_deltas)},
      {"warnings", model.warnings}};
}

// "    <label padded to `width`> max <mm> mm" for each shape.
std::string ShapeLines(const json& shapes, size_t width) {
  std::string t;
  for (const auto& s : shapes) {
    std::string label = s["label"].get<std::string>();
    if (label.size() < width) label.resize(width, ' ');
    t += "    " + label + " max " + NumberText("%.2f", s["max_displacement_mm"].get<double>()) +
         " mm\n";
  }
  return t;
}

std::string Text(const json& j) {
  const std::string texture = j["texture"].get<std::string>();
  std::string t = j["folder"].get<std::string>() + ": " +
                  (j["format"] == "gltf" ? "glTF face model" : "OBJ folder") + "\n";
  t += "  vertices   " + std::to_string(j["vertices"].get<int>()) + "\n";
  t += "  triangles  " + std::to_string(j["triangles"].get<int>()) + "\n";
  t += "  texture    " + (texture.empty() ? std::string("(none)") : texture) + "\n";
  t += "  shapes     " + std::to_string(j["shapes"].size()) + "\n";
  t += ShapeLines(j["shapes"], 6);
  t += "  look shapes " + std::to_string(j["look_shapes"].size()) + " (the lids follow the eyes)\n";
  t += ShapeLines(j["look_shapes"], 13);
  return t;
}

}  // namespace

mocap::InspectReport InspectFaceModel(const std::string& path) {
  const json j = Inspection(path);
  return {Text(j), j.dump(2) + "\n"};
}

mocap::InspectReport InspectInput(const std::string& path, const capture::CaptureOptions& capture) {
  if (!fs::exists(path)) throw InputError(path, 0, "does not exist");
  if (!fs::is_directory(path)) RequireRegularFile(path);  // a pipe would block for ever
  if (fs::is_directory(path) || model::IsGltfPath(path)) return InspectFaceModel(path);
  if (capture::ReadsAsCapture(path, capture.format)) return capture::InspectCapture(path, capture);
  return mocap::InspectMarkerFile(path);
}

}  // namespace facestudy::actors
