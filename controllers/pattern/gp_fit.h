// Hyperparameters of a GP basis by maximising the log marginal likelihood (NLopt L-BFGS on
// log b1, log b2, log b3 with the analytic gradient), with several restarts.
#pragma once

#include <cstdint>

#include "controllers/pattern/gp_basis.h"

namespace sp::pattern {

/// Settings of the optimisation.
struct GpFitOptions {
  int restarts = 4;           ///< starts besides the deterministic first one
  uint64_t seed = 1;          ///< for the restart points (reproducible files)
  int max_evaluations = 300;  ///< per start
};

/// The best hyperparameters found.
struct GpFitResult {
  GpHyper hyper;
  double log_ml = 0.0;        ///< log marginal likelihood at hyper
  int evaluations = 0;        ///< over all starts
};

/// Maximises log p(y | phases, h) over h within bounds relative to the data's variance v:
/// b1 in [1e-4 v, 1e4 v], b2 in [1e-2, 1e4], noise variance 1/b3 in [1e-8 v, v].
GpFitResult fit_hyperparameters(const Eigen::VectorXd& phases, const Eigen::MatrixXd& y,
                                const GpFitOptions& opt);

}  // namespace sp::pattern
