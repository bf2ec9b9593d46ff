#include "runner/simulate/paper_moments.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "analysis/stats/tests.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "runner/schedule/schedule.h"

namespace facestudy::simulate {

const std::array<PaperStatistic, kPaperStatisticCount>& PaperStatistics() {
  // Curio et al. 2006, section 4 (as the analysis's paper table quotes them).
  static const std::array<PaperStatistic, kPaperStatisticCount> kStats = {{
      {"significant_expressions", "expressions preferring A (one-tailed t, p < .05)", 6, true},
      {"anova_F", "RM ANOVA F(11, 198) of expression", 2.4, true},
      {"r_duration", "r(duration, preference)", 0.782, true},
      {"r_head_speed", "r(head speed, preference)", -0.646, true},
      {"r_mesh_difference", "r(mesh difference, preference)", 0.254, true},
      {"r_male_games", "r(male, 3D games experience)", 0.601, true},
      {"r_male_graphics", "r(male, computer graphics experience)", 0.651, true},
      {"r_movies_preference", "r(animated movies experience, preference)", -0.566, true},
      {"block_trend_F", "linear trend over blocks F(1, 11)", 3.328, false},
  }};
  return kStats;
}

PaperStudySimulator::PaperStudySimulator(const protocol::Protocol& p, int participants)
    : participants_(participants), blocks_(p.blocks) {
  for (const auto& [a, b] : p.condition_pairs)
    if (a != "A" || b != "B")
      throw InputError(p.file.string(), 0,
                       "the paper's statistics need the paper's design (A against B); this "
                       "protocol compares " +
                           a + " with " + b);
  if (participants < 2)
    throw InputError(OptionField("participants"), 0, "the paper's tests need at least 2");
  const formats::StimulusManifest m = formats::ReadStimulusManifest(p.stimuli / "manifest.json");
  z_ = StandardisedMetrics(p, m);  // the manifest read once for the metrics and their z
  for (const protocol::Pair& pair : p.pairs) {
    const formats::ManifestExpression* e = m.Find(pair.expression);
    duration_.push_back(e ? e->duration_s : NAN), speed_.push_back(e ? e->head_speed_mm_s : NAN),
        mesh_.push_back(e ? e->mesh_difference_mm : NAN);
  }
  for (int i = 1; i <= participants; ++i) {
    std::vector<Trial> plan;
    for (const schedule::PlannedTrial& t :
         schedule::MakeSchedule(p, SimulatedParticipantId(i, participants))) {
      if (!t.catch_kind.empty()) continue;  // the paper's statistics are of its pairs
      size_t k = 0;
      while (k < p.pairs.size() && p.pairs[k].expression != t.expression) ++k;
      plan.push_back({static_cast<int>(k), t.block, t.index, t.a_left});
    }
    trials_.push_back(std::move(plan));
  }
}

namespace {

double R(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> a, b;
  for (size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) a.push_back(x[i]), b.push_back(y[i]);
  const stats::Correlation c = stats::Pearson(a, b);
  return c.r ? *c.r : NAN;
}

}  // namespace

StudyMoments PaperStudySimulator::Study(const ObserverModel& model, uint64_t seed) const {
  const int P = participants_, E = expressions(), B = blocks_;
  Eigen::MatrixXd chosen = Eigen::MatrixXd::Zero(P, E), count = chosen;
  Eigen::MatrixXd bchosen = Eigen::MatrixXd::Zero(E * B, P), bcount = bchosen;
  std::vector<double> male(P), games(P), graphics(P), movies(P);
  for (int i = 0; i < P; ++i) {
    const Observer o = DrawObserver(model, seed, i + 1);
    male[i] = o.male, games[i] = o.games, graphics[i] = o.graphics, movies[i] = o.movies;
    for (const Trial& t : trials_[static_cast<size_t>(i)]) {
      const double pa = PreferA(model, o, z_[static_cast<size_t>(t.item)]);
      const bool a =
          DrawResponseFrom(model, o, pa, t.a_left, seed, i + 1, t.index).left == t.a_left;
      chosen(i, t.item) += a, count(i, t.item) += 1;
      bchosen(t.item * B + t.block - 1, i) += a, bcount(t.item * B + t.block - 1, i) += 1;
    }
  }
  StudyMoments s;
  s.fill(NAN);
  const Eigen::MatrixXd pref = chosen.array() / count.array().max(1.0);
  int significant = 0;
  std::vector<double> item_mean(E), col(P);
  for (int e = 0; e < E; ++e) {
    for (int i = 0; i < P; ++i) col[i] = pref(i, e);
    const stats::OneSampleT t = stats::OneSampleTTest(col, 0.5, stats::Tail::kGreater, 0.0);
    significant += t.p < 0.05, item_mean[e] = t.mean;
  }
  s[kSignificantExpressions] = significant;
  if (E >= 2) s[kAnovaF] = stats::RepeatedMeasuresAnova(pref).F;
  s[kRDuration] = R(item_mean, duration_), s[kRHeadSpeed] = R(item_mean, speed_),
  s[kRMeshDifference] = R(item_mean, mesh_);
  std::vector<double> person_mean(P);
  for (int i = 0; i < P; ++i) person_mean[i] = pref.row(i).mean();
  s[kRMaleGames] = R(male, games), s[kRMaleGraphics] = R(male, graphics),
  s[kRMoviesPreference] = R(movies, person_mean);
  if (B >= 2) {
    Eigen::MatrixXd block_means(E, B);
    for (int e = 0; e < E; ++e)
      for (int b = 0; b < B; ++b) {
        double sum = 0;
        int n = 0;
        for (int i = 0; i < P; ++i)
          if (bcount(e * B + b, i) > 0) sum += bchosen(e * B + b, i) / bcount(e * B + b, i), ++n;
        block_means(e, b) = n ? sum / n : NAN;
      }
    if (!block_means.hasNaN()) s[kBlockTrendF] = stats::LinearTrend(block_means).F;
  }
  return s;
}

std::vector<MomentRange> SimulatedRanges(const PaperStudySimulator& sim, const ObserverModel& m,
                                         int studies, uint64_t first_seed) {
  std::vector<std::vector<double>> values(kPaperStatisticCount);
  for (int s = 0; s < studies; ++s) {
    const StudyMoments v = sim.Study(m, first_seed + static_cast<uint64_t>(s));
    for (int k = 0; k < kPaperStatisticCount; ++k)
      if (std::isfinite(v[k])) values[k].push_back(v[k]);
  }
  auto quantile = [](const std::vector<double>& x, double q) {
    const double h = (static_cast<double>(x.size()) - 1) * q;
    const size_t lo = static_cast<size_t>(std::floor(h));
    const size_t hi = std::min(x.size() - 1, lo + 1);
    return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
  };
  std::vector<MomentRange> out(kPaperStatisticCount);
  for (int k = 0; k < kPaperStatisticCount; ++k) {
    std::vector<double>& x = values[k];
    MomentRange& r = out[k];
    r.studies = static_cast<int>(x.size());
    if (x.empty()) {
      r.low = r.median = r.high = NAN;
      continue;
    }
    std::sort(x.begin(), x.end());
    r.low = quantile(x, 0.025), r.median = quantile(x, 0.5), r.high = quantile(x, 0.975);
    const double paper = PaperStatistics()[static_cast<size_t>(k)].paper;
    r.inside = paper >= r.low && paper <= r.high;
  }
  return out;
}

}  // namespace facestudy::simulate
