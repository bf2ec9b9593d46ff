#pragma once
// The files of the motion analysis, their one reader and writer:
//   weights CSV    frame,time_s,<one column per basis element>,residual_mm
//                  (frame from 0, time_s = frame / rate in s, weights unitless, the
//                  solve's RMS marker residual in mm); written with %.6f (residual %.4f)
//   head pose CSV  frame,time_s,qw,qx,qy,qz,tx_mm,ty_mm,tz_mm: per frame, the reference
//                  head frame -> lab frame as a unit quaternion (qw >= 0) and a
//                  translation in mm
// What `facestudy solve` and the stimulus set write, and what a lab's own weights (any
// AU-named columns beside frame and time_s) come in as.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::formats {

struct WeightsTable {
  double rate_hz = 0;                        // frames per second (> 0)
  std::vector<std::string> labels;           // K, one per basis element (AU01, ...)
  std::vector<std::vector<double>> weights;  // F x K
  std::vector<double> residual_mm;           // F (NaN where the file has no residual)
  std::vector<double> time_s;  // F, s: as read (the writer writes frame / rate_hz instead)
};

struct HeadPoseTable {
  double rate_hz = 0;
  std::vector<std::array<double, 7>> poses;  // F x (qw, qx, qy, qz, tx_mm, ty_mm, tz_mm)
};

std::string FormatWeightsCsv(const WeightsTable& t);
void WriteWeightsCsv(const WeightsTable& t, const std::filesystem::path& path);
// Reads a weights CSV: frames numbered 0, 1, ... in order, time_s = frame / rate (the rate
// from the first two rows; 1 frame takes it from time_s of frame 0 as 0 and needs
// `rate_hz` given), every weight finite. residual_mm is optional. Fills time_s with the
// file's times. Throws InputError(file, line, problem).
WeightsTable ReadWeightsCsv(const std::filesystem::path& path, double rate_hz = 0);

// The head pose CSV that goes beside the weights CSV `weights`: the same folder, named
// <stem>_head_pose.csv (weights/happy.csv -> weights/happy_head_pose.csv). The one place
// that name is made.
std::filesystem::path HeadPosePathFor(const std::filesystem::path& weights);

std::string FormatHeadPoseCsv(const HeadPoseTable& t);
void WriteHeadPoseCsv(const HeadPoseTable& t, const std::filesystem::path& path);

}  // namespace facestudy::formats
