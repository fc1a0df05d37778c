// The style-phase EM estimator (paper Sec. 3.2, Appendix 3): online estimation of a user's
// phase phi, phase velocity omega and style w from observed joint angles y, on the learned
// two-factor observation model y = F(phi) w.
//   E-step: an extended Kalman filter on x = (phi, omega) with A = [[1, dt], [0, 1]]
//           (NOTES.md item 4) and the filtered-form gain K = S H^T (H S H^T + R)^-1 (item 3);
//           the model error may be white (the paper) or AR(1) in time (measurement
//           differencing, see EmConfig::error_time).
//   M-step: forgetting-factor weighted least squares for w (Eqs. 31-36), regularised by a
//           weak pull toward the model's mean style.
// All changing values live in a flat block of doubles (EmLayout), so a run state or a CLI
// loop owns them and copies are cheap; the estimator object itself is configuration only.
#pragma once

#include <Eigen/Dense>
#include <span>

#include "controllers/pattern/observation_model.h"

namespace sp::estimation {

/// Parameters of the EM estimator. Units are SI (rad, s); y is in the model's units.
struct EmConfig {
  /// Process noise densities: phase [rad^2/s] and phase velocity [rad^2/s^3]; the per-step
  /// covariance is diag(q_phi, q_omega) * dt, so results do not depend on the step.
  double q_phi = 0.02;
  double q_omega = 2.0;
  /// Observation noise density [y^2 s] (the model error's power spectral density at low
  /// frequency). White error (error_time = 0): the per-step covariance is (r / dt) I. Large
  /// on purpose: the error is a misfit of the pattern that lasts, not sensor noise, and the
  /// filter must not chase it. The defaults of r, error_time and forget_time were chosen by
  /// nested validation on the running data (docs/estimation-results.md: error_time is the
  /// identified correlation time of the model error of held-out training runners, r and
  /// forget_time the best grid setting on them; the held-out runners take no part).
  double r = 0.3;
  /// Correlation time of the model error [s]: the misfit of a learned pattern against a
  /// user it was not learned on lasts a good part of a step. 0: white error (the paper's R).
  /// > 0: an AR(1) (Ornstein-Uhlenbeck) error v_k = a v_{k-1} + u_k, a = exp(-dt /
  /// error_time), of stationary variance r / (2 error_time); the E-step then works on the
  /// whitened observation y_k - a y_{k-1} (measurement differencing, Bryson and Henrikson
  /// 1968), so a lasting misfit is not counted as fresh evidence at every sample.
  double error_time = 0.08;
  /// Forgetting time constant of the M-step [s]; lambda per step = exp(-dt / forget_time).
  /// Set lambda > 0 to give the per-step factor directly instead (the paper's lambda).
  double forget_time = 0.3;
  double lambda = 0.0;
  /// Strength of the pull of w toward the mean style, relative to trace(<F^T F>) / J.
  double style_pull = 0.1;
  /// Initial state and its standard deviations. With omega0_from_model, the initial omega is
  /// the middle of the frequency range the model was trained on (learned models record it;
  /// model_frequency.h) and omega0 only the fallback: the EKF converges in omega only from
  /// nearby, so a 11 rad/s walker started at 6 rad/s stays at a wrong frequency.
  double phi0 = 0.0, omega0 = 6.0;
  bool omega0_from_model = true;
  double sd_phi0 = 1.0, sd_omega0 = 3.0;
  /// Guard band for omega [rad/s]: keeps omega from collapsing to 0 or running away.
  double omega_min = 1.5, omega_max = 25.0;
  /// Prediction horizon for phase_pred and the predicted pattern [s] (paper Eq. 12).
  double predict_horizon = 0.0;
  /// Largest phase correction of one update [rad] (keeps the EKF local).
  double max_phase_step = 0.5;
  /// Global phase acquisition: grid search at the first sample, and a periodic check of
  /// phase-offset hypotheses that re-locks when the estimate has slipped by a whole lobe.
  bool acquire = true;
  int hypotheses = 16;            ///< offsets 2 pi k / hypotheses, k = 1..hypotheses-1
  int check_every = 6;            ///< steps between hypothesis evaluations
  double hypothesis_time = 0.4;   ///< averaging time of the hypothesis residuals [s]
  double switch_ratio = 0.5;      ///< jump when an offset fits this much better
  double min_hold = 0.6;          ///< time between jumps [s]
  /// Converged: sd(phi) below converge_sd [rad] and (with acquisition) the averaged residual
  /// at the current phase below converge_residual times that of the worst phase offset.
  double converge_sd = 0.3;
  double converge_residual = 0.25;
  /// Outlier gate (innovation gating): a sample whose normalised innovation squared
  /// nu^T S^-1 nu (S = H P H^T + R, the predicted covariance of the innovation nu) exceeds
  /// the chi-square quantile of D degrees of freedom at gate_sigma standard normal deviations
  /// (Wilson-Hilferty; 6 sigma, a tail of 1e-9: 72 for D = 13) is rejected: the filter only
  /// predicts, the style, the previous-sample memory and the phase hypotheses do not see it.
  /// A sensor glitch (a -999999 sentinel, a 1e10 spike) so costs one sample instead of the
  /// trial. 0 switches the gate off.
  double gate_sigma = 6.0;
  /// After this long with every sample rejected [s] the data may have changed rather than
  /// glitched: the estimator restarts (phase search, mean style, wide covariance) at every
  /// sample until one passes the gate against the restarted state, so a lasting change is
  /// followed while a sentinel that goes on (a dropout) stays rejected.
  double gate_reset_time = 0.5;
};

/// Offsets of every quantity in the flat state block of one estimator.
struct EmLayout {
  int D = 0, J = 0, G = 0;
  int phi = 0, omega = 1, p00 = 2, p01 = 3, p11 = 4;
  int w = 5, A = 0, b = 0, eta = 0, time = 0, init = 0, last_jump = 0, res = 0, checks = 0, steps = 0,
      hyp = 0, converged = 0, size = 0;
  /// The previous sample for the whitened (AR(1)) update: a flag, y_{k-1}, the prediction
  /// F(phi_{k-1}) w and its phase derivative dF(phi_{k-1}) w at the corrected phase.
  int has_prev = 0, prev_y = 0, prev_yhat = 0, prev_h = 0;
  /// Time since the last accepted sample while samples are being rejected by the gate [s].
  int rejected_time = 0;
  EmLayout(int channels, int styles, int hypotheses);
};

/// Everything one update produces (a snapshot; the state block holds the rest).
struct EmOutput {
  double phase = 0.0;          ///< unwrapped phase [rad]
  double omega = 0.0;          ///< [rad/s]
  double phase_pred = 0.0;     ///< phase + omega * horizon, unwrapped [rad]
  double var_phase = 0.0, var_omega = 0.0, cov_phase_omega = 0.0;
  bool converged = false;
  double nis = 0.0;            ///< normalised innovation squared of this sample (see gate_sigma)
  bool rejected = false;       ///< this sample was rejected as an outlier (the state only predicted)
  bool reacquired = false;     ///< re-acquired after gate_reset_time of rejected samples
};

/// Scratch matrices for one update; reused so that updates do not allocate.
struct EmWorkspace {
  Eigen::MatrixXd F, dF, A;
  Eigen::VectorXd yhat, h, e, u, v, b, w;
  Eigen::LLT<Eigen::MatrixXd> llt;
  void resize(int D, int J);
};

class StylePhaseEm {
 public:
  /// The model must outlive the estimator. Throws std::invalid_argument naming the bad value.
  StylePhaseEm(const pattern::ObservationModel& model, EmConfig cfg);

