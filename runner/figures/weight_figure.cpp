#include "runner/figures/weight_figure.h"

namespace facestudy::figures {

namespace fs = std::filesystem;

namespace {
constexpr const char* kTechniqueB = ": technique B (peak shape + blink)";
}  // namespace

report::Panel WeightPanel(const solve::Decomposition& d, double rate_hz, const std::string& title) {
  report::Panel p{title, "time (s)", "morph weight", {}};
  for (Eigen::Index k = 0; k < d.weights.rows(); ++k) {
    report::Series s{d.labels[static_cast<size_t>(k)], {}, {}};
    for (Eigen::Index f = 0; f < d.weights.cols(); ++f)
      s.x.push_back(f / rate_hz), s.y.push_back(d.weights(k, f));
    p.series.push_back(std::move(s));
  }
  return p;
}

void WriteTakeFigure5(const solve::Decomposition& a, const solve::Decomposition& b, double rate_hz,
                      const std::string& name, const fs::path& path) {
  report::WriteLinePanels(
      {WeightPanel(a, rate_hz,
                   name + ": technique A (" + std::to_string(a.labels.size()) + " AUs)"),
       WeightPanel(b, rate_hz, name + kTechniqueB)},
      path);
}

decltype(solve::WeightsFromTakeOptions::plot) TakeFigure5Plot(const fs::path& take,
                                                              const fs::path& path) {
  if (path.empty()) return {};
  return [name = take.stem().string(), path](const solve::Decomposition& a,
                                             const solve::Decomposition& b, double rate_hz) {
    WriteTakeFigure5(a, b, rate_hz, name, path);
  };
}

fs::path WriteStimulusSetFigure5(const stimulus_set::StimulusSetSummary& s,
                                 const fs::path& set_dir) {
  if (s.plot_picture.empty()) return {};
  const fs::path path = set_dir / s.plot_picture;
  report::WriteLinePanels({WeightPanel(s.plot_a, s.plot_rate_hz, s.plot_item + ": technique A"),
                           WeightPanel(s.plot_b, s.plot_rate_hz, s.plot_item + kTechniqueB)},
                          path);
  return path;
}

}  // namespace facestudy::figures
