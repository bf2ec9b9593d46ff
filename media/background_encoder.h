#pragma once
// An H.264 movie encoded on a thread of its own, so that libx264 runs on the cycles a
// renderer leaves while it waits for llvmpipe's rasterizer. At most 4 frames wait; their
// buffers are reused. The encoder's first error is rethrown by Add or Finish.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "media/h264_writer.h"

namespace facestudy::video {

class BackgroundEncoder {
 public:
  // Opens the movie as H264Mp4Writer does (written under a temporary name).
  BackgroundEncoder(const std::filesystem::path& path, const H264Options& options);
  ~BackgroundEncoder();
  BackgroundEncoder(const BackgroundEncoder&) = delete;
  BackgroundEncoder& operator=(const BackgroundEncoder&) = delete;

  // Queues a copy of `rgb` (width x height x 3 bytes, rows top-down); waits while 4 are
  // queued.
  void Add(const std::vector<uint8_t>& rgb);
  // Encodes what is queued, flushes and renames the movie (H264Mp4Writer::Finish).
  void Finish();
  // Seconds the encoder thread spent in libx264 and the muxer.
  double seconds() const;

 private:
  void Run();

  H264Mp4Writer writer_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::vector<uint8_t>> queue_;                    // guarded by mu_
  std::vector<std::vector<uint8_t>> spare_;                   // guarded by mu_
  bool stop_ = false, finishing_ = false, finished_ = false;  // guarded by mu_
  std::exception_ptr error_;                                  // guarded by mu_
  double seconds_ = 0;                                        // guarded by mu_
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace facestudy::video
