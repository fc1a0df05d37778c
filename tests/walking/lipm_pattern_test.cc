// Tests of the stepping pattern (lipm_pattern.h) against its derivation: the legs' inverse
// kinematics reproduces the planned ankle positions and a flat foot under forward kinematics,
// the lateral CoM is the closed-form periodic LIPM solution, the swing foot is at rest in the
// world after swing_end, the pelvis comes down to keep every leg within max_extension, and the
// feet's targets are continuous in the phase.
#include "controllers/walking/lipm_pattern.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace sp::walking {
namespace {

using W = WalkerJoints;

LegGeometry humanoid_leg() {  // humanoid22 at 1.58 m (scenes/bodies/humanoid22.sps)
  const double h = 1.58;
  LegGeometry g;
  g.thigh = 0.245 * h;
  g.shank = 0.246 * h;
  g.hip_y = 0.055 * h;
  g.ankle_height = 0.039 * h;
  g.foot_center = 0.044 * h;
  g.toe = 0.12 * h;
  return g;
}

struct Fixture {
  std::vector<std::string> names;
  WalkerJoints j;
  std::vector<double> initial, y;
  Fixture() {
    for (int id = 0; id < W::Count; ++id) names.push_back(W::name(W::Id(id)));
    std::string missing;
    EXPECT_TRUE(find_walker_joints(names, &j, &missing)) << missing;
    initial.assign(names.size(), 0.0);
    y.assign(names.size(), 0.0);
  }
  double at(W::Id id) const { return y[j.index[id]]; }
};

LipmGaitParams walking() {
  LipmGaitParams p;
  p.omega = 4.2;
  p.step_length = 0.4;
  p.step_width = 0.174;
  p.pelvis_height = 0.77;
  p.double_support = 0.2;
  p.foot_lift = 0.05;
  p.swing_end = 0.85;
  p.posture = {0, 0};
  p.sway = {0, 0};
  p.step = {0, 0};
  p.walk = {0, 0};  // everything on from t = 0
  return p;
}

Eigen::Matrix3d rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

// Forward kinematics of one leg from an upright pelvis: hip roll, hip pitch, knee, ankle pitch,
// ankle roll (hip yaw 0), link frames parallel in the zero pose.
void leg_fk(const LegGeometry& g, const std::array<double, 3>& hip, const double q[5], Eigen::Vector3d* ankle,
            Eigen::Matrix3d* foot) {
  const Eigen::Matrix3d r_thigh = rx(q[0]) * ry(q[1]);
  const Eigen::Matrix3d r_shank = r_thigh * ry(q[2]);
  *ankle = Eigen::Vector3d(hip[0], hip[1], hip[2]) + r_thigh * Eigen::Vector3d(0, 0, -g.thigh) +
           r_shank * Eigen::Vector3d(0, 0, -g.shank);
  *foot = r_shank * ry(q[3]) * rx(q[4]);
}

TEST(LipmPattern, InverseKinematicsReproducesTheFeetAndKeepsThemFlat) {
  Fixture f;
  const LegGeometry g = humanoid_leg();
  const LipmPattern pat(walking(), g, 9.81);
  for (int k = 0; k < 64; ++k) {
    const double phi = 2 * M_PI * k / 64.0;
    LipmPose pose;
    pat.eval(f.j, phi, 30.0, f.initial, {}, {}, f.y, &pose);
    ASSERT_TRUE(pose.reachable) << phi;
    for (const auto& [side, ankle, ids] :
         {std::tuple{1.0, pose.left_ankle, std::array{W::HipRollL, W::HipPitchL, W::KneeL, W::AnklePitchL, W::AnkleRollL}},
          std::tuple{-1.0, pose.right_ankle, std::array{W::HipRollR, W::HipPitchR, W::KneeR, W::AnklePitchR, W::AnkleRollR}}}) {
      double q[5];
      for (int i = 0; i < 5; ++i) q[i] = f.at(ids[i]);
      Eigen::Vector3d a;
      Eigen::Matrix3d r;
      leg_fk(g, {pose.pelvis[0], pose.pelvis[1] + side * g.hip_y, pose.pelvis[2]}, q, &a, &r);
      EXPECT_NEAR(a.x(), ankle[0], 1e-9) << "phi " << phi << " side " << side;
      EXPECT_NEAR(a.y(), ankle[1], 1e-9) << "phi " << phi << " side " << side;
      EXPECT_NEAR(a.z(), ankle[2], 1e-9) << "phi " << phi << " side " << side;
      // flat: the foot's x and y axes stay horizontal (yaw is the hip yaw's, 0 here)
      EXPECT_NEAR(r(2, 0), 0.0, 1e-9);
      EXPECT_NEAR(r(2, 1), 0.0, 1e-9);
      EXPECT_GT(q[2], 0.0) << "the knee bends forward";
    }
  }
}

TEST(LipmPattern, LateralComIsThePeriodicPendulumSolution) {
  // With no double support the lateral ZMP is a square wave of +-a (a = step_width / 2): the
  // periodic solution of y'' = w0^2 (y - p) is y = -+a (1 - cosh(w0 (t - t_mid)) / cosh(w0 T / 4))
  // on each half cycle, so at mid single support |y| = a (1 - 1 / cosh(w0 T / 4)).
  Fixture f;
  LipmGaitParams p = walking();
  p.double_support = 0.0;
  p.com_height = 0.84;
  const LipmPattern pat(p, humanoid_leg(), 9.81);
  const double a = 0.5 * p.step_width, w0 = std::sqrt(9.81 / p.com_height), T = 2 * M_PI / p.omega;
  LipmPose mid, edge;
  pat.eval(f.j, 2 * M_PI * 0.25, 30.0, f.initial, {}, {}, f.y, &mid);   // right single support
  pat.eval(f.j, 2 * M_PI * 0.5, 30.0, f.initial, {}, {}, f.y, &edge);   // the switch
  EXPECT_NEAR(mid.com[1], -a * (1.0 - 1.0 / std::cosh(w0 * T / 4)), 1e-3 * a);
  EXPECT_NEAR(edge.com[1], 0.0, 1e-3 * a);
  // rate per rad of phase at the switch: y' = a w0 tanh(w0 T / 4), d/dphi = y' / omega
  EXPECT_NEAR(edge.com_rate[1], a * w0 * std::tanh(w0 * T / 4) / p.omega, 2e-2 * a);
}

TEST(LipmPattern, SwingFootRestsInTheWorldAfterSwingEndAndStanceFootDoesNotMove) {
  Fixture f;
  const LipmGaitParams p = walking();
  const LipmPattern pat(p, humanoid_leg(), 9.81);
  // The moving frame advances 2 step lengths per cycle: world x = frame x + 2 L s.
  auto world_x = [&](double s, bool right) {
    LipmPose pose;
    pat.eval(f.j, 2 * M_PI * s, 30.0, f.initial, {}, {}, f.y, &pose);
    return (right ? pose.right_ankle[0] : pose.left_ankle[0]) + 2 * p.step_length * s;
  };
  const double lo = 0.5 + p.double_support;                   // right foot's lift-off
  const double rest = lo + p.swing_end * (1.0 - lo);           // its swing comes to rest
  EXPECT_NEAR(world_x(rest, true), world_x(0.999, true), 1e-9);
  EXPECT_GT(world_x(rest, true) - world_x(lo, true), 0.99 * 2 * p.step_length);  // it did move a stride
  EXPECT_NEAR(world_x(0.05, true), world_x(0.6, true), 1e-9);                      // stance: still
  // continuity of both feet through the cycle (no jump at touch-down or lift-off)
  LipmPose a, b;
  for (int k = 0; k < 2000; ++k) {
    pat.eval(f.j, 2 * M_PI * k / 2000.0, 30.0, f.initial, {}, {}, f.y, &a);
    pat.eval(f.j, 2 * M_PI * (k + 1) / 2000.0, 30.0, f.initial, {}, {}, f.y, &b);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(a.left_ankle[i] - b.left_ankle[i]), 3e-3) << k;
      EXPECT_LT(std::abs(a.right_ankle[i] - b.right_ankle[i]), 3e-3) << k;
    }
  }
}

