// An undamped double pendulum conserves energy: checked with an energy formula written in
// joint coordinates, independent of Bullet.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/world/double_pendulum.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

// Largest relative energy error over `duration` of the swing from (1.2, -0.6) rad.
double worst_energy_error(spec::Scene::PhysicsIntegrator integrator, double dt, double duration) {
  const DoublePendulum p;
  spec::Scene s = p.scene(1.2, -0.6);
  s.physics_integrator = integrator;
  s.experiment.step = dt;
  Harness h(s);
  EXPECT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  if (!h.sim) return INFINITY;
  const auto q1 = h.ctx.table.find("dp.upper.angle")->offset, q2 = h.ctx.table.find("dp.lower.angle")->offset;
  const auto w1 = h.ctx.table.find("dp.upper.velocity")->offset, w2 = h.ctx.table.find("dp.lower.velocity")->offset;
  auto energy = [&] { return p.energy(h.signals[q1], h.signals[q2], h.signals[w1], h.signals[w2]); };
  const double e0 = energy();
  double worst = 0.0;
  while (h.t < duration) {
    EXPECT_TRUE(h.step().ok);
    worst = std::max(worst, std::abs(energy() - e0) / std::abs(e0));
  }
  return worst;
}

TEST(DoublePendulum, Rk4EnergyIsConservedTo1e4Over10sAtHalfMillisecond) {
  const double err = worst_energy_error(spec::Scene::PhysicsIntegrator::Rk4, 0.5e-3, 10.0);
  std::printf("double pendulum, Bullet RK4, dt 0.5 ms: max relative energy error over 10 s = %.3g\n", err);
  EXPECT_LT(err, 1e-4);
}

TEST(DoublePendulum, SemiImplicitEulerEnergyErrorIsFirstOrderInStep) {
  // Bullet's default integrator is semi-implicit Euler, which is not symplectic for a
  // configuration-dependent mass matrix: the energy drifts in proportion to dt.
  using PI = spec::Scene::PhysicsIntegrator;
  const double coarse = worst_energy_error(PI::SemiImplicitEuler, 0.5e-3, 2.0);
  const double fine = worst_energy_error(PI::SemiImplicitEuler, 0.1e-3, 2.0);
  std::printf("double pendulum, semi-implicit Euler, 2 s: energy error %.3g at 0.5 ms, %.3g at 0.1 ms\n", coarse, fine);
  EXPECT_NEAR(coarse / fine, 5.0, 1.0);
  EXPECT_LT(coarse, 2e-2);
}

}  // namespace
}  // namespace sp::world::testing
