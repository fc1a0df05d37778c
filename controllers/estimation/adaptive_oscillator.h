// The adaptive-frequency-oscillator phase estimator (Righetti et al. 2006; Ronsse et al.
// 2011), a baseline for the style-phase EM estimator: an adaptive phase oscillator with a
// learned Fourier series of one periodic signal theta,
//   F = theta - theta_hat(phi),  theta_hat = a0 + sum_c a_c cos(c phi) + b_c sin(c phi),
//   dphi/dt = omega - nu_phi F sin(phi) / A,  domega/dt = -nu_omega F sin(phi) / A,
//   da0/dt = eta F,  da_c/dt = eta F cos(c phi),  db_c/dt = eta F sin(c phi),
// A a running amplitude of theta (Ronsse's normalisation, so the gains do not depend on the
// signal's units). The oscillator's phase has an arbitrary offset from the gait phase; the
// fundamental's phase delta = atan2(b_1, a_1) removes it (see aligned_phase).
#pragma once

#include <span>

#include "controllers/pattern/observation_model.h"

namespace sp::estimation {

/// Parameters of the adaptive oscillator. SI units.
struct AfoConfig {
  int harmonics = 4;          ///< Fourier terms of theta_hat
  double omega0 = 6.0;        ///< initial frequency [rad/s]
  double nu_phi = 10.0;       ///< phase coupling [1/s]
  double nu_omega = 10.0;     ///< frequency coupling [1/s^2]
  double eta = 2.0;           ///< learning rate of the Fourier coefficients [1/s]
  double omega_min = 1.5, omega_max = 25.0;  ///< guard band [rad/s]
  double amplitude_time = 2.0;  ///< averaging time of the amplitude [s]
};

/// What one update gives.
struct AfoOutput {
  double phase = 0.0;   ///< the oscillator's own unwrapped phase [rad]
  double omega = 0.0;   ///< [rad/s]
  double fundamental = 0.0;  ///< delta = atan2(b_1, a_1) [rad]
};

class AdaptiveOscillator {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit AdaptiveOscillator(AfoConfig cfg);
  int state_size() const { return 5 + 2 * cfg_.harmonics; }
  void init(std::span<double> state) const;
  /// One sample theta after dt > 0 (explicit Euler); a non-finite sample free-runs, false.
  bool update(std::span<double> state, double theta, double dt, AfoOutput* out = nullptr) const;
  AfoOutput output(std::span<const double> state) const;
  const AfoConfig& config() const { return cfg_; }

 private:
  AfoConfig cfg_;
};

/// Phase of the fundamental of channel `channel` of the model's mean pattern: y_c(phi) ~
/// R cos(phi - delta_m) + ...; returns delta_m [rad].
double model_fundamental_phase(const pattern::ObservationModel& model, int channel);

/// The AFO phase mapped to the model's phase: phi - delta + delta_m. The fundamental of theta
/// sits at the same place in both, so the offset needs no ground truth.
double aligned_phase(const AfoOutput& o, double model_delta);

}  // namespace sp::estimation
