// The 22-DOF humanoid of scenes/bodies/humanoid22.sps (loaded through the scene language):
// its mass, height and COM match the scene, and it stands for 10 s under the paper's PD
// gains (Kp 2000, Kd 100) and ground model at 0.5 ms with its CoP inside the support polygon.
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/load.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

spec::Scene load_standing() {
  dsl::LoadResult r = dsl::load_scene(std::string(SP_SOURCE_DIR) + "/examples/humanoid_standing.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  return r.scene ? *r.scene : spec::Scene{};
}

// Zero-pose world position of each link frame, from the scene alone (frames are parallel).
std::vector<spec::Vec3> link_origins(const spec::Body& b) {
  std::vector<spec::Vec3> o(b.links.size());
  for (size_t i = 0; i < b.links.size(); ++i) {
    const spec::Link& l = b.links[i];
    const spec::Vec3 p = l.parent < 0 ? b.base_pos : o[l.parent];
    const spec::Vec3 d = l.parent < 0 ? spec::Vec3{0, 0, 0} : l.origin;
    o[i] = {p[0] + d[0], p[1] + d[1], p[2] + d[2]};
  }
  return o;
}

TEST(Humanoid, MassHeightAndComMatchTheScene) {
  const spec::Scene s = load_standing();
  ASSERT_EQ(s.bodies.size(), 1u);
  const spec::Body& b = s.bodies[0];
  // The scene's own numbers: total mass, standing height (sole to the top of the head), COM.
  const auto o = link_origins(b);
  double mass = 0, com_z = 0, sole = INFINITY, top = -INFINITY;
  for (size_t i = 0; i < b.links.size(); ++i) {
    const spec::Link& l = b.links[i];
    mass += l.mass;
    com_z += l.mass * (o[i][2] + l.com[2]);
    for (const auto& p : l.points)
      if (p.contact) sole = std::min(sole, o[i][2] + p.pos[2]);
    if (l.shape.kind == spec::Shape::Kind::Sphere) top = std::max(top, o[i][2] + l.shape_offset[2] + l.shape.radius);
  }
  com_z /= mass;
  EXPECT_NEAR(mass, 60.0, 1e-9);
  EXPECT_NEAR(top - sole, 1.58, 1e-9);

  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  EXPECT_EQ(h.model->bodies[0].joints.size(), 22u);
  EXPECT_NEAR(h.get("robot.mass"), mass, 1e-9);
  EXPECT_NEAR(h.get("robot.com[2]"), com_z, 1e-9);
  double sim_sole = INFINITY;
  const int head = b.find_link("head");
  ASSERT_GE(head, 0);
  const double sim_top = h.get("robot.head.pos[2]") + b.links[head].shape_offset[2] + b.links[head].shape.radius;
  const int foot = b.find_link("l_foot");
  ASSERT_GE(foot, 0);
  for (const auto& p : b.links[foot].points) sim_sole = std::min(sim_sole, h.get("robot.l_foot.pos[2]") + p.pos[2]);
  EXPECT_NEAR(sim_top - sim_sole, 1.58, 1e-9);
  std::printf("humanoid22: mass %.3f kg, height %.4f m, COM height %.4f m (%.3f H) above the soles\n", mass,
              top - sole, com_z - sole, (com_z - sole) / 1.58);
}

TEST(Humanoid, StandsTenSecondsUnderPaperGainsWithCopInsideSupport) {
  Harness h(load_standing());
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  ASSERT_EQ(h.model->pd.size(), 1u);
  EXPECT_EQ(h.model->pd[0].kp, 2000.0);
  EXPECT_EQ(h.model->pd[0].kd, 100.0);
  EXPECT_EQ(h.scene.experiment.step, 0.5e-3);
  double min_margin = INFINITY, min_height = INFINITY, max_angle = 0, t_min = 0;
  while (h.t < 10.0) {
    const engine::StepStatus st = h.step();
    ASSERT_TRUE(st.ok) << st.message;
    if (h.get("robot.support.margin") < min_margin) t_min = h.t;
    min_margin = std::min(min_margin, h.get("robot.support.margin"));
    min_height = std::min(min_height, h.get("robot.base.height"));
  }
  for (int j = 0; j < 22; ++j) max_angle = std::max(max_angle, std::abs(h.get("robot.joints.angle[" + std::to_string(j) + "]")));
  std::printf("standing 10 s: min CoP margin %.4f m at t = %.3f s, min base height %.4f m, max |joint angle| %.4f rad at the end\n",
              min_margin, t_min, min_height, max_angle);
  EXPECT_GT(min_margin, 0.0);
  EXPECT_GT(min_height, 0.8);
  EXPECT_EQ(h.get("robot.support.count"), 4.0);  // both soles flat side by side: a rectangle
  EXPECT_LT(max_angle, 0.05);
}

}  // namespace
}  // namespace sp::world::testing
