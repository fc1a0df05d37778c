// One observation basis as a Gaussian process over z = (cos phi, sin phi) (paper Appendix 1):
// kernel k(z_p, z_q) = b1 exp(-b2 / 2 |z_p - z_q|^2) + delta_pq / b3, the D channels of the
// basis independent with a shared kernel. Gives the log marginal likelihood with its analytic
// gradient, and the predictive mean f(phi) = Y^T K^-1 k(phi) with its analytic d f / d phi.
#pragma once

#include <Eigen/Dense>

namespace sp::pattern {

/// Kernel hyperparameters (all > 0).
struct GpHyper {
  double b1 = 1.0;   ///< signal variance
  double b2 = 1.0;   ///< inverse squared length scale on the unit circle of z
  double b3 = 1.0;   ///< noise precision (1 / noise variance)
};

/// Gram matrix K (C x C) of the training phases, noise included.
Eigen::MatrixXd gram_matrix(const Eigen::VectorXd& phases, const GpHyper& h);

/// log p(Y | phases, h) for Y (C x D); if grad is not null, its gradient with respect to
/// (log b1, log b2, log b3). Returns -infinity when K is not positive definite.
double log_marginal_likelihood(const Eigen::VectorXd& phases, const Eigen::MatrixXd& y,
                               const GpHyper& h, Eigen::Vector3d* grad);

/// A fitted basis: the posterior mean of the GP and its phase derivative.
class GpBasis {
 public:
  GpBasis() = default;
  /// Conditions the GP on (phases, y) with hyperparameters h; false if K is not positive
  /// definite.
  bool fit(const Eigen::VectorXd& phases, const Eigen::MatrixXd& y, const GpHyper& h);
  /// f(phi) (size D). No allocation.
  void eval(double phi, Eigen::Ref<Eigen::VectorXd> f) const;
  /// f(phi) and d f / d phi (size D each). No allocation.
  void eval(double phi, Eigen::Ref<Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> df) const;
  /// Channels D.
  int channels() const { return static_cast<int>(alpha_t_.rows()); }
  /// Training values (C x D) and phases (C), as stored in a model file.
  const Eigen::MatrixXd& values() const { return values_; }
  const Eigen::VectorXd& phases() const { return phases_; }
  const GpHyper& hyper() const { return hyper_; }

 private:
  template <bool kDeriv>
  void eval_impl(double phi, Eigen::Ref<Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd>* df) const;
  GpHyper hyper_;
  Eigen::VectorXd phases_, cos_, sin_;
  Eigen::MatrixXd values_;    // C x D
  Eigen::MatrixXd alpha_t_;   // D x C: (K^-1 Y)^T, column c weighs k(phi, phase_c)
};

}  // namespace sp::pattern
