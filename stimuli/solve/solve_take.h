#pragma once
// One take solved with both of the paper's techniques: A on the AU marker basis, then B
// (compound peak shape + blink) built from A's peak and decomposed in turn. The one copy
// of this sequence, used by `solve`, `solve --evaluate` and the stimulus set.

#include "stimuli/solve/decompose.h"
#include "stimuli/solve/marker_basis.h"
#include "stimuli/solve/technique_b.h"

namespace facestudy::solve {

struct TakeSolution {
  Decomposition a;  // K x F weights on the AU basis
  TechniqueB b_basis;
  Decomposition b;  // 2 (or 1) x F weights on {peak, blink}
};

// Inputs: the marker basis (3M x K, mm, reference head frame) and a take aligned to its
// reference frame with the same M markers. Outputs: both decompositions, frame by frame.
TakeSolution SolveTake(const MarkerBasis& basis, const AlignedTake& take,
                       const DecomposeOptions& options = {});

}  // namespace facestudy::solve
