// Pendulum periods against the analytic results: small amplitude (2 pi sqrt(I/(m g L))) and
// 90 degrees (complete elliptic integral of the first kind).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sp::world::testing
