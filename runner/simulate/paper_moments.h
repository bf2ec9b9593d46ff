#pragma once
// The statistics Curio et al. 2006 report of their study (section 4: 19 observers, 12
// expressions, 6 blocks), as numbers, and the same statistics of simulated studies of
// the paper's design through the observer model: what the default observer is fitted
// to (observer_fit.h) and what `facestudy demo` checks it against.
//
// A simulated study here is the one `Simulate` stores, trial for trial (the same
// schedules, observers and draws for the same seed), scored as the paper's analysis
// scores it (analysis/study/study_analysis.h), without the store: a test holds the two
// equal.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"
#include "runner/simulate/observer.h"

namespace facestudy::simulate {

// The reported statistics, in this order.
enum PaperStatisticIndex {
  kSignificantExpressions,  // expressions preferring A, one-tailed t, p < .05 (count)
  kAnovaF,                  // RM ANOVA F of expression
  kRDuration,               // r over expressions: preference with duration
  kRHeadSpeed,              // ... with head speed
  kRMeshDifference,         // ... with the mean mesh difference of A and B
  kRMaleGames,              // r over participants: male with 3D-games experience
  kRMaleGraphics,           // ... male with computer-graphics experience
  kRMoviesPreference,       // ... animated-movies experience with mean preference
  kBlockTrendF,             // linear trend of preference over blocks, F(1, E - 1)
  kPaperStatisticCount
};

struct PaperStatistic {
  const char* key;    // results.json and CSV name
  const char* label;  // for people
  double paper;       // the value the paper reports
  bool fitted;        // a target of the observer fit (the block trend is only checked)
};

// kPaperStatisticCount entries, in PaperStatisticIndex order.
const std::array<PaperStatistic, kPaperStatisticCount>& PaperStatistics();

using StudyMoments = std::array<double, kPaperStatisticCount>;  // NaN where undefined

// Studies of `protocol`'s design (pairs resolved against a stimulus set whose manifest
// has the expressions' metrics; its pairs must be A against B) with `participants`
// simulated observers each. The schedules are made once; each study costs about 0.2 ms
// per 1,000 trials.
class PaperStudySimulator {
 public:
  PaperStudySimulator(const protocol::Protocol& protocol, int participants);

  // The statistics of the study `Simulate(protocol, store, participants, seed, model)`
  // would store.
  StudyMoments Study(const ObserverModel& model, uint64_t seed) const;

  int participants() const { return participants_; }
  int expressions() const { return static_cast<int>(z_.size()); }

 private:
  struct Trial {
    int item = 0, block = 0, index = 0;
    bool a_left = false;
  };
  int participants_ = 0, blocks_ = 0;
  std::vector<ItemZ> z_;                    // E
  std::vector<std::vector<Trial>> trials_;  // P x trials
  std::vector<double> duration_, speed_, mesh_;
};

// One statistic over simulated studies: the 2.5 %, 50 % and 97.5 % quantiles (type 7, as
// R's quantile) of its finite values, and whether the paper's value lies in [low, high].
struct MomentRange {
  double low = 0, median = 0, high = 0;
  int studies = 0;  // with a finite value
  bool inside = false;
};

// Studies with seeds first_seed, first_seed + 1, ... (`studies` of them) under `model`:
// one range per statistic, in PaperStatisticIndex order.
std::vector<MomentRange> SimulatedRanges(const PaperStudySimulator& simulator,
                                         const ObserverModel& model, int studies,
                                         uint64_t first_seed = 1);

}  // namespace facestudy::simulate
