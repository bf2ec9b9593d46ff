#include "stimuli/stimulus_set/contact_sheet.h"

#include <cstdint>
#include <vector>

#include "facestudy/common/atomic_output.h"
#include "stimuli/render/offscreen_renderer.h"
#include "stimuli/stimulus_set/pictures.h"

namespace facestudy::stimulus_set {

std::string WriteContactSheet(const MovieScene& scene, const model::BlendshapeModel& scan,
                              const std::filesystem::path& root) {
  render::OffscreenRenderer renderer(scene.renderer);
  renderer.SetMesh(scene.sub->faces, scene.uv, scene.texture.rgba, scene.texture.width,
                   scene.texture.height);
  std::vector<uint8_t> rgb;
  auto draw = [&](const Eigen::Matrix3Xf& base) {
    const Eigen::Matrix3Xf v = base * scene.sub->positions_t;
    renderer.Render(v, scene.sub->Normals(base, v), scene.camera, &rgb);
  };
  std::vector<std::vector<uint8_t>> images;
  std::vector<std::string> captions{"neutral"};
  draw(scan.neutral.vertices.cast<float>());
  images.push_back(rgb);
  for (int k = 0; k < scan.shape_count(); ++k) {
    draw((scan.neutral.vertices + scan.deltas[k]).cast<float>());
    images.push_back(rgb);
    captions.push_back(scan.labels[k]);
  }
  WriteFileAtomically(root / "pictures" / "contact_sheet.png",
                      ImageGridPng(images, captions, scene.video.width, scene.video.height, 8, 4));
  return renderer.driver();
}

}  // namespace facestudy::stimulus_set
