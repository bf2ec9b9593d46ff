#pragma once
// A looping clip decoded ahead of display: a background thread decodes the movie with
// libavcodec (one core) into a ring buffer of BGRA frames and, after frame
// loop_frames - 1, seeks back to frame 0, so the consumer sees 0, 1, ..., n-1, 0, 1, ...
// with no frame repeated or skipped at the wrap. Two streams of a pair, given the same
// loop_frames, stay in lockstep as long as both are popped once per movie frame.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "media/movie_reader.h"

namespace facestudy::playback {

// Frame buffers handed from the clips of one trial to those of the next. A clip's ring
// is about 14 frames of 1 MB; allocated afresh for every trial, its pages are faulted in
// again and zeroed (measured: 5 % of the decoder threads' time in a session).
// Thread-safe.
class FramePool {
 public:
  std::vector<uint8_t> Take();  // a buffer from an earlier clip, or an empty one
  void Give(std::vector<uint8_t> buffer);

 private:
  std::mutex mu_;
  std::vector<std::vector<uint8_t>> free_;
};

class ClipStream {
 public:
  // Starts decoding `path` at once. loop_frames: frames per loop (<= the movie's frames;
  // 0: all of them). capacity: frames held ahead of display (>= 2).
  // out_width x out_height: the size frames are scaled to on the decoder thread (so the
  // display copies them pixel for pixel); 0 x 0: the movie's own. pixels: kBgra (rows
  // top-down) or kBgraBottomUp (OpenGL's row order). pool: where the frame buffers come
  // from and go back to (none: allocated and freed with the clip).
  ClipStream(const std::filesystem::path& path, int loop_frames, int capacity = 12,
             int out_width = 0, int out_height = 0,
             video::MovieReader::Pixels pixels = video::MovieReader::Pixels::kBgra,
             std::shared_ptr<FramePool> pool = nullptr);
  ~ClipStream();  // stops and joins the decoder thread; gives the buffers to the pool
  ClipStream(const ClipStream&) = delete;
  ClipStream& operator=(const ClipStream&) = delete;

  // The next frame (width x height x 4 BGRA, rows in the order asked for), valid until
  // the next Pop. Waits for the decoder when the ring is empty and counts that in
  // underruns(). Throws the decoder's InputError (a corrupt movie) when the thread met one.
  const std::vector<uint8_t>& Pop();
  // Blocks until the ring holds `frames` frames (or the whole loop, if shorter).
  void WaitFilled(int frames);
  int width() const { return width_; }  // of the frames Pop returns
  int height() const { return height_; }
  int underruns() const { return underruns_; }
  // Index within the loop of the frame the last Pop returned.
  int frame_index() const { return last_index_; }

 private:
  void Run();

  std::shared_ptr<FramePool> pool_;
  std::string path_;
  int loop_frames_, capacity_, width_ = 0, height_ = 0;
  std::vector<std::vector<uint8_t>> ring_;
  std::vector<int> index_;
  std::vector<uint8_t> current_;
  size_t head_ = 0, count_ = 0;  // guarded by mu_
  int underruns_ = 0, last_index_ = -1;
  std::exception_ptr error_;  // guarded by mu_
  int known_loop_ = 0;        // frames per loop once known; guarded by mu_
  bool stop_ = false;         // guarded by mu_
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::thread thread_;
};

}  // namespace facestudy::playback
