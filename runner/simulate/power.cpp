#include "runner/simulate/power.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "analysis/stats/tests.h"
#include "facestudy/common/random.h"

namespace facestudy::simulate {

std::vector<PowerPoint> EstimatePower(const protocol::Protocol& p, const PowerOptions& o) {
  const int E = static_cast<int>(p.pairs.size());
  const std::vector<ItemZ> z = StandardisedMetrics(p);
  std::vector<PowerPoint> out;
  for (int n : o.participants) {
    PowerPoint pt;
    pt.participants = n;
    pt.expression_power.assign(E, 0);
    Eigen::MatrixXd y(n, E);
    std::vector<double> col(n);
    for (int s = 0; s < o.simulations; ++s) {
      const uint64_t study_seed =
          o.seed * 2654435761ull + static_cast<uint64_t>(s) * 97ull + static_cast<uint64_t>(n);
      Random rng(study_seed ^ 0xABCDEFull);
      for (int i = 0; i < n; ++i) {
        const Observer obs = DrawObserver(o.model, study_seed, i + 1);
        for (int e = 0; e < E; ++e) {
          const double pa = PreferA(o.model, obs, z[e]);
          int k = 0;
          for (int b = 0; b < p.blocks; ++b) k += rng.Uniform() < pa;
          y(i, e) = static_cast<double>(k) / p.blocks;
        }
      }
      bool any = false;
      for (int e = 0; e < E; ++e) {
        for (int i = 0; i < n; ++i) col[i] = y(i, e);
        const bool sig = stats::OneSampleTTest(col, 0.5, stats::Tail::kGreater, 0.0).p < o.alpha;
        pt.expression_power[e] += sig;
        any |= sig;
      }
      pt.any_expression_power += any;
      // The ANOVA's F test alone (Mauchly's test is not needed for power).
      const double grand = y.mean();
      const double ss_subj = E * (y.rowwise().mean().array() - grand).square().sum();
      const double ss_cond = n * (y.colwise().mean().array() - grand).square().sum();
      const double ss_err = (y.array() - grand).square().sum() - ss_subj - ss_cond;
      const double df1 = E - 1, df2 = (E - 1.0) * (n - 1.0);
      if (ss_err > 0) {
        const double F = (ss_cond / df1) / (ss_err / df2);
        pt.anova_power += stats::FTail(F, df1, df2) < o.alpha;
      }
    }
    for (auto& v : pt.expression_power) v /= o.simulations;
    pt.anova_power /= o.simulations;
    pt.any_expression_power /= o.simulations;
    out.push_back(pt);
  }
  return out;
}

}  // namespace facestudy::simulate
