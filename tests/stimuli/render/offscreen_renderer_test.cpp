// The offscreen renderer: the colour of a lit plane, the same pixels for the same inputs,
// and renderers that share a thread keep their own contexts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "facestudy/common/input_error.h"
#include "stimuli/model/mesh.h"
#include "stimuli/render/offscreen_renderer.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

// The renderer needs an EGL display; on a machine without one the tests say so and skip.
std::unique_ptr<render::OffscreenRenderer> MakeRenderer(render::RendererOptions o = {}) {
  try {
    return std::make_unique<render::OffscreenRenderer>(o);
  } catch (const InputError& e) {
    return nullptr;
  }
}

// A 200 x 200 mm plane at z = 0 facing the camera, white opaque texture.
struct Plane {
  Eigen::Matrix3Xf v{3, 4};
  Eigen::Matrix3Xi f{3, 2};
  Eigen::Matrix2Xf uv{2, 4};
  Plane() {
    v << -100, 100, 100, -100, -100, -100, 100, 100, 0, 0, 0, 0;
    f << 0, 0, 1, 2, 2, 3;
    uv << 0, 1, 1, 0, 0, 0, 1, 1;
  }
};

TEST(OffscreenRenderer, FlatLitPlaneGivesTheExpectedColour) {
  auto r = MakeRenderer();
  if (!r) GTEST_SKIP() << "no EGL display on this machine";
  const Plane p;
  r->SetMesh(p.f, p.uv, std::vector<uint8_t>(4, 255), 1, 1);
  Eigen::Matrix3Xf n(3, 4);
  n.colwise() = Eigen::Vector3f::UnitZ();
  std::vector<uint8_t> rgb;
  render::Camera cam;
  r->Render(p.v, n, cam, &rgb);
  ASSERT_EQ(rgb.size(), 480u * 640u * 3u);
  // Centre pixel: white texture x (0.18 ambient + 0.62 * n.l + 0.15 * fill + 0.22 facing) +
  // specular, with n = v = z, l = normalize(0, 0.75, 0.66), fill = normalize(0, -0.3, 1).
  const double nl = 0.66 / std::sqrt(0.75 * 0.75 + 0.66 * 0.66), fill = 1 / std::sqrt(1.09);
  const Eigen::Vector3d h =
      (Eigen::Vector3d(0, 0.75, 0.66).normalized() + Eigen::Vector3d::UnitZ()).normalized();
  const double expected =
      std::min(1.0, 0.18 + 0.62 * nl + 0.15 * fill + 0.22 + 0.12 * std::pow(h.z(), 24.0)) * 255;
  const size_t c = (320 * 480 + 240) * 3;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(rgb[c + k], expected, 2.5) << k;
  // A corner pixel is background (0.42, 0.42, 0.45).
  EXPECT_NEAR(rgb[0], 0.42 * 255, 1.0);
  EXPECT_NEAR(rgb[2], 0.45 * 255, 1.0);
  EXPECT_NE(r->driver().find("Core"), std::string::npos) << r->driver();
}

TEST(OffscreenRenderer, SameInputsSamePixels) {
  auto r = MakeRenderer();
  if (!r) GTEST_SKIP() << "no EGL display on this machine";
  const Plane p;
  r->SetMesh(p.f, p.uv, {200, 150, 120, 255, 90, 60, 50, 255, 200, 150, 120, 255, 90, 60, 50, 255},
             2, 2);
  Eigen::Matrix3Xf v = p.v;
  v.row(2) << 0, 0, 40, 0;  // tilt one corner so shading varies
  const Eigen::Matrix3Xf n = model::VertexNormals(v, p.f);
  std::vector<uint8_t> a, b;
  r->Render(v, n, {}, &a);
  r->Render(v, n, {}, &b);
  EXPECT_EQ(a, b);
}

// Several renderers on one thread (render_bench compares lightings that way): each call
// draws with its own context, so interleaved calls give what each gives alone.
TEST(OffscreenRenderer, RenderersSharingAThreadKeepTheirOwnContexts) {
  render::RendererOptions red, blue;
  red.background = {0.8f, 0.1f, 0.1f};
  blue.background = {0.1f, 0.1f, 0.8f};
  blue.per_vertex_lighting = true;
  auto a = MakeRenderer(red), b = MakeRenderer(blue);
  if (!a || !b) GTEST_SKIP() << "no EGL display on this machine";
  const Plane p;
  a->SetMesh(p.f, p.uv, std::vector<uint8_t>(4, 255), 1, 1);
  b->SetMesh(p.f, p.uv, {40, 200, 40, 255}, 1, 1);
  Eigen::Matrix3Xf n(3, 4);
  n.colwise() = Eigen::Vector3f::UnitZ();
  std::vector<uint8_t> alone_a, alone_b, x, y;
  a->Render(p.v, n, {}, &alone_a);
  b->Render(p.v, n, {}, &alone_b);
  for (int round = 0; round < 2; ++round) {
    a->Render(p.v, n, {}, &x);
    b->Render(p.v, n, {}, &y);
    EXPECT_EQ(x, alone_a) << "round " << round;
    EXPECT_EQ(y, alone_b) << "round " << round;
  }
  EXPECT_NEAR(x[0], 0.8 * 255, 1.0);  // each its own background
  EXPECT_NEAR(y[2], 0.8 * 255, 1.0);
}

}  // namespace
}  // namespace facestudy
