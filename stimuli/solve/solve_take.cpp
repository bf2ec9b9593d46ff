#include "stimuli/solve/solve_take.h"

namespace facestudy::solve {

TakeSolution SolveTake(const MarkerBasis& basis, const AlignedTake& take,
                       const DecomposeOptions& options) {
  TakeSolution s;
  s.a = Decompose(basis.B, basis.aus, take, options);
  s.b_basis = MakeTechniqueB(basis, take, s.a);
  s.b = Decompose(s.b_basis.B, s.b_basis.labels, take, options);
  return s;
}

}  // namespace facestudy::solve
