#include "runner/playback/clip_stream.h"

#include <pthread.h>
#include <sched.h>

#include "facestudy/common/input_error.h"

namespace facestudy::playback {

std::vector<uint8_t> FramePool::Take() {
  std::lock_guard<std::mutex> lock(mu_);
  if (free_.empty()) return {};
  std::vector<uint8_t> b = std::move(free_.back());
  free_.pop_back();
  return b;
}

void FramePool::Give(std::vector<uint8_t> buffer) {
  if (buffer.capacity() == 0) return;
  std::lock_guard<std::mutex> lock(mu_);
  free_.push_back(std::move(buffer));
}

ClipStream::ClipStream(const std::filesystem::path& path, int loop_frames, int capacity,
                       int out_width, int out_height, video::MovieReader::Pixels pixels,
                       std::shared_ptr<FramePool> pool)
    : pool_(std::move(pool)),
      path_(path.string()),
      loop_frames_(loop_frames),
      capacity_(std::max(2, capacity)) {
  // Opened here, on the caller's thread, so a missing movie throws from the constructor.
  auto reader = std::make_shared<video::MovieReader>(path, pixels, out_width, out_height);
  width_ = out_width > 0 ? out_width : reader->width();
  height_ = out_height > 0 ? out_height : reader->height();
  ring_.resize(static_cast<size_t>(capacity_));
  index_.resize(static_cast<size_t>(capacity_));
  if (pool_) {
    for (auto& b : ring_) b = pool_->Take();
    current_ = pool_->Take();
  }
  thread_ = std::thread([this, reader]() {
    // Decoding runs at normal priority even under a real-time presenter: the ring's 12
    // frames are 0.4 s of slack at 30 fps, a refresh has milliseconds.
    sched_param normal{};
    normal.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
    std::vector<uint8_t> rgb = pool_ ? pool_->Take() : std::vector<uint8_t>();
    try {
      int k = 0, loop = loop_frames_;
      while (true) {
        if ((loop > 0 && k == loop) || !reader->Next(&rgb)) {
          if (k == 0) throw InputError(path_, 0, "has no decodable frames");
          loop = k;
          {
            std::lock_guard<std::mutex> lock(mu_);
            known_loop_ = k;
          }
          reader->Rewind();
          k = 0;
          continue;
        }
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [&] { return stop_ || count_ < static_cast<size_t>(capacity_); });
        if (stop_) break;
        const size_t slot = (head_ + count_) % ring_.size();
        ring_[slot].swap(rgb);
        index_[slot] = k++;
        ++count_;
        cv_.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu_);
      error_ = std::current_exception();
      cv_.notify_all();
    }
    if (pool_) pool_->Give(std::move(rgb));
  });
}

ClipStream::~ClipStream() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
  if (pool_) {
    for (auto& b : ring_) pool_->Give(std::move(b));
    pool_->Give(std::move(current_));
  }
}

const std::vector<uint8_t>& ClipStream::Pop() {
  std::unique_lock<std::mutex> lock(mu_);
  if (count_ == 0 && !error_) {
    ++underruns_;
    cv_.wait(lock, [&] { return count_ > 0 || error_; });
  }
  if (count_ == 0) std::rethrow_exception(error_);
  current_.swap(ring_[head_]);  // the old current frame's buffer goes back to the ring
  last_index_ = index_[head_];
  head_ = (head_ + 1) % ring_.size();
  --count_;
  cv_.notify_all();
  return current_;
}

void ClipStream::WaitFilled(int frames) {
  std::unique_lock<std::mutex> lock(mu_);
  const size_t want = static_cast<size_t>(std::min(frames, capacity_));
  cv_.wait(lock, [&] {
    return count_ >= want || error_ ||
           (known_loop_ > 0 && count_ >= static_cast<size_t>(known_loop_));
  });
}

}  // namespace facestudy::playback
