#include "stimuli/stimulus_set/anchor_movies.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "media/h264_writer.h"
#include "media/movie_reader.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

namespace {

// `small` (sw x sh x 3, RGB) scaled up bilinearly to `big` (w x h x 3), pixel centres
// aligned.
void ScaleUp(const std::vector<uint8_t>& small, int sw, int sh, int w, int h,
             std::vector<uint8_t>* big) {
  big->resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    const double fy = std::clamp((y + 0.5) * sh / h - 0.5, 0.0, sh - 1.0);
    const int y0 = static_cast<int>(fy), y1 = std::min(y0 + 1, sh - 1);
    const double ty = fy - y0;
    for (int x = 0; x < w; ++x) {
      const double fx = std::clamp((x + 0.5) * sw / w - 0.5, 0.0, sw - 1.0);
      const int x0 = static_cast<int>(fx), x1 = std::min(x0 + 1, sw - 1);
      const double tx = fx - x0;
      for (int c = 0; c < 3; ++c) {
        auto at = [&](int yy, int xx) {
          return small[(static_cast<size_t>(yy) * sw + xx) * 3 + c];
        };
        const double v = (1 - ty) * ((1 - tx) * at(y0, x0) + tx * at(y0, x1)) +
                         ty * ((1 - tx) * at(y1, x0) + tx * at(y1, x1));
        (*big)[(static_cast<size_t>(y) * w + x) * 3 + c] = static_cast<uint8_t>(std::lround(v));
      }
    }
  }
}

video::H264Options AnchorOptions(const video::MovieReader& probe, const fs::path& source) {
  const double fps = probe.fps();
  const long whole = std::lround(fps);
  if (whole < 1 || std::abs(fps - static_cast<double>(whole)) > 1e-3 * fps)
    throw InputError(source.string(), 0,
                     "runs at " + NumberText("%g", fps) +
                         " fps: an anchor is written at a whole number of frames per second only "
                         "(re-import the set with --transcode --fps N)");
  if (probe.width() < 16 || probe.height() < 16)
    throw InputError(source.string(), 0,
                     "is " + std::to_string(probe.width()) + " x " +
                         std::to_string(probe.height()) + ": an anchor needs 16 x 16 pixels");
  video::H264Options o;
  o.width = probe.width(), o.height = probe.height(), o.fps = static_cast<int>(whole);
  return o;
}

}  // namespace

bool IsAnchorKind(const std::string& kind) {
  return kind == "quarter_resolution" || kind == "frame_drop";
}

void WriteAnchor(const fs::path& source, const fs::path& target, const std::string& kind) {
  if (!IsAnchorKind(kind)) throw std::invalid_argument("WriteAnchor: no anchor kind " + kind);
  const video::H264Options o = AnchorOptions(video::MovieReader(source), source);
  const bool small = kind == "quarter_resolution";
  const int sw = std::max(2, o.width / kAnchorFactor / 2 * 2);
  const int sh = std::max(2, o.height / kAnchorFactor / 2 * 2);
  video::MovieReader reader(source, video::MovieReader::Pixels::kRgb24, small ? sw : 0,
                            small ? sh : 0);
  fs::create_directories(target.parent_path());
  video::H264Mp4Writer writer(target, o);
  std::vector<uint8_t> frame, shown;
  int k = 0;
  for (; reader.Next(&frame); ++k) {
    if (small)
      ScaleUp(frame, sw, sh, o.width, o.height, &shown);
    else if (k % kAnchorFactor == 0)
      shown = frame;
    writer.Add(shown);
  }
  if (k == 0) throw InputError(source.string(), 0, "has no decodable frames");
  writer.Finish();
}

}  // namespace facestudy::stimulus_set
