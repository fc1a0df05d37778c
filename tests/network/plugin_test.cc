// The C++ plugin ABI: loading errors, schema registration (so the checker validates plugin
// parameters with source locations), and the example plugin (examples/custom_oscillator)
// behaving exactly like the built-in phase oscillator it reimplements.
#include <cmath>

#include "dsl/load.h"
#include "engine/plugin/oscillator_plugin.h"
#include "engine/plugin/plugin_loader.h"
#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

const std::string kPlugin = std::string(SP_BINARY_DIR) + "/examples/custom_oscillator/libsp_custom_oscillator.so";
const std::string kScene = std::string(SP_SOURCE_DIR) + "/examples/custom_oscillator/plugin_scene.sps";

TEST(Plugin, MissingLibraryIsAClearError) {
  std::string e = plugin::load_plugin("/nonexistent/libnothing.so");
  EXPECT_NE(e.find("cannot load plugin '/nonexistent/libnothing.so'"), std::string::npos) << e;
}

TEST(Plugin, LibraryWithoutEntryPointsIsAClearError) {
  std::string e = plugin::load_plugin("libm.so.6");
  EXPECT_NE(e.find("does not export stylephase_plugin_abi"), std::string::npos) << e;
}

// A misspelt registration symbol is named alone (it used to be "does not export
// stylephase_plugin_abi and stylephase_plugin_register" although the first was there).
TEST(Plugin, MisspeltRegistrationSymbolIsNamedAlone) {
  std::string e = plugin::load_plugin(std::string(SP_BINARY_DIR) + "/tests/bad_plugins/libsp_bad_misspelt_register.so");
  EXPECT_NE(e.find("does not export stylephase_plugin_register (declare it extern"), std::string::npos) << e;
  EXPECT_EQ(e.find("stylephase_plugin_abi"), std::string::npos) << e;
}

// A plugin compiled with the old std::string layout is refused by name before its
// registration runs (that registration traps: reaching it would kill the test).
TEST(Plugin, OldStdStringAbiIsRefusedBeforeAnythingCrosses) {
  std::string e = plugin::load_plugin(std::string(SP_BINARY_DIR) + "/tests/bad_plugins/libsp_bad_old_string_abi.so");
  EXPECT_NE(e.find("was compiled with _GLIBCXX_USE_CXX11_ABI=0, this stylephase with _GLIBCXX_USE_CXX11_ABI=1"),
            std::string::npos) << e;
}

// A plugin kind publishes its schema's outputs only: `check` refuses `x.omega` for a kind
// without it (it used to accept it, and `run` failed at the experiment line). Its NaN rate
// stops the run with the kind named (it used to run to "completed" with NaN outputs).
TEST(Plugin, PluginOutputsAreTheSchemasAndNanStopsTheRun) {
  ASSERT_EQ(plugin::load_plugin(std::string(SP_BINARY_DIR) + "/tests/bad_plugins/libsp_bad_nan_rate.so"), "");
  auto bad = dsl::load_scene_text("oscillator x = nan_rate {}\nexperiment e { duration = 1 s; step = 1 ms; record = [x.omega] }\n",
                                  "nan.sps");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.rendered().find("nan.sps:2:"), std::string::npos) << bad.rendered();
  EXPECT_NE(bad.rendered().find("'x' has no output 'omega'"), std::string::npos) << bad.rendered();
  auto good = dsl::load_scene_text("oscillator x = nan_rate {}\nexperiment e { duration = 1 s; step = 1 ms; record = [x.phase] }\n",
                                   "nan.sps");
  ASSERT_TRUE(good.ok()) << good.rendered();
  Harness h;
  h.scene = *good.scene;
  ASSERT_TRUE(h.build()) << h.errors();
  const engine::StepStatus st = h.run(1000, 1e-3);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("plugin kind 'nan_rate' returned a non-finite derivative"), std::string::npos) << st.message;
  EXPECT_LT(h.t, 0.2);   // it stopped when the rate turned NaN, at 0.1 s
}

TEST(Plugin, ExamplePluginRegistersItsSchemaAndMatchesTheBuiltinPhaseOscillator) {
  ASSERT_EQ(plugin::load_plugin(kPlugin), "");
  ASSERT_NE(plugin::oscillator_plugins().find("plugin_phase"), nullptr);
  const spec::NodeSchema* s = spec::schemas().find("plugin_phase");
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->oscillator);

  auto loaded = dsl::load_scene(kScene);
  ASSERT_TRUE(loaded.ok()) << loaded.rendered();
  Harness plug, builtin;
  plug.scene = *loaded.scene;
  builtin.scene = *loaded.scene;
  for (auto& o : builtin.scene.network.oscillators) o.kind = "phase";
  ASSERT_TRUE(plug.build()) << plug.errors();
  ASSERT_TRUE(builtin.build()) << builtin.errors();
  ASSERT_TRUE(plug.run(60000, 0.5e-3).ok);
  ASSERT_TRUE(builtin.run(60000, 0.5e-3).ok);
  EXPECT_NEAR(std::sin(plug.sig("a.phase") - plug.sig("b.phase")), 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(plug.sig("a.phase"), builtin.sig("a.phase"), 1e-12);
  EXPECT_NEAR(plug.sig("a.omega"), builtin.sig("a.omega"), 1e-12);
}

TEST(Plugin, CheckerValidatesPluginParametersWithLocations) {
  ASSERT_EQ(plugin::load_plugin(kPlugin), "");
  auto r = dsl::load_scene_text("oscillator a = plugin_phase {\n  initial = 1 rad\n  omgea = 3 rad/s\n}\n", "p.sps");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.rendered().find("p.sps:"), std::string::npos) << r.rendered();
  EXPECT_NE(r.rendered().find("omega"), std::string::npos) << r.rendered();
}

TEST(Plugin, ImplicitMethodUsesThePluginJacobian) {
  ASSERT_EQ(plugin::load_plugin(kPlugin), "");
  auto loaded = dsl::load_scene(kScene);
  ASSERT_TRUE(loaded.ok()) << loaded.rendered();
  Harness h;
  h.scene = *loaded.scene;
  h.scene.network.integrator.method = spec::Integrator::Method::CvodeBdf;
  h.scene.network.integrator.rtol = 1e-10;
  h.scene.network.integrator.atol = 1e-12;
  ASSERT_TRUE(h.build()) << h.errors();
  EXPECT_TRUE(h.model->has_jacobian_);
  ASSERT_TRUE(h.run(60000, 0.5e-3).ok);
  EXPECT_NEAR(std::sin(h.sig("a.phase") - h.sig("b.phase")), 1.0 / 3.0, 1e-6);
}

}  // namespace
}  // namespace sp::network::testing
