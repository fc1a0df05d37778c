// A small analytic two-factor observation model for estimator tests and benchmarks:
// f_j(phi) = c_j + sum_{k=1..3} a_jk cos(k phi) + b_jk sin(k phi), per channel, with fixed
// pseudo-random coefficients; styles are perturbations of the mean style (1, 0, ..., 0).
#pragma once

#include <cmath>
#include <random>
#include <string>

#include "controllers/pattern/observation_model.h"

namespace sp::estimation::testing {

class FourierModel : public pattern::ObservationModel {
 public:
  /// D channels, J styles, `collinear` makes the last basis a copy of the first
  /// (an ill-conditioned model).
  FourierModel(int D, int J, unsigned seed = 7, bool collinear = false) : D_(D), J_(J) {
    std::mt19937 gen(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    coef_.resize(D * J, 7);
    for (int r = 0; r < D * J; ++r)
      for (int c = 0; c < 7; ++c) coef_(r, c) = n(gen) * (c == 0 ? 0.3 : 1.0 / (1 + (c - 1) / 2));
    if (collinear && J > 1)
      for (int d = 0; d < D; ++d) coef_.row(d * J + J - 1) = coef_.row(d * J);
    for (int d = 0; d < D; ++d) names_.push_back("ch" + std::to_string(d));
  }
  int channels() const override { return D_; }
  int styles() const override { return J_; }
  void bases(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const override {
    double c[4], s[4];
    for (int k = 1; k <= 3; ++k) c[k] = std::cos(k * phi), s[k] = std::sin(k * phi);
    for (int d = 0; d < D_; ++d)
      for (int j = 0; j < J_; ++j) {
        auto row = coef_.row(d * J_ + j);
        double v = row(0), dv = 0.0;
        for (int k = 1; k <= 3; ++k) {
          v += row(2 * k - 1) * c[k] + row(2 * k) * s[k];
          dv += k * (-row(2 * k - 1) * s[k] + row(2 * k) * c[k]);
        }
        F(d, j) = v;
        if (dF) (*dF)(d, j) = dv;
      }
  }
  const std::vector<std::string>& channel_names() const override { return names_; }
  Eigen::VectorXd mean_style() const override {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(J_);
    w(0) = 1.0;
    return w;
  }

 private:
  int D_, J_;
  Eigen::MatrixXd coef_;   // (D * J) x 7: constant, then (cos, sin) for harmonics 1..3
  std::vector<std::string> names_;
};

}  // namespace sp::estimation::testing
