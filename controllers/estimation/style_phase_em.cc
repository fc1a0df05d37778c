// The style-phase EM estimator: E-step (EKF on phase and phase velocity) and M-step
// (forgetting-factor least squares for the style). See style_phase_em.h.
#include "controllers/estimation/style_phase_em.h"

#include "controllers/estimation/model_frequency.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sp::estimation {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kAcquireGrid = 64;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("StylePhaseEm: " + what);
}

bool finite(const Eigen::Ref<const Eigen::VectorXd>& v) { return v.allFinite(); }

}  // namespace

EmLayout::EmLayout(int channels, int styles, int hypotheses) : D(channels), J(styles), G(hypotheses) {
  A = w + J;
  b = A + J * J;
  eta = b + J;
  time = eta + 1;
  init = time + 1;
  last_jump = init + 1;
  res = last_jump + 1;
  checks = res + 1;
  steps = checks + 1;
  converged = steps + 1;
  hyp = converged + 1;
  has_prev = hyp + G;
  prev_y = has_prev + 1;
  prev_yhat = prev_y + D;
  prev_h = prev_yhat + D;
  rejected_time = prev_h + D;
  size = rejected_time + 1;
}

void EmWorkspace::resize(int D, int J) {
  if (F.rows() == D && F.cols() == J) return;
  F.resize(D, J);
  dF.resize(D, J);
  A.resize(J, J);
  yhat.resize(D);
  h.resize(D);
  e.resize(D);
  u.resize(D);
  v.resize(D);
  b.resize(J);
  w.resize(J);
  // Allocate the factorisation once (compute sets its status; the LLT(J) constructor leaves
  // m_info uninitialised, which a move-assignment then reads: UBSan, issue 16).
  llt.compute(Eigen::MatrixXd::Identity(J, J));
}

StylePhaseEm::StylePhaseEm(const pattern::ObservationModel& model, EmConfig cfg)
    : model_(model), cfg_(cfg), layout_(model.channels(), model.styles(), std::max(cfg.hypotheses, 2)) {
  require(model.channels() > 0 && model.styles() > 0, "the model has no channels or styles");
  require(cfg.q_phi >= 0 && cfg.q_omega >= 0, "Q must be >= 0");
  require(cfg.r > 0 && std::isfinite(cfg.r), "R must be > 0");
  require(cfg.error_time >= 0 && std::isfinite(cfg.error_time), "error_time must be >= 0");
  require(cfg.lambda >= 0 && cfg.lambda <= 1, "lambda must be in [0, 1]");
  require(cfg.lambda > 0 || cfg.forget_time > 0, "forget_time must be > 0 when lambda is not set");
  require(cfg.omega_min > 0 && cfg.omega_min < cfg.omega_max, "need 0 < omega_min < omega_max");
  require(cfg.omega0 >= cfg.omega_min && cfg.omega0 <= cfg.omega_max,
          "initial omega " + std::to_string(cfg.omega0) + " rad/s is outside [omega_min, omega_max]");
  require(cfg.sd_phi0 > 0 && cfg.sd_omega0 > 0, "initial standard deviations must be > 0");
  require(cfg.hypotheses >= 2 && cfg.check_every >= 1, "hypotheses >= 2 and check_every >= 1");
  require(cfg.max_phase_step > 0, "max_phase_step must be > 0");
  require(cfg.gate_sigma >= 0 && std::isfinite(cfg.gate_sigma), "gate_sigma must be >= 0");
  require(cfg.gate_reset_time > 0 && std::isfinite(cfg.gate_reset_time), "gate_reset_time must be > 0");
  mean_style_ = model.mean_style();
  omega0_ = cfg.omega0_from_model ? initial_frequency(model, cfg.omega0, cfg.omega_min, cfg.omega_max)
                                  : cfg.omega0;
  require(mean_style_.size() == model.styles() && mean_style_.allFinite(),
          "the model's mean style has the wrong size or is not finite");
}

double StylePhaseEm::lambda_for(double dt) const {
  return cfg_.lambda > 0 ? cfg_.lambda : std::exp(-dt / cfg_.forget_time);
}

