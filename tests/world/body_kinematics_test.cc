// BodyKinematics: its link velocities are Bullet's compTreeLinkVelocities bit for bit, and
// links left out by set_needed are NaN (never stale) until complete() computes them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "dsl/load.h"
#include "engine/world/body_kinematics.h"
#include "engine/world/multibody_factory.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

bool same_bits(const btVector3& a, const btVector3& b) {
  for (int k = 0; k < 3; ++k) {
    const double x = a[k], y = b[k];
    if (std::memcmp(&x, &y, sizeof x) != 0) return false;
  }
  return true;
}

spec::Scene pushed_humanoid() {
  dsl::LoadResult r = dsl::load_scene(std::string(SP_SOURCE_DIR) + "/examples/humanoid_standing.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  spec::Scene s = r.scene ? *r.scene : spec::Scene{};
  if (!s.bodies.empty()) {
    s.bodies[0].base_lin_vel = {0.6, -0.3, 0.2};
    s.bodies[0].base_pos[2] += 0.05;   // falls onto its feet
  }
  return s;
}

// A pushed humanoid stepped by the world, and a separate multibody of it that load() sets to
// the world's current state.
class BodyKinematicsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(h.compile());
    mb = make_multibody(b(), false);
    state.resize(h.sim->state_size());
  }
  const BodyModel& b() const { return h.model->bodies[0]; }
  void load() {
    h.sim->save_state(state);
    write_multibody_state(b(), std::span<const double>(state).subspan(b().state_offset, b().state_size()), *mb);
  }
  Harness h{pushed_humanoid()};
  std::unique_ptr<btMultiBody> mb;
  std::vector<double> state;
};

// The humanoid's states along 0.5 s of a pushed stand.
TEST_F(BodyKinematicsTest, LinkVelocitiesAreBulletsBitForBit) {
  const BodyModel& b = this->b();
  std::vector<btVector3> omega_ours(b.links.size()), vel_ours(b.links.size()), omega(b.links.size()),
      vel(b.links.size());
  int compared = 0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(h.step().ok);
    load();
    mb->compTreeLinkVelocities(omega.data(), vel.data());
    link_velocities(*mb, omega_ours.data(), vel_ours.data());
    for (size_t i = 0; i < b.links.size(); ++i) {
      ASSERT_TRUE(same_bits(omega[i], omega_ours[i])) << "link " << i << " at step " << k;
      ASSERT_TRUE(same_bits(vel[i], vel_ours[i])) << "link " << i << " at step " << k;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1000 * static_cast<int>(b.links.size()));
}

TEST_F(BodyKinematicsTest, LinksNotNeededAreNaNUntilCompleted) {
  const BodyModel& b = this->b();
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(h.step().ok);
  load();
  BodyKinematics all, some;
  std::vector<char> needed(b.links.size(), 0);
  needed[0] = needed[3] = 1;
  some.set_needed(needed);
  all.refresh(*mb);
  some.refresh(*mb);
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < b.links.size(); ++i) {
      const LinkState &x = all.links()[i], &y = some.links()[i];
      EXPECT_TRUE(same_bits(x.com, y.com));
      if (needed[i]) {
        EXPECT_TRUE(same_bits(x.vel, y.vel) && same_bits(x.omega, y.omega) && same_bits(x.rot[1], y.rot[1]));
      } else {
        EXPECT_TRUE(std::isnan(y.vel.x()) && std::isnan(y.omega.y()) && std::isnan(y.rot[2][2]) && std::isnan(y.quat.w()));
      }
    }
    some.complete();
    for (size_t i = 0; i < b.links.size(); ++i)
      EXPECT_TRUE(same_bits(all.links()[i].vel, some.links()[i].vel) && same_bits(all.links()[i].rot[0], some.links()[i].rot[0]));
    some.refresh(*mb);   // completed links are NaN again
  }
}

}  // namespace
}  // namespace sp::world::testing
