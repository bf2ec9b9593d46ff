// `facestudy inspect` of a face model, and which reader a path goes to.
#include "stimuli/actors/input_inspect.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "facestudy/common/input_error.h"
#include "stimuli/mocap/marker_csv.h"
#include "stimuli/model/obj.h"
#include "tests/temp_dir.h"

namespace facestudy::actors {
namespace {
namespace fs = std::filesystem;

// One triangle whose AU12 moves its first vertex by (3, 4, 0) mm: 5 mm.
model::BlendshapeModel Triangle() {
  model::BlendshapeModel m;
  m.neutral.vertices.resize(3, 3);
  m.neutral.vertices << 0, 10, 0, 0, 0, 10, 0, 0, 0;
  m.neutral.faces.resize(3, 1);
  m.neutral.faces << 0, 1, 2;
  m.labels = {"AU12"};
  m.deltas.push_back(Eigen::Matrix3Xd::Zero(3, 3));
  m.deltas[0].col(0) << 3, 4, 0;
  return m;
}

class InputInspect : public test::TempDir {};

TEST_F(InputInspect, AnObjFolderReportsItsMeshAndTheLargestDisplacementOfEachShape) {
  fs::create_directories(dir_ / "face");
  model::WriteObjFolder(Triangle(), dir_ / "face");
  const std::string path = (dir_ / "face").string();
  const mocap::InspectReport r = InspectFaceModel(path);
  EXPECT_EQ(r.text, path +
                        ": OBJ folder\n"
                        "  vertices   3\n"
                        "  triangles  1\n"
                        "  texture    (none)\n"
                        "  shapes     1\n"
                        "    AU12   max 5.00 mm\n"
                        "  look shapes 0 (the lids follow the eyes)\n");
  const auto j = nlohmann::json::parse(r.json);
  EXPECT_EQ(j["format"], "obj-folder");
  EXPECT_EQ(j["folder"], path);
  EXPECT_DOUBLE_EQ(j["shapes"][0]["max_displacement_mm"].get<double>(), 5.0);
  EXPECT_EQ(j["bounding_box_mm"]["max"], nlohmann::json({10.0, 10.0, 0.0}));
  EXPECT_EQ(j["look_shapes"].size(), 0u);
}

TEST_F(InputInspect, APathGoesToTheReaderOfItsKind) {
  fs::create_directories(dir_ / "face");
  model::WriteObjFolder(Triangle(), dir_ / "face");
  EXPECT_EQ(nlohmann::json::parse(InspectInput((dir_ / "face").string(), {}).json)["format"],
            "obj-folder");
  mocap::MarkerSequence s;
  s.rate_hz = 50, s.labels = {"A"};
  s.Resize(2);
  s.at(0, 0) = s.at(1, 0) = Eigen::Vector3d(1, 2, 3);
  const auto markers = Write("m.csv", mocap::SerializeMarkerCsv(s)).string();
  EXPECT_EQ(nlohmann::json::parse(InspectInput(markers, {}).json)["format"], "csv");
  std::string csv = "time_s,AU12\n";
  for (int f = 0; f < 30; ++f)
    csv += std::to_string(f / 30.0) + "," + std::to_string(0.01 * f) + "\n";
  const auto take = Write("take.csv", csv);
  EXPECT_EQ(nlohmann::json::parse(InspectInput(take.string(), {}).json)["format"], "capture");
  try {
    InspectInput((dir_ / "absent.c3d").string(), {});
    ADD_FAILURE() << "an absent file inspected";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "absent.c3d").string() + ": does not exist");
  }
}

}  // namespace
}  // namespace facestudy::actors
