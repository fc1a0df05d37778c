// Scene-language oscillator types coupled through each other's outputs: an output that is a
// function of the type's states is read at the integrator's state, like a state. Held over the
// step (as before), two such phase oscillators locked 1.5e-3 rad off the exact offset, first
// order in the step.
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/load.h"
#include "engine/run/compile.h"
#include "engine/run/run_loop.h"

namespace sp::run {
namespace {

// dA/dt = 2.5 + 0.5 sin(B - A), dB/dt = 2 + 0.5 sin(A - B): locked at sin(A - B) = 0.5 / (2 * 0.5).
std::string scene(const std::string& output, double step_ms) {
  return R"(
oscillator_type osc(omega = 1, k = 0) {
  state p = 0
  input u
  d p / dt = omega + k * sin(u - p)
  output )" + output + R"(
}
integrator { method = cvode_bdf; rtol = 1e-11; atol = 1e-12 }
oscillator a = osc { omega = 2.5; k = 0.5; u = b.out }
oscillator b = osc { omega = 2; k = 0.5; u = a.out }
experiment e { duration = 40 s; step = )" + std::to_string(step_ms) + R"( ms; record_every = 0; record = [a.p, b.p] }
)";
}

double locked_offset(const std::string& output, double step_ms) {
  dsl::LoadResult r = dsl::load_scene_text(scene(output, step_ms), "custom_output.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  if (!r.ok()) return NAN;
  CompileResult c = compile_model(*r.scene);
  EXPECT_TRUE(c.model) << (c.errors.empty() ? "" : c.errors[0].message);
  if (!c.model) return NAN;
  State s = make_state(*c.model);
  io::Recorder rec = make_recorder(*c.model);
  RunResult res = run(*c.model, s, rec);
  EXPECT_EQ(res.outcome.kind, Outcome::Kind::Completed) << res.outcome.describe();
  const size_t last = rec.rows() - 1;
  return std::remainder(rec.value(last, 0) - rec.value(last, 1), 2 * M_PI);
}

TEST(CustomOutput, PhasesCoupledThroughOutputsLockAtTheExactOffset) {
  for (double step_ms : {1.0, 4.0}) {
    SCOPED_TRACE(step_ms);
    // A plain function of the state, and a wrapped phase (continued from its published value).
    EXPECT_NEAR(locked_offset("out = p + 0", step_ms), M_PI / 6, 1e-8);
    EXPECT_NEAR(locked_offset("out = atan2(sin(p), cos(p))", step_ms), M_PI / 6, 1e-8);
  }
}

}  // namespace
}  // namespace sp::run
