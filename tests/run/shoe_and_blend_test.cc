// A body with ground_contact = false (the user standing in the exoskeleton's shoes) gets no
// ground force but keeps its contact points' signals; signal_blend's constant `weight` mixes
// two signals by a parameter (scenes/exo_setup.sps uses both).
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/register.h"
#include "dsl/load.h"
#include "engine/run/compile.h"
#include "engine/run/run_loop.h"

namespace sp::run {
namespace {

struct Outcome {
  bool loaded = false, compiled = false;
  std::string errors;
  RunResult result;
  double metric(const std::string& n) const {
    for (const auto& m : result.metrics)
      if (m.name == n) return m.value;
    return NAN;
  }
};

Outcome run_text(const std::string& text) {
  static const bool registered = [] {
    controllers::register_builtin_nodes(engine::node_registry());
    return true;
  }();
  (void)registered;
  Outcome out;
  dsl::LoadResult r = dsl::load_scene_text(text, "shoe_test.sps");
  out.loaded = r.ok();
  out.errors = r.rendered();
  if (!r.ok()) return out;
  CompileResult c = compile_model(*r.scene);
  for (const auto& e : c.errors) out.errors += e.message + "\n";
  out.compiled = c.model != nullptr;
  if (!c.model) return out;
  State s = make_state(*c.model);
  io::Recorder rec = make_recorder(*c.model);
  out.result = run(*c.model, s, rec);
  return out;
}

std::string box_scene(const std::string& contact_setting) {
  return R"(
ground { model = spring_damper; kp_z = 30000 N/m; kd_z = 1000 N*s/m; kd_x = 2500 N*s/m; kd_y = 2500 N*s/m }
param shoe = 0
body box { position = [0, 0, 0.2] m; )" + contact_setting + R"(
  link base { shape = box(0.2 m, 0.2 m, 0.1 m); mass = 2 kg
              contact c1 = [0.1, 0.1, -0.05] m; contact c2 = [-0.1, 0.1, -0.05] m
              contact c3 = [0.1, -0.1, -0.05] m; contact c4 = [-0.1, -0.1, -0.05] m } }
experiment e {
  duration = 1 s
  step = 0.5 ms
  metric z = final(box.base.pos[2])
  metric cop_x = final(box.cop[0])
}
)";
}

TEST(GroundContact, ABodyWithoutGroundContactFallsThroughAndKeepsItsCopSignal) {
  Outcome on = run_text(box_scene(""));
  ASSERT_TRUE(on.compiled) << on.errors;
  EXPECT_NEAR(on.metric("z"), 0.05 - 2 * 9.81 / 4 / 30000, 1e-4);   // resting on its 4 springs
  Outcome off = run_text(box_scene("ground_contact = shoe < 0.5;"));   // shoe = 0: contact on
  ASSERT_TRUE(off.compiled) << off.errors;
  EXPECT_DOUBLE_EQ(off.metric("z"), on.metric("z"));
  Outcome none = run_text(box_scene("ground_contact = false;"));
  ASSERT_TRUE(none.compiled) << none.errors;
  EXPECT_NEAR(none.metric("z"), 0.2 - 0.5 * 9.81 * 1.0, 2e-2);   // free fall for 1 s
  EXPECT_NEAR(none.metric("cop_x"), 0.0, 1e-9);                   // the points' mean: finite
}

TEST(GroundContact, OnlyTrueFalseOneOrZeroAndOnlyTheSpringDamperGround) {
  Outcome two = run_text(box_scene("ground_contact = 2;"));
  EXPECT_FALSE(two.loaded);
  EXPECT_NE(two.errors.find("'ground_contact' must be true or false (or 1 or 0)"), std::string::npos) << two.errors;
  Outcome b = run_text(R"(
ground { model = bullet }
body box { ground_contact = false; link base { shape = box(0.2 m, 0.2 m, 0.1 m); mass = 2 kg } }
experiment e { duration = 0.1 s; step = 1 ms }
)");
  EXPECT_FALSE(b.compiled);
  EXPECT_NE(b.errors.find("ground_contact = false needs the spring-damper ground"), std::string::npos) << b.errors;
}

std::string blend_scene(const std::string& weight) {
  return R"(
body a { position = [0, 0, 10] m; link base { shape = sphere(0.1 m); mass = 1 kg } }
body b { position = [0, 0, 20] m; velocity = [0, 0, 3] m/s; link base { shape = sphere(0.1 m); mass = 1 kg } }
controller mix = signal_blend { a = a.base.pos; b = b.base.pos; size = 3; )" + weight + R"( }
experiment e {
  duration = 0.5 s
  step = 1 ms
  metric err = max(abs(mix.y[2] - 0.75 * a.base.pos[2] - 0.25 * b.base.pos[2]))
  metric early = final(mix.y[2] - a.base.pos[2])
  metric late = final(mix.y[2] - b.base.pos[2])
}
)";
}

