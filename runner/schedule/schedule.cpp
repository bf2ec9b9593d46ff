#include "runner/schedule/schedule.h"

#include <algorithm>
#include <numeric>

#include "facestudy/common/random.h"

namespace facestudy::schedule {

uint64_t ParticipantSeed(long long study_seed, const std::string& participant) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : participant) h = (h ^ c) * 1099511628211ull;
  return h ^ (static_cast<uint64_t>(study_seed) * 0x9E3779B97F4A7C15ull);
}

namespace {
template <typename T>
void Shuffle(std::vector<T>& v, Random& rng) {
  for (size_t i = v.size(); i > 1; --i)
    std::swap(v[i - 1], v[static_cast<size_t>(rng.Uniform() * static_cast<double>(i))]);
}
}  // namespace

std::vector<PlannedTrial> MakeSchedule(const protocol::Protocol& p,
                                       const std::string& participant) {
  Random rng(ParticipantSeed(p.seed, participant));
  const int pairs = static_cast<int>(p.pairs.size());
  // Per pair, the blocks in which A is on the left: a random half.
  std::vector<std::vector<bool>> left(pairs, std::vector<bool>(p.blocks, false));
  for (int k = 0; k < pairs; ++k) {
    std::vector<int> b(p.blocks);
    std::iota(b.begin(), b.end(), 0);
    Shuffle(b, rng);
    for (int i = 0; i < p.blocks / 2; ++i) left[k][b[i]] = true;
  }
  std::vector<PlannedTrial> out;
  for (int block = 0; block < p.blocks; ++block) {
    std::vector<int> order(pairs);
    std::iota(order.begin(), order.end(), 0);
    Shuffle(order, rng);
    for (int k : order)
      out.push_back(
          {static_cast<int>(out.size()) + 1, block + 1, p.pairs[k].expression, left[k][block]});
  }
  return out;
}

}  // namespace facestudy::schedule
