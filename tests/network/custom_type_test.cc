// Custom oscillator types written as equations: evaluation, the Jacobian from forward-mode
// derivatives, and the stiff Van der Pol oscillator (mu = 1000) with CVODE BDF.
#include <cmath>

#include "engine/network/block.h"
#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

using Op = spec::Expr::Op;


// oscillator_type vdp(mu = 1) { state x = 2; state v = 0; input u
//   d x / dt = v;  d v / dt = mu * (1 - x^2) * v - x + u;  output phase = atan2(-v, x) }
spec::CustomType vdp_type() {
  spec::CustomType t;
  t.name = "vdp";
  t.states = {{"x", 2.0, {}}, {"v", 0.0, {}}};
  t.params = {{"mu", 1.0, {}}};
  t.inputs = {"u"};
  t.rhs.push_back(loc("v"));
  t.rhs.push_back(op(Op::Add, {op(Op::Sub, {op(Op::Mul, {op(Op::Mul, {loc("mu"), op(Op::Sub, {num(1), op(Op::Pow, {loc("x"), num(2)})})}), loc("v")}), loc("x")}), loc("u")}));
  t.outputs["phase"] = op(Op::Call, {op(Op::Neg, {loc("v")}), loc("x")}, "atan2");
  return t;
}

spec::Oscillator vdp(const std::string& name, double mu) {
  spec::Oscillator o;
  o.name = name;
  o.kind = "vdp";
  o.params["mu"] = value(mu);
  return o;
}

// The network's Jacobian at the current state equals central finite differences of its rhs.
void expect_jacobian_matches_finite_differences(Harness& h, int size) {
  std::vector<double> state(h.sim->state_size());
  h.sim->save_state(state);
  const int n = h.model->ode_size();
  ASSERT_EQ(n, size);
  std::vector<double> J(n * n, 0.0), f0(n), f1(n), y(state.begin(), state.begin() + n);
  ASSERT_EQ(h.sim->jacobian(0.0, y.data(), J.data(), false), 0);
  for (int j = 0; j < n; ++j) {
    const double eps = 1e-6;
    auto yp = y, ym = y;
    yp[j] += eps;
    ym[j] -= eps;
    h.sim->rhs(0.0, yp.data(), f1.data());
    h.sim->rhs(0.0, ym.data(), f0.data());
    for (int i = 0; i < n; ++i) EXPECT_NEAR(J[i + j * n], (f1[i] - f0[i]) / (2 * eps), 1e-6) << i << "," << j;
  }
}

TEST(CustomType, JacobianFromDerivativesMatchesFiniteDifferences) {
  Harness h;
  h.scene.network.types.push_back(vdp_type());
  h.scene.network.oscillators.push_back(vdp("v1", 3.0));
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_TRUE(h.run(100, 1e-3).ok);
  expect_jacobian_matches_finite_differences(h, 2);
}

TEST(CustomType, StiffVanDerPolWithBdfHasTheRelaxationPeriod) {
  const double mu = 1000.0;
  Harness h;
  h.scene.network.types.push_back(vdp_type());
  h.scene.network.oscillators.push_back(vdp("v1", mu));
  h.scene.network.integrator.method = spec::Integrator::Method::CvodeBdf;
  h.scene.network.integrator.rtol = 1e-8;
  h.scene.network.integrator.atol = 1e-8;
  ASSERT_TRUE(h.build()) << h.errors();
  std::vector<double> down;   // times of downward zero crossings of x
  double prev = h.sig("v1.x");
  const double dt = 0.05;
  for (int i = 0; i < 80000; ++i) {   // 4000 s, about 2.5 periods
    auto st = h.run(1, dt);
    ASSERT_TRUE(st.ok) << st.message;
    double x = h.sig("v1.x");
    if (prev > 0 && x <= 0) down.push_back(h.t - dt * x / (x - prev));
    prev = x;
  }
  ASSERT_GE(down.size(), 2u);
  // Relaxation period (3 - 2 ln 2) mu + 3 a mu^(-1/3), a = 2.338 (first zero of Ai(-x)).
  const double want = (3.0 - 2.0 * std::log(2.0)) * mu + 3.0 * 2.338 * std::cbrt(1.0 / mu);
  EXPECT_NEAR(down[1] - down[0], want, 2e-3 * want);
  // BDF with the expression Jacobian stays cheap: far fewer evaluations than explicit
  // stability (h < ~2 / (3 mu)) would need.
  EXPECT_LT(h.sim->rhs_evaluations(), 2'000'000);
  EXPECT_TRUE(std::isfinite(h.sig("v1.phase")));
}

