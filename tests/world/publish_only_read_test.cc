// publish_only_read (world.h): a world restricted to the signals some reader uses publishes
// those with the same bits as the unrestricted world, steps to the same state bit for bit,
// and leaves every other world signal NaN (never a stale value).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "dsl/load.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

spec::Scene pushed_humanoid() {
  dsl::LoadResult r = dsl::load_scene(std::string(SP_SOURCE_DIR) + "/examples/humanoid_standing.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  spec::Scene s = r.scene ? *r.scene : spec::Scene{};
  if (!s.bodies.empty()) s.bodies[0].base_lin_vel = {0.6, -0.3, 0.2};   // feet lift, contacts change
  return s;
}

// Steps the scene fully published and restricted to `read_names` side by side for `duration`.
// `unpublished` counts the NaN elements of the last step.
void compare(const spec::Scene& scene, const std::vector<std::string>& read_names, double duration,
             int& unpublished) {
  Harness full(scene);
  ASSERT_TRUE(full.compile()) << (full.ctx.errors.empty() ? "" : full.ctx.errors[0]);
  TestContext ctx(scene);
  std::unique_ptr<WorldModel> model = compile_world(scene, ctx);
  ASSERT_TRUE(model);
  const std::vector<engine::SignalSlot> inputs = ctx.resolve_inputs();
  ASSERT_TRUE(ctx.errors.empty()) << ctx.errors[0];
  std::vector<char> read(ctx.table.total_size(), 0);
  for (const std::string& n : read_names) {
    auto s = ctx.table.find(n);
    ASSERT_TRUE(s) << n;
    std::fill_n(read.begin() + s->offset, s->size, 1);
  }
  publish_only_read(*model, read);
  WorldSim sim(*model);
  std::vector<double> state(sim.state_size()), signals(ctx.table.total_size(), 0.0);
  sim.initial_state(state);
  sim.load_state(state);
  const double dt = scene.experiment.step;
  std::vector<double> a(sim.state_size()), b(sim.state_size());
  for (long k = 0; k * dt < duration; ++k) {
    sim.publish_sensors(k * dt, signals);
    unpublished = 0;
    for (size_t i = 0; i < signals.size(); ++i) {
      if (std::isnan(signals[i])) {
        ++unpublished;
        ASSERT_FALSE(read[i]) << "a read element is NaN at step " << k;
        continue;
      }
      ASSERT_TRUE(same_bits(signals[i], full.signals[i]))
          << "element " << i << " at step " << k << ": " << signals[i] << " vs " << full.signals[i];
    }
    const engine::StepStatus s = sim.step(k * dt, dt, signals, inputs);
    ASSERT_TRUE(s.ok) << s.message;
    ASSERT_TRUE(full.step().ok);
    sim.save_state(a);
    full.sim->save_state(b);
    for (size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(same_bits(a[i], b[i])) << "state " << i << " at step " << k;
  }
}

TEST(PublishOnlyRead, ReadSignalsKeepTheirBitsTheRestIsNaN) {
  int unpublished = 0;
  compare(pushed_humanoid(),
          {"robot.base.height", "robot.cop_heading", "robot.l_knee.angle", "robot.joints.torque[3]", "robot.r_foot.pos",
           "robot.l_foot.cop", "robot.torque_total"},
          1.0, unpublished);
  EXPECT_GT(unpublished, 300);   // everything else: links, support polygon, points, ...
}

TEST(PublishOnlyRead, EverySignalReadIsTheFullWorld) {
  const spec::Scene s = pushed_humanoid();
  TestContext ctx(s);
  ASSERT_TRUE(compile_world(s, ctx));
  int unpublished = -1;
  compare(s, ctx.table.names(), 0.2, unpublished);
  EXPECT_EQ(unpublished, 0);
}

TEST(PublishOnlyRead, SupportSignalsAloneStillComputeTheHull) {
  const spec::Scene s = pushed_humanoid();
  for (const char* name : {"robot.support.polygon", "robot.support.count", "robot.support.area", "robot.support.margin"}) {
    int unpublished = 0;
    compare(s, {name}, 0.3, unpublished);
  }
}

TEST(PublishOnlyRead, NothingReadPublishesNothing) {
  const spec::Scene s = pushed_humanoid();
  int unpublished = 0;
  compare(s, {}, 0.2, unpublished);
  TestContext ctx(s);
  ASSERT_TRUE(compile_world(s, ctx));
  EXPECT_EQ(unpublished, ctx.table.total_size());
}

}  // namespace
}  // namespace sp::world::testing
