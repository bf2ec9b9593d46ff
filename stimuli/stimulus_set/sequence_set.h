#pragma once
// A stimulus set of vertex sequences: what speech-driven talking-head methods write
// (capture/vertex_sequence.h), one folder per method, rendered as the takes' movies are
// (the same camera framing the template at 50 % coverage, light, shading, motion blur of
// 4 sub-frames per 30 fps frame, 480 x 640 H.264) with each utterance's sound, and
// measured against a ground truth with the papers' metrics (metrics/talking_head_metrics.h).
//
// The folder (`facestudy stimuli sequences DIR`):
//   DIR/<method>/<utterance>.npy    one folder per method, the set's conditions (in the
//                                   order of their names, or as options.conditions says)
//   DIR/<method>/<utterance>.wav    the utterance's sound for that method, or
//   DIR/<utterance>.wav             for all methods (take_sound.h: a movie of that name
//                                   serves too; resampled to 48 kHz, said)
// Every method must have the same utterances (the items of the set). Writes into `out`:
//   manifest.json                   conditions (the methods), an expression per utterance
//                                   with its movies, sound, frames and duration, and with a
//                                   ground truth the condition covariates
//                                   lip_vertex_error_mm, lip_vertex_error_mm2 (the papers'
//                                   tables), upper_face_dynamics_deviation_mm2 and _mm
//   <utterance>_<method>.mp4        one movie per method and utterance
//   pictures/<utterance>_<method>_filmstrip.png   eight frames of each
//
// Sequence frame i is the face at i / fps s; sub-frame k of movie frame n at
// (4n + k) / 120 s takes the linear interpolation of the two frames about it (the last
// frame held), so a 30 fps sequence and a 120 Hz take are blurred alike. The movie has
// round(T / fps x 30) frames.

#include <filesystem>
#include <string>
#include <vector>

#include "facestudy/common/units.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::stimulus_set {

struct SequenceSetOptions {
  std::filesystem::path sequences;      // DIR above
  std::filesystem::path template_mesh;  // OBJ or PLY, the methods' topology
  double fps = 0;                       // frames per second of every .npy, > 0
  LengthUnit unit = LengthUnit::kM;     // of the template and the sequences
  // Empty: every method folder, by name; else these, in this order (each a folder).
  std::vector<std::string> conditions;
  // The method folder of the ground truth (a condition too), and the lab's lip and
  // upper-face vertex lists (metrics::ReadVertexIndexList): with truth and lips the
  // manifest gets each condition's metrics; upper-face ones need the upper list.
  std::string truth;
  std::filesystem::path lip_vertices, upper_vertices;
  int subdivision = -1;  // as StimulusSetOptions
  bool per_pixel_lighting = false;
  int render_threads = 0;  // 0: one per core, at most 4
  bool quiet = false;
};

// Builds the set into `out` (replacing an earlier one; nothing half-written is left).
// Throws InputError for: a folder without method folders or a method folder without
// .npy; an utterance that a method lacks ("codetalker has no sentence02.npy, which
// faceformer has"); a condition or truth that is not a method folder; lips without a
// truth; what ReadTemplateMesh, ReadVertexSequence, ReadVertexIndexList and
// ReadTakeSound refuse; sequences of one utterance whose lengths differ by more than a
// frame (said as a warning when they differ by one); no EGL display.
StimulusSetSummary BuildSequenceSet(const SequenceSetOptions& options,
                                    const std::filesystem::path& out);

}  // namespace facestudy::stimulus_set
