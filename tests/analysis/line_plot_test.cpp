// Line plots: a PNG of the asked size whose pixels show the series, an SVG with its text
// as glyphs, and a bad extension refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cairo.h>

#include <filesystem>
#include <fstream>

#include "analysis/report/line_plot.h"
#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy::report {
namespace {

namespace fs = std::filesystem;

TEST(LinePlot, WritesPngAndSvgAndRefusesOtherExtensions) {
  const fs::path dir = test::TempPath("plot");
  fs::create_directories(dir);
  Panel p{"Happy: technique A", "time (s)", "morph weight", {}};
  p.series.push_back({"AU12", {0, 1, 2, 3}, {0, 1, 1, 0}});
  p.series.push_back({"AU06", {0, 1, 2, 3}, {0, 0.5, 0.5, 0}});
  WriteLinePanels({p, p}, dir / "f.png", 400, 300);
  cairo_surface_t* s = cairo_image_surface_create_from_png((dir / "f.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), 400);
  EXPECT_EQ(cairo_image_surface_get_height(s), 300);
  // Something other than the white background is drawn: axes, series and text.
  cairo_surface_flush(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  long ink = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 400; ++x)
      ink += (reinterpret_cast<const uint32_t*>(d + y * stride)[x] & 0xFFFFFF) != 0xFFFFFF;
  cairo_surface_destroy(s);
  EXPECT_GT(ink, 2000);
  WriteLinePanels({p}, dir / "f.svg", 400, 300);
  std::ifstream in(dir / "f.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("glyph"), std::string::npos);  // cairo draws text as glyph symbols
  EXPECT_THROW(WriteLinePanels({p}, dir / "f.bmp"), InputError);
  EXPECT_FALSE(fs::exists(dir / "f.bmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace facestudy::report
