#pragma once
// The paper's stimulus measures (section 3.1).

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace facestudy::metrics {

// Shapes are rows x columns: V vertices, F frames, W x H pixels. Units: mm, s, Hz.

// Average speed of the rigid head motion.
// Inputs: motion, F model-frame motions since frame 0 (retarget::ModelHeadMotion, mm);
// rate_hz, their rate; smooth_frames, the half-width of a moving average.
// Outputs: the length of the path of the face centre (each motion's translation),
// smoothed over +-smooth_frames first so that alignment jitter (about 0.1 mm per frame at
// 120 Hz) adds no length that no head travelled, divided by the duration F / rate_hz;
// mm/s. 0 for fewer than 2 frames.
double HeadSpeedMmPerS(const std::vector<Eigen::Isometry3d>& motion, double rate_hz,
                       int smooth_frames = 4);

// The mesh difference between techniques A and B. Add takes the two meshes of one time
// step (3 x V each, mm, the same neutral, rigid motion excluded) and Mean() gives the mean
// over time steps of the mean over vertices of |A - B|, mm.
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
