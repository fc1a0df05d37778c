// The example scenes of the network (examples/*.sps) load with the scene front end and
// behave as their comments say.
#include <cmath>

#include "dsl/load.h"
#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

Harness load(const std::string& file) {
  Harness h;
  auto r = dsl::load_scene(std::string(SP_SOURCE_DIR) + "/examples/" + file);
  EXPECT_TRUE(r.ok()) << r.rendered();
  if (r.scene) h.scene = *r.scene;
  return h;
}

TEST(ExampleScenes, Fig4LocksAtTheExactCommonFrequency) {
  Harness h = load("fig4_three_oscillators.sps");
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_TRUE(h.run(40000, 0.5e-3).ok);
  const double w1 = 4.2, w2 = 3.9, w3 = 4.6, K1 = 1, K2 = 2, K3 = 3, K4 = 1.5;
  const double W = (K2 * K4 * w1 + K1 * K4 * w2 + K2 * K3 * w3) / (K2 * K4 + K1 * K4 + K2 * K3);
  EXPECT_NEAR(h.sig("p1.omega"), W, 1e-6 * W);
  EXPECT_NEAR(h.sig("p2.omega"), W, 1e-6 * W);
  EXPECT_NEAR(h.sig("p3.omega"), W, 1e-6 * W);
}

TEST(ExampleScenes, FiveInputsWithScheduledGainsRuns) {
  Harness h = load("five_inputs.sps");
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_EQ(h.scene.network.oscillators.back().inputs.size(), 5u);
  ASSERT_TRUE(h.run(2000, 0.5e-3).ok);   // 1 s: only the ramp k1 and k3 have started
  const double early = h.sig("pg.omega");
  ASSERT_TRUE(h.run(38000, 0.5e-3).ok);  // 20 s
  EXPECT_TRUE(std::isfinite(h.sig("pg.phase")));
  EXPECT_NE(early, h.sig("pg.omega"));
}

TEST(ExampleScenes, VanDerPolSceneCompilesWithBdf) {
  Harness h = load("vdp_stiff.sps");
  ASSERT_TRUE(h.build()) << h.errors();
  EXPECT_EQ(h.scene.network.integrator.method, spec::Integrator::Method::CvodeBdf);
  EXPECT_TRUE(h.model->has_jacobian_);
  ASSERT_TRUE(h.run(2000, 0.05).ok);   // 100 s of the relaxation oscillation
  EXPECT_TRUE(std::isfinite(h.sig("v1.x")));
}

}  // namespace
}  // namespace sp::network::testing
