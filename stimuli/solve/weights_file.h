#pragma once
// The motion analysis's results as the files that facestudy/formats/weights_table.h owns:
// the weights CSV (`frame,time_s,<one column per basis element>,residual_mm`) and the head
// pose CSV (`frame,time_s,qw,qx,qy,qz,tx_mm,ty_mm,tz_mm`: the reference head frame -> lab
// frame per frame, unit quaternion and translation in mm).

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "stimuli/solve/decompose.h"

namespace facestudy::solve {

// d: K x F weights and F residuals (mm, NaN: none) at `rate_hz` frames per second.
void WriteWeightsCsv(const Decomposition& d, double rate_hz, const std::filesystem::path& path);

// poses: F reference head frame -> lab frame transforms (mm), written as unit quaternions
// with qw >= 0 (the one place of that sign rule) and translations.
void WriteHeadPoseCsv(const std::vector<Eigen::Isometry3d>& poses, double rate_hz,
                      const std::filesystem::path& path);

}  // namespace facestudy::solve
