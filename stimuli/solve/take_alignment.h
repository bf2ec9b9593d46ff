#pragma once
// One head frame for every take: each frame of a recording is rigidly aligned (Arun's SVD
// method) to one common neutral reference using the head-target markers (or other stable
// markers), so marker displacements of different recordings share coordinates however
// the head was held. The per-frame head pose is kept to drive the 3D head later.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "stimuli/mocap/gap_fill.h"
#include "stimuli/mocap/lowpass.h"
#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::solve {

// The default cutoff of the marker low-pass (Hz), chosen by `solve --evaluate` on the
// built-in actors (README, "Marker filtering").
inline constexpr double kDefaultLowpassHz = 8.0;

struct AlignmentOptions {
  // Markers the rigid alignment uses; empty: the head-target markers, i.e. every
  // marker whose label starts with "HEAD" (case-insensitive), at least three.
  std::vector<std::string> align_markers;
  mocap::GapFillOptions gaps;
  // Zero-lag Butterworth low-pass on the trajectories after gap filling (mocap/lowpass.h).
  mocap::LowpassOptions lowpass = {kDefaultLowpassHz, 2};
  // Frames averaged for a take's neutral start (0.1 s at 120 Hz).
  int neutral_frames = 12;
};

// True for labels of head-target markers ("HEAD..."); they never enter a decomposition.
bool IsHeadTargetLabel(const std::string& label);

// The common neutral reference: where the alignment markers are at the neutral start of
// the reference take (3 x A, mm, that take's lab frame, which defines the head frame).
struct HeadReference {
  std::vector<std::string> labels;
  Eigen::Matrix3Xd positions;
  std::string source;  // file the reference came from
};

// Reads the reference from the neutral start of `seq` (gap-filled already). Throws
// InputError(file) when alignment markers are absent, missing at the start, or collinear.
HeadReference MakeHeadReference(const mocap::MarkerSequence& seq, const std::string& file,
                                const AlignmentOptions& options);

struct AlignedTake {
  std::string file;
  double rate_hz = 0;
  // The face markers (every marker but the head-target ones), in file order.
  std::vector<std::string> labels;
  // (3 * markers) x frames: column f holds frame f's face markers (x, y, z per marker) in
  // the reference head frame, mm; NaN where a sample is still missing after gap filling.
  Eigen::MatrixXd aligned;
  // 3 * markers: the aligned neutral start (mean of the first neutral_frames frames).
  Eigen::VectorXd neutral;
  // Per frame: reference head frame -> lab frame (x_lab = pose * x_head).
  std::vector<Eigen::Isometry3d> head_to_lab;
  int frames_without_pose = 0;  // alignment markers missing: pose taken from the nearest frame
  mocap::GapFillReport gaps;

  int frames() const { return static_cast<int>(aligned.cols()); }
  int markers() const { return static_cast<int>(labels.size()); }
};

// Gap-fills and aligns `seq` to `reference`. Throws InputError(file) for a marker that is
// missing in every frame, absent alignment markers, or a neutral start with missing samples.
AlignedTake AlignTake(mocap::MarkerSequence seq, const std::string& file,
                      const HeadReference& reference, const AlignmentOptions& options);

// Mean marker displacement (mm) of every frame from the neutral start, over the markers
// present in that frame.
Eigen::VectorXd MeanDisplacement(const AlignedTake& take);

}  // namespace facestudy::solve