void StylePhaseEm::init(std::span<double> s) const {
  const EmLayout& L = layout_;
  std::fill(s.begin(), s.begin() + L.size, 0.0);
  s[L.phi] = cfg_.phi0;
  s[L.omega] = omega0_;
  s[L.p00] = cfg_.sd_phi0 * cfg_.sd_phi0;
  s[L.p11] = cfg_.sd_omega0 * cfg_.sd_omega0;
  for (int j = 0; j < L.J; ++j) s[L.w + j] = mean_style_[j];
  s[L.last_jump] = -1e9;
}

bool StylePhaseEm::update(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y,
                          double dt, EmWorkspace& ws, EmOutput* out) const {
  if (y.size() != model_.channels() || !finite(y) || !(dt > 0) || !std::isfinite(dt)) return false;
  ws.resize(model_.channels(), model_.styles());
  const EmLayout& L = layout_;
  // Rejected for gate_reset_time: the data may have changed rather than glitched. Start over
  // (phase search, mean style, wide covariance) at every sample until one passes the gate
  // against the restarted state; a sentinel that goes on fits no phase and stays rejected.
  const bool resetting = cfg_.gate_sigma > 0 && s[L.rejected_time] >= cfg_.gate_reset_time;
  if (resetting) {
    s[L.init] = 0.0;
    s[L.p00] = cfg_.sd_phi0 * cfg_.sd_phi0;
    s[L.p11] = cfg_.sd_omega0 * cfg_.sd_omega0;
    s[L.p01] = 0.0;
    for (int j = 0; j < L.J; ++j) s[L.w + j] = mean_style_[j];
    s[L.eta] = 0.0;
    s[L.has_prev] = 0.0;
  }
  if (cfg_.acquire && s[L.init] == 0.0) acquire_initial_phase(s, y, ws);
  s[L.init] = 1.0;
  double nis = 0.0;
  const bool accepted = e_step(s, y, dt, ws, cfg_.gate_sigma > 0, &nis);
  if (accepted) {
    s[L.rejected_time] = 0.0;
    m_step(s, y, dt, ws);
    remember(s, y, ws);
    if (cfg_.acquire) check_hypotheses(s, y, dt, ws);
  } else {
    s[L.rejected_time] += dt;
    s[L.has_prev] = 0.0;   // the next whitened difference would span the outlier
    s[L.steps] += 1;       // keep the hypothesis check on its schedule
  }
  s[L.time] += dt;
  bool fits = !cfg_.acquire || s[L.checks] == 0 || s[L.res] < cfg_.converge_residual;
  s[L.converged] = accepted && s[L.p00] < cfg_.converge_sd * cfg_.converge_sd && fits ? 1.0 : 0.0;
  if (out) {
    *out = output(s);
    out->nis = nis;
    out->rejected = !accepted;
    out->reacquired = resetting && accepted;
  }
  return true;
}

double StylePhaseEm::gate_threshold() const {
  // Wilson-Hilferty: the chi-square(k) quantile at z standard deviations.
  const double k = model_.channels(), z = cfg_.gate_sigma;
  const double c = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - c + z * std::sqrt(c), 3);
}

void StylePhaseEm::acquire_initial_phase(std::span<double> s,
                                         const Eigen::Ref<const Eigen::VectorXd>& y,
                                         EmWorkspace& ws) const {
  double best = INFINITY, best_phi = s[layout_.phi];
  for (int k = 0; k < kAcquireGrid; ++k) {
    double phi = kTwoPi * k / kAcquireGrid;
    model_.bases(phi, ws.F, nullptr);
    double r = (y - ws.F * mean_style_).squaredNorm();
    if (r < best) best = r, best_phi = phi;
  }
  s[layout_.phi] = best_phi;
  s[layout_.p00] = std::pow(kTwoPi / kAcquireGrid, 2);
  s[layout_.has_prev] = 0.0;
}

