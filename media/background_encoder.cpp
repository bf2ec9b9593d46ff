#include "media/background_encoder.h"

#include "facestudy/common/stopwatch.h"

#include <chrono>

namespace facestudy::video {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

BackgroundEncoder::BackgroundEncoder(const std::filesystem::path& path, const H264Options& options)
    : writer_(path, options), thread_([this] { Run(); }) {}

BackgroundEncoder::~BackgroundEncoder() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void BackgroundEncoder::Add(const std::vector<uint8_t>& rgb) {
  std::vector<uint8_t> b;
  {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return queue_.size() < 4 || error_; });
    if (error_) std::rethrow_exception(error_);
    if (!spare_.empty()) b = std::move(spare_.back()), spare_.pop_back();
  }
  b.assign(rgb.begin(), rgb.end());  // copied without holding the encoder up
  std::lock_guard<std::mutex> lock(mu_);
  queue_.push_back(std::move(b));
  cv_.notify_all();
}

void BackgroundEncoder::Finish() {
  std::unique_lock<std::mutex> lock(mu_);
  finishing_ = true;
  cv_.notify_all();
  cv_.wait(lock, [&] { return finished_ || error_; });
  if (error_) std::rethrow_exception(error_);
}

double BackgroundEncoder::seconds() const {
  std::lock_guard<std::mutex> lock(mu_);
  return seconds_;
}

void BackgroundEncoder::Run() {
  try {
    while (true) {
      std::vector<uint8_t> b;
      {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [&] { return stop_ || finishing_ || !queue_.empty(); });
        if (stop_) return;
        if (queue_.empty()) break;  // finishing, all encoded
        b = std::move(queue_.front());
        queue_.pop_front();
        cv_.notify_all();
      }
      const auto t = Clock::now();
      writer_.Add(b);
      const double dt = SecondsSince(t);
      std::lock_guard<std::mutex> lock(mu_);
      seconds_ += dt;
      spare_.push_back(std::move(b));
    }
    const auto t = Clock::now();
    writer_.Finish();
    const double dt = SecondsSince(t);
    std::lock_guard<std::mutex> lock(mu_);
    seconds_ += dt;
    finished_ = true;
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    error_ = std::current_exception();
  }
  cv_.notify_all();
}

}  // namespace facestudy::video
