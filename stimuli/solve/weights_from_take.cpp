#include "stimuli/solve/weights_from_take.h"

#include <cstdio>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/weights_table.h"
#include "stimuli/actors/face_model_input.h"
#include "stimuli/capture/capture_file.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/solve/marker_basis.h"
#include "stimuli/solve/take_file.h"
#include "stimuli/solve/weights_file.h"

namespace facestudy::solve {

namespace {

namespace fs = std::filesystem;

void AddWarnings(WeightsFromTakeSummary& s, const fs::path& file,
                 const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) s.warnings.push_back(file.string() + ": " + w);
}

// A blendshape capture: its AU weights are technique A, B is built from them.
WeightsFromTakeSummary FromCapture(const WeightsFromTakeOptions& o) {
  if (o.out.empty()) throw InputError("solve", 0, "needs --take CAPTURE --out weights.csv");
  capture::CaptureFileOptions co;
  co.reading = o.capture;
  co.reading.gaps = o.alignment.gaps;
  co.reading.lowpass = o.alignment.lowpass;
  co.aus = o.aus;
  if (co.aus.empty() && !o.model.empty()) co.aus = actors::FaceModelLabels(o.model);
  const capture::CaptureFileSolution c = capture::SolveCaptureFile(o.take, co);
  WeightsFromTakeSummary s;
  AddWarnings(s, o.take, c.warnings);
  const Decomposition& result = o.technique_b ? c.solution.b : c.solution.a;
  const fs::path pose = formats::HeadPosePathFor(o.out);
  WriteWeightsCsv(result, c.take.rate_hz, o.out);
  WriteHeadPoseCsv(c.solution.head_pose, c.take.rate_hz, pose);
  char b[160];
  std::snprintf(b, sizeof b, " capture, %d frames at %g Hz, %d gap frames (", c.take.frames(),
                c.take.rate_hz, c.take.gap_frames());
  s.lines.push_back("take: " + o.take.string() + ", " + capture::CaptureFormatName(c.take.format) +
                    b + c.take.mapping + ")");
  s.lines.push_back(
      std::string("technique ") + (o.technique_b ? "B" : "A") + ": " +
      std::to_string(result.labels.size()) + " weights" +
      (o.technique_b ? ", peak at frame " + std::to_string(c.solution.peak_frame) : ""));
  s.written = {o.out.string(), pose.string()};
  return s;
}

// The marker basis of `o`: --aus, or with a model the labels both have, or every recording.
MarkerBasis BasisOf(const WeightsFromTakeOptions& o) {
  BasisOptions bo;
  bo.alignment = o.alignment;
  bo.aus = o.aus;
  if (bo.aus.empty() && !o.model.empty()) {
    std::vector<std::string> mocap;
    for (const auto& [label, path] : ListAuRecordings(o.basis)) mocap.push_back(label);
    bo.aus = CommonBasis(actors::FaceModelLabels(o.model), mocap);
    if (bo.aus.empty())
      throw InputError(o.model.string(), 0,
                       "shares no AU label with the basis " + o.basis.string());
  }
  return BuildMarkerBasis(o.basis, bo);
}

WeightsFromTakeSummary FromMarkers(const WeightsFromTakeOptions& o) {
  if (o.basis.empty() || o.take.empty() || o.out.empty())
    throw InputError(
        "solve", 0, "needs --basis DIR --take FILE --out weights.csv (or --actors DIR --evaluate)");
  mocap::MarkerFormatOf(o.take);
  const MarkerBasis basis = BasisOf(o);
  TakeFileOptions to;
  to.alignment = o.alignment;
  to.decompose = o.decompose;
  const TakeFileSolution t = SolveTakeFile(basis, o.take, to);
  WeightsFromTakeSummary s;
  AddWarnings(s, o.basis, basis.warnings);
  AddWarnings(s, o.take, t.warnings);
  const Decomposition& result = o.technique_b ? t.solved.b : t.solved.a;
  if (o.plot) o.plot(t.solved.a, t.solved.b, t.take.rate_hz);
  const fs::path pose = formats::HeadPosePathFor(o.out);
  WriteWeightsCsv(result, t.take.rate_hz, o.out);
  WriteHeadPoseCsv(t.take.head_to_lab, t.take.rate_hz, pose);
  s.lines.push_back("basis: " + std::to_string(basis.size()) + " AUs from " + o.basis.string() +
                    " (reference head frame: " + basis.reference.source + ")");
  s.lines.push_back("take: " + o.take.string() + ", " + t.take.gaps.BriefReport());
  s.lines.push_back(std::string("technique ") + (o.technique_b ? "B" : "A") + ": " +
                    result.BriefReport());
  s.written = {o.out.string(), pose.string()};
  if (o.plot) s.written.push_back(o.plot_path.string());
  return s;
}

}  // namespace

std::string WeightsFromTakeSummary::BriefReport() const {
  std::string r;
  for (const auto& l : lines) r += l + "\n";
  r += "wrote";
  for (size_t i = 0; i < written.size(); ++i) r += (i ? " and " : " ") + written[i];
  return r;
}

WeightsFromTakeSummary SolveWeightsFromTake(const WeightsFromTakeOptions& o) {
  if (!o.take.empty() && capture::ReadsAsCapture(o.take, o.capture.format)) return FromCapture(o);
  return FromMarkers(o);
}

}  // namespace facestudy::solve
