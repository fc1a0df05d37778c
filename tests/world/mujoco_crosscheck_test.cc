// Independent cross-check: the double pendulum of double_pendulum.h simulated by MuJoCo
// (Debian libmujoco-dev) and by our Bullet world agree to 1e-3 rad over 2 s. Both use
// semi-implicit Euler at 0.5 ms. Skips, visibly, where MuJoCo is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "tests/world/double_pendulum.h"
#include "tests/world/test_context.h"

#ifdef SP_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace sp::world::testing {
namespace {

#ifdef SP_HAVE_MUJOCO
// The same model in MJCF: hinges about y, explicit inertials, no contacts.
std::string mjcf(const DoublePendulum& p) {
  char buf[1600];
  std::snprintf(buf, sizeof buf, R"(<mujoco>
  <option timestep="0.0005" gravity="0 0 %g" integrator="Euler"/>
  <worldbody>
    <body name="upper" pos="0 0 2">
      <joint name="j1" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 %g" mass="%g" diaginertia="%g %g %g"/>
      <body name="lower" pos="0 0 %g">
        <joint name="j2" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 %g" mass="%g" diaginertia="%g %g %g"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)", -p.g, -p.c1, p.m1, p.i_other, p.i1, p.i_other, -p.l1, -p.c2, p.m2, p.i_other, p.i2, p.i_other);
  return buf;
}
#endif

TEST(MujocoCrossCheck, DoublePendulumAgreesWithMujocoOver2s) {
#ifndef SP_HAVE_MUJOCO
  std::printf("*** MuJoCo (libmujoco-dev) not found at configure time: cross-check SKIPPED ***\n");
  GTEST_SKIP() << "MuJoCo not installed: independent cross-check skipped";
#else
  const DoublePendulum p;
  const double q1 = 1.2, q2 = -0.6;
  const std::string path = ::testing::TempDir() + "/sp_double_pendulum.xml";
  std::ofstream(path) << mjcf(p);
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  mjData* d = mj_makeData(m);
  d->qpos[0] = q1;
  d->qpos[1] = q2;
  Harness h(p.scene(q1, q2));
  ASSERT_TRUE(h.compile());
  double worst = 0.0;
  while (h.t < 2.0 - 1e-12) {
    mj_step(m, d);
    ASSERT_TRUE(h.step().ok);
    worst = std::max({worst, std::abs(h.get("dp.upper.angle") - d->qpos[0]), std::abs(h.get("dp.lower.angle") - d->qpos[1])});
  }
  std::printf("MuJoCo %s vs stylephase/Bullet, double pendulum, 2 s at 0.5 ms: max |angle difference| = %.3g rad\n",
              mj_versionString(), worst);
  EXPECT_LT(worst, 1e-3);
  // The motion is large: the check compares a swing, not a pendulum at rest.
  EXPECT_GT(std::abs(d->qpos[0] - q1) + std::abs(d->qpos[1] - q2), 0.1);
  mj_deleteData(d);
  mj_deleteModel(m);
#endif
}

}  // namespace
}  // namespace sp::world::testing
