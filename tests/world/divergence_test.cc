// Divergence is caught at the step where it happens and named (time, body, link, quantity).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dsl/load.h"
#include "tests/world/scene_builder.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

// A pendulum driven by joint_torque node "drive" reading signal "ext.u".
spec::Scene driven_pendulum() {
  spec::Scene s;
  spec::Body b;
  b.name = "p";
  b.fixed_base = true;
  b.links.push_back(make_link("support", -1, {0, 0, 0}, 1.0, {0, 0, 0}, {1e-3, 1e-3, 1e-3}));
  spec::Link arm = make_link("arm", 0, {0, 0, 0}, 1.0, {0, 0, -0.5}, {1e-3, 1e-3, 1e-3});
  arm.joint = revolute({0, 1, 0});
  b.links.push_back(arm);
  s.bodies.push_back(b);
  s.nodes.push_back(joint_torque_node("drive", "p", "ext.u"));
  return s;
}

TEST(Divergence, SpeedPinnedAtBulletsCapIsReportedWithJointAndTime) {
  Harness h(driven_pendulum());
  ASSERT_TRUE(h.compile({{"ext.u", 1}})) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  h.set("ext.u", 1e5);  // 1e5 N m on a 0.25 kg m^2 pendulum: 100 rad/s within 0.25 ms
  engine::StepStatus s;
  int steps = 0;
  while ((s = h.step()).ok && steps < 100) ++steps;
  ASSERT_FALSE(s.ok);
  EXPECT_LT(steps, 5);
  EXPECT_NE(s.message.find("body 'p', link 'arm'"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("speed of joint 'arm' pinned at the 100 rad/s cap"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("at t = "), std::string::npos) << s.message;
}

// The cap is a setting: a whirl that is valid at 150 rad/s (the passive whirl reached
// 124 rad/s in MuJoCo) diverges "pinned" at Bullet's default 100 and runs with
// `world { max_joint_speed = 300 rad/s }`, whose value Bullet and the check both use.
TEST(Divergence, SpeedCapIsTheWorldsSetting) {
  auto spin = [](double cap) {
    spec::Scene s = driven_pendulum();
    s.gravity = {0, 0, 0};
    s.bodies[0].links[1].com = {0, 0, -0.1};   // 15 m/s at 150 rad/s: under the 50 m/s link-speed check
    s.max_joint_speed = cap;
    Harness h(s);
    EXPECT_TRUE(h.compile({{"ext.u", 1}})) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
    h.set("ext.u", 50.0);   // 50 N m on 0.011 kg m^2: 150 rad/s after 33 ms
    engine::StepStatus st;
    while ((st = h.step()).ok && h.get("p.arm.velocity") < 150.0 && h.steps < 1000) {
    }
    return std::make_pair(st, h.get("p.arm.velocity"));
  };
  const auto [capped, v_capped] = spin(100.0);
  EXPECT_FALSE(capped.ok);
  EXPECT_NE(capped.message.find("pinned at the 100 rad/s cap"), std::string::npos) << capped.message;
  EXPECT_NE(capped.message.find("world { max_joint_speed = ... }"), std::string::npos) << capped.message;
  const auto [free, v_free] = spin(300.0);
  EXPECT_TRUE(free.ok) << free.message;
  EXPECT_GE(v_free, 150.0);
  // The scene language's setting, in rad/s; its dimension is checked.
  dsl::LoadResult r = dsl::load_scene_text("world { max_joint_speed = 300 rad/s }\n", "cap.sps");
  ASSERT_TRUE(r.ok()) << r.rendered();
  EXPECT_EQ(r.scene->max_joint_speed, 300.0);
  EXPECT_FALSE(dsl::load_scene_text("world { max_joint_speed = 0 rad/s }\n", "cap.sps").ok());
  EXPECT_FALSE(dsl::load_scene_text("world { max_joint_speed = 3 m }\n", "cap.sps").ok());
}

TEST(Divergence, NanTorqueIsReportedNotPropagated) {
  Harness h(driven_pendulum());
  ASSERT_TRUE(h.compile({{"ext.u", 1}}));
  h.set("ext.u", std::numeric_limits<double>::quiet_NaN());
  const engine::StepStatus s = h.step();
  ASSERT_FALSE(s.ok);
  EXPECT_NE(s.message.find("NaN"), std::string::npos) << s.message;
}

TEST(Divergence, ModestTorqueRunsFine) {
  Harness h(driven_pendulum());
  ASSERT_TRUE(h.compile({{"ext.u", 1}}));
  h.set("ext.u", 1.0);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(h.step().ok);
  EXPECT_EQ(h.get("p.arm.torque"), 1.0);
  EXPECT_GT(h.get("p.arm.angle"), 0.0);  // positive torque about +y turns the arm positively
}

TEST(Divergence, UnknownJointInPdIsASceneError) {
  spec::Scene s = driven_pendulum();
  s.nodes[0].kind = "pd";
  spec::Value joints;
  joints.kind = spec::Value::Kind::SignalList;
  joints.list = {"elbow"};
  s.nodes[0].params["joints"] = joints;
  s.nodes[0].params.erase("torque");
  Harness h(s);
  EXPECT_FALSE(h.compile());
  ASSERT_FALSE(h.ctx.errors.empty());
  EXPECT_NE(h.ctx.errors[0].find("no revolute or prismatic joint 'elbow'"), std::string::npos) << h.ctx.errors[0];
}

}  // namespace
}  // namespace sp::world::testing
