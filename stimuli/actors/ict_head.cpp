#include "stimuli/actors/ict_head.h"

#include "stimuli/retarget/eye_gaze.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <set>
#include <stdexcept>

#include "stimuli/model/mesh.h"

// The asset's bytes, assembled into the program's read-only data.
__asm__(
    ".pushsection .rodata\n"
    ".balign 16\n"
    ".global facestudy_ict_face_begin\n"
    "facestudy_ict_face_begin:\n"
    ".incbin \"" FACESTUDY_FACE_ASSET
    "\"\n"
    ".global facestudy_ict_face_end\n"
    "facestudy_ict_face_end:\n"
    ".popsection\n");
extern "C" const char facestudy_ict_face_begin[];
extern "C" const char facestudy_ict_face_end[];

namespace facestudy::actors {

const model::FaceAsset& BuiltinFaceAsset() {
  static const model::FaceAsset asset = model::ParseFaceAsset(
      std::string(facestudy_ict_face_begin,
                  static_cast<size_t>(facestudy_ict_face_end - facestudy_ict_face_begin)),
      "built-in face asset");
  return asset;
}

int Landmark(const model::FaceAsset& asset, int k) {
  return asset.landmarks.at(static_cast<size_t>(k));
}

Person MakePerson(const model::FaceAsset& asset, const std::vector<double>& coefficients) {
  Eigen::Matrix3Xf p = asset.neutral;
  for (size_t k = 0; k < coefficients.size() && k < asset.identities.size(); ++k)
    asset.identities[k].AddTo(p, static_cast<float>(coefficients[k]));
  const Eigen::Matrix3Xd v = p.cast<double>();
  auto at = [&](int k) { return Eigen::Vector3d(v.col(Landmark(asset, k))); };
  // Eye centres: the mean of each eye's six landmarks (36-41, 42-47).
  Eigen::Vector3d eyes = Eigen::Vector3d::Zero();
  for (int k = 36; k < 48; ++k) eyes += at(k) / 12.0;
  const Eigen::Vector3d mouth = 0.5 * (at(48) + at(54));
  const Eigen::Vector3d origin(0.5 * (eyes.x() + mouth.x()), 0.5 * (eyes.y() + mouth.y()),
                               0.5 * (at(39).z() + at(42).z()));
  Person person;
  person.neutral = v.colwise() - origin;
  person.normals = model::VertexNormals(person.neutral.cast<float>(), asset.faces).cast<double>();
  return person;
}

Eigen::Matrix3Xd EntryDelta(const model::FaceAsset& asset, const FacsEntry& entry) {
  Eigen::Matrix3Xf d = Eigen::Matrix3Xf::Zero(3, asset.vertex_count());
  for (const ShapeTerm& t : entry.terms) {
    const model::SparseDelta* s = asset.FindShape(t.shape);
    if (!s) throw std::logic_error("face asset has no shape " + t.shape);
    s->AddTo(d, static_cast<float>(t.weight));
  }
  return d.cast<double>();
}

namespace {

// The vertices of part `name`, each once.
std::set<int> PartVertices(const model::FaceAsset& asset, const std::string& name) {
  const model::FacePart* part = asset.FindPart(name);
  if (!part) throw std::invalid_argument("the face asset has no part " + name);
  std::set<int> out;
  for (int f = part->first_face; f < part->first_face + part->face_count; ++f)
    for (int k = 0; k < 3; ++k) out.insert(asset.faces(k, f));
  return out;
}

}  // namespace

Eigen::Vector3d EyeballCentre(const model::FaceAsset& asset, const Eigen::Matrix3Xd& positions,
                              const std::string& name) {
  const std::set<int> vs = PartVertices(asset, name);
  return retarget::SphereCentre(positions, std::vector<int>(vs.begin(), vs.end()));
}

Eigen::Matrix3Xd GazeRotated(const model::FaceAsset& asset, const Eigen::Matrix3Xd& positions,
                             const Gaze& gaze) {
  Eigen::Matrix3Xd out = positions;
  const Eigen::Matrix3d r =
      retarget::GazeRotation(gaze.yaw_deg * M_PI / 180, gaze.pitch_deg * M_PI / 180);
  for (const char* side : {"left", "right"}) {
    const std::string sclera = std::string("eyeball_sclera_") + side;
    const Eigen::Vector3d c = EyeballCentre(asset, positions, sclera);
    std::set<int> vs = PartVertices(asset, sclera);
    const std::set<int> iris = PartVertices(asset, std::string("eyeball_iris_") + side);
    vs.insert(iris.begin(), iris.end());
    for (int v : vs) out.col(v) = c + r * (positions.col(v) - c);
  }
  return out;
}

}  // namespace facestudy::actors
