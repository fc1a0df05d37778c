// Tests of the synthetic observed walker's schedule: continuous phase, speeds and styles
// per segment, blending, and the checks on its parameters.
#include "controllers/walking/observed_segments.h"

#include <gtest/gtest.h>

namespace sp::walking {
namespace {

std::vector<Eigen::VectorXd> three_styles() {
  return {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, 2)};
}

TEST(ObservedSegments, PhaseIsContinuousAndAdvancesAtEachSegmentsSpeed) {
  ObservedSegments s;
  std::string err;
  ASSERT_TRUE(ObservedSegments::make(three_styles(), {6.0, 8.0, 5.0}, {25.0, 37.5}, 0.5, 0.2, &s, &err)) << err;
  EXPECT_NEAR(s.at(0.0).phase, 0.2, 1e-12);
  EXPECT_NEAR(s.at(10.0).phase, 0.2 + 60.0, 1e-12);
  EXPECT_NEAR(s.at(25.0 - 1e-9).phase, s.at(25.0).phase, 1e-7);
  EXPECT_NEAR(s.at(30.0).phase, 0.2 + 150.0 + 40.0, 1e-12);
  EXPECT_NEAR(s.at(40.0).phase, 0.2 + 150.0 + 100.0 + 12.5, 1e-12);
  EXPECT_EQ(s.at(30.0).omega, 8.0);
  EXPECT_EQ(s.at(40.0).segment, 2);
}

TEST(ObservedSegments, BlendsTheStyleAfterASwitch) {
  ObservedSegments s;
  std::string err;
  ASSERT_TRUE(ObservedSegments::make(three_styles(), {6.0}, {25.0, 37.5}, 0.5, 0.0, &s, &err)) << err;
  EXPECT_TRUE(s.at(24.9).style.isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(s.at(25.25).style.isApprox(Eigen::Vector2d(0.5, 0.5)));
  EXPECT_TRUE(s.at(26.0).style.isApprox(Eigen::Vector2d(0, 1)));
  EXPECT_EQ(s.at(40.0).omega, 6.0);
}

TEST(ObservedSegments, RejectsInconsistentSchedules) {
  ObservedSegments s;
  std::string err;
  EXPECT_FALSE(ObservedSegments::make(three_styles(), {6.0, 7.0}, {25.0, 37.5}, 0.5, 0.0, &s, &err));
  EXPECT_NE(err.find("expected 3 speeds"), std::string::npos) << err;
  EXPECT_FALSE(ObservedSegments::make(three_styles(), {6.0}, {25.0}, 0.5, 0.0, &s, &err));
  EXPECT_NE(err.find("switch_at"), std::string::npos) << err;
  EXPECT_FALSE(ObservedSegments::make(three_styles(), {6.0}, {30.0, 20.0}, 0.5, 0.0, &s, &err));
  EXPECT_NE(err.find("increasing"), std::string::npos) << err;
  EXPECT_FALSE(ObservedSegments::make(three_styles(), {-1.0}, {25.0, 37.5}, 0.5, 0.0, &s, &err));
  EXPECT_NE(err.find("positive"), std::string::npos) << err;
  EXPECT_FALSE(ObservedSegments::make({}, {6.0}, {}, 0.5, 0.0, &s, &err));
}

}  // namespace
}  // namespace sp::walking
