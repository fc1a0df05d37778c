// Alignment: known offsets recovered by cross-correlation; events put phase 0 at the event.
#include "controllers/pattern/alignment.h"

#include <gtest/gtest.h>

#include "tests/pattern/synthetic.h"

namespace sp::pattern {
namespace {

using testing::make_sequence;
using testing::synthetic_channel;

TEST(Alignment, RecoversKnownOffsetsAcrossDifferentPeriods) {
  const std::vector<double> periods = {80.0, 91.3, 104.7, 86.2, 120.5};
  const std::vector<double> offsets = {0.0, 17.4, 40.25, 63.0, 5.5};
  std::vector<Sequence> data;
  for (size_t s = 0; s < periods.size(); ++s)
    data.push_back(make_sequence(700, periods[s], offsets[s], 5, 0.6 + 0.05 * s, 0.1, 0.003, s, "s"));
  AlignedData a;
  std::string err;
  ASSERT_TRUE(align(data, 0, false, &a, &err)) << err;
  EXPECT_EQ(a.reference, 0);
  EXPECT_EQ(a.samples, 80);
  for (size_t s = 0; s < periods.size(); ++s) {
    EXPECT_NEAR(a.periods[s], periods[s], 0.005 * periods[s]);
    // offsets are defined modulo the period; compare as phases
    double d = std::remainder(a.offsets[s] - offsets[s], periods[s]);
    EXPECT_LT(std::abs(d), 0.5) << "sequence " << s << " offset " << a.offsets[s];
  }
}

TEST(Alignment, ResampledCycleIsOnePeriodStartingAtTheOffset) {
  Sequence s = make_sequence(500, 100.0, 30.0, 3, 0.5, 0.2, 0.0, 1, "s");
  Eigen::MatrixXd cyc = resample_period(s.y, 30.0, 100.0, 50);
  for (int c = 0; c < 50; ++c)
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(cyc(c, d), synthetic_channel(d, 2 * std::numbers::pi * c / 50, 0.5, 0.2), 2e-3);
}

TEST(Alignment, FinelySampledPeriodsAreResampledToAtMost200Phases) {
  std::vector<Sequence> data;
  data.push_back(make_sequence(2000, 600.0, 0.0, 2, 0.5, 0.1, 0.0, 1, "fine"));
  AlignedData a;
  std::string err;
  ASSERT_TRUE(align(data, 0, false, &a, &err)) << err;
  EXPECT_EQ(a.samples, kMaxDefaultSamples);
  ASSERT_TRUE(align(data, 300, false, &a, &err)) << err;
  EXPECT_EQ(a.samples, 300);
}

TEST(Alignment, AveragingAllCyclesReducesNoise) {
  Sequence s = make_sequence(1000, 100.0, 0.0, 3, 0.5, 0.2, 0.05, 3, "s");
  Eigen::MatrixXd truth(50, 3);
  for (int c = 0; c < 50; ++c)
    for (int d = 0; d < 3; ++d) truth(c, d) = synthetic_channel(d, 2 * std::numbers::pi * c / 50, 0.5, 0.2);
  const double one = (resample_period(s.y, 0.0, 100.0, 50) - truth).norm();
  const double all = (average_cycle(s.y, 0.0, 100.0, 50) - truth).norm();
  EXPECT_LT(all, 0.5 * one);  // 9 whole cycles: noise down by about 3
}

TEST(Alignment, EventsFixPhaseZero) {
  std::vector<Sequence> data;
  data.push_back(make_sequence(600, 90.0, 12.0, 3, 0.5, 0.1, 0.0, 1, "a"));
  data.push_back(make_sequence(600, 95.0, 33.0, 3, 0.3, -0.1, 0.0, 2, "b"));
  AlignedData a;
  std::string err;
  ASSERT_TRUE(align(data, 0, true, &a, &err)) << err;
  EXPECT_DOUBLE_EQ(a.offsets[0], 12.0);
  EXPECT_DOUBLE_EQ(a.offsets[1], 33.0);
  data[1].events.clear();
  data[1].events.push_back(590);  // no whole period after it
  EXPECT_FALSE(align(data, 0, true, &a, &err));
  EXPECT_NE(err.find("b:"), std::string::npos) << err;
}

}  // namespace
}  // namespace sp::pattern
