#include "runner/schedule/schedule.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "facestudy/common/random.h"

namespace facestudy::schedule {

uint64_t ParticipantSeed(long long study_seed, const std::string& participant) {
  // FNV-1a's step with another start than its offset basis (a digit short of it): not
  // Fnv1a (random.h), and kept, since every stored schedule was drawn from it.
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

std::vector<int> HiddenOrder(long long study_seed, const std::string& participant, int trial,
                             int clips) {
  if (clips < 1) throw std::invalid_argument("HiddenOrder: a trial hides at least one clip");
  constexpr uint64_t kHiddenStream = 0x4D55534852414F52ull;  // apart from the schedule's
  Random rng(ParticipantSeed(study_seed, participant) ^ kHiddenStream ^
             (static_cast<uint64_t>(trial) * 0x9E3779B97F4A7C15ull));
  std::vector<int> order(static_cast<size_t>(clips));
  std::iota(order.begin(), order.end(), 0);
  Shuffle(order, rng);
  return order;
}

int ScheduleRule(const protocol::Protocol& p) {
  return p.design.given || p.condition_pairs.size() > 1 ? 2 : 1;
}

namespace {

// Schedule 1: left[k][b], pair k shows A on the left in block b; a random half per pair.
std::vector<std::vector<bool>> SidesByPair(const protocol::Protocol& p, Random& rng) {
  const size_t pairs = p.pairs.size();
  std::vector<std::vector<bool>> left(pairs, std::vector<bool>(p.blocks, false));
  for (size_t k = 0; k < pairs; ++k) {
    std::vector<int> b(p.blocks);
    std::iota(b.begin(), b.end(), 0);
    Shuffle(b, rng);
    for (int i = 0; i < p.blocks / 2; ++i) left[k][b[i]] = true;
  }
  return left;
}

// Schedule 2: per condition pair, items and blocks each in a random order (ranks r_i,
// s_b), and the first condition on the left where r_i + s_b is even: every item in half
// the blocks, every block for half the items.
std::vector<std::vector<bool>> SidesBalanced(const protocol::Protocol& p, Random& rng) {
  std::vector<std::vector<bool>> left(p.pairs.size(), std::vector<bool>(p.blocks, false));
  for (const auto& [a, b] : p.condition_pairs) {
    std::vector<size_t> members;
    for (size_t k = 0; k < p.pairs.size(); ++k)
      if (p.pairs[k].condition_a == a && p.pairs[k].condition_b == b) members.push_back(k);
    std::vector<int> item_rank(members.size()), block_rank(p.blocks);
    std::iota(item_rank.begin(), item_rank.end(), 0);
    std::iota(block_rank.begin(), block_rank.end(), 0);
    Shuffle(item_rank, rng);
    Shuffle(block_rank, rng);
    for (size_t i = 0; i < members.size(); ++i)
      for (int blk = 0; blk < p.blocks; ++blk)
        left[members[i]][blk] = (item_rank[i] + block_rank[blk]) % 2 == 0;
  }
  return left;
}

// The catch trials' stream, apart from the schedule's own (ParticipantSeed xor this), so
// that catch trials leave every other trial, its order and its side as they were.
constexpr uint64_t kCatchStream = 0xCA7C4E5F00D5EED5ull;

// Catch trials put into `regular` (a participant's schedule without them, numbered 1..n):
// per block, per_block of them, each right after a trial of the design (never first;
// where per_block is at most the block's trials, each after a different one, so never
// two in a row), the gaps drawn from `rng`; the items cycling through p.catch_pairs in
// a shuffled order (each once before any again); the right clip (condition_a) on the
// left in exactly half of them, in a shuffled order. Renumbered 1..n in order.
std::vector<PlannedTrial> WithCatchTrials(const protocol::Protocol& p,
                                          const std::vector<PlannedTrial>& regular, Random& rng) {
  const int per_block = p.catch_trials.per_block;
  std::vector<char> right_left(static_cast<size_t>(p.blocks) * per_block, 0);
  for (size_t i = 0; i < right_left.size() / 2; ++i) right_left[i] = 1;
  Shuffle(right_left, rng);
  std::vector<size_t> items;  // what is left of the current round, drawn from the back
  size_t drawn = 0, last = p.catch_pairs.size();
  auto next_item = [&]() {
    if (items.empty()) {
      items.resize(p.catch_pairs.size());
      std::iota(items.begin(), items.end(), size_t{0});
      Shuffle(items, rng);
      if (items.size() > 1 && items.back() == last) std::swap(items.back(), items.front());
    }
    last = items.back();
    items.pop_back();
    return last;
  };
  std::vector<PlannedTrial> out;
  for (size_t begin = 0; begin < regular.size();) {
    size_t end = begin;
    while (end < regular.size() && regular[end].block == regular[begin].block) ++end;
    const int n = static_cast<int>(end - begin);
    std::vector<int> gaps(static_cast<size_t>(n));  // catch trials after each trial
    std::iota(gaps.begin(), gaps.end(), 0);
    Shuffle(gaps, rng);
    std::vector<int> after(static_cast<size_t>(n), per_block / n);
    for (int g = 0; g < per_block % n; ++g) ++after[static_cast<size_t>(gaps[g])];
    for (int j = 0; j < n; ++j) {
      out.push_back(regular[begin + static_cast<size_t>(j)]);
      for (int c = 0; c < after[static_cast<size_t>(j)]; ++c) {
        const protocol::Pair& pair = p.catch_pairs[next_item()];
        PlannedTrial t;
        t.block = regular[begin].block, t.expression = pair.expression;
        t.condition_a = pair.condition_a, t.condition_b = pair.condition_b;
        t.a_left = drawn < right_left.size() && right_left[drawn] != 0;
        t.catch_kind = p.catch_trials.kind;
        ++drawn;
        out.push_back(t);
      }
    }
    begin = end;
  }
  for (size_t i = 0; i < out.size(); ++i) out[i].index = static_cast<int>(i) + 1;
  return out;
}

}  // namespace

std::vector<PlannedTrial> MakeSchedule(const protocol::Protocol& p,
                                       const std::string& participant) {
  Random rng(ParticipantSeed(p.seed, participant));
  const int pairs = static_cast<int>(p.pairs.size());
  const std::vector<std::vector<bool>> left =
      ScheduleRule(p) == 1 ? SidesByPair(p, rng) : SidesBalanced(p, rng);
  std::vector<PlannedTrial> out;
  for (int block = 0; block < p.blocks; ++block) {
    std::vector<int> order(pairs);
    std::iota(order.begin(), order.end(), 0);
    Shuffle(order, rng);
    for (int k : order) {
      const protocol::Pair& pair = p.pairs[k];
      PlannedTrial t;
      t.index = static_cast<int>(out.size()) + 1, t.block = block + 1;
      t.expression = pair.expression;
      t.condition_a = pair.condition_a, t.condition_b = pair.condition_b;
      t.a_left = p.design.ratings() || left[k][block];  // a rated clip has no side
      out.push_back(t);
    }
  }
  if (!p.catch_trials.any() || p.catch_pairs.empty()) return out;
  Random catch_rng(ParticipantSeed(p.seed, participant) ^ kCatchStream);
  return WithCatchTrials(p, out, catch_rng);
}

std::vector<PlannedTrial> CellSchedule(const protocol::Protocol& p, int cell) {
  if (cell < 1) throw std::invalid_argument("CellSchedule: cells count from 1");
  const int odd = cell % 2 == 1 ? cell : cell - 1;
  std::vector<PlannedTrial> plan = MakeSchedule(p, "cell" + std::to_string(odd));
  if (cell == odd) return plan;
  if (!p.design.ratings()) {
    for (PlannedTrial& t : plan) t.a_left = !t.a_left;
    return plan;
  }
  // A rating design's clips have no side: the even cell sees each block in reverse order.
  for (auto begin = plan.begin(); begin != plan.end();) {
    auto end = std::find_if(begin, plan.end(),
                            [&](const PlannedTrial& t) { return t.block != begin->block; });
    std::reverse(begin, end);
    begin = end;
  }
  for (size_t i = 0; i < plan.size(); ++i) plan[i].index = static_cast<int>(i) + 1;
  return plan;
}

}  // namespace facestudy::schedule
