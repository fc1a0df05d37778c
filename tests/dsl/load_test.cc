// The checked scene from inline texts: SI conversion, bodies, templates, loops, couplings,
// nodes against a schema, the network, the experiment, overrides and sweeps.
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/load.h"
#include "tests/dsl/test_schemas.h"

namespace sp::dsl {
namespace {

LoadResult load(const std::string& text, std::vector<std::pair<std::string, std::string>> sets = {}) {
  LoadOptions o;
  o.registry = &testing::test_schemas();
  o.overrides = std::move(sets);
  return load_scene_text(text, "inline.sps", o);
}

const char* kPendulum = R"(
param speed = 4.2 rad/s
world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30 kN/m;  kd_z = 1000 N*s/m
}
body pendulum {
  fixed_base = true
  position = [0, 0, 200] cm
  link support { shape = sphere(radius = 5 cm); mass = 1 kg }
  link arm {
    parent = support
    joint = revolute { axis = [0, 2, 0]; limits = [-90 deg, 90 deg]; damping = 0.5 N*m*s/rad; initial = 10 deg }
    shape = capsule(radius = 0.02 m, length = 1 m)
    shape_offset = [0, 0, -0.5] m
    mass = 500 g
    point tip = [0, 0, -1] m
    contact heel = [-0.05, 0.03, -0.02] m
  }
}
experiment e { duration = 2 min; step = 0.5 ms; record = [pendulum.arm.angle, pendulum.base.height] }
)";

TEST(Load, ConvertsEveryQuantityToSi) {
  LoadResult r = load(kPendulum);
  ASSERT_TRUE(r.ok()) << r.rendered();
  const spec::Scene& s = *r.scene;
  ASSERT_EQ(s.bodies.size(), 1u);
  const spec::Body& b = s.bodies[0];
  EXPECT_TRUE(b.fixed_base);
  EXPECT_DOUBLE_EQ(b.base_pos[2], 2.0);
  ASSERT_EQ(b.links.size(), 2u);
  EXPECT_DOUBLE_EQ(b.links[0].shape.radius, 0.05);
  const spec::Link& arm = b.links[1];
  EXPECT_EQ(arm.parent, 0);
  EXPECT_DOUBLE_EQ(arm.mass, 0.5);
  EXPECT_NEAR(arm.joint.lower, -M_PI / 2, 1e-12);
  EXPECT_NEAR(arm.joint.initial, 10 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(arm.joint.axis[1], 1.0);  // normalized
  EXPECT_DOUBLE_EQ(arm.com[2], -0.5);        // defaults to the shape offset
  EXPECT_FALSE(arm.inertia_given);
  EXPECT_GT(arm.inertia[0], arm.inertia[8]);  // a long capsule along z
  ASSERT_EQ(arm.points.size(), 2u);
  EXPECT_TRUE(arm.points[1].contact);
  EXPECT_DOUBLE_EQ(s.ground.kp_z, 30000.0);
  EXPECT_DOUBLE_EQ(s.experiment.duration, 120.0);
  EXPECT_DOUBLE_EQ(s.experiment.step, 0.0005);
  EXPECT_EQ(s.experiment.record.size(), 2u);
  EXPECT_EQ(s.parameters.at("speed"), "4.2 1/s");
}

TEST(Load, SpansPointAtTheSceneText) {
  LoadResult r = load(kPendulum);
  ASSERT_TRUE(r.ok()) << r.rendered();
  const spec::Link& arm = r.scene->bodies[0].links[1];
  EXPECT_EQ(arm.span.file, "inline.sps");
  EXPECT_EQ(arm.span.line, 12);
  EXPECT_EQ(arm.span.col, 3);
  std::string late = render_error(arm.span, "joint 'arm' diverged at t = 1.2 s");
  EXPECT_EQ(late, "inline.sps:12:3: error: joint 'arm' diverged at t = 1.2 s\n"
                  " 12 |   link arm {\n"
                  "    |   ^~~~~~~~\n");
}

TEST(Load, BoxInertiaFromShapeAndGivenInertia) {
  LoadResult r = load(R"(body b {
  link a { shape = box(1 m, 2 m, 3 m); mass = 12 kg }
  link c { parent = a; joint = fixed; inertia = diag(1, 2, 2) kg*m^2; mass = 1 kg }
})");
  ASSERT_TRUE(r.ok()) << r.rendered();
  const auto& a = r.scene->bodies[0].links[0];
  EXPECT_DOUBLE_EQ(a.inertia[0], 4 + 9);
  EXPECT_DOUBLE_EQ(a.inertia[4], 1 + 9);
  EXPECT_DOUBLE_EQ(a.inertia[8], 1 + 4);
  EXPECT_TRUE(r.scene->bodies[0].links[1].inertia_given);
  EXPECT_DOUBLE_EQ(r.scene->bodies[0].links[1].inertia[4], 2.0);
}

