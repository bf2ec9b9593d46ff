#include "stimuli/actors/scan_actor.h"

#include <stdexcept>

#include "stimuli/actors/facs_table.h"
#include "stimuli/actors/ict_head.h"
#include "stimuli/actors/skin_albedo.h"

namespace facestudy::actors {

std::vector<std::string> ScanActorLabels() {
  std::vector<std::string> l;
  for (const auto& e : FacsTable()) l.push_back(e.label);
  return l;
}

const std::vector<double>& ScanIdentity() {
  // A broad-faced person: components 0-7 of ICT's identity space.
  static const std::vector<double> c = {0.9, -0.6, 0.5, 0.0, -0.4, 0.3, 0.0, 0.2};
  return c;
}

ScanActor MakeScanActor(uint64_t seed) {
  const model::FaceAsset& asset = BuiltinFaceAsset();
  const Person person = MakePerson(asset, ScanIdentity());
  ScanActor a;
  auto& mesh = a.model.neutral;
  mesh.vertices = person.neutral;
  mesh.faces = asset.faces;
  mesh.uvs = AtlasUvs(asset);
  mesh.face_uvs = asset.face_uvs;
  mesh.face_parts.assign(static_cast<size_t>(asset.faces.cols()), 0);
  for (const auto& part : asset.parts) {
    for (int f = part.first_face; f < part.first_face + part.face_count; ++f)
      mesh.face_parts[static_cast<size_t>(f)] = static_cast<int>(mesh.part_names.size());
    mesh.part_names.push_back(part.name);
  }
  for (const auto& e : FacsTable()) {
    a.model.labels.push_back(e.label);
    a.model.deltas.push_back(EntryDelta(asset, e));
  }
  // The lids' look shapes, as ICT made them (they leave the eyeballs in place).
  for (const char* dir : {"Down", "In", "Out", "Up"})
    for (const char* side : {"_L", "_R"}) {
      const std::string name = std::string("eyeLook") + dir + side;
      const model::SparseDelta* shape = asset.FindShape(name);
      if (!shape) throw std::logic_error("the face asset has no shape " + name);
      Eigen::Matrix3Xf d = Eigen::Matrix3Xf::Zero(3, asset.vertex_count());
      shape->AddTo(d, 1.0f);
      a.model.look_labels.push_back(name);
      a.model.look_deltas.push_back(d.cast<double>());
    }
  a.texture_png = PaintSkinAlbedo(asset, person, mesh.uvs, seed);
  return a;
}

}  // namespace facestudy::actors