TEST(SignalBlend, AConstantWeightMixesTheTwoSignalsAtAllTimes) {
  Outcome w = run_text(blend_scene("weight = 0.25"));
  ASSERT_TRUE(w.compiled) << w.errors;
  EXPECT_LT(w.metric("err"), 1e-12);
  Outcome before = run_text(blend_scene("start = 10 s"));   // the ramp not started: y = a
  ASSERT_TRUE(before.compiled) << before.errors;
  EXPECT_EQ(before.metric("early"), 0.0);
  Outcome after = run_text(blend_scene("start = 0.1 s; ramp = 0.2 s"));   // handed over: y = b
  ASSERT_TRUE(after.compiled) << after.errors;
  EXPECT_EQ(after.metric("late"), 0.0);
  Outcome bad = run_text(blend_scene("weight = 1.5"));
  EXPECT_FALSE(bad.compiled && bad.loaded);
  EXPECT_NE(bad.errors.find("weight"), std::string::npos) << bad.errors;
}

std::string sum_scene(const std::string& extra) {
  return R"(
body a { position = [0, 0, 10] m; link base { shape = sphere(0.1 m); mass = 1 kg } }
body b { position = [0, 0, 20] m; velocity = [0, 0, 3] m/s; link base { shape = sphere(0.1 m); mass = 1 kg } }
body c { position = [1, 2, 30] m; velocity = [0, 1, 0] m/s; link base { shape = sphere(0.1 m); mass = 1 kg } }
controller s = signal_sum { a = a.base.pos; b = b.base.pos; size = 3; )" + extra + R"( }
experiment e {
  duration = 0.5 s
  step = 1 ms
  metric err_z = max(abs(s.y[2] - a.base.pos[2] - 0.5 * (b.base.pos[2] - c.base.pos[2])))
  metric err_y = max(abs(s.y[1] - a.base.pos[1] - 0.5 * (b.base.pos[1] - c.base.pos[1])))
  metric plain = max(abs(s.y[2] - a.base.pos[2] - b.base.pos[2]))
}
)";
}

// signal_sum: y = a + gain (b - c), c optional (scenes/step_exo_setup.sps adds the exoskeleton
// walker's feedback, y - pattern, to the learned pattern).
TEST(SignalSum, AddsTheGainTimesTheDifference) {
  Outcome w = run_text(sum_scene("c = c.base.pos; gain = 0.5"));
  ASSERT_TRUE(w.compiled) << w.errors;
  EXPECT_LT(w.metric("err_z"), 1e-12);
  EXPECT_LT(w.metric("err_y"), 1e-12);
  EXPECT_GT(w.metric("plain"), 1.0);   // the check could fail: without c and the gain it differs
  Outcome plain = run_text(sum_scene(""));   // no c, gain 1: y = a + b
  ASSERT_TRUE(plain.compiled) << plain.errors;
  EXPECT_LT(plain.metric("plain"), 1e-12);
  Outcome bad = run_text(sum_scene("c = c.base.quat"));   // 4 elements, not 3
  EXPECT_FALSE(bad.compiled && bad.loaded);
  EXPECT_NE(bad.errors.find("c.base.quat"), std::string::npos) << bad.errors;
}

}  // namespace
}  // namespace sp::run