const char* kTwoHumanoids = R"(
template humanoid(mass = 60 kg, width = 0.18 m) {
  link pelvis { shape = box(0.2 m, 0.25 m, 0.1 m); mass = 0.5 * mass }
  for (side, s) in [(l, 1), (r, -1)] {
    link {side}_thigh { parent = pelvis; origin = [0, s * width / 2, -0.05 m]
                        joint = revolute { axis = [0, 1, 0] }; shape = capsule(0.05 m, 0.4 m); mass = 0.1 * mass }
  }
}
body robot = humanoid(mass = 60 kg) { position = [0, 0, 0.93] m }
body user = humanoid(70 kg, 0.2 m) { position = [0, 1, 0.93] m }
for l in [l_thigh, r_thigh] {
  coupling cuff_{l} { a = robot.{l} @ [0, 0, -0.1] m; b = user.{l}; kp = diag(150, 150, 150) N/m; kd = 5 N*s/m }
}
)";

TEST(Load, TemplatesLoopsAndMirroring) {
  LoadResult r = load(kTwoHumanoids);
  ASSERT_TRUE(r.ok()) << r.rendered();
  const auto& s = *r.scene;
  ASSERT_EQ(s.bodies.size(), 2u);
  const auto& robot = s.bodies[0];
  const auto& user = s.bodies[1];
  ASSERT_EQ(robot.links.size(), 3u);
  EXPECT_EQ(robot.links[1].name, "l_thigh");
  EXPECT_EQ(robot.links[2].name, "r_thigh");
  EXPECT_DOUBLE_EQ(robot.links[1].origin[1], 0.09);
  EXPECT_DOUBLE_EQ(robot.links[2].origin[1], -0.09);
  EXPECT_DOUBLE_EQ(user.links[2].origin[1], -0.1);
  EXPECT_DOUBLE_EQ(robot.links[0].mass, 30.0);
  EXPECT_DOUBLE_EQ(user.links[1].mass, 7.0);
  EXPECT_DOUBLE_EQ(user.base_pos[1], 1.0);
  ASSERT_EQ(s.couplings.size(), 2u);
  EXPECT_EQ(s.couplings[1].name, "cuff_r_thigh");
  EXPECT_EQ(s.couplings[1].body_a, "robot");
  EXPECT_EQ(s.couplings[1].link_b, "r_thigh");
  EXPECT_DOUBLE_EQ(s.couplings[0].point_a[2], -0.1);
  EXPECT_DOUBLE_EQ(s.couplings[0].kp[4], 150.0);
  EXPECT_DOUBLE_EQ(s.couplings[0].kd[8], 5.0);
  EXPECT_FALSE(s.couplings[0].stable);   // explicit unless `damper = stable`
}

TEST(Load, CouplingDamperIsExplicitOrStable) {
  const std::string bodies = "body a { link base { shape = sphere(0.1 m); mass = 1 kg } }\n"
                             "body b { link base { shape = sphere(0.1 m); mass = 1 kg } }\n";
  LoadResult ok = load(bodies + "coupling c { a = a.base; b = b.base; kp = 150 N/m; kd = 5 N*s/m; damper = stable }\n");
  ASSERT_TRUE(ok.ok()) << ok.rendered();
  EXPECT_TRUE(ok.scene->couplings[0].stable);
  LoadResult bad = load(bodies + "coupling c { a = a.base; b = b.base; kp = 150 N/m; damper = implicit }\n");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.rendered().find(":3:61: error: unknown coupling damper 'implicit'"), std::string::npos) << bad.rendered();
  EXPECT_NE(bad.rendered().find("did you mean `explicit`?"), std::string::npos) << bad.rendered();
}

