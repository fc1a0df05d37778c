// Scene errors at source locations, and failures while stepping that name the oscillator,
// its location and the time (never an exception, never a silent NaN).
#include <cmath>

#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

using Op = spec::Expr::Op;
spec::Span at(int line, int col) { return {"s.sps", line, col, line, col + 5}; }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(NetworkErrors, UnknownKindListsTheKnownOnes) {
  Harness h;
  auto o = phase_osc("pg", 1.0, 0.0, {});
  o.kind = "phasee";
  o.span = at(3, 1);
  h.scene.network.oscillators.push_back(o);
  EXPECT_FALSE(h.build());
  EXPECT_TRUE(has(h.errors(), "s.sps:3:1: oscillator 'pg': unknown kind 'phasee' (known: phase, hopf")) << h.errors();
}

TEST(NetworkErrors, UnknownParameterIsReportedAtItsLocation) {
  Harness h;
  auto o = phase_osc("pg", 1.0, 0.0, {});
  spec::Value v = value(2.0);
  v.span = at(4, 9);
  o.params["omgea"] = v;
  h.scene.network.oscillators.push_back(o);
  EXPECT_FALSE(h.build());
  EXPECT_TRUE(has(h.errors(), "s.sps:4:9: oscillator 'pg': unknown parameter 'omgea' for kind 'phase'")) << h.errors();
}

TEST(NetworkErrors, UnknownInputSignalIsAnError) {
  Harness h;
  auto o = phase_osc("pg", 1.0, 0.0, {{"cop.phse", 1.0}});
  o.inputs[0].span = at(5, 3);
  h.scene.network.oscillators.push_back(o);
  EXPECT_FALSE(h.build({{"cop.phase", 1}}));
  EXPECT_TRUE(has(h.errors(), "s.sps:5:3: unknown signal 'cop.phse' (did you mean 'cop.phase'?)")) << h.errors();
}

TEST(NetworkErrors, VectorPhaseNeedsAnIndex) {
  Harness h;
  spec::Oscillator k;
  k.name = "net";
  k.kind = "kuramoto";
  spec::Value om, K;
  om.kind = spec::Value::Kind::Vector;
  om.numbers = {1, 2};
  K.kind = spec::Value::Kind::Matrix;
  K.rows = K.cols = 2;
  K.numbers = {0, 1, 1, 0};
  k.params["omega"] = om;
  k.params["K"] = K;
  h.scene.network.oscillators.push_back(k);
  auto o = phase_osc("pg", 1.0, 0.0, {{"net.phase", 1.0}});
  o.inputs[0].span = at(6, 2);
  h.scene.network.oscillators.push_back(o);
  EXPECT_FALSE(h.build());
  EXPECT_TRUE(has(h.errors(), "s.sps:6:2: signal 'net.phase' has 2 elements; an oscillator input takes one (e.g. net.phase[0])"))
      << h.errors();
  Harness ok;
  ok.scene = h.scene;
  ok.scene.network.oscillators[1].inputs[0].signal = "net.phase[1]";
  EXPECT_TRUE(ok.build()) << ok.errors();
}

TEST(NetworkErrors, UnknownLocalInACustomTypeIsAnErrorAtTheExpression) {
  Harness h;
  spec::CustomType t;
  t.name = "lin";
  t.states = {{"x", 1.0, {}}};
  spec::Expr e = loc("y");
  e.span = at(8, 14);
  t.rhs.push_back(e);
  h.scene.network.types.push_back(t);
  spec::Oscillator o;
  o.name = "c";
  o.kind = "lin";
  h.scene.network.oscillators.push_back(o);
  EXPECT_FALSE(h.build());
  EXPECT_TRUE(has(h.errors(), "s.sps:8:14: d x / dt: unknown name 'y' (not a state, parameter or input)")) << h.errors();
}

TEST(NetworkErrors, NonFiniteDerivativeStopsTheRunWithNameLocationAndTime) {
  // d x / dt = sqrt(0.90013 - t): NaN from t = 0.90013 s, first met at the stage t = 0.90025 s
  // of the step [0.9, 0.9005].
  Harness h;
  spec::CustomType t;
  t.name = "blowup";
  t.states = {{"x", 0.0, {}}};
  spec::Expr rhs = op(Op::Call, {op(Op::Sub, {num(0.90013), op(Op::Time)})}, "sqrt");
  t.rhs.push_back(rhs);
  h.scene.network.types.push_back(t);
  spec::Oscillator o;
  o.name = "bad";
  o.kind = "blowup";
  o.span = at(5, 1);
  h.scene.network.oscillators.push_back(o);
  ASSERT_TRUE(h.build()) << h.errors();
  auto st = h.run(4000, 0.5e-3);
  ASSERT_FALSE(st.ok);
  EXPECT_TRUE(has(st.message, "oscillator 'bad' (s.sps:5:1): non-finite derivative (state 0) at t = 0.90025 s"))
      << st.message;
  EXPECT_NEAR(h.t, 0.9, 1e-9);   // the step that failed starts at 0.9 s
  std::vector<double> state(h.sim->state_size());
  h.sim->save_state(state);
  for (double v : state) EXPECT_TRUE(std::isfinite(v));   // the state is not overwritten by NaN
}

}  // namespace
}  // namespace sp::network::testing
