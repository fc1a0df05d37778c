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

TEST(Coupling, TwoBodiesOscillateAtSqrtKOverReducedMass) {
  const double m1 = 2.0, m2 = 3.0, k = 150.0, rest = 0.5;
  spec::Scene s;
  s.gravity = {0, 0, 0};
  s.bodies.push_back(free_body("a", m1, 0.0));
  s.bodies.push_back(free_body("b", m2, rest + 0.05));
  spec::Coupling c;
  c.name = "cuff";
  c.body_a = "a";
  c.link_a = "core";
  c.point_a = {rest, 0, 0};  // the spring is relaxed when b is `rest` ahead of a
  c.body_b = "b";
  c.link_b = "core";
  c.kp = spec::scalar3(k);
  c.kd = spec::scalar3(0.0);
  s.couplings.push_back(c);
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

}  // namespace
}  // namespace sp::world::testing