const char* kNetwork = R"(
ground { model = spring_damper }; body p { link base { shape = sphere(0.1 m); mass = 1 kg; contact c = [0, 0, -0.1] m } }
model walk = pattern_model { file = "models/walk.model"; Q = diag(0.001, 0.01) }
estimator cop = cop_phase { signal = p.cop[1]; cutoff = 8 Hz }
controller hold = pd { kp = 30 N*m/rad; kd = when(cop.amplitude > 0.01 m, 2, 1) N*m*s/rad; body = p; joints = all }
oscillator pg = phase {
  omega = 4.2 rad/s
  input cop.phase gain k_h = schedule linear { 0 s: 0 /s, 5 s: 20 /s } offset 90 deg
  input cop.phase gain k_r = 20 /s * (1 - exp(-t / 2 s))
  input cop.phase gain after(pg.phase > 1) * 30 /s
}
oscillator_type vdp(mu = 1) {
  state x = 2
  state v = 0
  input u
  d x / dt = v
  d v / dt = mu * (1 - x^2) * v - x + u
  output phase = atan2(-v, x)
}
oscillator v1 = vdp { mu = 1000; u = cop.phase }
style st { model = walk; input cop.phase gain k_w = [100, 50] /s }
integrator { method = arkode_erk; rtol = 1e-6; atol = 1e-9; fixed_step = 0.1 ms }
experiment e {
  duration = 10 s
  fall when p.base.height < 0.5 m
  metric err = mean(abs(wrap(pg.phase - v1.phase))) from 5 s
  sweep pg.k_h in [10, 12.5] /s
}
)";

TEST(Load, NodesOscillatorsAndExperiment) {
  LoadResult r = load(kNetwork);
  ASSERT_TRUE(r.ok()) << r.rendered();
  const auto& s = *r.scene;
  ASSERT_EQ(s.nodes.size(), 3u);
  const spec::Node* walk = s.find_node("walk");
  ASSERT_TRUE(walk);
  EXPECT_EQ(walk->param("file")->str, "models/walk.model");
  EXPECT_EQ(walk->param("Q")->rows, 2);
  const spec::Node* cop = s.find_node("cop");
  EXPECT_EQ(cop->param("signal")->str, "p.cop[1]");
  EXPECT_NEAR(cop->param("omega")->number(), 2 * M_PI, 1e-12);  // schema default
  EXPECT_DOUBLE_EQ(cop->param("cutoff")->number(), 8.0);
  const spec::Node* hold = s.find_node("hold");
  EXPECT_EQ(hold->param("kd")->expr.op, spec::Expr::Op::Mul);
  EXPECT_EQ(hold->param("joints")->list.at(0), "all");
  ASSERT_EQ(s.network.oscillators.size(), 2u);
  const auto& pg = s.network.oscillators[0];
  ASSERT_EQ(pg.inputs.size(), 3u);
  EXPECT_EQ(pg.inputs[0].gain.op, spec::Expr::Op::Piecewise);
  EXPECT_EQ(pg.inputs[0].gain.table.size(), 2u);
  EXPECT_NEAR(pg.inputs[0].offset.value, M_PI / 2, 1e-12);
  EXPECT_EQ(pg.inputs[1].gain.op, spec::Expr::Op::Mul);
  EXPECT_EQ(pg.inputs[2].gain.args[0].op, spec::Expr::Op::Latch);
  EXPECT_EQ(s.network.oscillators[1].kind, "vdp");
  EXPECT_DOUBLE_EQ(s.network.oscillators[1].params.at("mu").number(), 1000.0);
  ASSERT_EQ(s.network.types.size(), 1u);
  EXPECT_EQ(s.network.types[0].rhs.size(), 2u);
  EXPECT_EQ(s.network.types[0].outputs.count("phase"), 1u);
  ASSERT_EQ(s.network.styles.size(), 1u);
  EXPECT_EQ(s.network.styles[0].inputs[0].gain.size(), 2u);
  EXPECT_EQ(s.network.integrator.method, spec::Integrator::Method::ArkodeErk);
  EXPECT_DOUBLE_EQ(s.network.integrator.fixed_step, 1e-4);
  ASSERT_EQ(s.experiment.fall.size(), 1u);
  EXPECT_EQ(s.experiment.fall[0].label, "p.base.height < 0.5 m");
  ASSERT_EQ(s.experiment.metrics.size(), 1u);
  EXPECT_EQ(s.experiment.metrics[0].reducer, "mean");
  EXPECT_DOUBLE_EQ(s.experiment.metrics[0].from, 5.0);
  ASSERT_EQ(s.experiment.sweeps.size(), 1u);
  EXPECT_EQ(s.experiment.sweeps[0].param, "pg.k_h");
  EXPECT_EQ(s.experiment.sweeps[0].values, (std::vector<std::string>{"10 /s", "12.5 /s"}));
}

