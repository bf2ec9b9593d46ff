#pragma once
// Offscreen OpenGL 3.3 core rendering through EGL with no display (the surfaceless
// platform of Mesa, which is llvmpipe on a machine without a GPU, or an EGL device such
// as the NVIDIA driver's). Draws a textured face mesh with the paper's look: Blinn
// shading under a directional light from above, an ambient term from the angle between
// normal and view direction, the texture's alpha blending the mesh border into the
// background, optional multisampling. Reads the image back as RGB. It draws whatever the
// mesh holds (eyes and mouth interior are the model's parts); the soft shadows are the
// ambient occlusion the skin albedo bakes into the texture, not computed here.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace facestudy::render {

struct Camera {
  // Eye position and target in the model frame (mm); y is up.
  Eigen::Vector3f eye{0, 0, 900}, target{0, 0, 0};
  float vertical_fov_deg = 17.0f;
  float near_mm = 200, far_mm = 2000;
};

struct RendererOptions {
  int width = 480, height = 640;
  int msaa_samples = 4;
  bool per_vertex_lighting = false;  // Gouraud instead of per-pixel Blinn (for speed)
  Eigen::Vector3f background{0.42f, 0.42f, 0.45f};  // linear RGB 0..1
};

class OffscreenRenderer {
 public:
  // Creates the EGL context. Throws InputError("EGL", 0, <what to install>) when no EGL
  // display or no OpenGL 3.3 core context can be had.
  explicit OffscreenRenderer(const RendererOptions& options = {});
  ~OffscreenRenderer();
  // True once any renderer was made in this process (EGL and its driver loaded). A
  // process that forks workers must not have: fork() copies the driver's state and
  // locks without the threads that own them.
  static bool UsedInThisProcess();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The mesh topology (3 x F vertex indices), per-vertex UVs (2 x V) and the RGBA
  // texture (width x height x 4 bytes, rows top-down). Called once per mesh.
  void SetMesh(const Eigen::Matrix3Xi& faces, const Eigen::Matrix2Xf& uvs,
               const std::vector<uint8_t>& rgba, int texture_width, int texture_height);

  // Draws vertices (3 x V, mm, model frame) with normals (3 x V, unit) and returns the
  // image as width x height x 3 bytes, rows top-down.
  void Render(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xf& normals,
              const Camera& camera, std::vector<uint8_t>* rgb);

  // The same in two halves, so that drawing one frame overlaps finishing the one before:
  // Submit() hands the draw to the driver and returns (llvmpipe rasterizes it on its own
  // threads); Collect() waits for the oldest submitted frame and reads it back. At most
  // two frames are in flight: Submit, Submit, Collect, Submit, Collect, ..., Collect.
  // Returns the same pixels as Render().
  void Submit(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xf& normals,
              const Camera& camera);
  void Collect(std::vector<uint8_t>* rgb);

  int width() const;
  int height() const;
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile)
  // Mesa 22.3.6".
  const std::string& driver() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace facestudy::render