bool StylePhaseEm::e_step(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y,
                          double dt, EmWorkspace& ws, bool gate, double* nis) const {
  const EmLayout& L = layout_;
  Eigen::Map<const Eigen::VectorXd> w(&s[L.w], L.J);
  // Prediction (Eqs. 25-26) with A = [[1, dt], [0, 1]] and Q * dt.
  double phi = s[L.phi] + s[L.omega] * dt, omega = s[L.omega];
  double p00 = s[L.p00] + 2 * dt * s[L.p01] + dt * dt * s[L.p11] + cfg_.q_phi * dt;
  double p01 = s[L.p01] + dt * s[L.p11];
  double p11 = s[L.p11] + cfg_.q_omega * dt;
  // Linearised observation (Eq. 29): H = [dF(phi) w, 0].
  model_.bases(phi, ws.F, &ws.dF);
  ws.yhat.noalias() = ws.F * w;
  ws.h.noalias() = ws.dF * w;
  ws.e = y - ws.yhat;
  // Update (Eqs. 27-28, gain per NOTES.md item 3) for an observation matrix H = [h0 h1]
  // (D x 2) and R = rk I: K = P H' (H P H' + rk I)^-1 = (I + P G)^-1 P H' / rk with
  // G = H'H / rk (2 x 2), so the update costs O(D), not a D x D inverse.
  //  - white error: innovation y - F(phi) w, h0 = dF(phi) w, h1 = 0, rk = r / dt;
  //  - AR(1) error v_k = a v_{k-1} + u_k (EmConfig::error_time): the whitened observation
  //    y_k - a y_{k-1} has white noise u_k, var(u) = r (1 - a^2) / (2 error_time), and is
  //    predicted by F(phi) w - a F(phi_{k-1}) w with phi_{k-1} = phi - omega dt, so
  //    h0 = dF(phi) w - a h_prev and h1 = a dt h_prev (h_prev = dF(phi_{k-1}) w).
  double g00, g01 = 0.0, g11 = 0.0, z0, z1 = 0.0, nu2;   // nu2 = |nu|^2 / rk
  if (cfg_.error_time > 0 && s[L.has_prev] != 0.0) {
    Eigen::Map<const Eigen::VectorXd> prev_y(&s[L.prev_y], L.D), prev_yhat(&s[L.prev_yhat], L.D),
        prev_h(&s[L.prev_h], L.D);
    const double a = std::exp(-dt / cfg_.error_time);
    const double inv_r = 2.0 * cfg_.error_time / (cfg_.r * (1.0 - a * a));
    ws.v.noalias() = ws.e - a * (prev_y - prev_yhat);   // whitened innovation
    ws.u.noalias() = ws.h - a * prev_h;                  // h0
    const double c = a * dt;                             // h1 = c h_prev
    g00 = ws.u.squaredNorm() * inv_r;
    g01 = c * ws.u.dot(prev_h) * inv_r;
    g11 = c * c * prev_h.squaredNorm() * inv_r;
    z0 = ws.u.dot(ws.v) * inv_r;
    z1 = c * prev_h.dot(ws.v) * inv_r;
    nu2 = ws.v.squaredNorm() * inv_r;
  } else {
    const double inv_r = dt / cfg_.r;
    g00 = ws.h.squaredNorm() * inv_r;
    z0 = ws.h.dot(ws.e) * inv_r;
    nu2 = ws.e.squaredNorm() * inv_r;
  }
  // M = I + P G; posterior covariance M^-1 P, correction M^-1 P z (z = H' nu / rk).
  const double m00 = 1.0 + p00 * g00 + p01 * g01, m01 = p00 * g01 + p01 * g11;
  const double m10 = p01 * g00 + p11 * g01, m11 = 1.0 + p01 * g01 + p11 * g11;
  const double det = m00 * m11 - m01 * m10;   // >= 1: det(I + P G) with P, G >= 0
  const double c0 = p00 * z0 + p01 * z1, c1 = p01 * z0 + p11 * z1;
  double dphi = (m11 * c0 - m01 * c1) / det, domega = (m00 * c1 - m10 * c0) / det;
  // Normalised innovation squared nu^T S^-1 nu, S = H P H^T + rk I. By the matrix inversion
  // lemma S^-1 = (I - H M^-1 P H^T / rk) / rk, so it is |nu|^2 / rk - z^T (dphi, domega): no
  // D x D matrix. Non-finite (an overflowing sample) counts as failing the gate.
  *nis = nu2 - (z0 * dphi + z1 * domega);
  if (gate && !(*nis <= gate_threshold())) {
    s[L.phi] = phi;   // prediction only
    s[L.omega] = std::clamp(omega, cfg_.omega_min, cfg_.omega_max);
    s[L.p00] = p00;
    s[L.p01] = p01;
    s[L.p11] = p11;
    if (!std::isfinite(*nis)) *nis = INFINITY;
    return false;
  }
  double limit = cfg_.max_phase_step;
  if (std::abs(dphi) > limit) {
    double scale = limit / std::abs(dphi);
    dphi *= scale;
    domega *= scale;
  }
  double n00 = (m11 * p00 - m01 * p01) / det, n01 = (m11 * p01 - m01 * p11) / det;
  double n11 = (m00 * p11 - m10 * p01) / det;
  // Keep the covariance symmetric positive definite.
  const double eps = 1e-12;
  if (!(n00 > eps) || !(n11 > eps) || !std::isfinite(n01)) {
    n00 = std::max(std::isfinite(n00) ? n00 : 0.0, cfg_.q_phi * dt + eps);
    n11 = std::max(std::isfinite(n11) ? n11 : 0.0, cfg_.q_omega * dt + eps);
    n01 = 0.0;
  }
  double cmax = std::sqrt(n00 * n11) * (1.0 - 1e-9);
  n01 = std::clamp(n01, -cmax, cmax);
  s[L.phi] = phi + dphi;
  s[L.omega] = std::clamp(omega + domega, cfg_.omega_min, cfg_.omega_max);
  s[L.p00] = n00;
  s[L.p01] = n01;
  s[L.p11] = n11;
  // First-order move of the bases and the prediction to the corrected phase, used by the
  // M-step and the next whitened update (fast path: no second evaluation of the model).
  ws.F += dphi * ws.dF;
  ws.yhat += dphi * ws.h;
  return true;
}