TEST(Overrides, ReplaceTheFileValueAndAreChecked) {
  LoadResult r = load(kNetwork, {{"pg.k_h", "30 /s"}, {"hold.kp", "50 N*m/rad"}, {"experiment.duration", "1 min"}});
  ASSERT_TRUE(r.ok()) << r.rendered();
  const auto& s = *r.scene;
  EXPECT_TRUE(s.network.oscillators[0].inputs[0].gain.is_const());
  EXPECT_DOUBLE_EQ(s.network.oscillators[0].inputs[0].gain.value, 30.0);
  EXPECT_DOUBLE_EQ(s.find_node("hold")->param("kp")->number(), 50.0);
  EXPECT_DOUBLE_EQ(s.experiment.duration, 60.0);
  EXPECT_EQ(s.overrides.at("pg.k_h"), "30 /s");
}

TEST(Overrides, SweepValuesAreAcceptedAsOverrides) {
  LoadResult first = load(kNetwork);
  ASSERT_TRUE(first.ok()) << first.rendered();
  for (const auto& v : first.scene->experiment.sweeps[0].values) {
    LoadResult r = load(kNetwork, {{"pg.k_h", v}});
    EXPECT_TRUE(r.ok()) << v << "\n" << r.rendered();
  }
}

TEST(Overrides, WrongUnitUnknownNameAndBadSyntaxAreErrors) {
  LoadResult unit = load(kNetwork, {{"pg.k_h", "30 ms"}});
  EXPECT_FALSE(unit.ok());
  EXPECT_EQ(unit.rendered(), "<--set pg.k_h>:1:1: error: wrong unit for 'gain': expected 1/s, got s\n"
                             " 1 | 30 ms\n"
                             "   | ^~~~~\n");
  LoadResult name = load(kNetwork, {{"pg.k_hh", "30 /s"}});
  EXPECT_NE(name.rendered().find("error: --set: unknown parameter 'pg.k_hh'"), std::string::npos) << name.rendered();
  EXPECT_NE(name.rendered().find("did you mean `pg.k_h`?"), std::string::npos) << name.rendered();
  LoadResult syntax = load(kNetwork, {{"experiment.duration", "3 s s"}});
  EXPECT_FALSE(syntax.ok());
  LoadResult param = load(kPendulum, {{"speed", "3 m"}});
  EXPECT_NE(param.rendered().find("--set speed: expected 1/s, got m"), std::string::npos) << param.rendered();
  LoadResult good = load(kPendulum, {{"speed", "4.0rad/s"}});
  ASSERT_TRUE(good.ok()) << good.rendered();
  EXPECT_EQ(good.scene->parameters.at("speed"), "4 1/s");
}

const char* kFrequencies = R"(param w1 = 4 rad/s
param w2 = w1 * 2
body b { link l { shape = sphere(0.1 m); mass = 1 kg } }
oscillator o = phase { omega = w2 }
)";

TEST(Overrides, NameValuedFieldsAndFieldsOfOmittedBlocks) {
  // The file has no world, ground or integrator block: --set acts on an empty one.
  LoadResult r = load(kFrequencies, {{"world.integrator", "rk4"}, {"ground.model", "bullet"},
                                     {"ground.friction", "0.5"}, {"integrator.method", "arkode_erk"}});
  ASSERT_TRUE(r.ok()) << r.rendered();
  EXPECT_EQ(r.scene->physics_integrator, spec::Scene::PhysicsIntegrator::Rk4);
  EXPECT_EQ(r.scene->ground.model, spec::Ground::Model::Bullet);
  EXPECT_DOUBLE_EQ(r.scene->ground.friction, 0.5);
  EXPECT_EQ(r.scene->network.integrator.method, spec::Integrator::Method::ArkodeErk);
  LoadResult none = load(kNetwork, {{"ground.model", "none"}});
  EXPECT_NE(none.rendered().find("published only with the spring-damper ground"), std::string::npos) << none.rendered();
  LoadResult bad = load(kFrequencies, {{"world.integrator", "rk5"}});
  EXPECT_EQ(bad.rendered(), "<--set world.integrator>:1:1: error: unknown physics integrator 'rk5'\n"
                            " 1 | rk5\n"
                            "   | ^~~\n"
                            "note: did you mean `rk4`?\n");
}

