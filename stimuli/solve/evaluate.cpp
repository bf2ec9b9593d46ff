#include "stimuli/solve/evaluate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "facestudy/common/input_error.h"
#include "facestudy/common/progress.h"
#include "facestudy/formats/ground_truth.h"
#include "stimuli/mocap/marker_file.h"
#include "stimuli/model/mesh.h"
#include "stimuli/model/obj.h"
#include "stimuli/solve/solve_take.h"

namespace facestudy::solve {

namespace fs = std::filesystem;

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The rms over frames and rows of the second difference of w (K x F).
double Jitter(const Eigen::MatrixXd& w) {
  if (w.cols() < 3) return 0;
  const Eigen::Index n = w.cols() - 2;
  const Eigen::MatrixXd d2 = w.rightCols(n) - 2 * w.middleCols(1, n) + w.leftCols(n);
  return std::sqrt(d2.squaredNorm() / static_cast<double>(d2.size()));
}

ExpressionScore Score(const std::string& name, const std::string& technique,
                      const Eigen::MatrixXd& w, const Eigen::VectorXd& residual,
                      const std::vector<std::string>& aus,
                      const std::map<std::string, std::vector<double>>& truth) {
  ExpressionScore s;
  s.name = name;
  s.technique = technique;
  const Eigen::Index frames = w.cols();
  std::vector<double> rs, rmses;
  Eigen::MatrixXd truth_w = Eigen::MatrixXd::Zero(w.rows(), frames);
  for (size_t k = 0; k < aus.size(); ++k) {
    const auto it = truth.find(aus[k]);
    if (it != truth.end() && static_cast<Eigen::Index>(it->second.size()) == frames)
      truth_w.row(static_cast<Eigen::Index>(k)) =
          Eigen::Map<const Eigen::RowVectorXd>(it->second.data(), frames);
    if (it == truth.end() || static_cast<Eigen::Index>(it->second.size()) != frames) continue;
    const Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(it->second.data(), frames);
    const Eigen::VectorXd e = w.row(static_cast<Eigen::Index>(k)).transpose();
    const Eigen::VectorXd tc = t.array() - t.mean(), ec = e.array() - e.mean();
    if (tc.norm() < 1e-9) continue;
    rs.push_back(ec.norm() < 1e-12 ? 0.0 : tc.dot(ec) / (tc.norm() * ec.norm()));
    rmses.push_back(std::sqrt((e - t).squaredNorm() / static_cast<double>(frames)));
  }
  s.aus_scored = static_cast<int>(rs.size());
  s.jitter = Jitter(w.topRows(static_cast<Eigen::Index>(aus.size())));
  s.truth_jitter = Jitter(truth_w.topRows(static_cast<Eigen::Index>(aus.size())));
  s.jitter_ratio = s.truth_jitter > 0 ? s.jitter / s.truth_jitter : 0;
  s.au_correlation_median = Median(rs);
  s.au_rmse_median = Median(rmses);
  s.residual_mm_rms = std::sqrt(residual.squaredNorm() /
                                static_cast<double>(std::max<Eigen::Index>(1, residual.size())));
  return s;
}

}  // namespace

std::string Evaluation::Table() const {
  std::string o;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%-20s %-4s %5s %10s %10s %12s %12s\n", "expression", "tech",
                "AUs", "median r", "median RMSE", "residual mm", "jitter ratio");
  o += buf;
  for (const auto& e : expressions) {
    std::snprintf(buf, sizeof buf, "%-20s %-4s %5d %10.3f %10.3f %12.3f %12.2f\n", e.name.c_str(),
                  e.technique.c_str(), e.aus_scored, e.au_correlation_median, e.au_rmse_median,
                  e.residual_mm_rms, e.jitter_ratio);
    o += buf;
  }
  std::snprintf(
      buf, sizeof buf,
      "technique A over %zu expressions: median r %.3f, median RMSE %.3f, median residual %.3f mm "
      "(marker noise %.2f mm per coordinate, %.2f mm in 3D), median jitter %.2fx the truth's\n",
      expressions.size() / 2, median_correlation_a, median_rmse_a, median_residual_a, noise_mm,
      noise_mm * std::sqrt(3.0), median_jitter_ratio_a);
  o += buf;
  return o;
}

Evaluation EvaluateOnActors(const fs::path& dir, const EvaluationOptions& options) {
  const fs::path gt_path = dir / "ground_truth.json";
  if (!fs::exists(gt_path))
    throw InputError(dir.string(), 0, "has no ground_truth.json (write one with facestudy actors)");
  const formats::GroundTruth gt = formats::ReadGroundTruth(gt_path);
  Evaluation ev;
  ev.noise_mm = gt.marker_noise_mm;
  std::vector<std::string> mocap;
  for (const auto& [label, path] : ListAuRecordings(dir / "mocap" / "basis"))
    mocap.push_back(label);
  ev.basis = CommonBasis(model::ObjFolderLabels(dir / "scan"), mocap);
  BasisOptions bo;
  bo.alignment = options.alignment;
  bo.aus = ev.basis;
  const MarkerBasis basis = BuildMarkerBasis(dir / "mocap" / "basis", bo);
  ev.warnings = basis.warnings;

  std::vector<const formats::GroundTruthRecording*> takes;
  for (const auto& r : gt.recordings)
    if (!r.single_au) takes.push_back(&r);
  Progress progress("evaluate", static_cast<int>(takes.size()), options.quiet);
  std::vector<double> ra, rmsea, resa, jita;
  for (const formats::GroundTruthRecording* r : takes) {
    const fs::path file = dir / r->file;
    AlignedTake take =
        AlignTake(mocap::ReadMarkerFile(file), file.string(), basis.reference, options.alignment);
    CheckSameMarkers(basis, take);
    const std::string& name = r->name;
    const TakeSolution solved = SolveTake(basis, take, options.decompose);
    const Decomposition& a = solved.a;
    const ExpressionScore sa = Score(name, "A", a.weights, a.residual_mm, basis.aus, r->weights);
    const TechniqueB& tb = solved.b_basis;
    const Decomposition& b = solved.b;
    const ExpressionScore sb =
        Score(name, "B", TechniqueBAsAuWeights(tb, b, basis), b.residual_mm, basis.aus, r->weights);
    ev.expressions.push_back(sa);
    ev.expressions.push_back(sb);
    ra.push_back(sa.au_correlation_median);
    rmsea.push_back(sa.au_rmse_median);
    resa.push_back(sa.residual_mm_rms);
    jita.push_back(sa.jitter_ratio);
    progress.Step(name);
  }
  ev.median_correlation_a = Median(ra);
  ev.median_rmse_a = Median(rmsea);
  ev.median_residual_a = Median(resa);
  ev.median_jitter_ratio_a = Median(jita);
  return ev;
}

}  // namespace facestudy::solve
