// Line plots: a PNG of the asked size with each series drawn at its values, an SVG with
// its text as glyphs, and a bad extension refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cairo.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <utility>
#include <vector>
#include <fstream>

#include "analysis/report/line_plot.h"
#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy::report {
namespace {

namespace fs = std::filesystem;

// Whether pixel `p` (0xRRGGBB) is colour `c` drawn over the white background with
// coverage of at least 0.4 (anti-aliased lines blend into white): the coverage each
// channel implies, 1 - (255 - p) / (255 - c), is the same in every channel.
bool IsColourOverWhite(uint32_t p, const int (&c)[3]) {
  const int got[3] = {static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255),
                      static_cast<int>(p & 255)};
  double lo = 1, hi = 0;
  for (int k = 0; k < 3; ++k) {
    if (255 - c[k] < 60) continue;  // a channel near white says little of the coverage
    const double a = (255.0 - got[k]) / (255.0 - c[k]);
    lo = std::min(lo, a), hi = std::max(hi, a);
  }
  if (!(lo >= 0.4 && hi - lo < 0.15)) return false;
  for (int k = 0; k < 3; ++k)
    if (std::abs((255 - got[k]) - lo * (255 - c[k])) > 40) return false;
  return true;
}

// Where the pixels of one palette colour lie in an ARGB32 image: (x, y) of each, the
// legend's swatch (the rightmost 20 columns of that colour) left out.
std::vector<std::pair<int, int>> PixelsOf(cairo_surface_t* s, const int (&c)[3]) {
  cairo_surface_flush(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < cairo_image_surface_get_height(s); ++y)
    for (int x = 0; x < cairo_image_surface_get_width(s); ++x)
      if (IsColourOverWhite(reinterpret_cast<const uint32_t*>(d + y * stride)[x], c))
        out.push_back({x, y});
  int right = 0;
  for (const auto& [x, y] : out) right = std::max(right, x);
  std::erase_if(out, [&](const auto& p) { return p.first > right - 20; });
  return out;
}

// The mean row of `pixels` in the columns from `from` to `to` (fractions of their x span).
double MeanRow(const std::vector<std::pair<int, int>>& pixels, double from, double to) {
  int lo = 1 << 30, hi = 0;
  for (const auto& [x, y] : pixels) lo = std::min(lo, x), hi = std::max(hi, x);
  double sum = 0;
  int n = 0;
  for (const auto& [x, y] : pixels)
    if (x >= lo + from * (hi - lo) && x <= lo + to * (hi - lo)) sum += y, ++n;
  return n ? sum / n : -1;
}

TEST(LinePlot, DrawsEachSeriesWhereItsValuesAre) {
  const fs::path dir = test::TempPath("plot");
  fs::create_directories(dir);
  Panel p{"Item: condition", "time (s)", "morph weight", {}};
  p.series.push_back({"AU12", {0, 1, 2, 3}, {0, 1, 1, 0}});      // first colour: blue
  p.series.push_back({"AU06", {0, 1, 2, 3}, {0, 0.5, 0.5, 0}});  // second colour: orange
  WriteLinePanels({p}, dir / "f.png", 400, 300);
  cairo_surface_t* s = cairo_image_surface_create_from_png((dir / "f.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), 400);
  EXPECT_EQ(cairo_image_surface_get_height(s), 300);
  const int kBlue[3] = {31, 120, 181}, kOrange[3] = {255, 128, 13};  // the palette's first two
  const auto blue = PixelsOf(s, kBlue), orange = PixelsOf(s, kOrange);
  cairo_surface_destroy(s);
  ASSERT_GT(blue.size(), 100u);
  ASSERT_GT(orange.size(), 100u);
  // Screen rows grow downwards: at weight 1 (the middle third of the time axis) the blue
  // line is far above its start at weight 0, and the orange one (0.5) half-way between.
  const double blue_top = MeanRow(blue, 0.4, 0.6), blue_start = MeanRow(blue, 0, 0.02);
  const double orange_mid = MeanRow(orange, 0.4, 0.6);
  EXPECT_LT(blue_top, blue_start - 100);
  EXPECT_NEAR(orange_mid, (blue_top + blue_start) / 2, 8);
  fs::remove_all(dir);
}

TEST(LinePlot, WritesSvgWithItsTextAsGlyphsAndRefusesOtherExtensions) {
  const fs::path dir = test::TempPath("plot_svg");
  fs::create_directories(dir);
  Panel p{"Title", "time", "weight", {}};
  p.series.push_back({"AU12", {0, 1}, {0, 1}});
  WriteLinePanels({p}, dir / "f.svg", 400, 300);
  std::ifstream in(dir / "f.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // cairo draws text as glyph symbols used once per character: at least the title, the
  // axis labels and the legend's (tick labels come on top).
  size_t uses = 0;
  for (size_t at = svg.find("#glyph"); at != std::string::npos; at = svg.find("#glyph", at + 1))
    ++uses;
  EXPECT_GE(uses, std::string("Titletimeweight" "AU12").size());
  EXPECT_THROW(WriteLinePanels({p}, dir / "f.bmp"), InputError);
  EXPECT_FALSE(fs::exists(dir / "f.bmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace facestudy::report
