// The paper's ground model: a box resting on its corners sinks m g / (n kp_z).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <Eigen/Dense>

#include "engine/world/ground_contact.h"

#include "tests/world/scene_builder.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

TEST(GroundContact, RestingBoxSinksWeightOverContactStiffness) {
  const double m = 20.0, kp = 30000.0, g = 9.81, h = 0.2;
  spec::Scene s;
  s.gravity = {0, 0, -g};
  s.ground = spring_damper_ground(kp, 1000.0, 2500.0);
  s.bodies.push_back(contact_box("box", m, {0.4, 0.3, h}, {0.0, 0.0, 0.5 * h + 0.01}));
  Harness hs(s);
  ASSERT_TRUE(hs.compile()) << (hs.ctx.errors.empty() ? "" : hs.ctx.errors[0]);
  while (hs.t < 3.0) ASSERT_TRUE(hs.step().ok) << "t = " << hs.t;
  const int n = 4;  // the bottom corners touch
  const double expected = m * g / (n * kp);
  const double sink = -(hs.get("box.base.pos[2]") - 0.5 * h);
  EXPECT_NEAR(sink / expected, 1.0, 0.01) << "sink " << sink << " m, expected " << expected << " m";
  EXPECT_NEAR(hs.get("box.contact_force[2]"), m * g, 1e-3 * m * g);
  EXPECT_EQ(hs.get("box.support.count"), 4.0);
  EXPECT_NEAR(hs.get("box.support.area"), 0.4 * 0.3, 1e-9);
  // The CoP of a level box is under its centre, 0.15 m from the nearest (long) edge.
  EXPECT_NEAR(hs.get("box.cop[0]"), 0.0, 1e-6);
  EXPECT_NEAR(hs.get("box.support.margin"), 0.15, 1e-6);
}

TEST(GroundContact, SlidingBoxIsSlowedByViscousFriction) {
  // Horizontal friction is purely viscous (Eqs. 17-18): a box pushed sideways stops.
  spec::Scene s;
  s.ground = spring_damper_ground(30000.0, 1000.0, 2500.0);
  spec::Body b = contact_box("box", 20.0, {0.4, 0.3, 0.2}, {0.0, 0.0, 0.099});
  b.base_lin_vel = {1.0, 0.0, 0.0};
  s.bodies.push_back(b);
  Harness hs(s);
  ASSERT_TRUE(hs.compile());
  while (hs.t < 1.0) ASSERT_TRUE(hs.step().ok);
  EXPECT_LT(std::abs(hs.get("box.base.linvel[0]")), 1e-3);
  EXPECT_GT(hs.get("box.base.pos[0]"), 0.0);
}

// add_damping_term gives C += J^T D J with the bits of the 6x6 product it replaces, over
// random contact offsets (and zero components) and dampings, accumulated as in a foot solve.
TEST(GroundContact, DampingTermHasTheBitsOfTheProduct) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-0.2, 0.2), gain(0.0, 5000.0);
  int compared = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Eigen::Vector3d d(gain(rng), gain(rng), trial % 3 == 0 ? 1000.0 : gain(rng));
    Eigen::Matrix<double, 6, 6> fast = Eigen::Matrix<double, 6, 6>::Zero(), product = fast;
    for (int point = 0; point < 1 + trial % 8; ++point) {
      Eigen::Vector3d r(pos(rng), pos(rng), pos(rng));
      if (trial % 101 == 0) r[point % 3] = 0.0;
      Eigen::Matrix3d s;
      s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
      Eigen::Matrix<double, 3, 6> J;
      J << Eigen::Matrix3d::Identity(), -s;
      product += J.transpose() * d.asDiagonal() * J;
      add_damping_term(d, r, fast);
    }
    for (int i = 0; i < 36; ++i) {
      const double a = fast.data()[i], b = product.data()[i];
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "trial " << trial << ", entry " << i % 6 << "," << i / 6 << ": "
                                                   << a << " vs " << b;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 20000 * 36);
}

}  // namespace
}  // namespace sp::world::testing
