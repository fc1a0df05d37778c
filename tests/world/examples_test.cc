// Every physics example scene loads, compiles and runs its first second without divergence.
#include <gtest/gtest.h>

#include "dsl/load.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

class Example : public ::testing::TestWithParam<const char*> {};

TEST_P(Example, LoadsAndRunsOneSecond) {
  dsl::LoadResult r = dsl::load_scene(std::string(SP_SOURCE_DIR) + "/examples/" + GetParam());
  ASSERT_TRUE(r.ok()) << r.rendered();
  Harness h(*r.scene);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  while (h.t < 1.0) {
    const engine::StepStatus s = h.step();
    ASSERT_TRUE(s.ok) << s.message;
  }
}

INSTANTIATE_TEST_SUITE_P(Physics, Example,
                         ::testing::Values("pendulum.sps", "double_pendulum.sps", "box_on_ground.sps",
                                           "humanoid_standing.sps"));

}  // namespace
}  // namespace sp::world::testing
