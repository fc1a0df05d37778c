// Style-phase EM estimator on synthetic data with known phase and style.
#include "controllers/estimation/style_phase_em.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "controllers/estimation/phase_metrics.h"
#include "controllers/pattern/learn.h"
#include "tests/estimation/fourier_model.h"
#include "tests/estimation/synthetic_gait.h"

namespace sp::estimation {
namespace {

using testing::FourierModel;
using testing::make_gait;
using testing::scalar;
using testing::Schedule;

constexpr double kPi = std::numbers::pi;

struct Trace {
  std::vector<double> phase, omega, style_err, sd_phase;
  std::vector<bool> converged;
  std::vector<int> rejected, reacquired;   // rows flagged by the outlier gate
  int nonfinite_states = 0;
};

Trace run(const StylePhaseEm& em, const testing::SyntheticGait& g, double dt) {
  std::vector<double> s(em.state_size());
  em.init(s);
  EmWorkspace ws;
  Trace tr;
  for (size_t i = 0; i < g.t.size(); ++i) {
    EmOutput o;
    EXPECT_TRUE(em.update(s, g.y[i], dt, ws, &o));
    tr.phase.push_back(o.phase);
    tr.omega.push_back(o.omega);
    tr.style_err.push_back((em.style(s) - g.w[i]).norm() / g.w[i].norm());
    tr.converged.push_back(o.converged);
    tr.sd_phase.push_back(std::sqrt(o.var_phase));
    if (o.rejected) tr.rejected.push_back(static_cast<int>(i));
    if (o.reacquired) tr.reacquired.push_back(static_cast<int>(i));
    tr.nonfinite_states += !std::all_of(s.begin(), s.end(), [](double v) { return std::isfinite(v); });
  }
  return tr;
}

// Largest |phase error| in % of the cycle over [from, to).
double max_error(const testing::SyntheticGait& g, const Trace& tr, double from, double to) {
  double m = 0;
  for (size_t i = 0; i < g.t.size(); ++i)
    if (g.t[i] >= from && g.t[i] < to)
      m = std::max(m, 50.0 / kPi * std::abs(phase_difference(tr.phase[i], g.phi[i])));
  return m;
}

double mean_of(const std::vector<double>& v, const testing::SyntheticGait& g, double from, double to) {
  double s = 0;
  int n = 0;
  for (size_t i = 0; i < g.t.size(); ++i)
    if (g.t[i] >= from && g.t[i] < to) s += v[i], ++n;
  return s / n;
}

Eigen::VectorXd style_a(const FourierModel& m) { return m.mean_style(); }
Eigen::VectorXd style_b(const FourierModel& m) {
  Eigen::VectorXd w = m.mean_style();
  w(1) = 0.4;
  w(2) = -0.3;
  w(0) = 0.8;
  return w;
}

TEST(StylePhaseEm, ConvergesFromWrongPhaseAndFrequencyWithoutAcquisition) {
  FourierModel m(8, 3);
  const double dt = 0.01;
  auto g = make_gait(m, 10.0, dt, {{0}, {scalar(2 * kPi)}}, {{0}, {style_a(m)}}, 0.05, 0.0);
  EmConfig cfg;
  cfg.acquire = false;
  cfg.phi0 = 0.8;                 // 13 % of the cycle off
  cfg.omega0 = 2 * kPi * 0.75;    // 25 % too slow
  StylePhaseEm em(m, cfg);
  Trace tr = run(em, g, dt);
  EXPECT_LT(max_error(g, tr, 3.0, 10.0), 3.0);
  EXPECT_NEAR(mean_of(tr.omega, g, 5.0, 10.0), 2 * kPi, 0.1);
  EXPECT_TRUE(tr.converged.back()) << "sd(phi) " << tr.sd_phase.back();
}

TEST(StylePhaseEm, AcquisitionConvergesFromAnyStartingPhase) {
  FourierModel m(8, 3);
  const double dt = 0.01;
  for (double true_phi0 : {0.5, 2.0, 3.1, 4.4, 5.9}) {
    auto g = make_gait(m, 4.0, dt, {{0}, {scalar(2 * kPi * 1.2)}}, {{0}, {style_a(m)}}, 0.05,
                       true_phi0);
    EmConfig cfg;
    cfg.phi0 = 0.0;
    cfg.omega0 = 2 * kPi;   // 20 % off
    StylePhaseEm em(m, cfg);
    Trace tr = run(em, g, dt);
    EXPECT_LT(max_error(g, tr, 1.5, 4.0), 10.0) << "true initial phase " << true_phi0;
  }
}

TEST(StylePhaseEm, TracksFrequencyStepAndStyleSwitch) {
  FourierModel m(8, 3);
  const double dt = 0.01;
  // Frequency 1 Hz -> 1.3 Hz at 20 s; style a -> b at 40 s (the paper's switch times).
  auto g = make_gait(m, 60.0, dt, {{0, 20}, {scalar(2 * kPi), scalar(2 * kPi * 1.3)}},
                     {{0, 40}, {style_a(m), style_b(m)}}, 0.05);
  EmConfig cfg;
  StylePhaseEm em(m, cfg);
  Trace tr = run(em, g, dt);
  EXPECT_LT(max_error(g, tr, 5.0, 20.0), 3.0);
  EXPECT_LT(max_error(g, tr, 22.0, 40.0), 3.0);
  EXPECT_LT(max_error(g, tr, 42.0, 60.0), 3.0);
  EXPECT_NEAR(mean_of(tr.omega, g, 25.0, 40.0), 2 * kPi * 1.3, 0.15);
  EXPECT_LT(mean_of(tr.style_err, g, 45.0, 60.0), 0.1);
}

// lambda per step at 100 Hz: 0.7 forgets in ~3 steps, 0.9 in ~10, 1.0 never. After a style
// switch the faster forgetting re-adapts sooner; without noise on the phase its steady
// style estimate is noisier.
TEST(StylePhaseEm, ForgettingFactorTradesAdaptationSpeedForNoise) {
  FourierModel m(8, 3);
  const double dt = 0.01;
  auto g = make_gait(m, 30.0, dt, {{0}, {scalar(2 * kPi)}}, {{0, 20}, {style_a(m), style_b(m)}},
                     0.1);
  std::vector<double> after_switch, steady_jitter;
  for (double lambda : {0.7, 0.9, 1.0}) {
    EmConfig cfg;
    cfg.lambda = lambda;
    cfg.style_pull = 1e-4;
    cfg.acquire = false;
    StylePhaseEm em(m, cfg);
    Trace tr = run(em, g, dt);
    double recovered = INFINITY;   // first time after the switch with style error < 15 %
    for (size_t i = 0; i < g.t.size(); ++i)
      if (g.t[i] > 20.0 && tr.style_err[i] < 0.15) {
        recovered = g.t[i] - 20.0;
        break;
      }
    after_switch.push_back(recovered);
    steady_jitter.push_back(mean_of(tr.style_err, g, 10.0, 20.0));
  }
  EXPECT_LT(after_switch[0], after_switch[1]);
  EXPECT_LT(after_switch[1], after_switch[2]);
  EXPECT_GT(after_switch[2], 5.0);     // lambda = 1 averages over all 20 s before the switch
  EXPECT_GT(steady_jitter[0], steady_jitter[1]);
  EXPECT_GT(steady_jitter[1], steady_jitter[2]);
}

// White error (the paper) and AR(1) error (the default) alike: densities, not per-step values.
TEST(StylePhaseEm, ResultsDoNotDependOnTheStep) {
  FourierModel m(8, 3);
  for (double error_time : {0.0, 0.08}) {
    std::vector<double> err;
    for (double dt : {0.005, 0.02}) {
      auto g = make_gait(m, 20.0, dt, {{0}, {scalar(2 * kPi * 1.1)}}, {{0}, {style_b(m)}}, 0.0);
      EmConfig cfg;
      cfg.acquire = false;
      cfg.phi0 = 0.6;
      cfg.error_time = error_time;
      StylePhaseEm em(m, cfg);
      Trace tr = run(em, g, dt);
      err.push_back(max_error(g, tr, 0.2, 0.4));   // still converging: compare the transients
    }
    EXPECT_GT(err[0], 0.8) << "error_time " << error_time << ": the transient must still be visible";
    EXPECT_NEAR(err[0], err[1], 0.3 * std::max(err[0], err[1]) + 0.2) << "error_time " << error_time;
  }
}

// One whitened (AR(1) error) update against the Kalman update of the differenced observation
// z = y - a y_prev written out with D x D matrices: H = [dF w - a h_prev, a dt h_prev],
// R = r (1 - a^2) / (2 error_time) I, K = P H' (H P H' + R)^-1, P+ = (I - K H) P.
TEST(StylePhaseEm, WhitenedUpdateIsTheKalmanUpdateOfTheDifferencedObservation) {
  FourierModel m(8, 3);
  const double dt = 0.01;
  auto g = make_gait(m, 1.0, dt, {{0}, {scalar(2 * kPi * 1.1)}}, {{0}, {style_b(m)}}, 0.05, 0.4);
  EmConfig cfg;
  cfg.acquire = false;
  cfg.error_time = 0.07;
  cfg.r = 0.02;
  cfg.phi0 = 0.3;
  StylePhaseEm em(m, cfg);
  const EmLayout& L = em.layout();
  std::vector<double> s(em.state_size());
  em.init(s);
  EmWorkspace ws;
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(em.update(s, g.y[i], dt, ws));
  ASSERT_EQ(s[L.has_prev], 1.0);
  const int D = 8;
  Eigen::Map<const Eigen::VectorXd> w(&s[L.w], 3), prev_y(&s[L.prev_y], D), prev_yhat(&s[L.prev_yhat], D),
      prev_h(&s[L.prev_h], D);
  Eigen::Matrix2d P;
  P << s[L.p00], s[L.p01], s[L.p01], s[L.p11];
  ASSERT_GT(std::abs(s[L.p01]), 1e-6);   // a correlated prior, so the omega row matters
  Eigen::Matrix2d A;
  A << 1, dt, 0, 1;
  Eigen::Matrix2d Pp = A * P * A.transpose();
  Pp(0, 0) += cfg.q_phi * dt;
  Pp(1, 1) += cfg.q_omega * dt;
  Eigen::Vector2d x(s[L.phi] + s[L.omega] * dt, s[L.omega]);
  Eigen::MatrixXd F(D, 3), dF(D, 3);
  m.bases(x(0), F, &dF);
  const Eigen::VectorXd& y = g.y[40];
  const double a = std::exp(-dt / cfg.error_time);
  Eigen::MatrixXd H(D, 2);
  H.col(0) = dF * w - a * prev_h;
  H.col(1) = a * dt * prev_h;
  Eigen::VectorXd nu = (y - a * prev_y) - (F * w - a * prev_yhat);
  Eigen::MatrixXd R = cfg.r * (1 - a * a) / (2 * cfg.error_time) * Eigen::MatrixXd::Identity(D, D);
  Eigen::MatrixXd K = Pp * H.transpose() * (H * Pp * H.transpose() + R).inverse();
  Eigen::Vector2d expect = x + K * nu;
  Eigen::Matrix2d expect_P = (Eigen::Matrix2d::Identity() - K * H) * Pp;
  ASSERT_LT(std::abs((K * nu)(0)), cfg.max_phase_step);   // no step limit in play
  ASSERT_TRUE(em.update(s, y, dt, ws));
  EXPECT_NEAR(s[L.phi], expect(0), 1e-9);
  EXPECT_NEAR(s[L.omega], expect(1), 1e-7);
  EXPECT_NEAR(s[L.p00], expect_P(0, 0), 1e-9 * expect_P(0, 0));
  EXPECT_NEAR(s[L.p01], expect_P(0, 1), 1e-9 * std::abs(expect_P(0, 1)) + 1e-15);
  EXPECT_NEAR(s[L.p11], expect_P(1, 1), 1e-9 * expect_P(1, 1));
}

// A model error that lasts (AR(1), 1 s, as long as a gait cycle) on top of the pattern: the
// white filter takes each sample of it as fresh evidence and follows it with the phase; the
// filter that knows the error is correlated (error_time) is disturbed less (measured: 0.73 %
// vs 0.49 % RMSE). Same r (the error's low-frequency density) for both.
TEST(StylePhaseEm, CorrelatedErrorModelFollowsALastingMisfitLess) {
  FourierModel m(8, 3);
  const double dt = 0.01, tau = 1.0;
  auto g = make_gait(m, 30.0, dt, {{0}, {scalar(2 * kPi)}}, {{0}, {style_a(m)}}, 0.0);
  std::mt19937 gen(11);
  std::normal_distribution<double> n(0.0, 1.0);
  const double a = std::exp(-dt / tau), sd = 0.5;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(8);
  for (auto& y : g.y) {
    for (int d = 0; d < 8; ++d) v(d) = a * v(d) + sd * std::sqrt(1 - a * a) * n(gen);
    y += v;
  }
  std::vector<double> err;
  for (double error_time : {0.0, tau}) {
    EmConfig cfg;
    cfg.acquire = false;
    cfg.error_time = error_time;
    cfg.r = 2 * sd * sd * tau;   // the true low-frequency density of the error
    cfg.style_pull = 1e3;        // style held at the (true) mean style: only the phase moves
    StylePhaseEm em(m, cfg);
    Trace tr = run(em, g, dt);
    double sq = 0;
    int k = 0;
    for (size_t i = 0; i < g.t.size(); ++i)
      if (g.t[i] >= 5.0) sq += std::pow(50.0 / kPi * phase_difference(tr.phase[i], g.phi[i]), 2), ++k;
    err.push_back(std::sqrt(sq / k));
  }
  EXPECT_LT(err[1], 0.8 * err[0]) << "white " << err[0] << " %, AR(1) " << err[1] << " %";
}

// A model learned from 0.55 s cycles (11.4 rad/s, the humanoid walker's frequency): the
// estimator starts at the model's training frequency and tracks. (On the simulated walker,
// whose joints move a few degrees, the fixed start of 6 rad/s stayed at about 6.4 rad/s;
// on this clean synthetic gait it would converge anyway, so that is not asserted here.)
// A model that records no training frequencies starts at the fallback omega0.
TEST(StylePhaseEm, StartsAtTheTrainingFrequencyOfALearnedModel) {
  FourierModel truth(8, 3);
  const double dt = 0.01, period = 0.55, omega = 2 * kPi / period;
  std::vector<pattern::Sequence> data;
  Eigen::MatrixXd F(8, 3);
  for (int k = 0; k < 6; ++k) {
    pattern::Sequence q;
    q.source = "cycle" + std::to_string(k);
    for (int d = 0; d < 8; ++d) q.columns.push_back("ch" + std::to_string(d));
    q.dt = dt;
    Eigen::VectorXd w = truth.mean_style();
    w(1) = 0.2 * std::sin(1.3 * k);
    w(2) = 0.2 * std::cos(0.7 * k);
    const int L = static_cast<int>(5 * period / dt);
    q.y.resize(L, 8);
    for (int i = 0; i < L; ++i) {
      truth.bases(omega * i * dt, F, nullptr);
      q.y.row(i) = (F * w).transpose();
      if (i % 55 == 0) q.events.push_back(i);
    }
    data.push_back(std::move(q));
  }
  pattern::LearnOptions lo;
  lo.styles = 3;
  lo.restarts = 0;
  lo.event_column = "ev";
  std::string err;
  auto model = pattern::learn(data, lo, nullptr, &err);
  ASSERT_TRUE(model) << err;
  auto g = make_gait(truth, 10.0, dt, {{0}, {scalar(omega)}}, {{0}, {style_a(truth)}}, 0.02, 1.0);
  EmConfig cfg;
  StylePhaseEm em(*model, cfg);
  EXPECT_NEAR(em.initial_omega(), omega, 0.03 * omega);
  Trace tr = run(em, g, dt);
  EXPECT_LT(max_error(g, tr, 3.0, 10.0), 5.0);
  EXPECT_NEAR(mean_of(tr.omega, g, 5.0, 10.0), omega, 0.05 * omega);
  StylePhaseEm analytic(truth, cfg);   // no provenance: the fallback
  EXPECT_DOUBLE_EQ(analytic.initial_omega(), cfg.omega0);
  cfg.omega0_from_model = false;
  cfg.omega0 = 7.0;
  StylePhaseEm fixed(*model, cfg);
  EXPECT_DOUBLE_EQ(fixed.initial_omega(), 7.0);
}

TEST(StylePhaseEm, RejectsNonFiniteInputAndKeepsState) {
  FourierModel m(6, 2);
  StylePhaseEm em(m, {});
  std::vector<double> s(em.state_size());
  em.init(s);
  EmWorkspace ws;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(6);
  y(2) = NAN;
  std::vector<double> before = s;
  EXPECT_FALSE(em.update(s, y, 0.01, ws));
  EXPECT_FALSE(em.update(s, Eigen::VectorXd::Zero(5), 0.01, ws));
  EXPECT_FALSE(em.update(s, Eigen::VectorXd::Zero(6), 0.0, ws));
  EXPECT_EQ(s, before);
}

TEST(StylePhaseEm, StaysFiniteOnIllConditionedModelAndHugeInputs) {
  FourierModel m(6, 3, 11, /*collinear=*/true);
  StylePhaseEm em(m, {});
  std::vector<double> s(em.state_size());
  em.init(s);
  EmWorkspace ws;
  for (int i = 0; i < 2000; ++i) {
    Eigen::VectorXd y = Eigen::VectorXd::Constant(6, i % 2 ? 1e6 : -1e6);
    if (i % 100 == 0) y.setZero();
    ASSERT_TRUE(em.update(s, y, 0.01, ws));
  }
  for (double v : s) ASSERT_TRUE(std::isfinite(v));
  EmOutput o = em.output(s);
  EXPECT_GT(o.var_phase, 0);
  EXPECT_GT(o.var_phase * o.var_omega - o.cov_phase_omega * o.cov_phase_omega, 0);
  EXPECT_GE(o.omega, em.config().omega_min);
  EXPECT_LE(o.omega, em.config().omega_max);
}

// Issue 18: one sensor glitch pinned omega at its guard for the rest of a trial. The
// outlier gate rejects it (the filter only predicts there) and flags that one sample.
// Issue 18: one sensor glitch pinned omega at its guard for the rest of a trial. The
// outlier gate rejects it (the filter only predicts there) and flags that one sample.
TEST(StylePhaseEm, AGlitchIsRejectedAndCostsOneSample) {
  FourierModel m(8, 3);
  const double dt = 0.01;
  for (double glitch : {-999999.0, 1e10, 1e300}) {
    auto g = make_gait(m, 20.0, dt, {{0}, {scalar(2 * kPi)}}, {{0}, {style_a(m)}}, 0.05);
    g.y[1000](2) = glitch;   // t = 10 s, one channel
    EmConfig cfg;
    Trace gated = run(StylePhaseEm(m, cfg), g, dt);
    EXPECT_EQ(gated.nonfinite_states, 0);
    EXPECT_EQ(gated.rejected, std::vector<int>{1000}) << glitch;
    EXPECT_TRUE(gated.reacquired.empty());
    EXPECT_LT(max_error(g, gated, 5.0, 20.0), 3.0) << glitch;
    if (glitch > 1e20) continue;   // without the gate this one overflows
    cfg.gate_sigma = 0.0;          // the same data without the gate
    Trace plain = run(StylePhaseEm(m, cfg), g, dt);
    EXPECT_TRUE(plain.rejected.empty());
    EXPECT_GT(max_error(g, plain, 10.0, 20.0), 3 * max_error(g, gated, 10.0, 20.0)) << glitch;
  }
}

TEST(StylePhaseEm, ALastingDropoutReacquiresAndRecovers) {
  // 0.8 s of a -999999 sentinel on every channel (a sensor unplugged), then data again.
  FourierModel m(8, 3);
  const double dt = 0.01;
  auto g = make_gait(m, 20.0, dt, {{0}, {scalar(2 * kPi)}}, {{0}, {style_a(m)}}, 0.05);
  for (int i = 1000; i < 1080; ++i) g.y[i].setConstant(-999999.0);
  Trace r = run(StylePhaseEm(m, {}), g, dt);
  EXPECT_EQ(r.nonfinite_states, 0);
  ASSERT_FALSE(r.rejected.empty());
  EXPECT_EQ(r.rejected.front(), 1000);
  EXPECT_LT(r.rejected.back(), 1080);
  EXPECT_GE(r.reacquired.size(), 1u);   // after gate_reset_time (0.5 s) of rejections
  EXPECT_LT(max_error(g, r, 12.0, 20.0), 3.0);
}

TEST(StylePhaseEm, OmegaGuardHoldsWhenTheSignalStops) {
  FourierModel m(6, 2);
  EmConfig cfg;
  cfg.omega0 = 6.0;
  StylePhaseEm em(m, cfg);
  std::vector<double> s(em.state_size());
  em.init(s);
  EmWorkspace ws;
  Eigen::MatrixXd F(6, 2);
  m.bases(1.0, F, nullptr);
  Eigen::VectorXd y = F * m.mean_style();   // a frozen pose
  for (int i = 0; i < 3000; ++i) em.update(s, y, 0.01, ws);
  EXPECT_GE(em.output(s).omega, cfg.omega_min);
}

TEST(StylePhaseEm, PredictionAddsOmegaTimesHorizon) {
  FourierModel m(6, 2);
  EmConfig cfg;
  cfg.predict_horizon = 0.1;
  StylePhaseEm em(m, cfg);
  std::vector<double> s(em.state_size());
  em.init(s);
  EmWorkspace ws;
  EmOutput o;
  Eigen::MatrixXd F(6, 2);
  m.bases(0.3, F, nullptr);
  em.update(s, F * m.mean_style(), 0.01, ws, &o);
  EXPECT_DOUBLE_EQ(o.phase_pred, o.phase + 0.1 * o.omega);
  Eigen::VectorXd yp(6), expect(6);
  em.predicted_pattern(s, yp, ws);
  m.bases(o.phase_pred, F, nullptr);
  expect = F * em.style(s);
  EXPECT_LT((yp - expect).norm(), 1e-12);
}

TEST(StylePhaseEm, RejectsBadConfigurationWithAMessage) {
  FourierModel m(6, 2);
  EmConfig cfg;
  cfg.r = 0;
  EXPECT_THROW({ StylePhaseEm em(m, cfg); }, std::invalid_argument);
  cfg = {};
  cfg.error_time = -0.1;
  EXPECT_THROW({ StylePhaseEm em(m, cfg); }, std::invalid_argument);
  cfg = {};
  cfg.omega0 = 100;
  try {
    StylePhaseEm em(m, cfg);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos);
  }
}

}  // namespace
}  // namespace sp::estimation
