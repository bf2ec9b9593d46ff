#include "stimuli/capture/capture_inspect.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "facestudy/common/number_text.h"

namespace facestudy::capture {

namespace {

using nlohmann::json;

json Inspection(const std::string& path, const CaptureOptions& options) {
  const CaptureTake t = ReadCaptureTake(path, options);
  const char* gaze = t.gaze_frame == GazeFrame::kHead     ? "head"
                     : t.gaze_frame == GazeFrame::kCamera ? "camera"
                                                          : "none";
  int longest = 0;
  for (const auto* list : {&t.gap_report.filled, &t.gap_report.left})
    for (const auto& e : *list) longest = std::max(longest, e.gap.length);
  return {{"file", path},
          {"format", "capture"},
          {"capture_format", CaptureFormatName(t.format)},
          {"rate_hz", t.rate_hz},
          {"frames", t.frames()},
          {"duration_s", t.duration_s()},
          {"au_channels", t.labels},
          {"aus_missing", MissingAus(t)},
          {"mapping", t.mapping},
          {"head_rotation", t.has_head_rotation},
          {"head_translation", t.has_head_translation},
          {"gaze", gaze},
          {"gaps",
           {{"frames", t.gap_frames()},
            {"filled", t.gap_report.filled.size()},
            {"left", t.gap_report.left.size()},
            {"longest_frames", longest}}},
          {"columns_used", t.columns_used.size()},
          {"columns_ignored", t.columns_ignored},
          {"warnings", t.warnings}};
}

// A list of names on one line, "(none)" when empty.
std::string List(const json& a) {
  std::string s;
  for (const auto& l : a) s += (s.empty() ? "" : " ") + l.get<std::string>();
  return s.empty() ? std::string("(none)") : s;
}

std::string Text(const json& j) {
  std::string t =
      j["file"].get<std::string>() + ": " + j["capture_format"].get<std::string>() + " capture\n";
  t += "  rate       " + NumberText("%g", j["rate_hz"].get<double>()) + " Hz\n";
  t += "  frames     " + std::to_string(j["frames"].get<int>()) + " (" +
       NumberText("%.3f", j["duration_s"].get<double>()) + " s)\n";
  t += "  AUs        " + List(j["au_channels"]) + "\n";
  t += "  missing    " + List(j["aus_missing"]) + "\n";
  t += "  mapping    " + j["mapping"].get<std::string>() + "\n";
  t += std::string("  head       ") + (j["head_rotation"].get<bool>() ? "rotation" : "none") +
       (j["head_translation"].get<bool>() ? " and translation" : "") + "\n";
  t += "  gaze       " + j["gaze"].get<std::string>() + "\n";
  const auto& g = j["gaps"];
  t += "  gaps       " + std::to_string(g["frames"].get<int>()) + " frames (" +
       std::to_string(g["filled"].get<size_t>()) + " filled, " +
       std::to_string(g["left"].get<size_t>()) + " left; longest " +
       std::to_string(g["longest_frames"].get<int>()) + " frames)\n";
  t += "  ignored    " + List(j["columns_ignored"]) + "\n";
  for (const auto& w : j["warnings"]) t += "  warning    " + w.get<std::string>() + "\n";
  return t;
}

}  // namespace

mocap::InspectReport InspectCapture(const std::string& path, const CaptureOptions& options) {
  const json j = Inspection(path, options);
  return {Text(j), j.dump(2) + "\n"};
}

}  // namespace facestudy::capture