void StylePhaseEm::remember(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y,
                            const EmWorkspace& ws) const {
  const EmLayout& L = layout_;
  if (!(cfg_.error_time > 0)) return;
  std::copy(y.data(), y.data() + L.D, s.begin() + L.prev_y);
  std::copy(ws.yhat.data(), ws.yhat.data() + L.D, s.begin() + L.prev_yhat);
  std::copy(ws.h.data(), ws.h.data() + L.D, s.begin() + L.prev_h);
  s[L.has_prev] = 1.0;
}

void StylePhaseEm::m_step(std::span<double> s, const Eigen::Ref<const Eigen::VectorXd>& y,
                          double dt, EmWorkspace& ws) const {
  const EmLayout& L = layout_;
  const int J = L.J;
  Eigen::Map<Eigen::MatrixXd> A(&s[L.A], J, J);
  Eigen::Map<Eigen::VectorXd> b(&s[L.b], J), w(&s[L.w], J);
  // Recursive forgetting-factor means (Eqs. 34-36).
  double lambda = lambda_for(dt);
  double eta_prev = s[L.eta];
  double eta = eta_prev > 0 ? 1.0 / (1.0 + lambda / eta_prev) : 1.0;
  s[L.eta] = eta;
  A *= (1.0 - eta);
  A.noalias() += eta * ws.F.transpose() * ws.F;
  b *= (1.0 - eta);
  b.noalias() += eta * ws.F.transpose() * y;
  // Regularised normal equations (Eq. 33 with a pull toward the mean style).
  double scale = std::max(A.trace() / J, 1e-300);
  double rho = cfg_.style_pull * scale + 1e-12 * scale;
  for (int attempt = 0; attempt < 6; ++attempt, rho *= 100.0) {
    ws.A = A;
    ws.A.diagonal().array() += rho;
    ws.b = b + rho * mean_style_;
    ws.llt.compute(ws.A);
    if (ws.llt.info() != Eigen::Success) continue;
    ws.w = ws.llt.solve(ws.b);
    if (ws.w.allFinite()) {
      w = ws.w;
      break;
    }
  }
  if (!A.allFinite() || !b.allFinite()) {  // never keep a poisoned sum
    A.setZero();
    b.setZero();
    s[L.eta] = 0.0;
  }
}

