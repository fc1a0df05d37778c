// Adaptive-frequency-oscillator baseline and the time-based estimator.
#include "controllers/estimation/adaptive_oscillator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controllers/estimation/heel_strike_timer.h"
#include "controllers/estimation/phase_metrics.h"
#include "tests/estimation/fourier_model.h"

namespace sp::estimation {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(AdaptiveOscillator, LearnsFrequencyAndAlignsToTheModelPhase) {
  testing::FourierModel m(4, 2);
  AdaptiveOscillator afo({.omega0 = 2 * kPi * 0.8});
  std::vector<double> s(afo.state_size());
  afo.init(s);
  const double w = 2 * kPi * 1.1, dt = 1.0 / 150;
  const double delta_m = model_fundamental_phase(m, 0);
  Eigen::MatrixXd F(4, 2);
  double max_err = 0;
  AfoOutput o;
  for (double t = 0; t < 40; t += dt) {
    m.bases(w * t, F, nullptr);
    afo.update(s, F.row(0).dot(m.mean_style()), dt, &o);
    if (t > 30) max_err = std::max(max_err, std::abs(phase_difference(aligned_phase(o, delta_m), w * (t + dt))));
  }
  EXPECT_NEAR(o.omega, w, 0.05);
  EXPECT_LT(max_err, 0.15);
}

TEST(AdaptiveOscillator, NeverEmitsNaN) {
  AdaptiveOscillator afo({});
  std::vector<double> s(afo.state_size());
  afo.init(s);
  AfoOutput o;
  EXPECT_FALSE(afo.update(s, NAN, 0.01, &o));
  for (int i = 0; i < 1000; ++i) afo.update(s, 3.0, 0.01, &o);   // constant input
  EXPECT_TRUE(std::isfinite(o.phase) && std::isfinite(o.omega) && std::isfinite(o.fundamental));
}

TEST(HeelStrikeTimer, InterpolatesWithThePreviousCycle) {
  HeelStrikeTimer timer(2 * kPi);
  std::vector<double> s(HeelStrikeTimer::state_size());
  timer.init(s);
  EXPECT_DOUBLE_EQ(timer.update(s, 0.0, true), 0.0);
  EXPECT_NEAR(timer.update(s, 0.25, false), kPi / 2, 1e-12);   // omega0 until a period is known
  EXPECT_DOUBLE_EQ(timer.update(s, 0.8, true), 0.0);
  EXPECT_NEAR(timer.update(s, 1.2, false), kPi, 1e-12);        // T = 0.8 s
  EXPECT_LT(timer.update(s, 5.0, false), 2 * kPi);             // held below 2 pi
  EXPECT_NEAR(timer.omega(s), 2 * kPi / 0.8, 1e-12);
}

TEST(PhaseMetrics, TruthFromEventsAndRmse) {
  std::vector<double> t, flags;
  for (int i = 0; i <= 300; ++i) t.push_back(i * 0.01), flags.push_back(i % 100 == 0);
  auto truth = phase_from_events(t, flags);
  EXPECT_NEAR(truth[50], kPi, 1e-12);
  EXPECT_DOUBLE_EQ(truth[300], 0.0);
  std::vector<double> est(t.size());
  for (size_t i = 0; i < t.size(); ++i) est[i] = truth[i] + (t[i] < 1.0 ? 2.0 : 0.02 * 2 * kPi);
  auto acc = phase_accuracy(t, est, truth, 1.0);
  EXPECT_NEAR(acc.rmse_percent, 2.0, 1e-9);
  EXPECT_NEAR(acc.mean_percent, 2.0, 1e-9);   // a constant lead of 2 %
  for (size_t i = 0; i < t.size(); ++i) est[i] = truth[i] + (i % 2 ? 1 : -1) * 0.02 * 2 * kPi;
  acc = phase_accuracy(t, est, truth, 1.0);
  EXPECT_NEAR(acc.rmse_percent, 2.0, 1e-9);
  EXPECT_LT(std::abs(acc.mean_percent), 0.05);   // no offset, the same RMSE
  for (size_t i = 0; i < t.size(); ++i) est[i] = truth[i] + (t[i] < 1.0 ? 2.0 : 0.02 * 2 * kPi);
  acc = phase_accuracy(t, est, truth, 1.0);
  ASSERT_TRUE(acc.converge_time.has_value());
  EXPECT_NEAR(*acc.converge_time, 1.0, 1e-12);
  EXPECT_NEAR(phase_difference(0.1, 2 * kPi - 0.1), 0.2, 1e-12);
}

}  // namespace
}  // namespace sp::estimation
