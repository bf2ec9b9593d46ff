#pragma once
// `facestudy solve --take FILE --out weights.csv`: a take file, marker data or a
// blendshape capture, solved with both of the paper's techniques and written as the
// weights CSV of one technique with the head pose CSV beside it
// (facestudy/formats/weights_table.h). Marker takes are solved by SolveTakeFile
// (take_file.h) on a basis built from a folder of single-AU recordings; captures by
// capture::SolveCaptureFile (capture/capture_file.h), their AU weights being technique A.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "stimuli/capture/capture_take.h"
#include "stimuli/solve/decompose.h"
#include "stimuli/solve/take_alignment.h"

namespace facestudy::solve {

struct WeightsFromTakeOptions {
  std::filesystem::path take;   // .c3d, .trc, marker .csv, or a blendshape capture
  std::filesystem::path basis;  // marker takes: folder of single-AU recordings
  std::filesystem::path out;    // the weights CSV; the head pose goes beside it
  // The basis labels; empty: every recording (a capture: the AUs it has), or with `model`
  // the labels the scan model and the recordings share (a capture: the model's).
  std::vector<std::string> aus;
  std::filesystem::path model;  // optional scan OBJ folder or glTF
  bool technique_b = false;     // write technique B's weights (peak + blink), else A's
  AlignmentOptions alignment;   // marker takes; its gaps and low-pass also a capture's
  DecomposeOptions decompose;
  capture::CaptureOptions capture;  // a capture's reading options (gaps, low-pass: alignment's)
  // Called for a marker take, before any file is written, with A's and B's weights and
  // the take's rate (Hz): the caller draws the paper's Figure 5 at `plot_path`.
  std::function<void(const Decomposition& a, const Decomposition& b, double rate_hz)> plot;
  std::filesystem::path plot_path;  // reported as written when `plot` is set
};

struct WeightsFromTakeSummary {
  // Each "<file>: <warning>": the basis's, then the take's (gaps left, absent channels).
  std::vector<std::string> warnings;
  std::vector<std::string> lines;    // basis (marker takes), take and technique, one each
  std::vector<std::string> written;  // the files written, in order
  // "basis: ...\ntake: ...\ntechnique A: ...\nwrote weights.csv and weights_head_pose.csv"
  std::string BriefReport() const;
};

// Solves options.take (a capture when capture::ReadsAsCapture says so) and writes options.out and
// the head pose CSV beside it. Throws InputError for missing inputs ("solve" needs ...), a model
// that shares no AU with the basis, and as the readers and solvers do.
WeightsFromTakeSummary SolveWeightsFromTake(const WeightsFromTakeOptions& options);

}  // namespace facestudy::solve
