#pragma once
// Token buckets by key (a client address, a session token): `rate` requests per second
// sustained, bursts of `burst`. Thread-safe. The table is bounded (`max_keys`): when it
// is full, the key seen least recently is dropped, one at a time, so a flood of new keys
// never makes the limiter forget everyone at once, and the keys it drops are the ones
// whose buckets have had the longest to refill. The clock is injectable, so that tests
// do not depend on how fast the machine runs.

#include <chrono>
#include <functional>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>

namespace facestudy::web {

using SteadyClock = std::function<std::chrono::steady_clock::time_point()>;

class RateLimiter {
 public:
  // rate: tokens per second (> 0); burst: bucket size (>= 1); max_keys >= 1; clock:
  // steady_clock::now unless given.
  RateLimiter(double rate, double burst, size_t max_keys = 100000, SteadyClock clock = {});
  // True when `key` may make one more request now (and counts it).
  bool Allow(const std::string& key);
  size_t keys() const;

 private:
  struct Bucket {
    double tokens = 0;
    std::chrono::steady_clock::time_point last;
    std::list<std::string>::iterator age;  // place in recent_ (front: most recent)
  };
  double rate_, burst_;
  size_t max_keys_;
  SteadyClock clock_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Bucket> buckets_;
  std::list<std::string> recent_;
};

}  // namespace facestudy::web