TEST(LipmPattern, PelvisComesDownToKeepTheLegsWithinReach) {
  Fixture f;
  LipmGaitParams p = walking();
  p.step_length = 0.6;
  p.max_extension = 0.97;
  const LegGeometry g = humanoid_leg();
  const LipmPattern pat(p, g, 9.81);
  double lowest = 1e9;
  for (int k = 0; k < 200; ++k) {
    LipmPose pose;
    pat.eval(f.j, 2 * M_PI * k / 200.0, 30.0, f.initial, {}, {}, f.y, &pose);
    lowest = std::min(lowest, pose.pelvis[2]);
    for (const auto& [ankle, side] : {std::pair{pose.left_ankle, 1.0}, std::pair{pose.right_ankle, -1.0}}) {
      const double d = std::hypot(ankle[0] - pose.pelvis[0], ankle[1] - pose.pelvis[1] - side * g.hip_y,
                                  ankle[2] - pose.pelvis[2]);
      EXPECT_LE(d, 0.97 * (g.thigh + g.shank) + 1e-9);
    }
    EXPECT_TRUE(pose.reachable);
  }
  EXPECT_LT(lowest, p.pelvis_height - 0.01) << "0.6 m steps need the pelvis lower than 0.77 m";
}

TEST(LipmPattern, OffsetsMoveTheLandingFootOnly) {
  Fixture f;
  const LipmPattern pat(walking(), humanoid_leg(), 9.81);
  FootOffsets live;
  live.right = {0.05, -0.02};
  LipmPose plain, moved;
  const double s_end = 0.999;  // right foot about to land
  pat.eval(f.j, 2 * M_PI * s_end, 30.0, f.initial, {}, {}, f.y, &plain);
  pat.eval(f.j, 2 * M_PI * s_end, 30.0, f.initial, {}, live, f.y, &moved);
  EXPECT_NEAR(moved.right_ankle[0] - plain.right_ankle[0], 0.05, 1e-6);
  EXPECT_NEAR(moved.right_ankle[1] - plain.right_ankle[1], -0.02, 1e-6);
  EXPECT_DOUBLE_EQ(moved.left_ankle[0], plain.left_ankle[0]);  // the stance foot keeps its place
}

}  // namespace
}  // namespace sp::walking
