// CoP phase observer; see cop_phase_observer.h.
#include "controllers/estimation/cop_phase_observer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "controllers/estimation/phase_metrics.h"

namespace sp::estimation {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// State layout.
enum : int { kInit, kLow, kLowRate, kBias, kPhase, kOmega, kAmp, kMeasPrev, kMeasRate, kRate,
             kMeas, kConf };

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("cop_phase: " + what);
}

}  // namespace

CopPhaseObserver::CopPhaseObserver(CopPhaseConfig cfg) : cfg_(cfg) {
  require(cfg.omega > 0 && std::isfinite(cfg.omega), "omega must be > 0");
  require(!cfg.filter || cfg.cutoff > 0, "cutoff must be > 0");
  require(cfg.lock_gain >= 0 && cfg.omega_gain >= 0, "gains must be >= 0");
  require(cfg.rate_band >= 0 && cfg.rate_band < 1, "rate_band must be in [0, 1)");
  require(cfg.omega_range >= 1, "omega_range must be >= 1");
  require(cfg.amplitude_time > 0 && cfg.stall_time > 0, "averaging times must be > 0");
  if (cfg_.highpass < 0) cfg_.highpass = cfg.omega / kTwoPi / 10.0;
}

void CopPhaseObserver::init(std::span<double> s) const {
  std::fill(s.begin(), s.begin() + state_size(), 0.0);
  s[kOmega] = cfg_.omega;
  s[kRate] = cfg_.omega;
}

bool CopPhaseObserver::update(std::span<double> s, double p, double dt, CopPhaseOutput* out) const {
  if (!(dt > 0) || !std::isfinite(dt)) return false;
  double omega = s[kOmega];
  if (!std::isfinite(p)) {  // free-run through a missing sample
    s[kPhase] += omega * dt;
    s[kRate] = omega;
    s[kConf] = 0.0;
    if (out) *out = output(s);
    return false;
  }
  if (s[kInit] == 0.0) {
    s[kLow] = p;
    s[kBias] = p;
    s[kInit] = 1.0;
  }
  // Critically damped 2nd-order low-pass as a state-variable filter (backward Euler), so that
  // the rate is the exact derivative of the filtered CoP.
  double x, v;
  if (cfg_.filter) {
    double wc = kTwoPi * cfg_.cutoff;
    s[kLowRate] = (s[kLowRate] + dt * wc * wc * (p - s[kLow])) / (1 + 2 * dt * wc + dt * dt * wc * wc);
    s[kLow] += dt * s[kLowRate];
    double wh = kTwoPi * cfg_.highpass;
    s[kBias] += (1.0 - std::exp(-wh * dt)) * (s[kLow] - s[kBias]);
    x = s[kLow] - s[kBias];
    v = s[kLowRate] - wh * x;
  } else {
    v = (p - s[kLow]) / dt;
    s[kLow] = p;
    x = p;
  }
  // Four-quadrant phase on the normalised plane (x, v / omega): x = a sin(w t) gives w t.
  double meas = std::atan2(x, v / omega);
  if (cfg_.filter && cfg_.compensate_lag) {
    meas += 2.0 * std::atan(omega / (kTwoPi * cfg_.cutoff));
    if (cfg_.highpass > 0) meas -= std::atan(kTwoPi * cfg_.highpass / omega);
  }
  double radius = std::hypot(x, v / omega);
  double period = kTwoPi / omega;
  s[kAmp] += (1.0 - std::exp(-dt / (cfg_.amplitude_time * period))) * (radius - s[kAmp]);
  // The measured phase rate: near omega while the CoP sweeps, near 0 while it saturates.
  double meas_rate = phase_difference(meas, s[kMeasPrev]) / dt;
  s[kMeasPrev] = meas;
  s[kMeasRate] += (1.0 - std::exp(-dt / cfg_.stall_time)) * (meas_rate - s[kMeasRate]);
  double moving = std::clamp(s[kMeasRate] / omega, 0.0, 1.0);
  double large = s[kAmp] > 0 ? std::clamp(radius / (0.3 * s[kAmp]), 0.0, 1.0) : 0.0;
  double conf = moving * large;
  // Phase-locked internal oscillator; its rate stays in a band around omega_hat.
  double err = std::sin(meas - s[kPhase]);
  double rate = std::clamp(omega + cfg_.lock_gain * conf * err, (1 - cfg_.rate_band) * omega,
                           (1 + cfg_.rate_band) * omega);
  s[kPhase] += rate * dt;
  s[kOmega] = std::clamp(omega + dt * cfg_.omega_gain * conf * err, cfg_.omega / cfg_.omega_range,
                         cfg_.omega * cfg_.omega_range);
  s[kRate] = rate;
  s[kMeas] = meas;
  s[kConf] = conf;
  if (out) *out = output(s);
  return true;
}

CopPhaseOutput CopPhaseObserver::output(std::span<const double> s) const {
  return {s[kPhase], s[kRate], s[kAmp], s[kMeas], s[kConf]};
}

}  // namespace sp::estimation
