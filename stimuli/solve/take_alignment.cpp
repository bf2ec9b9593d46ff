#include "stimuli/solve/take_alignment.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "facestudy/common/ascii.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "stimuli/mocap/rigid_align.h"

namespace facestudy::solve {

bool IsHeadTargetLabel(const std::string& label) {
  // Subject prefixes ("Actor:HEADL") are ignored.
  const auto colon = label.rfind(':');
  const std::string l = colon == std::string::npos ? label : label.substr(colon + 1);
  return StartsWithIgnoringCase(l, "HEAD");
}

namespace {

std::vector<int> AlignmentIndices(const mocap::MarkerSequence& seq, const std::string& file,
                                  const std::vector<std::string>& wanted) {
  std::vector<int> idx;
  if (wanted.empty()) {
    for (int m = 0; m < seq.markers(); ++m)
      if (IsHeadTargetLabel(seq.labels[m])) idx.push_back(m);
    if (idx.size() < 3)
      throw InputError(file, 0,
                       "found " + std::to_string(idx.size()) +
                           " head-target markers (HEAD...), need 3: name stable markers with " +
                           OptionField("align_markers"));
    return idx;
  }
  std::string absent;
  for (const auto& w : wanted) {
    const int m = seq.Find(w);
    if (m < 0)
      absent += (absent.empty() ? "" : ", ") + w;
    else
      idx.push_back(m);
  }
  if (!absent.empty()) throw InputError(file, 0, "alignment markers absent: " + absent);
  if (idx.size() < 3) throw InputError(file, 0, "need at least 3 alignment markers");
  return idx;
}

Eigen::Matrix3Xd Gather(const mocap::MarkerSequence& seq, int f, const std::vector<int>& idx) {
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(idx.size()));
  for (size_t a = 0; a < idx.size(); ++a) p.col(static_cast<Eigen::Index>(a)) = seq.at(f, idx[a]);
  return p;
}

}  // namespace

HeadReference MakeHeadReference(const mocap::MarkerSequence& seq, const std::string& file,
                                const AlignmentOptions& options) {
  const std::vector<int> idx = AlignmentIndices(seq, file, options.align_markers);
  const int n = std::min(options.neutral_frames, seq.frames());
  if (n < 1) throw InputError(file, 0, "has no frames");
  HeadReference ref;
  ref.source = file;
  for (int m : idx) ref.labels.push_back(seq.labels[m]);
  ref.positions = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(idx.size()));
  for (int f = 0; f < n; ++f) {
    const Eigen::Matrix3Xd p = Gather(seq, f, idx);
    if (p.hasNaN())
      throw InputError(
          file, 0,
          "alignment markers missing at the neutral start (frame " + std::to_string(f) + ")");
    ref.positions += p / n;
  }
  if (mocap::IsCollinear(ref.positions))
    throw InputError(
        file, 0,
        "alignment markers are collinear; choose others with " + OptionField("align_markers"));
  return ref;
}

AlignedTake AlignTake(mocap::MarkerSequence seq, const std::string& file,
                      const HeadReference& reference, const AlignmentOptions& options) {
  AlignedTake t;
  t.file = file;
  t.rate_hz = seq.rate_hz;
  t.gaps = mocap::FillGaps(seq, options.gaps);
  mocap::LowpassMarkers(seq, options.lowpass);
  for (const auto& e : t.gaps.left)
    if (e.gap.length == seq.frames())
      throw InputError(file, 0,
                       "marker " + seq.labels[e.gap.marker] + " is missing in every frame");
  const std::vector<int> idx = AlignmentIndices(seq, file, reference.labels);
  std::vector<int> face;
  for (int m = 0; m < seq.markers(); ++m)
    if (!IsHeadTargetLabel(seq.labels[m])) face.push_back(m), t.labels.push_back(seq.labels[m]);
  const int frames = seq.frames();
  const int nf = static_cast<int>(face.size());

  // Rigid transform of every frame onto the reference; frames whose alignment markers
  // are missing take the pose of the nearest frame that has them.
  std::vector<Eigen::Isometry3d> to_ref(frames);
  std::vector<bool> valid(frames, false);
  for (int f = 0; f < frames; ++f) {
    const Eigen::Matrix3Xd p = Gather(seq, f, idx);
    if (p.hasNaN()) continue;
    to_ref[f] = mocap::ArunAlign(p, reference.positions);
    valid[f] = true;
  }
  int last = -1;
  for (int f = 0; f < frames; ++f) {
    if (valid[f]) {
      last = f;
      continue;
    }
    int next = f + 1;
    while (next < frames && !valid[next]) ++next;
    const int pick = last < 0 ? next : next >= frames ? last : (f - last <= next - f ? last : next);
    if (pick < 0 || pick >= frames)
      throw InputError(file, 0, "alignment markers are missing in every frame");
    to_ref[f] = to_ref[pick];
    ++t.frames_without_pose;
  }
  t.aligned.resize(3 * nf, frames);
  t.head_to_lab.resize(frames);
  for (int f = 0; f < frames; ++f) {
    t.head_to_lab[f] = to_ref[f].inverse();
    for (int a = 0; a < nf; ++a) t.aligned.block<3, 1>(3 * a, f) = to_ref[f] * seq.at(f, face[a]);
  }
  const int n = std::min(options.neutral_frames, frames);
  t.neutral = t.aligned.leftCols(n).rowwise().mean();
  if (t.neutral.hasNaN()) {
    for (int a = 0; a < nf; ++a)
      if (std::isnan(t.neutral[3 * a]))
        throw InputError(file, 0,
                         "marker " + t.labels[a] + " is missing at the neutral start (first " +
                             std::to_string(n) + " frames)");
  }
  return t;
}

Eigen::VectorXd MeanDisplacement(const AlignedTake& take) {
  Eigen::VectorXd d(take.frames());
  for (int f = 0; f < take.frames(); ++f) {
    double sum = 0;
    int n = 0;
    for (int a = 0; a < take.markers(); ++a) {
      const Eigen::Vector3d v = take.aligned.block<3, 1>(3 * a, f) - take.neutral.segment<3>(3 * a);
      if (std::isnan(v.x())) continue;
      sum += v.norm(), ++n;
    }
    d[f] = n ? sum / n : 0.0;
  }
  return d;
}

}  // namespace facestudy::solve
