// Extraction of styles and observation bases (paper Eq. 21, NOTES.md item 6): the aligned
// cycles are stacked into an S x DC matrix M = U S V^T; the style matrix W is the first J
// columns of U and the bases the first J rows of S V^T, so M ~ W B. The mean is NOT removed
// first (as in the paper): the first basis carries the mean pattern, and y = sum_j w_j f_j
// needs no offset term.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace sp::pattern {

/// The factorisation M ~ W B.
struct StyleFactorization {
  int styles = 0;                       ///< J
  Eigen::MatrixXd w;                    ///< W, S x J
  std::vector<Eigen::MatrixXd> bases;   ///< J bases, each C x D (row c = phase 2 pi c / C)
  Eigen::VectorXd singular_values;      ///< all min(S, DC) of them
  Eigen::VectorXd energy;               ///< share of sum sigma^2 per component
  double energy_kept = 0.0;             ///< sum of energy over the J kept
};

/// Stacks C x D cycles into the S x DC matrix (row s = cycle s, column d * C + c).
Eigen::MatrixXd stack_cycles(const std::vector<Eigen::MatrixXd>& cycles);

/// Factorises the cycles. J = `styles` if > 0 (capped at the rank), else the smallest J whose
/// energy share reaches `energy`.
StyleFactorization factorize(const std::vector<Eigen::MatrixXd>& cycles, double energy,
                             int styles);

}  // namespace sp::pattern
