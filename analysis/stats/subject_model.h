#pragma once
// The subject model of Li, Bampis, Janowski and Katsavounidis (2020), "A simple model for
// subject behavior in subjective experiments", which ITU-T P.913 (06/2021) took up and
// Netflix's sureal fits: each rating is the stimulus's true quality shifted by the
// observer's bias, with noise of the observer's inconsistency,
//   u[i,j] = psi[j] + delta[i] + nu[i] X,   X ~ N(0, 1),
// observer i = 0..I-1, stimulus j = 0..J-1 (an item x condition). The biases sum to 0 (else
// psi and delta trade off). Li and Bampis's earlier model added each content's ambiguity
// phi[c] Y; with every observer rating every content its variance nu[i]^2 + phi[c]^2 lets
// any constant move from every nu^2 to every phi^2 unchanged (the likelihood has a ridge),
// so it is left out: what an item adds to the spread is read from the ratings themselves.
// Fitted by maximum likelihood with Li et al.'s alternating projection (each block of
// parameters at its maximum given the others, until nothing moves). 95 % intervals from the
// inverse of the observed information (the exact Hessian; the biases' sum held at 0 by a
// stiff penalty): psi and delta symmetric, nu on the log scale (exp(log nu +- 1.96 se)).

#include <vector>

namespace facestudy::stats {

struct SubjectRating {
  int observer = 0, stimulus = 0;  // 0-based
  double value = 0;                // the rating's unit
};

struct Estimate {
  double value = 0, se = 0, ci_low = 0, ci_high = 0;
};

struct SubjectModelFit {
  std::vector<Estimate> quality;        // J: psi, the stimulus's quality (the rating's unit)
  std::vector<Estimate> bias;           // I: delta (sums to 0)
  std::vector<Estimate> inconsistency;  // I: nu (sd, the rating's unit)
  double log_likelihood = 0;
  int iterations = 0;
  bool converged = false;
};

// The fit of `ratings` over `observers` x `stimuli` (any subset rated, repeats allowed).
// Throws std::invalid_argument for an index out of range, fewer than 2 observers, a
// stimulus without a rating, or an observer with fewer than 2.
SubjectModelFit FitSubjectModel(const std::vector<SubjectRating>& ratings, int observers,
                                int stimuli);

}  // namespace facestudy::stats