TEST(Overrides, ABadValueIsReportedOnceWithoutFollowUpErrors) {
  LoadResult r = load(kFrequencies, {{"w1", "8 m"}});
  EXPECT_EQ(r.rendered(), "<--set w1>:1:1: error: --set w1: expected 1/s, got m\n"
                          " 1 | 8 m\n"
                          "   | ^~~\n");
}

TEST(Overrides, HertzForAnAngularRateIsAnError) {
  LoadResult hz = load(kFrequencies, {{"w1", "8Hz"}});
  EXPECT_NE(hz.rendered().find("error: --set w1: the scene writes 'w1' as an angular rate (rad/s at 1:12); Hz is 1/s, "
                               "so 8Hz is 8 rad/s here, not 2*pi*8 = 50.27 rad/s"),
            std::string::npos)
      << hz.rendered();
  EXPECT_TRUE(load(kFrequencies, {{"w1", "2*pi*8Hz"}}).ok());
  EXPECT_TRUE(load(kFrequencies, {{"w1", "50rad/s"}}).ok());
  EXPECT_TRUE(load(kFrequencies, {{"o.omega", "3rad/s"}}).ok());
}

TEST(Overrides, GainNamesInterpolatedInLoopsAreSettable) {
  const char* text = R"(oscillator src = phase { omega = 1 rad/s }
for i in range(3) {
  oscillator o{i} = phase { omega = 1 rad/s; input src.phase gain k{i} = 1 /s }
}
)";
  LoadResult r = load(text, {{"o2.k2", "7 /s"}});
  ASSERT_TRUE(r.ok()) << r.rendered();
  ASSERT_EQ(r.scene->network.oscillators.size(), 4u);
  EXPECT_DOUBLE_EQ(r.scene->network.oscillators[3].inputs[0].gain.value, 7.0);
  EXPECT_DOUBLE_EQ(r.scene->network.oscillators[2].inputs[0].gain.value, 1.0);
  LoadResult dup = load("oscillator a = phase { omega = 1 rad/s\n  for i in [1, 1] { input a.phase gain k{i} = 1 /s }\n}\n");
  EXPECT_NE(dup.rendered().find("duplicate gain name 'k1' in oscillator 'a'"), std::string::npos) << dup.rendered();
}

TEST(Load, EveryIndependentErrorInOneRun) {
  LoadResult r = load(R"(body p {
  link base { shape = sphere(0.1 m); mass = -1 kg }
  link arm { parent = bse; shape = sphere(0.1 m); mass = 1 kg }
}
ground { kp_z = 3 s }
experiment e { record = [p.base.heigth] }
)");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.size(), 4u) << r.rendered();
}

TEST(Load, ErrorLimitStopsEarly) {
  std::string text;
  for (int i = 0; i < 200; ++i) text += "param p" + std::to_string(i) + " = 1 m + 1 s\n";
  LoadOptions o;
  o.max_errors = 10;
  LoadResult r = load_scene_text(text, "many.sps", o);
  EXPECT_EQ(r.diagnostics.size(), 10u);
  EXPECT_NE(r.rendered().find("too many errors (limit 10)"), std::string::npos);
}

}  // namespace
}  // namespace sp::dsl

namespace sp::dsl {
namespace {

TEST(Load, WorldIntegratorDefaultsToSemiImplicitEulerAndAcceptsRk4) {
  const std::string body = "body p { link base { shape = sphere(0.1 m); mass = 1 kg } }\n";
  LoadResult a = load_scene_text("world { gravity = [0, 0, -9.81] m/s^2 }\n" + body, "a.sps");
  ASSERT_TRUE(a.ok()) << a.rendered();
  EXPECT_EQ(a.scene->physics_integrator, spec::Scene::PhysicsIntegrator::SemiImplicitEuler);
  LoadResult b = load_scene_text("world { integrator = rk4 }\n" + body, "b.sps");
  ASSERT_TRUE(b.ok()) << b.rendered();
  EXPECT_EQ(b.scene->physics_integrator, spec::Scene::PhysicsIntegrator::Rk4);
}

}  // namespace
}  // namespace sp::dsl
