// robot.cop_heading: the CoP relative to the base origin in the heading (yaw-only) frame.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/world/scene_builder.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

TEST(CopHeading, IsTheCopRelativeToTheBaseInTheHeadingFrame) {
  // A box turned 90 deg about z, away from the world origin, with its centre of mass 5 cm
  // ahead of and 2 cm left of its frame origin: resting, its CoP is under the COM, so
  // cop_heading = [0.05, 0.02] m whatever the position and yaw (world cop - base is rotated).
  const double s2 = std::sqrt(0.5);
  spec::Scene s;
  s.gravity = {0, 0, -9.81};
  s.ground = spring_damper_ground(30000.0, 1000.0, 2500.0);
  spec::Body b = contact_box("box", 20.0, {0.4, 0.3, 0.2}, {1.0, 2.0, 0.099});
  b.base_quat = {0.0, 0.0, s2, s2};
  b.links[0].com = {0.05, 0.02, 0.0};
  s.bodies.push_back(b);
  Harness hs(s);
  ASSERT_TRUE(hs.compile()) << (hs.ctx.errors.empty() ? "" : hs.ctx.errors[0]);
  while (hs.t < 2.0) {
    ASSERT_TRUE(hs.step().ok);
    const double yaw = hs.get("box.base.rpy[2]");
    const double dx = hs.get("box.cop[0]") - hs.get("box.base.pos[0]");
    const double dy = hs.get("box.cop[1]") - hs.get("box.base.pos[1]");
    ASSERT_NEAR(hs.get("box.cop_heading[0]"), std::cos(yaw) * dx + std::sin(yaw) * dy, 1e-12);
    ASSERT_NEAR(hs.get("box.cop_heading[1]"), -std::sin(yaw) * dx + std::cos(yaw) * dy, 1e-12);
  }
  EXPECT_NEAR(hs.get("box.base.rpy[2]"), std::numbers::pi / 2, 1e-4);  // drifts ~1e-6 rad
  EXPECT_NEAR(hs.get("box.cop_heading[0]"), 0.05, 1e-3);
  EXPECT_NEAR(hs.get("box.cop_heading[1]"), 0.02, 1e-3);
  // In the world frame the offset is turned: 5 cm ahead is +y, 2 cm left is -x.
  EXPECT_NEAR(hs.get("box.cop[1]") - hs.get("box.base.pos[1]"), 0.05, 1e-3);
  EXPECT_NEAR(hs.get("box.cop[0]") - hs.get("box.base.pos[0]"), -0.02, 1e-3);
}

}  // namespace
}  // namespace sp::world::testing
