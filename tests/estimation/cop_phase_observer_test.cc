// CoP phase observer: four-quadrant phase, lag compensation, saturation robustness.
#include "controllers/estimation/cop_phase_observer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "controllers/estimation/phase_metrics.h"

namespace sp::estimation {
namespace {

constexpr double kPi = std::numbers::pi;

struct CopRun {
  std::vector<double> t, phase, rate;
};

// Feeds p(t) at 2 kHz (the physics step) for `duration` seconds.
template <class Signal>
CopRun feed(const CopPhaseObserver& obs, Signal p, double duration, double dt = 0.0005) {
  std::vector<double> s(CopPhaseObserver::state_size());
  obs.init(s);
  CopRun r;
  for (double t = 0; t < duration; t += dt) {
    CopPhaseOutput o;
    obs.update(s, p(t), dt, &o);
    r.t.push_back(t + dt);
    r.phase.push_back(o.phase);
    r.rate.push_back(o.rate);
  }
  return r;
}

double max_error_after(const CopRun& r, double from, double omega) {
  double m = 0;
  for (size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= from) m = std::max(m, std::abs(phase_difference(r.phase[i], omega * r.t[i])));
  return m;
}

TEST(CopPhaseObserver, TracksASinusoidWithBiasInAllFourQuadrants) {
  const double w = 2 * kPi * 0.9;
  CopPhaseObserver obs({.omega = 2 * kPi});   // 10 % off
  CopRun r = feed(obs, [&](double t) { return 0.01 + 0.05 * std::sin(w * t); }, 20.0);
  EXPECT_LT(max_error_after(r, 10.0, w), 0.1);
  EXPECT_NEAR(r.rate.back(), w, 0.1);
}

TEST(CopPhaseObserver, UncompensatedFilterLagShowsWhyCompensationIsNeeded) {
  const double w = 2 * kPi;
  CopPhaseConfig cfg{.omega = w};
  cfg.compensate_lag = false;
  CopRun r = feed(CopPhaseObserver(cfg), [&](double t) { return 0.05 * std::sin(w * t); }, 15.0);
  // Two first-order lags of atan(1 / 8) each, minus the high-pass lead atan(0.1).
  EXPECT_NEAR(max_error_after(r, 10.0, w), 2 * std::atan(1.0 / 8) - std::atan(0.1), 0.06);
}

// A CoP that saturates on a foot edge for 40 % of the cycle: the measured phase stalls, but
// the observer keeps moving at a positive rate and stays near the true phase on average.
TEST(CopPhaseObserver, KeepsMovingThroughSaturation) {
  const double w = 2 * kPi;
  CopPhaseObserver obs({.omega = w});
  auto clipped = [&](double t) { return std::clamp(0.05 * std::sin(w * t), -0.03, 0.03); };
  CopRun r = feed(obs, clipped, 20.0);
  double min_rate = INFINITY;
  for (size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] > 5) min_rate = std::min(min_rate, r.rate[i]);
  EXPECT_GT(min_rate, 0.4 * w);
  EXPECT_LT(max_error_after(r, 10.0, w), 0.6);
  // Without saturation handling a raw four-quadrant phase would stop: check that it does.
  CopPhaseConfig raw{.omega = w};
  raw.lock_gain = 1e4;
  raw.rate_band = 0.999;
  raw.stall_time = 1e-6;
  CopRun r2 = feed(CopPhaseObserver(raw), clipped, 20.0);
  double min_rate2 = INFINITY;
  for (size_t i = 0; i < r2.t.size(); ++i)
    if (r2.t[i] > 5) min_rate2 = std::min(min_rate2, r2.rate[i]);
  EXPECT_LT(min_rate2, 0.1 * w);
}

TEST(CopPhaseObserver, FreeRunsThroughMissingSamplesAndNeverEmitsNaN) {
  CopPhaseObserver obs({.omega = 6.0});
  std::vector<double> s(CopPhaseObserver::state_size());
  obs.init(s);
  CopPhaseOutput o;
  EXPECT_FALSE(obs.update(s, NAN, 0.001, &o));
  EXPECT_NEAR(o.phase, 0.006, 1e-12);
  for (int i = 0; i < 1000; ++i) obs.update(s, 0.0, 0.001, &o);   // a CoP that never moves
  EXPECT_TRUE(std::isfinite(o.phase) && std::isfinite(o.rate) && std::isfinite(o.amplitude));
  EXPECT_GT(o.rate, 0.0);
}

TEST(CopPhaseObserver, RejectsBadParameters) {
  EXPECT_THROW(CopPhaseObserver({.omega = 0}), std::invalid_argument);
  EXPECT_THROW(CopPhaseObserver({.omega = 6, .filter = true, .cutoff = -1}), std::invalid_argument);
}

}  // namespace
}  // namespace sp::estimation
