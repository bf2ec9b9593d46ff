#pragma once
// Token buckets by key (a client address, a session token): `rate` requests per second
// sustained, bursts of `burst`. Thread-safe; idle keys are forgotten so that a flood of
// addresses cannot grow the table without bound (at most kMaxKeys, oldest dropped).

#include <chrono>
#include <mutex>
#include <string>
#include <unordered_map>

namespace facestudy::web {

class RateLimiter {
 public:
  RateLimiter(double rate, double burst) : rate_(rate), burst_(burst) {}
  // True when `key` may make one more request now (and counts it).
  bool Allow(const std::string& key);

 private:
  static constexpr size_t kMaxKeys = 100000;
  struct Bucket {
    double tokens = 0;
    std::chrono::steady_clock::time_point last;
  };
  double rate_, burst_;
  std::mutex mutex_;
  std::unordered_map<std::string, Bucket> buckets_;
};

}  // namespace facestudy::web
