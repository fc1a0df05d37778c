// Pendulum periods against the analytic results: small amplitude (2 pi sqrt(I/(m g L))) and
// 90 degrees (complete elliptic integral of the first kind).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/world/scene_builder.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

constexpr double kLength = 1.0, kMass = 1.0, kInertia = 1e-3, kG = 9.81;

spec::Scene pendulum_scene(double amplitude) {
  spec::Scene s;
  s.gravity = {0, 0, -kG};
  spec::Body b;
  b.name = "pendulum";
  b.fixed_base = true;
  b.base_pos = {0, 0, 2};
  b.links.push_back(make_link("support", -1, {0, 0, 0}, 1.0, {0, 0, 0}, {1e-3, 1e-3, 1e-3}));
  spec::Link arm = make_link("arm", 0, {0, 0, 0}, kMass, {0, 0, -kLength}, {kInertia, kInertia, kInertia});
  arm.joint = revolute({0, 1, 0}, amplitude);
  b.links.push_back(arm);
  s.bodies.push_back(b);
  return s;
}

// Mean period from upward zero crossings of the joint angle over `duration`.
double measured_period(Harness& h, double duration) {
  std::vector<double> crossings;
  double prev = h.get("pendulum.arm.angle");
  while (h.t < duration) {
    const double t0 = h.t;
    EXPECT_TRUE(h.step().ok);
    const double now = h.get("pendulum.arm.angle");
    if (prev < 0 && now >= 0) crossings.push_back(t0 + (h.t - t0) * (-prev) / (now - prev));
    prev = now;
  }
  EXPECT_GE(crossings.size(), 3u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

double analytic_period(double amplitude) {
  const double ip = kInertia + kMass * kLength * kLength;
  return 4.0 * std::sqrt(ip / (kMass * kG * kLength)) * std::comp_ellint_1(std::sin(amplitude / 2));
}

TEST(Pendulum, SmallAmplitudePeriodMatchesLinearTheory) {
  Harness h(pendulum_scene(2.0 * std::numbers::pi / 180));
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  const double linear = 2 * std::numbers::pi * std::sqrt((kInertia + kMass * kLength * kLength) / (kMass * kG * kLength));
  const double T = measured_period(h, 12.0);
  EXPECT_NEAR(T / linear - 1.0, 0.0, 1e-3) << "T = " << T << " s, linear theory " << linear << " s";
}

TEST(Pendulum, NinetyDegreePeriodMatchesEllipticIntegral) {
  Harness h(pendulum_scene(std::numbers::pi / 2));
  ASSERT_TRUE(h.compile());
  const double T = measured_period(h, 12.0);
  const double exact = analytic_period(std::numbers::pi / 2);
  EXPECT_NEAR(T / exact - 1.0, 0.0, 1e-3) << "T = " << T << " s, elliptic integral " << exact << " s";
  // The 90-degree period is 18 % longer than the linear one: the test can tell them apart.
  EXPECT_GT(T / analytic_period(1e-6), 1.15);
}


// Joint limits: released inside [0.5, 1.0] rad, gravity swings the arm down onto the lower limit,
// where it rests tau / k past it (k = 0.25 / (dt^2 a_ii), docs/physics.md); without the limit
// it swings through 0.
TEST(Pendulum, JointLimitStopsTheArm) {
  for (bool limited : {false, true}) {
    spec::Scene s = pendulum_scene(0.8);
    spec::Joint& j = s.bodies[0].links[1].joint;
    j.limited = limited;
    j.lower = 0.5;
    j.upper = 1.0;
    Harness h(s);
    ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
    double lowest = 1e9;
    while (h.t < 3.0) {
      ASSERT_TRUE(h.step().ok);
      lowest = std::min(lowest, h.get("pendulum.arm.angle"));
    }
    if (!limited) {
      EXPECT_LT(lowest, -0.5);
      continue;
    }
    const double a = 1.0 / (kInertia + kMass * kLength * kLength), dt = h.model->step;
    const double k = 0.25 / (dt * dt * a), tau = kMass * kG * kLength * std::sin(0.5);
    // It hits the limit at v (energy from 0.8 rad down to 0.5); an undamped spring would stop it
    // v / omega_n past the limit, the critical damper sooner.
    const double v = std::sqrt(2 * kMass * kG * kLength * (std::cos(0.5) - std::cos(0.8)) * a);
    EXPECT_GT(lowest, 0.5 - v / std::sqrt(k * a));
    EXPECT_NEAR(h.get("pendulum.arm.angle"), 0.5 - tau / k, 0.05 * tau / k);   // at rest on it
  }
}

}  // namespace
}  // namespace sp::world::testing
