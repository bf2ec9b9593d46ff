// The weights figure of `solve --plot` and `stimuli`: a panel holds each basis element's
// weights at the frame times, and each figure is the line plot of its two panels with
// their titles, byte for byte; a set without a Figure 5 item gets no picture.
#include "runner/figures/weight_figure.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/temp_dir.h"

namespace facestudy::figures {
namespace {
namespace fs = std::filesystem;

// Technique A of two AUs and technique B of peak and blink, over 3 frames.
solve::Decomposition A() {
  solve::Decomposition d;
  d.labels = {"AU06", "AU12"};
  d.weights.resize(2, 3);
  d.weights << 0.0, 0.5, 1.0, 0.25, 0.75, 0.125;
  return d;
}
solve::Decomposition B() {
  solve::Decomposition d;
  d.labels = {"peak", "AU45"};
  d.weights.resize(2, 3);
  d.weights << 0.1, 0.9, 0.4, 0.0, 1.0, 0.0;
  return d;
}

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(WeightPanel, EachSeriesIsOneElementsWeightsAtTheFrameTimes) {
  const report::Panel p = WeightPanel(A(), 120.0, "Happy: technique A");
  EXPECT_EQ(p.title, "Happy: technique A");
  EXPECT_EQ(p.x_label, "time (s)");
  EXPECT_EQ(p.y_label, "morph weight");
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[1].label, "AU12");
  ASSERT_EQ(p.series[1].x.size(), 3u);
  EXPECT_DOUBLE_EQ(p.series[1].x[0], 0.0);
  EXPECT_DOUBLE_EQ(p.series[1].x[2], 2.0 / 120.0);
  EXPECT_EQ(p.series[1].y, (std::vector<double>{0.25, 0.75, 0.125}));
  EXPECT_EQ(p.series[0].y, (std::vector<double>{0.0, 0.5, 1.0}));
}

class WeightFigureTest : public test::TempDir {};

TEST_F(WeightFigureTest, ASetsFigureIsItsItemsTwoPanelsInItsPicture) {
  stimulus_set::StimulusSetSummary s;
  s.plot_item = "Happy";
  s.plot_a = A(), s.plot_b = B(), s.plot_rate_hz = 120;
  s.plot_picture = fs::path("pictures") / "figure5_happy.png";
  fs::create_directories(dir_ / "set" / "pictures");
  const fs::path written = WriteStimulusSetFigure5(s, dir_ / "set");
  EXPECT_EQ(written, dir_ / "set" / "pictures" / "figure5_happy.png");
  report::WriteLinePanels({WeightPanel(A(), 120, "Happy: technique A"),
                           WeightPanel(B(), 120, "Happy: technique B (peak shape + blink)")},
                          dir_ / "expected.png");
  const std::string bytes = Bytes(written);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(bytes, Bytes(dir_ / "expected.png"));
  // The take's figure names the AUs in its first title: another picture.
  WriteTakeFigure5(A(), B(), 120, "Happy", dir_ / "take.png");
  EXPECT_NE(Bytes(dir_ / "take.png"), bytes);
}

TEST_F(WeightFigureTest, ASetWithoutAFigure5ItemGetsNoPicture) {
  stimulus_set::StimulusSetSummary s;  // no item had both weights
  EXPECT_EQ(WriteStimulusSetFigure5(s, dir_ / "set"), fs::path());
  EXPECT_FALSE(fs::exists(dir_ / "set"));
}

TEST_F(WeightFigureTest, ATakesFigureIsNamedAfterItsFileAndDrawnOnlyWithAPath) {
  EXPECT_FALSE(static_cast<bool>(TakeFigure5Plot("takes/happy.c3d", {})));
  const auto plot = TakeFigure5Plot("takes/happy.c3d", dir_ / "f.png");
  ASSERT_TRUE(static_cast<bool>(plot));
  plot(A(), B(), 60);
  report::WriteLinePanels({WeightPanel(A(), 60, "happy: technique A (2 AUs)"),
                           WeightPanel(B(), 60, "happy: technique B (peak shape + blink)")},
                          dir_ / "expected_take.png");
  const std::string png = Bytes(dir_ / "f.png");
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png, Bytes(dir_ / "expected_take.png"));
}

}  // namespace
}  // namespace facestudy::figures
