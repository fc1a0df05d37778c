// Adaptive-frequency-oscillator phase estimator; see adaptive_oscillator.h.
#include "controllers/estimation/adaptive_oscillator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sp::estimation {
namespace {

enum : int { kPhase, kOmega, kAmp, kInit, kA0, kCoef };  // then a_c, b_c for c = 1..M

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("afo: " + what);
}

}  // namespace

AdaptiveOscillator::AdaptiveOscillator(AfoConfig cfg) : cfg_(cfg) {
  require(cfg.harmonics >= 1 && cfg.harmonics <= 20, "harmonics must be in 1..20");
  require(cfg.omega_min > 0 && cfg.omega_min < cfg.omega_max, "need 0 < omega_min < omega_max");
  require(cfg.omega0 >= cfg.omega_min && cfg.omega0 <= cfg.omega_max, "omega0 outside the guard band");
  require(cfg.nu_phi >= 0 && cfg.nu_omega >= 0 && cfg.eta >= 0, "gains must be >= 0");
  require(cfg.amplitude_time > 0, "amplitude_time must be > 0");
}

void AdaptiveOscillator::init(std::span<double> s) const {
  std::fill(s.begin(), s.begin() + state_size(), 0.0);
  s[kOmega] = cfg_.omega0;
}

bool AdaptiveOscillator::update(std::span<double> s, double theta, double dt, AfoOutput* out) const {
  if (!(dt > 0) || !std::isfinite(dt)) return false;
  double phi = s[kPhase], omega = s[kOmega];
  if (!std::isfinite(theta)) {
    s[kPhase] = phi + omega * dt;
    if (out) *out = output(s);
    return false;
  }
  const int M = cfg_.harmonics;
  if (s[kInit] == 0.0) {
    s[kA0] = theta;
    s[kInit] = 1.0;
  }
  double est = s[kA0];
  for (int c = 1; c <= M; ++c)
    est += s[kCoef + 2 * (c - 1)] * std::cos(c * phi) + s[kCoef + 2 * (c - 1) + 1] * std::sin(c * phi);
  double F = theta - est;
  // Running amplitude of theta around its mean (RMS * sqrt 2), floored to stay finite.
  double dev = theta - s[kA0];
  double k = 1.0 - std::exp(-dt / cfg_.amplitude_time);
  s[kAmp] += k * (2.0 * dev * dev - s[kAmp]);
  double amp = std::sqrt(std::max(s[kAmp], 1e-12));
  double Fn = F / amp;
  s[kPhase] = phi + dt * (omega - cfg_.nu_phi * Fn * std::sin(phi));
  s[kOmega] = std::clamp(omega - dt * cfg_.nu_omega * Fn * std::sin(phi), cfg_.omega_min, cfg_.omega_max);
  s[kA0] += dt * cfg_.eta * F;
  for (int c = 1; c <= M; ++c) {
    s[kCoef + 2 * (c - 1)] += dt * cfg_.eta * F * std::cos(c * phi);
    s[kCoef + 2 * (c - 1) + 1] += dt * cfg_.eta * F * std::sin(c * phi);
  }
  if (out) *out = output(s);
  return true;
}

AfoOutput AdaptiveOscillator::output(std::span<const double> s) const {
  return {s[kPhase], s[kOmega], std::atan2(s[kCoef + 1], s[kCoef])};
}

double model_fundamental_phase(const pattern::ObservationModel& model, int channel) {
  const int n = 256;
  Eigen::MatrixXd F(model.channels(), model.styles());
  Eigen::VectorXd w = model.mean_style();
  double a = 0, b = 0;
  for (int i = 0; i < n; ++i) {
    double phi = 2.0 * std::numbers::pi * i / n;
    model.bases(phi, F, nullptr);
    double y = F.row(channel).dot(w);
    a += y * std::cos(phi);
    b += y * std::sin(phi);
  }
  return std::atan2(b, a);
}

double aligned_phase(const AfoOutput& o, double model_delta) {
  return o.phase - o.fundamental + model_delta;
}

}  // namespace sp::estimation