// oscillator_type follower(k = 5) { state phi = 0; input u; d phi / dt = 1 + k * sin(u - phi)
//   output phase = phi }, its input bound to another block's phase (u = src.phase).
spec::CustomType follower_type() {
  spec::CustomType t;
  t.name = "follower";
  t.states = {{"phi", 0.0, {}}};
  t.params = {{"k", 5.0, {}}};
  t.inputs = {"u"};
  t.rhs.push_back(op(Op::Add, {num(1), op(Op::Mul, {loc("k"), op(Op::Call, {op(Op::Sub, {loc("u"), loc("phi")})}, "sin")})}));
  t.outputs["phase"] = loc("phi");
  return t;
}

// An oscillator of the follower type with its input u bound to `signal`.
spec::Oscillator follower(const std::string& name, const std::string& signal) {
  spec::Oscillator f;
  f.name = name;
  f.kind = "follower";
  spec::Value u;
  u.kind = spec::Value::Kind::Signal;
  u.str = signal;
  f.params["u"] = u;
  return f;
}

TEST(CustomType, InputFromAnotherBlockIsItsStateWithTheJacobianColumn) {
  Harness h;
  h.scene.network.types.push_back(follower_type());
  h.scene.network.oscillators.push_back(phase_osc("src", 2.0, 0.5, {}));
  h.scene.network.oscillators.push_back(follower("f", "src.phase"));
  ASSERT_TRUE(h.build()) << h.errors();
  // Locked at 1 + 5 sin(src - phi) = 2: exact only if u is read inside the step (a value held
  // over the 1 ms step would lag by omega dt / 2 = 1e-3 rad).
  ASSERT_TRUE(h.run(20000, 1e-3).ok);
  EXPECT_NEAR(std::remainder(h.sig("src.phase") - h.sig("f.phase"), 2 * M_PI), std::asin(0.2), 1e-9);
  expect_jacobian_matches_finite_differences(h, 2);
}

TEST(CustomType, InputFromAnotherBlocksOutputIsReadAtTheStateWithItsJacobian) {
  // f follows the phase output of a Van der Pol oscillator, atan2(-v, x): a function of the
  // vdp's states, read at the integrator's state (not held over the step), with the chain rule
  // d rhs_f / d u * d u / d (x, v) in the vdp's columns.
  Harness h;
  h.scene.network.types.push_back(vdp_type());
  h.scene.network.types.push_back(follower_type());
  h.scene.network.oscillators.push_back(vdp("v1", 1.0));
  h.scene.network.oscillators.push_back(follower("f", "v1.phase"));
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_EQ(h.model->blocks()[0]->computed_signals.size(), 1u);
  ASSERT_TRUE(h.run(500, 1e-3).ok);
  expect_jacobian_matches_finite_differences(h, 3);
}

TEST(CustomType, PhaseOutputIsUnwrapped) {
  Harness h;
  h.scene.network.types.push_back(vdp_type());
  h.scene.network.oscillators.push_back(vdp("v1", 0.5));
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_TRUE(h.run(60000, 0.5e-3).ok);   // 30 s, several cycles
  EXPECT_GT(h.sig("v1.phase"), 4 * 2 * M_PI);
}

}  // namespace
}  // namespace sp::network::testing
