// Direct stepping (Stepping::Auto: each btMultiBody stepped with the calls the world makes,
// engine/world/direct_step.h) gives what btMultiBodyDynamicsWorld::stepSimulation gives:
// the whole state and every published signal agree after every step for 1 s, on scenes with
// the paper's contact, PD servos, joint damping, couplings and free, moving bodies; scenes it
// cannot reproduce (RK4, Bullet's collision ground) step through the world.
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/load.h"
#include "tests/world/double_pendulum.h"
#include "tests/world/scene_builder.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

spec::Scene standing_humanoid() {
  dsl::LoadResult r = dsl::load_scene(std::string(SP_SOURCE_DIR) + "/examples/humanoid_standing.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  return r.scene ? *r.scene : spec::Scene{};
}

// Largest difference between the two ways of stepping over `duration`, state and signals.
double max_difference(const spec::Scene& scene, double duration) {
  Harness direct(scene), world(scene);
  world.stepping = Stepping::World;
  EXPECT_TRUE(direct.compile()) << (direct.ctx.errors.empty() ? "" : direct.ctx.errors[0]);
  EXPECT_TRUE(world.compile());
  if (!direct.sim || !world.sim) return INFINITY;
  EXPECT_TRUE(direct.sim->steps_directly());
  EXPECT_FALSE(world.sim->steps_directly());
  std::vector<double> a(direct.sim->state_size()), b(world.sim->state_size());
  double worst = 0.0;
  while (direct.t < duration) {
    const engine::StepStatus sa = direct.step(), sb = world.step();
    EXPECT_TRUE(sa.ok) << sa.message;
    EXPECT_TRUE(sb.ok) << sb.message;
    if (!sa.ok || !sb.ok) return INFINITY;
    direct.sim->save_state(a);
    world.sim->save_state(b);
    for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    for (size_t k = 0; k < direct.signals.size(); ++k) {
      const double x = direct.signals[k], y = world.signals[k];
      if (std::isinf(x) || std::isinf(y)) {
        if (x != y) return INFINITY;   // support.margin is -inf without contact
        continue;
      }
      worst = std::max(worst, std::abs(x - y));
    }
  }
  return worst;
}

TEST(DirectStepping, StandingHumanoidEqualsWorldStepping) {
  const double d = max_difference(standing_humanoid(), 1.0);
  std::printf("standing humanoid, 1 s: max |direct - world| over state and signals = %.3g\n", d);
  EXPECT_LE(d, 1e-12);
}

TEST(DirectStepping, PushedHumanoidEqualsWorldStepping) {
  spec::Scene s = standing_humanoid();
  ASSERT_EQ(s.bodies.size(), 1u);
  s.bodies[0].base_lin_vel = {0.6, -0.3, 0.2};   // it stumbles: feet lift, contacts change
  const double d = max_difference(s, 1.0);
  std::printf("pushed humanoid, 1 s: max |direct - world| = %.3g\n", d);
  EXPECT_LE(d, 1e-12);
}

TEST(DirectStepping, CoupledBoxesOnTheGroundEqualWorldStepping) {
  spec::Scene s;
  s.ground = spring_damper_ground(30000, 1000, 2500);
  s.bodies.push_back(contact_box("a", 5.0, {0.4, 0.3, 0.2}, {0.0, 0.0, 0.15}));
  s.bodies.push_back(contact_box("b", 3.0, {0.3, 0.3, 0.2}, {0.6, 0.1, 0.3}));
  s.bodies[1].base_lin_vel = {-0.5, 0.2, 0.0};
  spec::Coupling c;
  c.name = "cuff";
  c.body_a = "a";
  c.link_a = s.bodies[0].links[0].name;
  c.point_a = {0.2, 0, 0.1};
  c.body_b = "b";
  c.link_b = s.bodies[1].links[0].name;
  c.point_b = {-0.15, 0, 0};
  c.kp = spec::scalar3(150.0);
  c.kd = spec::scalar3(5.0);
  s.couplings.push_back(c);
  const double d = max_difference(s, 1.0);
  std::printf("coupled boxes on the spring-damper ground, 1 s: max |direct - world| = %.3g\n", d);
  EXPECT_LE(d, 1e-12);
}

TEST(DirectStepping, DampedDoublePendulumEqualsWorldStepping) {
  spec::Scene s = DoublePendulum{}.scene(1.2, -0.6);
  s.bodies[0].links[1].joint.damping = 0.05;
  const double d = max_difference(s, 1.0);
  std::printf("damped double pendulum, 1 s: max |direct - world| = %.3g\n", d);
  EXPECT_LE(d, 1e-12);
}

TEST(DirectStepping, Rk4AndBulletGroundStepThroughTheWorld) {
  spec::Scene rk4 = DoublePendulum{}.scene(1.2, -0.6);
  rk4.physics_integrator = spec::Scene::PhysicsIntegrator::Rk4;
  Harness h(rk4);
  ASSERT_TRUE(h.compile());
  EXPECT_FALSE(h.sim->steps_directly());
  spec::Scene bullet;
  bullet.ground.model = spec::Ground::Model::Bullet;
  bullet.bodies.push_back(contact_box("box", 5.0, {0.4, 0.3, 0.2}, {0.0, 0.0, 0.3}));
  Harness g(bullet);
  ASSERT_TRUE(g.compile());
  EXPECT_FALSE(g.sim->steps_directly());
  spec::Scene plain = DoublePendulum{}.scene(1.2, -0.6);
  Harness p(plain);
  ASSERT_TRUE(p.compile());
  EXPECT_TRUE(p.sim->steps_directly());
}

}  // namespace
}  // namespace sp::world::testing
