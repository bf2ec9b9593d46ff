#pragma once
// The paper's stimulus measures (section 3.1).

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace facestudy::metrics {

// Average speed (mm/s) of the rigid head motion: the length of the path of the face
// centre (the translation of each per-frame model-frame motion), divided by the duration.
// The path is smoothed over +-smooth_frames first so that alignment jitter (about
// 0.1 mm per frame at 120 Hz) does not add length that no head travelled.
double HeadSpeedMmPerS(const std::vector<Eigen::Isometry3d>& motion, double rate_hz,
                       int smooth_frames = 4);

// Accumulates the mesh difference between techniques A and B: per time step, the mean
// over vertices of |(A - neutral) - (B - neutral)| (rigid motion excluded), averaged over
// time steps by Mean().
class MeshDifference {
 public:
  void Add(const Eigen::Matrix3Xf& a, const Eigen::Matrix3Xf& b);
  double Mean() const { return steps_ ? sum_ / steps_ : 0.0; }

 private:
  double sum_ = 0;
  long steps_ = 0;
};

// Frame measures of a rendered movie frame: `rgb` is W x H x 3 bytes, rows top-down;
// `background` the clear colour, RGB in 0..1.
//
// The face's share of the frame: the fraction of pixels whose summed |RGB - background|
// exceeds 6 (of 765), in 0..1.
double FaceCoverage(const std::vector<uint8_t>& rgb, const Eigen::Vector3f& background);
// True when any pixel of the outermost row or column differs from the background by more
// than 24 (summed over RGB): the face, or its neck, touches the frame's border.
bool TouchesFrameBorder(const std::vector<uint8_t>& rgb, int width, int height,
                        const Eigen::Vector3f& background);

}  // namespace facestudy::metrics
