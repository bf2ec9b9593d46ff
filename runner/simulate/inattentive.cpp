#include "runner/simulate/inattentive.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>

#include "facestudy/common/random.h"

namespace facestudy::simulate {

std::vector<int> InattentiveParticipants(int count, double fraction, uint64_t seed) {
  if (count < 0 || !(fraction >= 0 && fraction <= 1))
    throw std::invalid_argument("InattentiveParticipants: a fraction of 0 to 1 of 0 or more");
  const int k = static_cast<int>(std::lround(fraction * count));
  std::vector<int> all(static_cast<size_t>(count));
  std::iota(all.begin(), all.end(), 1);
  // A stream apart from the observers' (DrawObserver) and the trials' (DrawResponse).
  Random rng(seed * 2654435761ull + 0x1A77E47ull);
  for (int j = 0; j < k; ++j)  // a partial Fisher-Yates shuffle: the first k are drawn
    std::swap(all[static_cast<size_t>(j)], all[static_cast<size_t>(rng.Int(j, count - 1))]);
  all.resize(static_cast<size_t>(k));
  std::sort(all.begin(), all.end());
  return all;
}

std::string InattentiveIdsJson(const std::vector<int>& indices, int count) {
  nlohmann::json ids = nlohmann::json::array();
  for (int i : indices) ids.push_back(SimulatedParticipantId(i, count));
  return ids.dump();
}

SimulatedResponse DrawInattentiveResponse(uint64_t seed, int index, int trial) {
  Random rng(seed * 1000003ull + static_cast<uint64_t>(index) * 7919ull +
             static_cast<uint64_t>(trial) * 104729ull + 0x5EEDull);
  SimulatedResponse r;
  r.left = rng.Uniform() < 0.5;
  r.rt_s = std::max(kInattentiveRtFloorS,
                    kInattentiveRtMedianS * std::exp(rng.Normal(0, kInattentiveRtLogSd)));
  return r;
}

}  // namespace facestudy::simulate
