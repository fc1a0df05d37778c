// Period by autocorrelation: accuracy below one sample, noise, harmonics, too-short input.
#include "controllers/pattern/period.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace sp::pattern {
namespace {

// D channels: a fundamental of amplitude a1 and a 2nd and 3rd harmonic, plus white noise.
Eigen::MatrixXd signal(int L, double T, double a1, double a2, double a3, double noise, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  const int D = 3;
  Eigen::MatrixXd y(L, D);
  for (int i = 0; i < L; ++i)
    for (int d = 0; d < D; ++d) {
      double p = 2 * std::numbers::pi * i / T;
      y(i, d) = a1 * std::sin(p + d) + a2 * std::sin(2 * p + 0.7 * d) + a3 * std::cos(3 * p - d) +
                0.2 * d + n(rng);
    }
  return y;
}

// The estimated period of y; NaN (failing the comparisons) when none is found.
double period_of(const Eigen::MatrixXd& y) {
  double est = 0;
  std::string err;
  if (!estimate_period(y, &est, &err)) {
    ADD_FAILURE() << err;
    return std::nan("");
  }
  return est;
}

TEST(Period, NonIntegerPeriodsWithNoiseAndHarmonicsWithinHalfAPercent) {
  int cases = 0;
  for (double T : {23.7, 57.31, 88.0, 115.2, 149.9})
    for (double noise : {0.0, 0.1, 0.3})
      for (auto [a2, a3] : {std::pair{0.0, 0.0}, std::pair{0.5, 0.3}, std::pair{1.0, 0.6}}) {
        Eigen::MatrixXd y = signal(static_cast<int>(std::ceil(10.3 * T)), T, 1.0, a2, a3, noise, cases++);
        EXPECT_NEAR(period_of(y), T, 0.005 * T) << "T " << T << " noise " << noise << " a2 " << a2;
      }
}

TEST(Period, ADominantSecondHarmonicIsNotTakenForThePeriod) {
  // The 2nd harmonic carries 2.5x the fundamental's amplitude: r(T/2) = (6.25 - 1) / 7.25 = 0.72.
  const double T = 80.4;
  Eigen::MatrixXd y = signal(900, T, 1.0, 2.5, 0.0, 0.05, 7);
  EXPECT_NEAR(period_of(y), T, 0.005 * T);
}

TEST(Period, ShortPeriodIsNotTakenForItsMultiple) {
  // Only two and a half periods: the peak at 2T is near r(T); T must win.
  const double T = 100.0;
  Eigen::MatrixXd y = signal(250, T, 1.0, 0.4, 0.2, 0.02, 3);
  EXPECT_NEAR(period_of(y), T, 0.005 * T);
}

// A long walk at 150 Hz: cadence drifting slowly by +-2 % around the mean period T, noise.
// Returns the recording and, in *events, the sample of every cycle start (heel strikes).
Eigen::MatrixXd long_walk(int L, double T, uint64_t seed, std::vector<int>* events = nullptr) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 0.05);
  Eigen::MatrixXd y(L, 3);
  double phase = 0.0;   // in cycles
  for (int i = 0; i < L; ++i) {
    const double p = 2 * std::numbers::pi * phase;
    for (int d = 0; d < 3; ++d)
      y(i, d) = std::sin(p + d) + 0.5 * std::sin(2 * p + 0.7 * d) + 0.2 * std::cos(3 * p - d) + n(rng);
    const double before = phase;
    phase += (1.0 + 0.02 * std::sin(2 * std::numbers::pi * i / 20000.0)) / T;
    if (events && std::floor(phase) > std::floor(before)) events->push_back(i + 1);
  }
  return y;
}

TEST(Period, LongRecordingsKeepTheirPeriodNotAMultiple) {
  // Issue 18: 60000 rows of a 97.3-sample gait gave 194.6 samples (block averaging to 4096
  // rows left 6.5 blocks a period). At full resolution the period is the mean cycle.
  for (int L : {60000, 300000}) {
    Eigen::MatrixXd y = long_walk(L, 97.3, 5);
    EXPECT_NEAR(period_of(y), 97.3, 0.005 * 97.3) << L << " rows";
  }
}

TEST(Period, TheEventsBoundThePeriod) {
  // A strong 2nd harmonic in one channel and a sub-harmonic (a limp: every other step
  // differs) in another make the autocorrelation's first high peak 2T; the median interval
  // between heel strikes bounds the search to T.
  const double T = 97.3;
  const int L = 20000;
  std::vector<int> ev;
  Eigen::MatrixXd y = long_walk(L, T, 9, &ev);
  for (int i = 0; i < L; ++i) y(i, 2) += 1.0 * std::sin(std::numbers::pi * i / T);   // period 2T
  double unbounded = 0, bounded = 0;
  std::string err;
  ASSERT_TRUE(estimate_period(y, &unbounded, &err)) << err;
  EXPECT_NEAR(unbounded, 2 * T, 0.01 * 2 * T) << "the test's signal should fool the unbounded search";
  ASSERT_TRUE(estimate_period(y, &bounded, &err, T)) << err;
  EXPECT_NEAR(bounded, T, 0.005 * T);
}

TEST(Period, FinelySampledRecordingsAreAccurate) {
  // 0.5 ms sampling of a 1.13 s gait: 2260 samples a period, 30000 samples.
  const double T = 2260.0;
  Eigen::MatrixXd y = signal(30000, T, 1.0, 0.5, 0.2, 0.05, 11);
  EXPECT_NEAR(period_of(y), T, 0.005 * T);
}

TEST(Period, LessThanTwoPeriodsIsAnError) {
  Eigen::MatrixXd y = signal(150, 100.0, 1.0, 0.0, 0.0, 0.0, 1);
  double est = 0;
  std::string err;
  EXPECT_FALSE(estimate_period(y, &est, &err));
  EXPECT_NE(err.find("two periods"), std::string::npos) << err;
}

TEST(Period, AutocorrelationIsOneAtZeroLagAndMinusOneAtHalfAPeriod) {
  Eigen::MatrixXd y = signal(1000, 50.0, 1.0, 0.0, 0.0, 0.0, 1);
  Eigen::VectorXd r = autocorrelation(y, 100);
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_NEAR(r[25], -1.0, 0.02);
  EXPECT_NEAR(r[50], 1.0, 0.02);
}

}  // namespace
}  // namespace sp::pattern