  const EmLayout& layout() const { return layout_; }
  const EmConfig& config() const { return cfg_; }
  /// The initial omega init() uses [rad/s].
  double initial_omega() const { return omega0_; }
  const pattern::ObservationModel& model() const { return model_; }
  int state_size() const { return layout_.size; }
  /// The outlier gate's threshold on the normalised innovation squared (EmConfig::gate_sigma).
  double gate_threshold() const;

  /// Writes the initial state (phi0, omega0, mean style, empty sums).
  void init(std::span<double> state) const;
  /// One E-step + M-step with observation y (size D, finite) after a step dt > 0 [s].
  /// Never produces NaN: a non-finite y or dt is rejected with false and the state is kept;
  /// an outlier (EmConfig::gate_sigma) returns true with out->rejected set.
  bool update(std::span<double> state, const Eigen::Ref<const Eigen::VectorXd>& y, double dt,
              EmWorkspace& ws, EmOutput* out = nullptr) const;
  /// Reads the current output from a state block.
  EmOutput output(std::span<const double> state) const;
  /// Current style estimate (size J).
  Eigen::Map<const Eigen::VectorXd> style(std::span<const double> state) const;
  /// Predicted joint pattern F(phase_pred) w (size D) into y_pred.
  void predicted_pattern(std::span<const double> state, Eigen::Ref<Eigen::VectorXd> y_pred,
                         EmWorkspace& ws) const;

 private:
  double lambda_for(double dt) const;
  void acquire_initial_phase(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y,
                             EmWorkspace& ws) const;
  void check_hypotheses(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y,
                        double dt, EmWorkspace& ws) const;
  /// False (state only predicted) when `gate` and the sample fails the outlier gate.
  bool e_step(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y, double dt,
              EmWorkspace& ws, bool gate, double* nis) const;
  void m_step(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y, double dt,
              EmWorkspace& ws) const;
  void remember(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y,
                const EmWorkspace& ws) const;

  const pattern::ObservationModel& model_;
  EmConfig cfg_;
  EmLayout layout_;
  Eigen::VectorXd mean_style_;
  double omega0_;   // the initial omega used (see EmConfig::omega0_from_model)
};

}  // namespace sp::estimation
