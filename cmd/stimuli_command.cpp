#include <cstdio>
#include <filesystem>

#include "cmd/commands.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/text_fields.h"
#include "facestudy/common/units.h"
#include "runner/figures/weight_figure.h"
#include "stimuli/model/gltf_import.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::cli {

namespace {
namespace fs = std::filesystem;

struct StimuliArgs {
  std::string actors, basis, takes, model, out = "results/stimuli", aus, ground_truth;
  std::string eyes = "auto", units = "mm", techniques = "A,B", shard, framing = "fixed";
  int subdivision = -1, render_threads = 0;
  bool quiet = false, per_pixel = false, every = false;
};

// The library's options from the command line's (units_given: --model-units was given).
stimulus_set::StimulusSetOptions OptionsOf(const StimuliArgs& a, bool units_given) {
  stimulus_set::StimulusSetOptions o;
  if (!a.actors.empty()) {
    o = stimulus_set::ActorsStimulusOptions(a.actors);
  } else {
    if (a.takes.empty() || a.model.empty())
      throw InputError("stimuli", 0,
                       "needs --actors DIR, or --takes DIR --model DIR (with --basis DIR for "
                       "marker takes)");
    o.basis = a.basis, o.takes = a.takes, o.model = a.model;
    o.ground_truth = a.ground_truth;
    if (model::IsGltfPath(o.model) && units_given && a.units != "m")
      throw InputError("--model-units", 0,
                       "is for OBJ folders; a glTF file is in metres by its specification");
  }
  o.aus = SplitList(a.aus, "--aus", "AU labels");
  o.techniques = stimulus_set::ParseTechniques(a.techniques);
  o.quiet = a.quiet;
  o.eyes = stimulus_set::ParseEyeGeometry(a.eyes);
  o.framing = stimulus_set::ParseFraming(a.framing);
  o.subdivision = a.subdivision;
  o.model_units = ParseLengthUnit(a.units).value_or(LengthUnit::kMm);  // CLI::IsMember
  o.render_threads = a.render_threads;
  o.per_pixel_lighting = a.per_pixel, o.every_subframe = a.every;
  if (!a.shard.empty()) o.shard = stimulus_set::ParseShard(a.shard);
  return o;
}
// `facestudy stimuli merge SHARD_DIR... --out DIR` (shards.h).
CLI::App* AddMergeCommand(CLI::App& stimuli) {
  auto* merge = stimuli.add_subcommand(
      "merge", "Assemble the shard folders of `stimuli --shard K/N` into the stimulus set");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  merge->add_option("shards", *dirs, "The shard folders, all N of them, in any order")->required();
  merge->add_option("--out", *out, "The stimulus set to write (replaced if it exists)")->required();
  merge->callback([dirs, out] {
    const stimulus_set::MergeSummary s =
        stimulus_set::MergeShards({dirs->begin(), dirs->end()}, *out);
    std::printf("merged %d shards: %d expressions, %d files\nwrote %s\n", s.shards, s.expressions,
                s.files, (fs::path(*out) / "manifest.json").c_str());
  });
  return merge;
}

}  // namespace

void AddStimuliCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "stimuli",
      "Render and encode each take's movie per technique (A and B, the paper's) with their "
      "metrics and manifest.json");
  auto a = std::make_shared<StimuliArgs>();
  CLI::Option* actors =
      cmd->add_option("--actors", a->actors, "A data set written by facestudy actors");
  // The data set names its own basis, takes and model: one source or the other, never a
  // mix that would silently render the data set's.
  for (CLI::Option* own :
       {cmd->add_option("--basis", a->basis, "Instead of --actors: folder of single-AU recordings"),
        cmd->add_option("--takes", a->takes,
                        "Instead of --actors: folder of complex-expression takes (C3D, TRC, "
                        "marker CSV, or blendshape captures: OpenFace, Live Link Face, "
                        "blendshape CSV)"),
        cmd->add_option("--model", a->model,
                        "Instead of --actors: the scan face, an OBJ folder or a glTF 2.0 file "
                        "(.glb, .gltf) with morph targets named by AU label or ARKit name")})
    actors->excludes(own);
  cmd->add_option("--ground-truth", a->ground_truth,
                  "With --takes: a ground_truth.json of `facestudy actors` for the takes' "
                  "expression names and gaze (--actors reads its own)");
  cmd->add_option("--aus", a->aus,
                  "Comma-separated AU labels of the basis (default: the common basis)");
  cmd->add_option("--techniques", a->techniques,
                  "Comma-separated techniques to render, the set's conditions in this order: A, "
                  "B (the paper's), A-raw (A without the marker low-pass: the trembling face); "
                  "A is required")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Folder to write (replaced if it exists)")
      ->capture_default_str();
  CLI::Option* units = cmd->add_option("--model-units", a->units,
                                       "Length unit of the --model OBJ folder (glTF is in metres)")
                           ->check(LengthUnitFlag())
                           ->capture_default_str();
  cmd->add_option("--eyes", a->eyes,
                  "Eye geometry: none (the paper: no eyeballs), static (eyeballs and lashes "
                  "looking at the camera), tracked (the eyeballs follow each take's gaze: a "
                  "capture's, or a built-in take's from the ground truth), or auto: tracked "
                  "when a capture take has gaze and the face has eyeballs, else none (with "
                  "--shard, give --eyes: each shard resolves auto from its own takes)")
      ->check(CLI::IsMember({"none", "static", "tracked", "auto"}))
      ->capture_default_str();
  cmd->add_option("--framing", a->framing,
                  "fixed: one camera for every take (the paper's); per-take: each take's camera "
                  "moved back until its head motion keeps the face inside the frame")
      ->check(CLI::IsMember({"fixed", "per-take"}))
      ->capture_default_str();
  cmd->add_option("--subdivision", a->subdivision,
                  "Loop subdivision steps, 0 or 1 (default: 1 for meshes under 10,000 vertices)")
      ->check(WholeNumber(0, 1));
  cmd->add_option("--render-threads", a->render_threads,
                  "Movies rendered at once, each in a worker process with its own EGL context "
                  "(default: one per core, at most 4)")
      ->check(WholeNumber(0, 16));
  cmd->add_flag("--quiet", a->quiet, "No progress output");
  cmd->add_flag("--every-subframe", a->every,
                "Draw all 4 sub-frames of every frame (default: as many as its motion needs)");
  cmd->add_flag("--per-pixel-lighting", a->per_pixel,
                "Blinn shading per pixel instead of per vertex (61 dB apart; 1.2x slower)");
  cmd->add_option("--shard", a->shard,
                  "K/N: render only share K of N of the takes (take k when k mod N = K - 1), "
                  "as a shard folder for `stimuli merge` (a Slurm job array: "
                  "--shard $((SLURM_ARRAY_TASK_ID))/N)");
  CLI::App* merge = AddMergeCommand(*cmd);
  CLI::App* sequences = AddSequencesCommand(*cmd);
  cmd->callback([a, units, merge, sequences] {
    if (merge->parsed() || sequences->parsed()) return;  // a subcommand ran
    const stimulus_set::StimulusSetOptions o = OptionsOf(*a, units->count() > 0);
    const stimulus_set::StimulusSetSummary s = stimulus_set::BuildStimulusSet(o, a->out);
    for (const std::string& w : s.warnings)
      std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
    figures::WriteStimulusSetFigure5(s, a->out);  // Figure 5's item, when the set has one
    std::printf("%s\n", s.WrittenReport().c_str());
  });
}

}  // namespace facestudy::cli
