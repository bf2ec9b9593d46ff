// `facestudy stimuli sequences DIR`: talking-head methods' vertex sequences as a stimulus
// set (stimuli/stimulus_set/sequence_set.h).
#include <cstdio>

#include "cmd/commands.h"
#include "facestudy/common/text_fields.h"
#include "facestudy/common/units.h"
#include "stimuli/stimulus_set/sequence_set.h"

namespace facestudy::cli {

namespace {

struct SequencesArgs {
  std::string dir, template_mesh, units = "m", conditions, truth, lips, upper;
  std::string out = "results/stimuli";
  double fps = 0;
  int subdivision = -1, render_threads = 0;
  bool quiet = false, per_pixel = false;
};

stimulus_set::SequenceSetOptions OptionsOf(const SequencesArgs& a) {
  stimulus_set::SequenceSetOptions o;
  o.sequences = a.dir, o.template_mesh = a.template_mesh, o.fps = a.fps;
  o.unit = ParseLengthUnit(a.units).value_or(LengthUnit::kM);  // LengthUnitFlag checked it
  o.conditions = SplitList(a.conditions, "--conditions", "method folders");
  o.truth = a.truth, o.lip_vertices = a.lips, o.upper_vertices = a.upper;
  o.subdivision = a.subdivision, o.render_threads = a.render_threads;
  o.per_pixel_lighting = a.per_pixel, o.quiet = a.quiet;
  return o;
}

}  // namespace

CLI::App* AddSequencesCommand(CLI::App& stimuli) {
  auto* cmd = stimuli.add_subcommand(
      "sequences",
      "Render talking-head methods' vertex sequences (.npy, one folder per method) with each "
      "utterance's sound, and measure them against a ground truth");
  auto a = std::make_shared<SequencesArgs>();
  cmd->add_option("dir", a->dir,
                  "Folder of method folders: DIR/<method>/<utterance>.npy, the sound as "
                  "DIR/<utterance>.wav or DIR/<method>/<utterance>.wav")
      ->required();
  cmd->add_option("--template", a->template_mesh,
                  "The methods' template mesh, OBJ or PLY (FLAME's for VOCASET, BIWI's)")
      ->required();
  cmd->add_option("--fps", a->fps, "Frames per second of the sequences (VOCASET 30, BIWI 25)")
      ->required()
      ->check(FiniteNumber());
  cmd->add_option("--units", a->units, "Length unit of the template and the sequences")
      ->check(LengthUnitFlag())
      ->capture_default_str();
  cmd->add_option("--conditions", a->conditions,
                  "Comma-separated method folders, the set's conditions in this order "
                  "(default: every method folder, by name)");
  cmd->add_option("--truth", a->truth,
                  "The method folder of the ground truth: each method's lip vertex error and "
                  "upper-face dynamics deviation against it go into the manifest");
  cmd->add_option("--lip-vertices", a->lips, "With --truth: the lip vertices, 0-based indices");
  cmd->add_option("--upper-vertices", a->upper,
                  "With --truth: the upper-face vertices, 0-based indices");
  cmd->add_option("--out", a->out, "Folder to write (replaced if it exists)")
      ->capture_default_str();
  cmd->add_option("--subdivision", a->subdivision,
                  "Loop subdivision steps, 0 or 1 (default: 1 for meshes under 10,000 vertices)")
      ->check(WholeNumber(0, 1));
  cmd->add_option("--render-threads", a->render_threads,
                  "Movies rendered at once (default: one per core, at most 4)")
      ->check(WholeNumber(0, 16));
  cmd->add_flag("--per-pixel-lighting", a->per_pixel, "Blinn shading per pixel");
  cmd->add_flag("--quiet", a->quiet, "No progress output");
  cmd->callback([a] {
    const stimulus_set::StimulusSetSummary s =
        stimulus_set::BuildSequenceSet(OptionsOf(*a), a->out);
    for (const std::string& w : s.warnings)
      std::fprintf(stderr, "facestudy: warning: %s\n", w.c_str());
    std::printf("%s\n", s.WrittenReport().c_str());
  });
  return cmd;
}

}  // namespace facestudy::cli
