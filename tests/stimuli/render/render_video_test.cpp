#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "facestudy/common/input_error.h"
#include "media/h264_writer.h"
#include "media/probe.h"
#include "stimuli/model/mesh.h"
#include "stimuli/model/subdivision.h"
#include "stimuli/render/offscreen_renderer.h"
#include "tests/temp_dir.h"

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

TEST(LoopSubdivision, CountsAndBoundaryRules) {
  const Plane p;
  const model::LoopSubdivision s = model::MakeLoopSubdivision(p.f, 4);
  EXPECT_EQ(s.vertex_count, 4 + 5);  // 4 corners + 5 edges
  EXPECT_EQ(s.faces.cols(), 8);
  const Eigen::Matrix3Xf v = p.v * s.positions_t;
  // Every vertex of a planar mesh stays in its plane; boundary edge points are midpoints.
  EXPECT_LT(v.row(2).cwiseAbs().maxCoeff(), 1e-6f);
  for (int i = 4; i < 9; ++i) EXPECT_LE(v.col(i).cwiseAbs().maxCoeff(), 100.0f + 1e-4f);
}

double Psnr(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  double se = 0;
  for (size_t i = 0; i < a.size(); ++i) se += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  const double mse = se / static_cast<double>(a.size());
  return mse == 0 ? 99 : 10 * std::log10(255.0 * 255.0 / mse);
}

TEST(H264Mp4Writer, EncodeThenDecodeKeepsFramesAndQuality) {
  auto r = MakeRenderer();
  const fs::path path = test::TempPath("video.mp4");
  video::H264Options o;
  std::vector<std::vector<uint8_t>> frames;
  const Plane p;
  if (r) r->SetMesh(p.f, p.uv, {220, 170, 140, 255}, 1, 1);
  for (int i = 0; i < 45; ++i) {
    std::vector<uint8_t> rgb(480 * 640 * 3);
    if (r) {
      Eigen::Matrix3Xf v = p.v;
      v.row(0) *= 0.6f + 0.01f * i;  // the plane grows: motion to encode
      v.row(2) << 0, 0, 30.0f * std::sin(i * 0.2f), 0;
      r->Render(v, model::VertexNormals(v, p.f), {}, &rgb);
    } else {
      for (size_t k = 0; k < rgb.size(); ++k)
        rgb[k] = static_cast<uint8_t>((k / 3 % 480 + i * 3) % 256 / 2 + 60);
    }
    frames.push_back(rgb);
  }
  {
    video::H264Mp4Writer w(path, o);
    for (const auto& f : frames) w.Add(f);
    EXPECT_FALSE(fs::exists(path));  // nothing under the final name until Finish()
    w.Finish();
  }
  std::vector<std::vector<uint8_t>> decoded;
  const video::MovieInfo info = video::ProbeMovie(path, &decoded);
  EXPECT_EQ(info.frames, 45);
  EXPECT_EQ(info.width, 480);
  EXPECT_EQ(info.height, 640);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_NEAR(info.fps, 30.0, 1e-9);
  EXPECT_TRUE(info.faststart);
  ASSERT_EQ(decoded.size(), frames.size());
  double worst = 99;
  for (size_t i = 0; i < frames.size(); ++i) worst = std::min(worst, Psnr(frames[i], decoded[i]));
  EXPECT_GE(worst, 40.0);
  fs::remove(path);
}

TEST(H264Mp4Writer, UnwritableFolderIsBadInput) {
  EXPECT_THROW(video::H264Mp4Writer("/proc/facestudy/x.mp4", {}), InputError);
}

}  // namespace
}  // namespace facestudy
