// WorldSim's state contract and the Bullet ground model.
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/load.h"
#include "tests/world/scene_builder.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

TEST(WorldSim, SavedStateContinuesBitIdentically) {
  dsl::LoadResult r = dsl::load_scene(std::string(SP_SOURCE_DIR) + "/examples/humanoid_standing.sps");
  ASSERT_TRUE(r.ok()) << r.rendered();
  Harness h(*r.scene);
  ASSERT_TRUE(h.compile());
  for (int i = 0; i < 150; ++i) ASSERT_TRUE(h.step().ok);   // past an inertia-cache refresh
  std::vector<double> saved(h.sim->state_size());
  h.sim->save_state(saved);
  const double t_saved = h.t;
  const long steps_saved = h.steps;
  for (int i = 0; i < 150; ++i) ASSERT_TRUE(h.step().ok);
  const std::vector<double> first = h.signals;
  h.sim->load_state(saved);
  h.t = t_saved;
  h.steps = steps_saved;
  h.publish();
  for (int i = 0; i < 150; ++i) ASSERT_TRUE(h.step().ok);
  ASSERT_EQ(first.size(), h.signals.size());
  for (size_t k = 0; k < first.size(); ++k) ASSERT_EQ(first[k], h.signals[k]) << "signal slot " << k;
}

TEST(WorldSim, BoxRestsOnBulletsOwnGround) {
  spec::Scene s;
  s.ground.model = spec::Ground::Model::Bullet;
  s.bodies.push_back(contact_box("box", 5.0, {0.4, 0.3, 0.2}, {0.0, 0.0, 0.3}));
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  while (h.t < 2.0) ASSERT_TRUE(h.step().ok);
  // Dropped from 0.2 m, it comes to rest on its face (within Bullet's collision margins).
  EXPECT_NEAR(h.get("box.base.pos[2]"), 0.1, 0.01);
  EXPECT_LT(std::abs(h.get("box.base.linvel[2]")), 1e-2);
}

}  // namespace
}  // namespace sp::world::testing