void StylePhaseEm::check_hypotheses(std::span<double> s,
                                    const Eigen::Ref<const Eigen::VectorXd>& y, double dt,
                                    EmWorkspace& ws) const {
  const EmLayout& L = layout_;
  const int G = L.G;
  double checks = s[L.checks];
  long step = std::lround(s[L.steps]);
  s[L.steps] += 1;
  if (step % cfg_.check_every != 0) return;
  double alpha = checks == 0 ? 1.0 : 1.0 - std::exp(-dt * cfg_.check_every / cfg_.hypothesis_time);
  // Residual of each phase offset under the mean style, so that an adapted style cannot
  // make the current (possibly slipped) phase look better than it is.
  double phi = s[L.phi];
  for (int k = 0; k < G; ++k) {
    model_.bases(phi + kTwoPi * k / G, ws.F, nullptr);
    ws.yhat.noalias() = ws.F * mean_style_;
    double r = (y - ws.yhat).squaredNorm();
    s[L.hyp + k] += alpha * (r - s[L.hyp + k]);
  }
  s[L.checks] = checks + 1;
  int best = 0;
  for (int k = 1; k < G; ++k)
    if (s[L.hyp + k] < s[L.hyp + best]) best = k;
  double spread = 0.0;
  for (int k = 0; k < G; ++k) spread = std::max(spread, s[L.hyp + k]);
  s[L.res] = spread > 0 ? s[L.hyp] / spread : 0.0;
  bool settled = s[L.time] - s[L.last_jump] > cfg_.min_hold && s[L.time] >= cfg_.hypothesis_time;
  if (best == 0 || !settled || !(s[L.hyp + best] < cfg_.switch_ratio * s[L.hyp])) return;
  // Re-lock: move to the better offset, keep the hypotheses relative to the new phase,
  // widen the phase variance and restart the style from the mean.
  double offset = kTwoPi * best / G;
  if (offset > std::numbers::pi) offset -= kTwoPi;
  s[L.phi] = phi + offset;
  s[L.has_prev] = 0.0;   // the previous prediction belongs to the old phase
  std::rotate(s.begin() + L.hyp, s.begin() + L.hyp + best, s.begin() + L.hyp + G);
  s[L.last_jump] = s[L.time];
  s[L.p00] = std::max(s[L.p00], std::pow(kTwoPi / G, 2));
  s[L.p01] = 0.0;
  for (int j = 0; j < L.J; ++j) s[L.w + j] = mean_style_[j];
  s[L.eta] = 0.0;
}

EmOutput StylePhaseEm::output(std::span<const double> s) const {
  const EmLayout& L = layout_;
  EmOutput o;
  o.phase = s[L.phi];
  o.omega = s[L.omega];
  o.phase_pred = s[L.phi] + s[L.omega] * cfg_.predict_horizon;
  o.var_phase = s[L.p00];
  o.var_omega = s[L.p11];
  o.cov_phase_omega = s[L.p01];
  o.converged = s[L.converged] != 0.0;
  return o;
}

Eigen::Map<const Eigen::VectorXd> StylePhaseEm::style(std::span<const double> s) const {
  return {&s[layout_.w], layout_.J};
}

void StylePhaseEm::predicted_pattern(std::span<const double> s, Eigen::Ref<Eigen::VectorXd> y_pred,
                                     EmWorkspace& ws) const {
  ws.resize(model_.channels(), model_.styles());
  model_.bases(output(s).phase_pred, ws.F, nullptr);
  y_pred.noalias() = ws.F * style(s);
}

}  // namespace sp::estimation
