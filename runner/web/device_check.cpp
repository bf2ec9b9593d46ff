#include "runner/web/device_check.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "runner/web/request_schema.h"

namespace facestudy::web {

namespace {

std::string Number(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// "800 pixels wide and 600 high", "800 pixels wide", "600 pixels high".
std::string WindowNeed(int width, int height) {
  if (width > 0 && height > 0)
    return std::to_string(width) + " pixels wide and " + std::to_string(height) + " high";
  return width > 0 ? std::to_string(width) + " pixels wide"
                   : std::to_string(height) + " pixels high";
}

void Fail(DeviceVerdict& v, const char* check, const std::string& reason) {
  v.passed = false;
  v.failed.push_back(check);
  v.reasons.push_back(reason);
}

}  // namespace

DeviceFindings ParseDeviceFindings(const nlohmann::json& j) {
  DeviceFindings f;
  f.webcodecs = BoolField(j, "webcodecs");
  f.audio = BoolField(j, "audio");
  f.width_px = static_cast<int>(IntField(j, "width", 1, 100000));
  f.height_px = static_cast<int>(IntField(j, "height", 1, 100000));
  f.refresh_hz = NumberField(j, "refresh_hz", 1, 1000);
  f.decode_s = NumberField(j, "decode_s", -1, 3600);
  f.clip_s = NumberField(j, "clip_s", 0, 3600);
  f.mobile = BoolField(j, "mobile");
  f.touch = BoolField(j, "touch");
  return f;
}

DeviceVerdict JudgeDevice(const protocol::Protocol& p, const DeviceFindings& f,
                          int clips_per_trial) {
  DeviceVerdict v;
  const protocol::OnlineOptions& o = p.online;
  if (!f.webcodecs)
    Fail(v, "webcodecs",
         "This browser cannot decode the study's videos (it has no WebCodecs video decoder for "
         "H.264). Please open the link in a recent Chrome, Edge, Firefox or Safari.");
  if (p.audio.plays() && !f.audio)
    Fail(v, "audio", "This browser cannot play the study's sound. Please use another browser.");
  if (f.width_px < o.min_width_px || f.height_px < o.min_height_px)
    Fail(v, "window",
         "The browser window is " + std::to_string(f.width_px) + " x " +
             std::to_string(f.height_px) + " pixels; the study needs it at least " +
             WindowNeed(o.min_width_px, o.min_height_px) +
             ". Please make the window larger (or full screen) and reload the page.");
  if (f.refresh_hz < 0.95 * p.movie_fps)
    Fail(v, "refresh",
         "The screen shows " + Number(f.refresh_hz, 0) + " pictures a second; the videos need " +
             std::to_string(p.movie_fps) + ".");
  if (f.webcodecs && (f.decode_s < 0 || f.clip_s <= 0))
    Fail(v, "decode", "This browser could not decode a test video of the study.");
  else if (f.webcodecs && clips_per_trial * f.decode_s > kMaxDecodeShare * f.clip_s)
    Fail(v, "decode",
         "This computer is too slow to play the study's videos smoothly (it took " +
             Number(f.decode_s, 1) + " s to decode a " + Number(f.clip_s, 1) +
             " s video). Please close other programs, or use a faster computer.");
  if (o.devices == "desktop" && f.mobile)
    Fail(v, "device", "This study runs on a computer, not on a phone or tablet.");
  if (o.devices == "mobile" && !f.mobile)
    Fail(v, "device", "This study runs on a phone or tablet, not on a computer.");
  return v;
}

std::string DeviceCheckJson(const DeviceFindings& f, const DeviceVerdict& v) {
  return nlohmann::json{
      {"webcodecs", f.webcodecs}, {"audio", f.audio},           {"width", f.width_px},
      {"height", f.height_px},    {"refresh_hz", f.refresh_hz}, {"decode_s", f.decode_s},
      {"clip_s", f.clip_s},       {"mobile", f.mobile},         {"touch", f.touch},
      {"passed", v.passed},       {"failed", v.failed},         {"reasons", v.reasons}}
      .dump();
}

}  // namespace facestudy::web
