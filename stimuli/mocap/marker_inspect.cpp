#include "stimuli/mocap/marker_inspect.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "facestudy/common/number_text.h"
#include "stimuli/mocap/c3d.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::mocap {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The C3D part of the inspection; the units as written in the file.
json C3dPart(const C3dInfo& info) {
  const char* proc = info.processor == C3dProcessor::kIntel ? "intel"
                     : info.processor == C3dProcessor::kDec ? "dec"
                                                            : "mips";
  return {{"processor", proc},
          {"point_format", info.float_data ? "float" : "int16"},
          {"scale", info.scale},
          {"analog_channels", info.analog_channels},
          {"analog_samples_per_frame", info.analog_samples_per_frame},
          {"declared_frames", info.declared_frames}};
}

// The gaps of `seq`: how many, the longest, and per marker with gaps.
json GapsPart(const MarkerSequence& seq) {
  const auto gaps = FindGaps(seq);
  json per = json::array();
  int longest = 0;
  for (const auto& g : gaps) longest = std::max(longest, g.length);
  for (int m = 0; m < seq.markers(); ++m) {
    int n = 0, missing = 0;
    for (const auto& g : gaps)
      if (g.marker == m) ++n, missing += g.length;
    if (n) per.push_back({{"label", seq.labels[m]}, {"gaps", n}, {"missing_frames", missing}});
  }
  return {{"count", gaps.size()}, {"longest_frames", longest}, {"markers_with_gaps", per}};
}

json Inspection(const std::string& path) {
  json j;
  MarkerSequence seq;
  std::vector<std::string> warnings;
  if (MarkerFormatOf(path) == MarkerFormat::kC3d) {
    C3dInfo info;
    seq = ReadC3d(path, &info);
    warnings = info.warnings;
    j["c3d"] = C3dPart(info);
    j["units"] = info.units;
  } else {
    seq = ReadMarkerFile(path);
    warnings = seq.warnings;
    j["units"] = "mm";
  }
  j["file"] = path;
  j["format"] = fs::path(path).extension().string().substr(1);
  j["rate_hz"] = seq.rate_hz;
  j["frames"] = seq.frames();
  j["first_frame"] = seq.first_frame;
  j["duration_s"] = seq.duration_s();
  j["markers"] = seq.markers();
  j["labels"] = seq.labels;
  j["missing_samples"] = CountMissing(seq);
  j["gaps"] = GapsPart(seq);
  j["warnings"] = warnings;
  return j;
}

std::string Text(const json& j) {
  std::string t = j["file"].get<std::string>() + ": " + j["format"].get<std::string>() + "\n";
  if (j.contains("c3d")) {
    const auto& c = j["c3d"];
    t += "  processor  " + c["processor"].get<std::string>() + ", " +
         c["point_format"].get<std::string>() + " points, " +
         std::to_string(c["analog_channels"].get<int>()) + " analog channels (skipped)\n";
  }
  t += "  rate       " + NumberText("%g", j["rate_hz"].get<double>()) + " Hz\n";
  t += "  frames     " + std::to_string(j["frames"].get<int>()) + " (" +
       NumberText("%.3f", j["duration_s"].get<double>()) + " s)\n";
  t += "  units      " + j["units"].get<std::string>() + " (read as mm)\n";
  t += "  markers    " + std::to_string(j["markers"].get<int>()) + "\n";
  std::string labels;
  for (const auto& l : j["labels"]) labels += (labels.empty() ? "" : " ") + l.get<std::string>();
  t += "  labels     " + labels + "\n";
  t += "  missing    " + std::to_string(j["missing_samples"].get<long>()) + " samples in " +
       std::to_string(j["gaps"]["count"].get<size_t>()) + " gaps (longest " +
       std::to_string(j["gaps"]["longest_frames"].get<int>()) + " frames)\n";
  for (const auto& w : j["warnings"]) t += "  warning    " + w.get<std::string>() + "\n";
  return t;
}

}  // namespace

InspectReport InspectMarkerFile(const std::string& path) {
  const json j = Inspection(path);
  return {Text(j), j.dump(2) + "\n"};
}

}  // namespace facestudy::mocap
