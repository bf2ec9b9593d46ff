#include "stimuli/solve/technique_b.h"

#include <algorithm>

namespace facestudy::solve {

namespace {
int IndexOf(const std::vector<std::string>& v, const std::string& s) {
  auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}
}  // namespace

TechniqueB MakeTechniqueB(const MarkerBasis& basis, const AlignedTake& take, const Decomposition& a,
                          const std::string& blink_au) {
  TechniqueB b;
  Eigen::Index peak;
  MeanDisplacement(take).maxCoeff(&peak);
  b.peak_frame = static_cast<int>(peak);
  b.peak_weights = a.weights.col(peak);
  const int blink = IndexOf(basis.aus, blink_au);
  if (blink >= 0) b.peak_weights[blink] = 0.0;
  b.labels = {"peak"};
  b.B.resize(basis.B.rows(), blink >= 0 ? 2 : 1);
  b.B.col(0) = basis.B * b.peak_weights;
  if (blink >= 0) {
    b.labels.push_back(blink_au);
    b.B.col(1) = basis.B.col(blink);
  }
  return b;
}

Eigen::MatrixXd TechniqueBAsAuWeights(const TechniqueB& b, const Decomposition& tb,
                                      const MarkerBasis& basis, const std::string& blink_au) {
  Eigen::MatrixXd w = b.peak_weights * tb.weights.row(0);
  const int blink = IndexOf(basis.aus, blink_au);
  if (blink >= 0 && tb.weights.rows() > 1) w.row(blink) = tb.weights.row(1);
  return w;
}

}  // namespace facestudy::solve
