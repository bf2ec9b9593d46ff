#pragma once
// Technique B of the paper (section 3.1): a global model with two elements per complex
// expression: its compound peak shape (technique A's weights at the expression's peak
// frame applied to the basis) and the eye blink.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stimuli/solve/decompose.h"
#include "stimuli/solve/marker_basis.h"

namespace facestudy::solve {

struct TechniqueB {
  int peak_frame = 0;               // frame of maximum mean marker displacement
  Eigen::VectorXd peak_weights;     // K: technique A at the peak, the blink weight zeroed
  std::vector<std::string> labels;  // {"peak", <blink AU>} (just {"peak"} without a blink AU)
  Eigen::MatrixXd B;                // 3M x 2 (or 1): compound peak shape, blink shape
};

// Builds technique B's basis for `take` from technique A's decomposition of it. The blink
// AU (default AU45) is left out of the compound peak shape and kept as its own channel,
// so blinks are animated identically by both techniques.
TechniqueB MakeTechniqueB(const MarkerBasis& basis, const AlignedTake& take,
                          const Decomposition& technique_a, const std::string& blink_au = "AU45");

// Weights of technique B expressed on the AU basis (K x frames): peak weight x the
// compound's AU weights, plus the blink channel on the blink AU. Lets B be compared with
// the ground truth and with A on the same scale.
Eigen::MatrixXd TechniqueBAsAuWeights(const TechniqueB& b, const Decomposition& technique_b,
                                      const MarkerBasis& basis,
                                      const std::string& blink_au = "AU45");

}  // namespace facestudy::solve
