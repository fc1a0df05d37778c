// Phase of a periodic centre-of-pressure signal (paper Eq. 13 with NOTES.md item 5): the
// four-quadrant phase on the normalised phase plane (p, pdot / omega), made robust to CoP
// saturation (PITFALLS.md "CoP coupling window"). The measured phase drives an internal
// phase-locked oscillator whose rate stays within a band around the adapted frequency, so the
// output keeps moving when the CoP sits on a foot edge and the measured phase stalls.
#pragma once

#include <span>

namespace sp::estimation {

/// Parameters of the CoP phase observer. SI units (rad, s, Hz where stated).
struct CopPhaseConfig {
  double omega = 6.28;         ///< frequency guess [rad/s]
  bool filter = true;          ///< low-pass p (2nd order, critically damped) and high-pass it
  double cutoff = 8.0;         ///< low-pass cutoff [Hz]
  double highpass = -1.0;      ///< bias-removal cutoff [Hz]; < 0: omega / (2 pi) / 10; 0: off
  bool compensate_lag = true;  ///< add back the filters' phase shift at the current frequency
  double lock_gain = 8.0;      ///< pull of the internal oscillator toward the measured phase [1/s]
  double omega_gain = 4.0;     ///< frequency adaptation gain [1/s^2]
  double rate_band = 0.5;      ///< output rate stays in [1 - band, 1 + band] * omega_hat
  double omega_range = 3.0;    ///< omega_hat stays in [omega / range, omega * range]
  double amplitude_time = 2.0; ///< averaging time of the amplitude, in periods of omega
  double stall_time = 0.1;     ///< averaging time of the measured phase rate [s]
};

/// What one update gives.
struct CopPhaseOutput {
  double phase = 0.0;       ///< unwrapped phase [rad], increasing with time
  double rate = 0.0;        ///< its rate [rad/s]
  double amplitude = 0.0;   ///< amplitude of the (filtered, bias-free) CoP [m]
  double measured = 0.0;    ///< the raw four-quadrant phase of this sample [rad]
  double confidence = 0.0;  ///< 0..1: how much the measurement steered the oscillator
};

class CopPhaseObserver {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit CopPhaseObserver(CopPhaseConfig cfg);
  /// Size of the flat state block.
  static constexpr int state_size() { return 12; }
  /// Initial state (phase 0, omega guess).
  void init(std::span<double> state) const;
  /// One sample p of the CoP after a step dt > 0; a non-finite p or dt is ignored (the
  /// oscillator free-runs) and false is returned.
  bool update(std::span<double> state, double p, double dt, CopPhaseOutput* out = nullptr) const;
  /// The current output without a new sample.
  CopPhaseOutput output(std::span<const double> state) const;
  const CopPhaseConfig& config() const { return cfg_; }

 private:
  CopPhaseConfig cfg_;
};

}  // namespace sp::estimation
