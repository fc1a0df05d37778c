// Two free bodies joined by a coupling spring oscillate at sqrt(k / mu).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/world/scene_builder.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

spec::Body free_body(const std::string& name, double m, double x) {
  spec::Body b;
  b.name = name;
  b.base_pos = {x, 0, 1};
  b.links.push_back(make_link("core", -1, {0, 0, 0}, m, {0, 0, 0}, {0.01, 0.01, 0.01}));
  return b;
}

spec::Coupling coupling(const std::string& a, const std::string& la, spec::Vec3 pa, const std::string& b,
                        const std::string& lb, spec::Vec3 pb, double kp, double kd, bool stable) {
  spec::Coupling c;
  c.name = "cuff";
  c.body_a = a;
  c.link_a = la;
  c.point_a = pa;
  c.body_b = b;
  c.link_b = lb;
  c.point_b = pb;
  c.kp = spec::scalar3(kp);
  c.kd = spec::scalar3(kd);
  c.stable = stable;
  return c;
}

TEST(Coupling, TwoBodiesOscillateAtSqrtKOverReducedMass) {
  const double m1 = 2.0, m2 = 3.0, k = 150.0, rest = 0.5;
  spec::Scene s;
  s.gravity = {0, 0, 0};
  s.bodies.push_back(free_body("a", m1, 0.0));
  s.bodies.push_back(free_body("b", m2, rest + 0.05));
  // the spring is relaxed when b is `rest` ahead of a
  s.couplings.push_back(coupling("a", "core", {rest, 0, 0}, "b", "core", {0, 0, 0}, k, 0.0, false));
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  auto stretch = [&] { return h.get("b.base.pos[0]") - h.get("a.base.pos[0]") - rest; };
  std::vector<double> crossings;
  double prev = stretch();
  double momentum_drift = 0.0;
  while (h.t < 5.0) {
    const double t0 = h.t;
    ASSERT_TRUE(h.step().ok);
    const double now = stretch();
    if (prev < 0 && now >= 0) crossings.push_back(t0 + (h.t - t0) * (-prev) / (now - prev));
    prev = now;
    momentum_drift = std::max(momentum_drift, std::abs(m1 * h.get("a.base.linvel[0]") + m2 * h.get("b.base.linvel[0]")));
  }
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double mu = m1 * m2 / (m1 + m2);
  const double expected = 2 * std::numbers::pi / std::sqrt(k / mu);
  EXPECT_NEAR(period / expected, 1.0, 1e-3) << "period " << period << " s, expected " << expected << " s";
  // Equal and opposite forces: total momentum stays zero.
  EXPECT_LT(momentum_drift, 1e-9);
  EXPECT_NEAR(h.get("cuff.force[0]"), -k * stretch(), 1.0);
}



// A stable coupling's cache holds W = W_a + W_b, the points' inverse inertia: for a free rigid
// body at a point r from its COM, W = I/m + [r]x^T I^-1 [r]x (world = body axes here); a
// fixed body without joints adds nothing.
TEST(Coupling, StableDamperUsesThePointsInverseInertia) {
  spec::Scene s;
  s.gravity = {0, 0, 0};
  spec::Body wall;
  wall.name = "wall";
  wall.fixed_base = true;
  wall.links.push_back(make_link("core", -1, {0, 0, 0}, 5.0, {0, 0, 0}, {0.1, 0.1, 0.1}));
  s.bodies.push_back(wall);
  const double m = 2.0;
  const spec::Vec3 inertia{0.1, 0.2, 0.3}, r{0.1, 0.2, -0.1};
  spec::Body b;
  b.name = "b";
  b.base_pos = {0, 0, 1};
  b.links.push_back(make_link("core", -1, {0, 0, 0}, m, {0, 0, 0}, inertia));
  s.bodies.push_back(b);
  s.couplings.push_back(coupling("wall", "core", {r[0], r[1], 1 + r[2]}, "b", "core", r, 100.0, 1.0, true));
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  std::vector<double> state(h.sim->state_size());
  h.sim->save_state(state);
  const int off = h.model->couplings[0].cache_offset;
  ASSERT_GE(off, 0);
  // [r]x^T I^-1 [r]x, written out
  const double rx[3][3] = {{0, -r[2], r[1]}, {r[2], 0, -r[0]}, {-r[1], r[0], 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double w = i == j ? 1.0 / m : 0.0;
      for (int k = 0; k < 3; ++k) w += rx[k][i] * rx[k][j] / inertia[k];
      EXPECT_NEAR(state[off + 3 * i + j], w, 1e-12) << "W(" << i << "," << j << ")";
    }
}

// The damper is implicit, the spring is not: a 1 kg mass hanging on a stable coupling from a
// fixed body sags exactly m g / kp.
TEST(Coupling, StableDamperKeepsTheStaticStiffness) {
  spec::Scene s;
  spec::Body wall;
  wall.name = "wall";
  wall.fixed_base = true;
  wall.base_pos = {0, 0, 2};
  wall.links.push_back(make_link("core", -1, {0, 0, 0}, 5.0, {0, 0, 0}, {0.1, 0.1, 0.1}));
  s.bodies.push_back(wall);
  s.bodies.push_back(free_body("b", 1.0, 0.0));
  const double kp = 1000.0;
  s.couplings.push_back(coupling("wall", "core", {0, 0, -1}, "b", "core", {0, 0, 0}, kp, 50.0, true));
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  while (h.t < 3.0) ASSERT_TRUE(h.step().ok);
  EXPECT_NEAR(1.0 - h.get("b.base.pos[2]"), 9.81 / kp, 1e-9);
  EXPECT_NEAR(h.get("cuff.force[2]"), 9.81, 1e-6);
}

// A stiff cuff between two light links: dt kd W = 4 (explicit damping diverges past 2); the
// stable damper settles it.
TEST(Coupling, StableDamperHoldsAStiffCuffBetweenLightLinks) {
  for (bool stable : {false, true}) {
    spec::Scene s;
    s.gravity = {0, 0, 0};
    spec::Body arm;
    arm.name = "arm";
    arm.fixed_base = true;
    arm.base_pos = {0, 0, 1};
    arm.links.push_back(make_link("core", -1, {0, 0, 0}, 1.0, {0, 0, 0}, {0.01, 0.01, 0.01}));
    spec::Link l = make_link("hand", 0, {0, 0, 0}, 0.05, {0.1, 0, 0}, {1e-5, 1e-5, 1e-5});
    l.joint = revolute({0, 0, 1});
    arm.links.push_back(l);
    s.bodies.push_back(arm);
    s.bodies.push_back(free_body("b", 0.05, 0.0));
    s.bodies.back().base_pos = {0.1, 0.001, 1};   // 1 mm off
    s.couplings.push_back(coupling("arm", "hand", {0.1, 0, 0}, "b", "core", {0, 0, 0}, 1e5, 200.0, stable));
    Harness h(s);
    ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
    bool ok = true;
    double force = 0.0;   // |force on b| [N]; 100 N at the initial 1 mm
    while (h.t < 1.0 && ok) {
      ok = h.step().ok;
      force = std::hypot(h.get("cuff.force[0]"), h.get("cuff.force[1]"), h.get("cuff.force[2]"));
      if (!(force < 1e4)) ok = false;
    }
    if (stable) {
      EXPECT_TRUE(ok);
      EXPECT_LT(force, 1e-6);
    } else {
      EXPECT_FALSE(ok) << "explicit damping at dt kd W = 4 should diverge (force " << force << " N)";
    }
  }
}

}  // namespace
}  // namespace sp::world::testing
