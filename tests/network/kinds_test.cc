// The other built-in kinds: Hopf (amplitude and phase), the adaptive-frequency oscillator,
// Matsuoka's oscillator, and the ImEx split with a stiff custom block.
#include <cmath>

#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

spec::Oscillator osc(const std::string& name, const std::string& kind, std::map<std::string, double> p) {
  spec::Oscillator o;
  o.name = name;
  o.kind = kind;
  for (auto& [k, v] : p) o.params[k] = value(v);
  return o;
}

TEST(Hopf, AmplitudeConvergesToSqrtMuAndPhaseLocksLikeEq6) {
  Harness h;
  auto hopf = osc("h", "hopf", {{"omega", 5.0}, {"mu", 4.0}, {"gamma", 2.0}, {"amplitude", 0.5}});
  hopf.inputs.push_back({"b.phase", num(1.0), num(0.0), {}});
  h.scene.network.oscillators.push_back(hopf);
  h.scene.network.oscillators.push_back(phase_osc("b", 4.0, 0.0, {{"h.phase", 2.0}}));
  ASSERT_TRUE(h.build()) << h.errors();
  // r(t) solves dr/dt = gamma (mu - r^2) r: r^2 = mu / (1 + (mu / r0^2 - 1) e^{-2 gamma mu t}).
  ASSERT_TRUE(h.run(200, 0.5e-3).ok);   // t = 0.1 s
  const double r2 = 4.0 / (1.0 + (4.0 / 0.25 - 1.0) * std::exp(-2 * 2.0 * 4.0 * 0.1));
  EXPECT_NEAR(h.sig("h.amplitude"), std::sqrt(r2), 1e-8);
  ASSERT_TRUE(h.run(40000, 0.5e-3).ok);
  EXPECT_NEAR(h.sig("h.amplitude"), 2.0, 1e-9);
  EXPECT_NEAR(std::sin(h.sig("h.phase") - h.sig("b.phase")), 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(h.sig("h.x"), 2.0 * std::cos(h.sig("h.phase")), 1e-12);
}

TEST(Afo, LearnsTheFrequencyAndAmplitudeOfATeachingSignal) {
  Harness h;
  auto afo = osc("afo", "afo", {{"omega", 5.0}, {"nu_phi", 10.0}, {"nu_omega", 10.0}, {"eta", 2.0}});
  spec::Value s;
  s.kind = spec::Value::Kind::Signal;
  s.str = "user.angle";
  afo.params["signal"] = s;
  h.scene.network.oscillators.push_back(afo);
  ASSERT_TRUE(h.build({{"user.angle", 1}})) << h.errors();
  const double w = 6.5, A = 0.8, offset = 0.2;
  auto st = h.run(120000, 0.5e-3, [&](double t) { h.sig("user.angle") = offset + A * std::sin(w * t); });
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_NEAR(h.sig("afo.omega"), w, 0.01 * w);
  // The learned model reproduces the signal: its estimate tracks theta.
  double worst = 0.0;
  auto st2 = h.run(2000, 0.5e-3, [&](double t) {
    double theta = offset + A * std::sin(w * t);
    worst = std::max(worst, std::abs(h.sig("afo.estimate") - (offset + A * std::sin(w * (t - 0.5e-3)))));
    h.sig("user.angle") = theta;
  });
  ASSERT_TRUE(st2.ok);
  EXPECT_LT(worst, 0.05 * A);
}

TEST(Matsuoka, OscillatesWithSustainedAmplitude) {
  Harness h;
  h.scene.network.oscillators.push_back(osc("m", "matsuoka", {}));   // defaults: tau 0.05, tau' 0.6, beta = w = 2.5
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_TRUE(h.run(20000, 0.5e-3).ok);   // 10 s transient
  int crossings = 0;
  double prev = h.sig("m.output"), lo = 1e9, hi = -1e9;
  for (int i = 0; i < 20000; ++i) {     // 10 s
    ASSERT_TRUE(h.run(1, 0.5e-3).ok);
    double y = h.sig("m.output");
    if ((prev < 0) != (y < 0)) ++crossings;
    lo = std::min(lo, y);
    hi = std::max(hi, y);
    prev = y;
  }
  EXPECT_GE(crossings, 6);               // at least 3 periods in 10 s
  EXPECT_GT(hi - lo, 0.1);               // not decaying to a fixed point
  EXPECT_NEAR(hi, -lo, 0.05 * (hi - lo));  // symmetric between the two neurons
}

TEST(ImEx, StiffCustomBlockImplicitPhaseOscillatorExplicit) {
  // Linear stiff custom block dx/dt = -1000 (x - 1) next to a phase oscillator, ImEx with
  // adaptive steps: x relaxes to 1 and the phase advances at omega.
  Harness h;
  spec::CustomType t;
  t.name = "relax";
  t.states = {{"x", 0.0, {}}};
  using Op = spec::Expr::Op;
  spec::Expr rhs = op(Op::Mul, {num(-1000.0), op(Op::Sub, {loc("x"), num(1.0)})});
  t.rhs.push_back(rhs);
  h.scene.network.types.push_back(t);
  spec::Oscillator c;
  c.name = "c";
  c.kind = "relax";
  h.scene.network.oscillators.push_back(c);
  h.scene.network.oscillators.push_back(phase_osc("p", 3.0, 0.0, {}));
  h.scene.network.integrator.method = spec::Integrator::Method::ArkodeImex;
  h.scene.network.integrator.rtol = 1e-10;
  h.scene.network.integrator.atol = 1e-12;
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_TRUE(h.run(100, 0.01).ok);   // 1 s
  EXPECT_NEAR(h.sig("c.x"), 1.0, 1e-9);
  EXPECT_NEAR(h.sig("p.phase"), 3.0, 1e-8);
}

}  // namespace
}  // namespace sp::network::testing
