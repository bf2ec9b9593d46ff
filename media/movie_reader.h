#pragma once
// A streaming movie decoder (libavformat + libavcodec on the calling thread, one decoder
// thread inside libavcodec): frames come out one at a time as RGB24 or BGRA (alpha 255,
// the layout GPUs and llvmpipe upload and sample fastest), rows top-down (or, for
// OpenGL textures, bottom-up), and
// Rewind() starts again at frame 0, so a clip can loop without holding all its frames.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace facestudy::video {

class MovieReader {
 public:
  // Opens `path` and its video stream. Throws InputError(path) when it cannot be opened
  // or has no decodable video stream.
  // kBgraBottomUp: BGRA with the bottom row first, OpenGL's texture row order, so a frame
  // is drawn without flipping it (flipped in the conversion, at no cost).
  enum class Pixels { kRgb24, kBgra, kBgraBottomUp };
  // out_width x out_height: the size frames come out at (swscale, bicubic); 0 x 0: the
  // movie's own. Keep out_width even: swscale has no SIMD path for odd output widths and
  // scales to them about 10x slower (7 ms against 0.7 ms per 480 x 640 frame, measured).
  explicit MovieReader(const std::filesystem::path& path, Pixels pixels = Pixels::kRgb24,
                       int out_width = 0, int out_height = 0);
  ~MovieReader();
  MovieReader(const MovieReader&) = delete;
  MovieReader& operator=(const MovieReader&) = delete;

  int width() const;  // the movie's own size, pixels
  int height() const;
  double fps() const;                // average frame rate of the video stream
  std::string codec() const;         // decoder name, e.g. "h264"
  std::string pixel_format() const;  // e.g. "yuv420p"
  // Decodes the next frame into `rgb` (out_width x out_height x 3 or 4 bytes, resized as
  // needed); with `rgb` null the frame is decoded and not converted (counting frames).
  // Returns false at the end of the movie. Throws InputError(path) on a corrupt stream.
  bool Next(std::vector<uint8_t>* rgb);
  // Seeks back to the first frame; the next Next() returns frame 0.
  void Rewind();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace facestudy::video
