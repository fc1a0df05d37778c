// Tests of the sinusoidal walking pattern: ramps, sway/lift/step relations from its
// definition (Morimoto et al. 2008), the foot-flat identity and joint lookup.
#include "controllers/walking/sine_pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace sp::walking {
namespace {

using W = WalkerJoints;

std::vector<std::string> leg_and_arm_names() {
  std::vector<std::string> n = {"waist_yaw"};
  for (int id = 0; id < W::Count; ++id) n.push_back(W::name(W::Id(id)));
  return n;
}

struct Fixture {
  std::vector<std::string> names = leg_and_arm_names();
  WalkerJoints j;
  std::vector<double> initial = std::vector<double>(names.size(), 0.0);
  std::vector<double> y = std::vector<double>(names.size(), 0.0);
  Fixture() {
    std::string missing;
    EXPECT_TRUE(find_walker_joints(names, &j, &missing)) << missing;
  }
  double at(W::Id id) const { return y[j.index[id]]; }
};

SinePatternParams walking_params() {
  SinePatternParams p;
  p.roll_amplitude = 0.07;
  p.lift_amplitude = 0.07;
  p.step_amplitude = 0.1;
  p.arm_swing = 0.2;
  p.hip_pitch_bias = -0.17;
  p.knee_bias = 0.35;
  p.ankle_pitch_bias = -0.17;
  p.lean = 0.04;
  p.hip_roll_bias = 0.02;
  return p;
}

TEST(Ramp, IsZeroBeforeOneAfterAndHalfInTheMiddle) {
  Ramp r{2.0, 4.0};
  EXPECT_EQ(r.at(1.0), 0.0);
  EXPECT_EQ(r.at(2.0), 0.0);
  EXPECT_NEAR(r.at(4.0), 0.5, 1e-12);
  EXPECT_EQ(r.at(6.0), 1.0);
  EXPECT_EQ(r.at(100.0), 1.0);
  Ramp step{1.0, 0.0};
  EXPECT_EQ(step.at(0.99), 0.0);
  EXPECT_EQ(step.at(1.01), 1.0);
}

TEST(FindWalkerJoints, ReportsTheFirstMissingLegJoint) {
  std::vector<std::string> names = {"l_hip_roll", "r_hip_roll", "l_hip_pitch"};
  WalkerJoints j;
  std::string missing;
  EXPECT_FALSE(find_walker_joints(names, &j, &missing));
  EXPECT_EQ(missing, "r_hip_pitch");
}

TEST(FindWalkerJoints, ArmsAndTorsoAreOptional) {
  std::vector<std::string> names;
  for (int id = 0; id <= W::AnkleRollR; ++id) names.push_back(W::name(W::Id(id)));
  WalkerJoints j;
  std::string missing;
  ASSERT_TRUE(find_walker_joints(names, &j, &missing));
  EXPECT_EQ(j.index[W::KneeR], 5);
  EXPECT_EQ(j.index[W::ElbowL], -1);
}

TEST(SinePattern, StartsAtTheInitialPoseAndReachesTheStance) {
  Fixture f;
  std::iota(f.initial.begin(), f.initial.end(), 1.0);
  SinePatternParams p = walking_params();
  sine_pattern(p, f.j, 0.3, 0.0, f.initial, f.y);
  for (size_t i = 0; i < f.y.size(); ++i) EXPECT_DOUBLE_EQ(f.y[i], f.initial[i]) << f.names[i];
  sine_pattern(p, f.j, 0.0, 2.0, f.initial, f.y);   // after the posture ramp, before the sway
  EXPECT_DOUBLE_EQ(f.y[0], 0.0);                      // undriven joint: to zero
  EXPECT_NEAR(f.at(W::KneeL), p.knee_bias, 1e-12);
  EXPECT_NEAR(f.at(W::HipPitchR), p.hip_pitch_bias + p.lean, 1e-12);
  EXPECT_NEAR(f.at(W::AnklePitchR), p.ankle_pitch_bias - p.lean, 1e-12);
  EXPECT_NEAR(f.at(W::HipRollL), p.hip_roll_bias, 1e-12);
  EXPECT_NEAR(f.at(W::HipRollR), -p.hip_roll_bias, 1e-12);
}

// The foot stays parallel to the pelvis: hip + knee + ankle pitch = 0 and hip roll + ankle
// roll = 0 on each leg, at every phase and time, when the biases are foot-flat.
TEST(SinePattern, KeepsTheFeetParallelToThePelvis) {
  Fixture f;
  SinePatternParams p = walking_params();
  p.ankle_pitch_bias = -(p.hip_pitch_bias + p.knee_bias);
  for (double t : {0.5, 6.0, 11.0, 30.0})
    for (double phi = 0; phi < 7; phi += 0.37) {
      sine_pattern(p, f.j, phi, t, f.initial, f.y);
      EXPECT_NEAR(f.at(W::HipPitchL) + f.at(W::KneeL) + f.at(W::AnklePitchL), 0.0, 1e-12);
      EXPECT_NEAR(f.at(W::HipPitchR) + f.at(W::KneeR) + f.at(W::AnklePitchR), 0.0, 1e-12);
      EXPECT_NEAR(f.at(W::HipRollL) + f.at(W::AnkleRollL), 0.0, 1e-12);
      EXPECT_NEAR(f.at(W::HipRollR) + f.at(W::AnkleRollR), 0.0, 1e-12);
    }
}

TEST(SinePattern, SwaysWithSinPhiAndLiftsOneLegPerHalfWave) {
  Fixture f;
  SinePatternParams p = walking_params();
  const double t = 40.0;   // everything ramped in
  sine_pattern(p, f.j, M_PI / 2, t, f.initial, f.y);
  EXPECT_NEAR(f.at(W::HipRollL) - p.hip_roll_bias, p.roll_amplitude, 1e-12);
  EXPECT_NEAR(f.at(W::HipRollR) + p.hip_roll_bias, p.roll_amplitude, 1e-12);
  EXPECT_NEAR(f.at(W::KneeL), p.knee_bias + 2 * p.lift_amplitude, 1e-12);   // left lifted
  EXPECT_NEAR(f.at(W::KneeR), p.knee_bias, 1e-12);                          // right on the ground
  sine_pattern(p, f.j, 3 * M_PI / 2, t, f.initial, f.y);
  EXPECT_NEAR(f.at(W::HipRollL) - p.hip_roll_bias, -p.roll_amplitude, 1e-12);
  EXPECT_NEAR(f.at(W::KneeL), p.knee_bias, 1e-12);
  EXPECT_NEAR(f.at(W::KneeR), p.knee_bias + 2 * p.lift_amplitude, 1e-12);
}

TEST(SinePattern, LiftThresholdShortensTheLiftAndKeepsItsPeak) {
  Fixture f;
  SinePatternParams p = walking_params();
  p.lift_threshold = 0.5;
  const double t = 40.0;
  sine_pattern(p, f.j, M_PI / 2, t, f.initial, f.y);   // the peak: the full lift
  EXPECT_NEAR(f.at(W::KneeL), p.knee_bias + 2 * p.lift_amplitude, 1e-12);
  sine_pattern(p, f.j, M_PI / 6, t, f.initial, f.y);   // sin = 0.5: at the threshold, not lifted
  EXPECT_NEAR(f.at(W::KneeL), p.knee_bias, 1e-12);
  sine_pattern(p, f.j, M_PI / 3, t, f.initial, f.y);   // sin = 0.866: (0.866 - 0.5) / 0.5 of the lift
  EXPECT_NEAR(f.at(W::KneeL), p.knee_bias + 2 * p.lift_amplitude * (std::sin(M_PI / 3) - 0.5) / 0.5, 1e-12);
  EXPECT_NEAR(f.at(W::KneeR), p.knee_bias, 1e-12);      // both feet down between the lifts
}

TEST(SinePattern, SwingsTheLiftedLegForwardAndTheArmsAgainstTheLegs) {
  Fixture f;
  SinePatternParams p = walking_params();
  auto hip_l = [&](double phi) {
    sine_pattern(p, f.j, phi, 40.0, f.initial, f.y);
    return f.at(W::HipPitchL);
  };
  // Left hip flexes (decreases) while the left leg is lifted (phi in (0, pi)).
  EXPECT_GT(hip_l(0.2), hip_l(M_PI - 0.2));
  EXPECT_LT(hip_l(M_PI + 0.2), hip_l(2 * M_PI - 0.2));
  sine_pattern(p, f.j, 0.0, 40.0, f.initial, f.y);
  EXPECT_NEAR(f.at(W::ShoulderPitchL), -p.arm_swing, 1e-12);   // left leg back, left arm forward
  EXPECT_NEAR(f.at(W::ShoulderPitchR), p.arm_swing, 1e-12);
}

TEST(SinePattern, RampsGateSwayStepAndWalkSeparately) {
  Fixture f;
  SinePatternParams p = walking_params();
  sine_pattern(p, f.j, M_PI / 2, 7.0, f.initial, f.y);   // sway ramping, no step yet
  EXPECT_GT(f.at(W::HipRollL) - p.hip_roll_bias, 0.0);
  EXPECT_NEAR(f.at(W::KneeL), p.knee_bias, 1e-12);
  sine_pattern(p, f.j, 0.0, 15.0, f.initial, f.y);       // stepping, no stride yet
  EXPECT_NEAR(f.at(W::HipPitchL), p.hip_pitch_bias + p.lean, 1e-12);
}

}  // namespace
}  // namespace sp::walking
