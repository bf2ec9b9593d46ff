#include "runner/web/rate_limiter.h"

#include <algorithm>

namespace facestudy::web {

RateLimiter::RateLimiter(double rate, double burst, size_t max_keys, SteadyClock clock)
    : rate_(rate),
      burst_(std::max(1.0, burst)),
      max_keys_(std::max<size_t>(1, max_keys)),
      clock_(clock ? std::move(clock)
                   : SteadyClock([] { return std::chrono::steady_clock::now(); })) {}

bool RateLimiter::Allow(const std::string& key) {
  const auto now = clock_();
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = buckets_.find(key);
  if (it == buckets_.end()) {
    if (buckets_.size() >= max_keys_) {  // drop the key seen least recently
      buckets_.erase(recent_.back());
      recent_.pop_back();
    }
    recent_.push_front(key);
    it = buckets_.emplace(key, Bucket{burst_, now, recent_.begin()}).first;
  } else {
    Bucket& b = it->second;
    const double elapsed = std::max(0.0, std::chrono::duration<double>(now - b.last).count());
    b.tokens = std::min(burst_, b.tokens + elapsed * rate_);
    b.last = now;
    recent_.splice(recent_.begin(), recent_, b.age);
  }
  Bucket& b = it->second;
  if (b.tokens < 1) return false;
  b.tokens -= 1;
  return true;
}

size_t RateLimiter::keys() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return buckets_.size();
}

}  // namespace facestudy::web
