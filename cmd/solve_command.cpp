#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/report/line_plot.h"
#include "facestudy/common/input_error.h"
#include "cmd/capture_flags.h"
#include "cmd/commands.h"
#include "cmd/weight_panel.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/capture/capture_solution.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/obj.h"
#include "stimuli/solve/evaluate.h"
#include "stimuli/solve/solve_take.h"
#include "stimuli/solve/weights_file.h"

namespace facestudy::cli {

namespace {
namespace fs = std::filesystem;

struct SolveArgs {
  std::string basis, take, technique = "A", align, aus, model, out, plot, actors;
  bool upper = false, evaluate = false, json = false, quiet = false;
  double smooth = 0, max_gap_s = 0.5, lowpass_hz = solve::kDefaultLowpassHz;
  int lowpass_order = 2;
  CaptureFlags capture;
};

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

fs::path HeadPosePath(const fs::path& weights) {
  fs::path p = weights;
  p.replace_filename(weights.stem().string() + "_head_pose.csv");
  return p;
}

void RunEvaluate(const SolveArgs& a, const solve::AlignmentOptions& align,
                 const solve::DecomposeOptions& dec) {
  solve::EvaluationOptions o;
  o.alignment = align;
  o.decompose = dec;
  o.quiet = a.quiet || a.json;
  const solve::Evaluation ev = solve::EvaluateOnActors(a.actors, o);
  PrintWarnings(a.actors, ev.warnings);
  if (a.json) {
    nlohmann::json j;
    j["basis"] = ev.basis;
    j["marker_noise_mm"] = ev.noise_mm;
    j["median_correlation_a"] = ev.median_correlation_a;
    j["median_rmse_a"] = ev.median_rmse_a;
    j["median_residual_mm_a"] = ev.median_residual_a;
    j["median_jitter_ratio_a"] = ev.median_jitter_ratio_a;
    auto num = [](double v) {
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    };
    for (const auto& e : ev.expressions)
      j["expressions"].push_back({{"name", e.name},
                                  {"technique", e.technique},
                                  {"aus_scored", e.aus_scored},
                                  {"au_correlation_median", num(e.au_correlation_median)},
                                  {"au_rmse_median", num(e.au_rmse_median)},
                                  {"residual_mm_rms", num(e.residual_mm_rms)},
                                  {"jitter", num(e.jitter)},
                                  {"truth_jitter", num(e.truth_jitter)},
                                  {"jitter_ratio", num(e.jitter_ratio)}});
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("common basis (%zu AUs):", ev.basis.size());
    for (const auto& b : ev.basis) std::printf(" %s", b.c_str());
    std::printf("\n%s", ev.Table().c_str());
  }
}

// A blendshape capture as the take: its AU weights are technique A, B is built from them
// (capture_solution.h); the basis is --aus, the AUs --model has, or the capture's own.
void RunSolveCapture(const SolveArgs& a, const solve::AlignmentOptions& align) {
  if (a.out.empty()) throw InputError("solve", 0, "needs --take CAPTURE --out weights.csv");
  capture::CaptureOptions o = CaptureOptionsOf(a.capture);
  o.gaps = align.gaps;
  o.lowpass = align.lowpass;
  capture::CaptureTake take = capture::ReadCaptureTake(a.take, o);
  std::vector<std::string> aus = SplitList(a.aus);
  if (aus.empty() && !a.model.empty()) aus = actors::FaceModelLabels(a.model);
  if (aus.empty()) aus = capture::CaptureBasisLabels(take);
  const capture::CaptureSolution s = capture::SolveCapture(take, aus);
  PrintWarnings(a.take, take.warnings);
  for (const auto& e : take.gap_report.left)
    std::fprintf(stderr, "facestudy: warning: %s: frames %d-%d left missing (%s): held\n",
                 a.take.c_str(), e.gap.first, e.gap.first + e.gap.length - 1, e.reason.c_str());
  if (!s.absent.empty()) {
    std::string absent;
    for (const auto& l : s.absent) absent += " " + l;
    PrintWarnings(a.take, {"no channel for" + absent + ": weight 0"});
  }
  capture::HoldMissing(take);
  const capture::CaptureSolution held = capture::SolveCapture(take, aus);
  const solve::Decomposition& result = a.technique == "B" ? held.b : held.a;
  solve::WriteWeightsCsv(result, take.rate_hz, a.out);
  solve::WriteHeadPoseCsv(held.head_pose, take.rate_hz, HeadPosePath(a.out));
  std::printf("take: %s, %s capture, %d frames at %g Hz, %d gap frames (%s)\n", a.take.c_str(),
              capture::CaptureFormatName(take.format), take.frames(), take.rate_hz,
              take.gap_frames(), take.mapping.c_str());
  std::printf(
      "technique %s: %zu weights%s\n", a.technique.c_str(), result.labels.size(),
      a.technique == "B" ? (", peak at frame " + std::to_string(held.peak_frame)).c_str() : "");
  std::printf("wrote %s and %s\n", a.out.c_str(), HeadPosePath(a.out).string().c_str());
}

void RunSolve(const SolveArgs& a, const solve::AlignmentOptions& align,
              const solve::DecomposeOptions& dec) {
  if (a.technique != "A" && a.technique != "B")
    throw InputError("--technique", 0, "must be A or B");
  if (!a.take.empty() && IsCapturePath(a.take, a.capture)) return RunSolveCapture(a, align);
  if (a.basis.empty() || a.take.empty() || a.out.empty())
    throw InputError(
        "solve", 0, "needs --basis DIR --take FILE --out weights.csv (or --actors DIR --evaluate)");
  if (a.technique != "A" && a.technique != "B")
    throw InputError("--technique", 0, "must be A or B");
  mocap::MarkerFormatOf(a.take);
  solve::BasisOptions bo;
  bo.alignment = align;
  bo.aus = SplitList(a.aus);
  if (bo.aus.empty() && !a.model.empty()) {
    std::vector<std::string> mocap;
    for (const auto& [label, path] : solve::ListAuRecordings(a.basis)) mocap.push_back(label);
    bo.aus = solve::CommonBasis(actors::FaceModelLabels(a.model), mocap);
    if (bo.aus.empty())
      throw InputError(a.model, 0, "shares no AU label with the basis " + a.basis);
  }
  const solve::MarkerBasis basis = solve::BuildMarkerBasis(a.basis, bo);
  const solve::AlignedTake take =
      solve::AlignTake(mocap::ReadMarkerFile(a.take), a.take, basis.reference, align);
  solve::CheckSameMarkers(basis, take);
  // Warnings only once the inputs are known to be usable: bad input gets one line.
  PrintWarnings(a.basis, basis.warnings);
  for (const auto& e : take.gaps.left)
    std::fprintf(stderr, "facestudy: warning: %s: marker %s frames %d-%d left missing (%s)\n",
                 a.take.c_str(), e.label.c_str(), e.gap.first, e.gap.first + e.gap.length - 1,
                 e.reason.c_str());
  const solve::TakeSolution solved = solve::SolveTake(basis, take, dec);
  const solve::Decomposition& da = solved.a;
  const solve::Decomposition& result = a.technique == "B" ? solved.b : solved.a;
  if (!a.plot.empty()) {
    // The paper's Figure 5: the weights of technique A above those of technique B.
    const solve::Decomposition& db = solved.b;
    const std::string name = fs::path(a.take).stem().string();
    report::WriteLinePanels(
        {WeightPanel(da, take.rate_hz,
                     name + ": technique A (" + std::to_string(basis.size()) + " AUs)"),
         WeightPanel(db, take.rate_hz, name + ": technique B (peak shape + blink)")},
        a.plot);
  }
  solve::WriteWeightsCsv(result, take.rate_hz, a.out);
  solve::WriteHeadPoseCsv(take.head_to_lab, take.rate_hz, HeadPosePath(a.out));
  std::printf("basis: %d AUs from %s (reference head frame: %s)\n", basis.size(), a.basis.c_str(),
              basis.reference.source.c_str());
  std::printf("take: %s, %s\n", a.take.c_str(), take.gaps.BriefReport().c_str());
  std::printf("technique %s: %s\n", a.technique.c_str(), result.BriefReport().c_str());
  std::printf("wrote %s and %s%s%s\n", a.out.c_str(), HeadPosePath(a.out).string().c_str(),
              a.plot.empty() ? "" : " and ", a.plot.c_str());
}
}  // namespace

void AddSolveCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "solve",
      "Decompose a motion-capture take into AU weights (technique A: the AU basis; "
      "B: peak shape + blink), or evaluate on the built-in actors");
  auto a = std::make_shared<SolveArgs>();
  cmd->add_option("--basis", a->basis,
                  "Folder of single-AU recordings named by label (AU01.c3d, AU12.trc, ...)");
  cmd->add_option("--take", a->take,
                  "The take to decompose (.c3d, .trc, .csv), or a blendshape capture (OpenFace, "
                  "Live Link Face, blendshape CSV: its AU weights are technique A's)");
  AddCaptureFlags(cmd, a->capture, CaptureFlagSet::kReading);
  cmd->add_option("--technique", a->technique, "A (the AU basis) or B (peak shape + blink)")
      ->capture_default_str();
  cmd->add_option("--align-markers", a->align,
                  "Comma-separated markers for the rigid alignment (default: the HEAD* markers)");
  cmd->add_option("--aus", a->aus,
                  "Comma-separated AU labels of the basis (default: every recording, or the common "
                  "basis with --model)");
  cmd->add_option("--model", a->model, "Scan OBJ folder: the basis becomes the AUs both have");
  cmd->add_flag("--upper-bound", a->upper, "Also bound the weights by 1");
  cmd->add_option("--smooth", a->smooth,
                  "Temporal term lambda ||w_t - w_t-1||^2 (mm^2); 0 = the paper's method")
      ->capture_default_str();
  cmd->add_option("--max-gap", a->max_gap_s, "Longest gap (s) filled by spline interpolation")
      ->capture_default_str();
  cmd->add_option("--lowpass-hz", a->lowpass_hz,
                  "Cutoff of the zero-lag Butterworth low-pass on the marker trajectories (Hz); "
                  "0 = none")
      ->capture_default_str();
  cmd->add_option("--lowpass-order", a->lowpass_order,
                  "Poles per pass of that filter (2, 4, 6, 8); run forward and backward")
      ->capture_default_str();
  cmd->add_option("--out", a->out,
                  "Weights CSV to write (the head pose goes beside it, *_head_pose.csv)");
  cmd->add_option("--plot", a->plot,
                  "Also draw the weight time courses of techniques A and B (.png or .svg), like "
                  "the paper's Figure 5");
  cmd->add_option("--actors", a->actors, "With --evaluate: a data set written by facestudy actors");
  cmd->add_flag("--evaluate", a->evaluate,
                "Compare techniques A and B with the ground truth of --actors");
  cmd->add_flag("--json", a->json, "With --evaluate: machine-readable output");
  cmd->add_flag("--quiet", a->quiet, "No progress output");
  cmd->callback([a] {
    solve::AlignmentOptions align;
    align.align_markers = SplitList(a->align);
    align.gaps.max_gap_s = a->max_gap_s;
    if (std::string error; !align.gaps.IsValid(&error)) throw InputError("--max-gap", 0, error);
    if (a->lowpass_hz < 0) throw InputError("--lowpass-hz", 0, "must be 0 (off) or positive");
    align.lowpass = {a->lowpass_hz, a->lowpass_order};
    solve::DecomposeOptions dec;
    dec.upper_bound = a->upper;
    dec.smooth_lambda = a->smooth;
    std::string error;
    if (!dec.IsValid(&error)) throw InputError("--smooth", 0, error);
    if (a->evaluate) {
      if (a->actors.empty()) throw InputError("--evaluate", 0, "needs --actors DIR");
      RunEvaluate(*a, align, dec);
    } else {
      RunSolve(*a, align, dec);
    }
  });
}

}  // namespace facestudy::cli
