// Synthetic observations with known phase and style for estimator tests: the phase
// integrates a piecewise-constant frequency, the style switches at given times, and
// Gaussian noise of a given standard deviation is added to y = F(phi) w.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "controllers/pattern/observation_model.h"

namespace sp::estimation::testing {

struct SyntheticGait {
  std::vector<double> t, phi;          ///< time [s], true unwrapped phase [rad]
  std::vector<Eigen::VectorXd> y, w;   ///< observation and true style per sample
};

/// Piecewise-constant schedule: value[i] applies from time[i] on.
struct Schedule {
  std::vector<double> time;
  std::vector<Eigen::VectorXd> value;
  const Eigen::VectorXd& at(double t) const {
    size_t i = 0;
    while (i + 1 < time.size() && t >= time[i + 1]) ++i;
    return value[i];
  }
};

inline SyntheticGait make_gait(const pattern::ObservationModel& m, double duration, double dt,
                               const Schedule& omega, const Schedule& style, double noise_sd,
                               double phi0 = 0.0, unsigned seed = 3) {
  SyntheticGait g;
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd F(m.channels(), m.styles());
  double phi = phi0;
  for (double t = 0.0; t < duration - 1e-12; t += dt) {
    m.bases(phi, F, nullptr);
    Eigen::VectorXd w = style.at(t);
    Eigen::VectorXd y = F * w;
    for (int d = 0; d < y.size(); ++d) y(d) += noise_sd * n(gen);
    g.t.push_back(t);
    g.phi.push_back(phi);
    g.y.push_back(y);
    g.w.push_back(w);
    phi += omega.at(t)(0) * dt;
  }
  return g;
}

inline Eigen::VectorXd scalar(double v) { return Eigen::VectorXd::Constant(1, v); }

}  // namespace sp::estimation::testing
