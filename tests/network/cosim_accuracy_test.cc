// Co-simulation accuracy of the default integrator on the paper's network (Sec. 4.3 gains:
// k_h = 30, k_r = 40, k_w = 100; a 6-dimensional style): after 60 s of 0.5 ms steps with
// inputs held over each step, the phase differs from a high-accuracy reference (CVODE Adams,
// rtol = atol = 1e-12, same held inputs) by less than 1e-6 rad.
#include <cmath>

#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

constexpr int kStyle = 6;

spec::Scene paper_network(spec::Integrator integ) {
  spec::Scene s;
  s.network.oscillators.push_back(
      phase_osc("pg", 4.2, 0.0, {{"user_motion.phase_pred", 30.0}, {"cop.phase", 40.0}}));
  spec::Style st;
  st.name = "pg_style";
  st.dim = kStyle;
  st.inputs.push_back({"user_motion.style", {num(100.0)}, {}});
  s.network.styles.push_back(st);
  s.network.integrator = integ;
  return s;
}

// External inputs: the user's phase at a varying speed, a noisy CoP phase, a moving style.
void drive(Harness& h, double t) {
  h.sig("user_motion.phase_pred") = 3.9 * t + 0.3 * std::sin(0.7 * t);
  h.sig("cop.phase") = 4.0 * t - 0.4 + 0.05 * std::sin(13.0 * t);
  auto slot = *h.ctx->table.find("user_motion.style");
  for (int j = 0; j < kStyle; ++j) h.signals[slot.offset + j] = std::sin(0.3 * (j + 1) * t) + 0.1 * j;
}

struct Result { double phase; std::vector<double> w; };

Result run60(spec::Integrator integ) {
  Harness h;
  h.scene = paper_network(integ);
  EXPECT_TRUE(h.build({{"user_motion.phase_pred", 1}, {"cop.phase", 1}, {"user_motion.style", kStyle}}))
      << h.errors();
  auto st = h.run(120000, 0.5e-3, [&](double t) { drive(h, t); });
  EXPECT_TRUE(st.ok) << st.message;
  Result r{h.sig("pg.phase"), {}};
  auto slot = *h.ctx->table.find("pg_style.w");
  r.w.assign(h.signals.begin() + slot.offset, h.signals.begin() + slot.offset + kStyle);
  return r;
}

TEST(CoSimulation, DefaultIntegratorMatchesAHighAccuracyReferenceAfter60s) {
  spec::Integrator reference;
  reference.method = spec::Integrator::Method::CvodeAdams;
  reference.rtol = 1e-12;
  reference.atol = 1e-12;
  Result ref = run60(reference);
  Result got = run60(spec::Integrator{});   // the default
  EXPECT_GT(ref.phase, 200.0);              // it did run for 60 s at about 4 rad/s
  EXPECT_LT(std::abs(got.phase - ref.phase), 1e-6);
  for (int j = 0; j < kStyle; ++j) EXPECT_NEAR(got.w[j], ref.w[j], 1e-6) << "style " << j;
}

}  // namespace
}  // namespace sp::network::testing
