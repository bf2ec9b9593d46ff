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

std::string SerializeWeightsCsv(const Decomposition& d, double rate_hz);
void WriteWeightsCsv(const Decomposition& d, double rate_hz, const std::filesystem::path& path);

std::string SerializeHeadPoseCsv(const std::vector<Eigen::Isometry3d>& poses, double rate_hz);
void WriteHeadPoseCsv(const std::vector<Eigen::Isometry3d>& poses, double rate_hz,
                      const std::filesystem::path& path);

}  // namespace facestudy::solve
