#include <cstdio>

#include "cmd/capture_flags.h"
#include "cmd/commands.h"
#include "cmd/solve_evaluate.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/text_fields.h"
#include "runner/figures/weight_figure.h"
#include "stimuli/solve/weights_from_take.h"

namespace facestudy::cli {

namespace {

struct SolveArgs {
  std::string basis, take, technique = "A", align, aus, model, out, plot, actors;
  bool upper = false, evaluate = false, json = false, quiet = false;
  double smooth = 0, max_gap_s = 0.5, lowpass_hz = solve::kDefaultLowpassHz;
  int lowpass_order = 2;
  CaptureFlags capture;
};

// `solve --take FILE --out weights.csv`: one library call (solve/weights_from_take.h).
void RunSolve(const SolveArgs& a, const solve::AlignmentOptions& align,
              const solve::DecomposeOptions& dec) {
  if (a.technique != "A" && a.technique != "B")
    throw InputError("--technique", 0, "must be A or B");
  solve::WeightsFromTakeOptions o;
  o.take = a.take, o.basis = a.basis, o.out = a.out, o.model = a.model;
  o.aus = SplitList(a.aus, "--aus", "AU labels");
  o.technique_b = a.technique == "B";
  o.alignment = align;
  o.decompose = dec;
  o.capture = CaptureOptionsOf(a.capture);
  o.plot_path = a.plot;
  o.plot = figures::TakeFigure5Plot(a.take, a.plot);  // the paper's Figure 5; none without --plot
  const solve::WeightsFromTakeSummary s = solve::SolveWeightsFromTake(o);
  for (const std::string& w : s.warnings)
    std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
  std::printf("%s\n", s.BriefReport().c_str());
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
    align.align_markers = SplitList(a->align, "--align-markers", "markers");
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
      solve::EvaluationOptions o;
      o.alignment = align, o.decompose = dec, o.quiet = a->quiet || a->json;
      RunSolveEvaluate(a->actors, o, a->json);
    } else {
      RunSolve(*a, align, dec);
    }
  });
}

}  // namespace facestudy::cli
