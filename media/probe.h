#pragma once
// Probing a movie: its size, frame rate, codec, pixel format, whether its index comes
// first (faststart), and its frame count by decoding every frame (libavformat and
// libavcodec through MovieReader).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::video {

// What a decoder finds in a movie: used by tests and by the stimulus set's own check.
struct MovieInfo {
  int width = 0, height = 0, frames = 0;
  double fps = 0;
  std::string codec, pixel_format;
  bool faststart = false;  // the moov atom precedes mdat
};

// Decodes every frame of `path` (and gives the frames as RGB24 when `frames` is set).
MovieInfo ProbeMovie(const std::filesystem::path& path,
                     std::vector<std::vector<uint8_t>>* frames = nullptr);

}  // namespace facestudy::video
