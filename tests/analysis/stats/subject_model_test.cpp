// The subject model of ITU-T P.913 (analysis/stats/subject_model.h) on simulated studies
// whose truth is known: the estimates recover the observers' biases and inconsistencies,
// and the 95 % intervals hold the true values in 90 to 99 % of the cases over 20 seeds
// (each kind of parameter on its own); bad input is refused.
#include "analysis/stats/subject_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "facestudy/common/random.h"

namespace facestudy::stats {
namespace {

struct Truth {
  std::vector<double> quality, bias, inconsistency;
};

// Every observer rates every stimulus (an item x condition) once, as P.913's model says.
std::vector<SubjectRating> Simulate(uint64_t seed, int observers, int items, int conditions,
                                    Truth* truth) {
  Random rng(seed);
  const int stimuli = items * conditions;
  truth->quality.clear(), truth->bias.clear(), truth->inconsistency.clear();
  for (int j = 0; j < stimuli; ++j) truth->quality.push_back(rng.Uniform(1.5, 4.5));
  double sum = 0;
  for (int i = 0; i < observers; ++i) sum += truth->bias.emplace_back(rng.Normal(0, 0.4));
  for (double& b : truth->bias) b -= sum / observers;  // the model's biases sum to 0
  for (int i = 0; i < observers; ++i) truth->inconsistency.push_back(rng.Uniform(0.2, 0.9));
  std::vector<SubjectRating> out;
  for (int i = 0; i < observers; ++i)
    for (int j = 0; j < stimuli; ++j)
      out.push_back(
          {i, j, truth->quality[j] + truth->bias[i] + truth->inconsistency[i] * rng.Normal()});
  return out;
}

double Correlation(const std::vector<Estimate>& e, const std::vector<double>& truth) {
  double me = 0, mt = 0;
  for (size_t k = 0; k < truth.size(); ++k) me += e[k].value, mt += truth[k];
  me /= truth.size(), mt /= truth.size();
  double see = 0, stt = 0, set = 0;
  for (size_t k = 0; k < truth.size(); ++k) {
    see += (e[k].value - me) * (e[k].value - me), stt += (truth[k] - mt) * (truth[k] - mt);
    set += (e[k].value - me) * (truth[k] - mt);
  }
  return set / std::sqrt(see * stt);
}

struct Coverage {
  int held = 0, cases = 0;
  void Add(const std::vector<Estimate>& e, const std::vector<double>& truth) {
    for (size_t k = 0; k < truth.size(); ++k, ++cases)
      held += e[k].ci_low <= truth[k] && truth[k] <= e[k].ci_high;
  }
  double share() const { return static_cast<double>(held) / cases; }
};

TEST(SubjectModel, RecoversBiasesAndInconsistenciesWithIntervalsThatHoldTheTruth) {
  Coverage quality, bias, inconsistency;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    Truth truth;
    const auto ratings = Simulate(seed, 24, 12, 6, &truth);
    const SubjectModelFit fit = FitSubjectModel(ratings, 24, 72);
    ASSERT_TRUE(fit.converged) << "seed " << seed;
    EXPECT_GT(Correlation(fit.bias, truth.bias), 0.95) << "seed " << seed;
    EXPECT_GT(Correlation(fit.inconsistency, truth.inconsistency), 0.85) << "seed " << seed;
    double sum = 0;
    for (const Estimate& b : fit.bias) sum += b.value;
    EXPECT_NEAR(sum, 0, 1e-6);
    quality.Add(fit.quality, truth.quality);
    bias.Add(fit.bias, truth.bias);
    inconsistency.Add(fit.inconsistency, truth.inconsistency);
  }
  for (const auto& [name, c] :
       {std::pair{"quality", quality}, {"bias", bias}, {"inconsistency", inconsistency}}) {
    std::printf("%-14s 95 %% intervals holding the truth: %.3f of %d\n", name, c.share(), c.cases);
    EXPECT_GE(c.share(), 0.90) << name;
    EXPECT_LE(c.share(), 0.99) << name;
  }
}

TEST(SubjectModel, ABiasedObserverIsFoundWithAnIntervalAwayFromZero) {
  Truth truth;
  auto ratings = Simulate(99, 16, 8, 4, &truth);
  for (SubjectRating& r : ratings)
    if (r.observer == 3) r.value += 1.5;  // observer 3 rates everything 1.5 higher
  const SubjectModelFit fit = FitSubjectModel(ratings, 16, 32);
  EXPECT_GT(fit.bias[3].ci_low, 0.8);
  EXPECT_GT(fit.bias[3].value, fit.bias[3].ci_low);
}

TEST(SubjectModel, RefusesTooFewObserversAndIndicesOutOfRange) {
  EXPECT_THROW(FitSubjectModel({{0, 0, 3}, {0, 1, 4}}, 1, 2), std::invalid_argument);
  EXPECT_THROW(FitSubjectModel({{0, 0, 3}, {0, 1, 4}, {1, 0, 3}, {1, 5, 2}}, 2, 2),
               std::invalid_argument);
  EXPECT_THROW(FitSubjectModel({{0, 0, 3}, {0, 0, 4}, {1, 0, 3}, {1, 0, 2}}, 2, 2),
               std::invalid_argument);  // stimulus 1 never rated
}

}  // namespace
}  // namespace facestudy::stats
