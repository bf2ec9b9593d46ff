#pragma once
// The paper's Figure 5: decomposition weights over time, technique A's panel above
// technique B's, drawn with analysis' line plot (analysis/report/line_plot.h). One home
// for the figure of `solve --plot` (one take) and of `stimuli` (the set's Figure 5 item).
// Here in runner/, above both stages: stimuli/ keeps the weights and names the picture,
// analysis/ draws lines, and neither may include the other.

#include <filesystem>
#include <string>

#include "analysis/report/line_plot.h"
#include "stimuli/solve/decompose.h"
#include "stimuli/solve/weights_from_take.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::figures {

// A panel of `d`'s weights (K x F, d.labels the K series) over time: series k has x the
// frame times f / rate_hz (s, from 0) and y its weights d.weights(k, f) (morph weight,
// unitless); axes "time (s)" and "morph weight".
report::Panel WeightPanel(const solve::Decomposition& d, double rate_hz, const std::string& title);

// The figure of one take, for `solve --plot`: `a` (technique A, K x F) above `b`
// (technique B, 1 or 2 x F), both at `rate_hz` (Hz), titled "<name>: technique A (<K>
// AUs)" and "<name>: technique B (peak shape + blink)", written to `path` (.png or .svg,
// 1000 x 700; report::WriteLinePanels, which throws InputError for another extension).
void WriteTakeFigure5(const solve::Decomposition& a, const solve::Decomposition& b, double rate_hz,
                      const std::string& name, const std::filesystem::path& path);

// What solve::WeightsFromTakeOptions::plot calls: WriteTakeFigure5 with the stem of
// `take` as the name, to `path`; an empty function (no figure) when `path` is empty.
decltype(solve::WeightsFromTakeOptions::plot) TakeFigure5Plot(const std::filesystem::path& take,
                                                              const std::filesystem::path& path);

// The figure of a stimulus set, for `stimuli`: s.plot_a above s.plot_b (at s.plot_rate_hz),
// titled "<plot_item>: technique A" and "<plot_item>: technique B (peak shape + blink)",
// written to set_dir / s.plot_picture (a PNG under pictures/, 1000 x 700). Returns that
// path; writes nothing and returns an empty path when s.plot_picture is empty (no item of
// the set has both weights).
std::filesystem::path WriteStimulusSetFigure5(const stimulus_set::StimulusSetSummary& s,
                                              const std::filesystem::path& set_dir);

}  // namespace facestudy::figures
