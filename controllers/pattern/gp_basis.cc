#include "controllers/pattern/gp_basis.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace sp::pattern {

Eigen::MatrixXd gram_matrix(const Eigen::VectorXd& phases, const GpHyper& h) {
  const Eigen::Index C = phases.size();
  Eigen::MatrixXd k(C, C);
  for (Eigen::Index p = 0; p < C; ++p)
    for (Eigen::Index q = 0; q <= p; ++q) {
      // |z_p - z_q|^2 = 2 - 2 cos(phi_p - phi_q)
      double v = h.b1 * std::exp(-h.b2 * (1.0 - std::cos(phases[p] - phases[q])));
      k(p, q) = k(q, p) = v;
    }
  k.diagonal().array() += 1.0 / h.b3;
  return k;
}

double log_marginal_likelihood(const Eigen::VectorXd& phases, const Eigen::MatrixXd& y,
                               const GpHyper& h, Eigen::Vector3d* grad) {
  const double C = static_cast<double>(y.rows()), D = static_cast<double>(y.cols());
  Eigen::MatrixXd k = gram_matrix(phases, h);
  Eigen::LLT<Eigen::MatrixXd> llt(k);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  Eigen::MatrixXd alpha = llt.solve(y);  // K^-1 Y
  double logdet = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  double lml = -0.5 * (y.array() * alpha.array()).sum() - 0.5 * D * logdet -
               0.5 * D * C * std::log(2.0 * std::numbers::pi);
  if (grad) {
    // d lml / d theta = 1/2 tr((alpha alpha^T - D K^-1) dK/dtheta)
    Eigen::MatrixXd kinv = llt.solve(Eigen::MatrixXd::Identity(y.rows(), y.rows()));
    Eigen::MatrixXd w = alpha * alpha.transpose() - D * kinv;
    Eigen::MatrixXd e = k;  // the noise-free part b1 E
    e.diagonal().array() -= 1.0 / h.b3;
    double g1 = 0.0, g2 = 0.0;
    for (Eigen::Index p = 0; p < y.rows(); ++p)
      for (Eigen::Index q = 0; q < y.rows(); ++q) {
        double d2half = 1.0 - std::cos(phases[p] - phases[q]);  // |z_p - z_q|^2 / 2
        g1 += w(p, q) * e(p, q);                   // dK/dlog b1 = b1 E
        g2 += w(p, q) * e(p, q) * (-h.b2 * d2half);  // dK/dlog b2 = -b2 |dz|^2/2 b1 E
      }
    double g3 = -w.trace() / h.b3;                 // dK/dlog b3 = -I / b3
    *grad = 0.5 * Eigen::Vector3d(g1, g2, g3);
  }
  return lml;
}

bool GpBasis::fit(const Eigen::VectorXd& phases, const Eigen::MatrixXd& y, const GpHyper& h) {
  Eigen::LLT<Eigen::MatrixXd> llt(gram_matrix(phases, h));
  if (llt.info() != Eigen::Success) return false;
  hyper_ = h;
  phases_ = phases;
  cos_ = phases.array().cos();
  sin_ = phases.array().sin();
  values_ = y;
  alpha_t_ = llt.solve(y).transpose();
  return true;
}

template <bool kDeriv>
void GpBasis::eval_impl(double phi, Eigen::Ref<Eigen::VectorXd> f,
                        Eigen::Ref<Eigen::VectorXd>* df) const {
  const double c = std::cos(phi), s = std::sin(phi);
  f.setZero();
  if constexpr (kDeriv) df->setZero();
  // Kernel values in blocks on the stack (no allocation), each block one matrix-vector product.
  constexpr Eigen::Index kBlock = 64;
  double k[kBlock], dk[kBlock];
  const Eigen::Index C = phases_.size();
  for (Eigen::Index b = 0; b < C; b += kBlock) {
    const Eigen::Index n = std::min(kBlock, C - b);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double zz = c * cos_[b + i] + s * sin_[b + i];   // cos(phi - phi_i)
      k[i] = hyper_.b1 * std::exp(-hyper_.b2 * (1.0 - zz));
      if constexpr (kDeriv) dk[i] = -hyper_.b2 * (s * cos_[b + i] - c * sin_[b + i]) * k[i];  // sin(phi - phi_i)
    }
    f.noalias() += alpha_t_.middleCols(b, n) * Eigen::Map<const Eigen::VectorXd>(k, n);
    if constexpr (kDeriv) df->noalias() += alpha_t_.middleCols(b, n) * Eigen::Map<const Eigen::VectorXd>(dk, n);
  }
}

void GpBasis::eval(double phi, Eigen::Ref<Eigen::VectorXd> f) const {
  eval_impl<false>(phi, f, nullptr);
}

void GpBasis::eval(double phi, Eigen::Ref<Eigen::VectorXd> f,
                   Eigen::Ref<Eigen::VectorXd> df) const {
  eval_impl<true>(phi, f, &df);
}

}  // namespace sp::pattern
