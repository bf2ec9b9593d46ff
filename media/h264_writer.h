#pragma once
// H.264 (libx264 through libavcodec) in MP4 with faststart: yuv420p, constant frame
// rate. Frames come in as RGB24; swscale converts them. The file is written under a
// temporary name and renamed on Finish(), so no partial movie is left behind. Encoder
// errors throw with FFmpeg's message.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace facestudy::video {

struct H264Options {
  int width = 480, height = 640;
  int fps = 30;
  int crf = 16;                     // x264 constant rate factor (0 lossless .. 51)
  std::string preset = "veryfast";  // x264 preset
  int threads = 1;                  // encoder threads; x264 output does not depend on it
};

class H264Mp4Writer {
 public:
  // Opens `path` (.mp4). Throws InputError(path) when it cannot be written and
  // std::runtime_error when libx264 is missing or refuses the options.
  H264Mp4Writer(const std::filesystem::path& path, const H264Options& options);
  ~H264Mp4Writer();
  H264Mp4Writer(const H264Mp4Writer&) = delete;
  H264Mp4Writer& operator=(const H264Mp4Writer&) = delete;

  // Appends one frame: width x height x 3 bytes, rows top-down.
  void Add(const std::vector<uint8_t>& rgb);
  // Flushes the encoder, writes the index (moved to the front: faststart), renames.
  void Finish();
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace facestudy::video
