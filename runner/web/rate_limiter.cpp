#include "runner/web/rate_limiter.h"

#include <algorithm>

namespace facestudy::web {

bool RateLimiter::Allow(const std::string& key) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (buckets_.size() >= kMaxKeys) {  // forget the full buckets (idle keys), then the rest
    for (auto it = buckets_.begin(); it != buckets_.end();)
      it = std::chrono::duration<double>(now - it->second.last).count() * rate_ >= burst_
               ? buckets_.erase(it)
               : std::next(it);
    if (buckets_.size() >= kMaxKeys) buckets_.clear();
  }
  auto [it, fresh] = buckets_.try_emplace(key);
  Bucket& b = it->second;
  if (fresh) {
    b.tokens = burst_;
  } else {
    b.tokens =
        std::min(burst_, b.tokens + std::chrono::duration<double>(now - b.last).count() * rate_);
  }
  b.last = now;
  if (b.tokens < 1) return false;
  b.tokens -= 1;
  return true;
}

}  // namespace facestudy::web
