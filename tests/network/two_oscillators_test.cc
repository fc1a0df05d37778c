// NOTES.md item 2 (Appendix 2): two coupled phase oscillators lock with
// sin(Phi*) = (w1 - w2)/(K1 + K2) at the compromise frequency (K2 w1 + K1 w2)/(K1 + K2), and
// beyond |w1 - w2| = K1 + K2 drift with beat frequency sqrt(dw^2 - (K1 + K2)^2).
#include <cmath>
#include <ostream>

#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

using Method = spec::Integrator::Method;

spec::Scene two(double w1, double w2, double K1, double K2, spec::Integrator integ = {}) {
  spec::Scene s;
  s.network.oscillators.push_back(phase_osc("a", w1, 0.3, {{"b.phase", K1}}));
  s.network.oscillators.push_back(phase_osc("b", w2, -1.0, {{"a.phase", K2}}));
  s.network.integrator = integ;
  return s;
}

struct MethodCase { Method method; double rtol; const char* name; };
// gtest prints the parameter in test listings and failures: its name, not its bytes.
void PrintTo(const MethodCase& c, std::ostream* os) { *os << c.name; }

class TwoLock : public ::testing::TestWithParam<MethodCase> {};

TEST_P(TwoLock, LocksAtTheDerivedPhaseDifferenceAndFrequency) {
  const double w1 = 5.0, w2 = 4.0, K1 = 1.0, K2 = 2.0, dt = 0.5e-3;
  spec::Integrator integ;
  integ.method = GetParam().method;
  integ.rtol = GetParam().rtol;
  integ.atol = 1e-12;
  Harness h;
  h.scene = two(w1, w2, K1, K2, integ);
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_TRUE(h.run(40000, dt).ok);   // 20 s: the lock converges at rate (K1+K2) cos(Phi*) = 2.8 /s
  const double a0 = h.sig("a.phase"), b0 = h.sig("b.phase");
  ASSERT_TRUE(h.run(20000, dt).ok);   // 10 s more
  const double Phi = h.sig("a.phase") - h.sig("b.phase");
  const double want_sin = (w1 - w2) / (K1 + K2);
  EXPECT_NEAR(std::sin(Phi), want_sin, 1e-6 * want_sin);
  EXPECT_GT(std::cos(Phi), 0.0);   // the stable fixed point
  const double want_freq = (K2 * w1 + K1 * w2) / (K1 + K2);
  EXPECT_NEAR((h.sig("a.phase") - a0) / 10.0, want_freq, 1e-6 * want_freq);
  EXPECT_NEAR((h.sig("b.phase") - b0) / 10.0, want_freq, 1e-6 * want_freq);
  EXPECT_NEAR(h.sig("a.omega"), want_freq, 1e-6 * want_freq);
}

INSTANTIATE_TEST_SUITE_P(Integrators, TwoLock,
                         ::testing::Values(MethodCase{Method::ArkodeErk, 0, "arkode_erk"},
                                           MethodCase{Method::Rk4, 0, "rk4"},
                                           MethodCase{Method::CvodeAdams, 1e-10, "cvode_adams"},
                                           MethodCase{Method::CvodeBdf, 1e-10, "cvode_bdf"},
                                           MethodCase{Method::ArkodeDirk, 1e-10, "arkode_dirk"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(TwoOscillators, NoLockBeyondTheSumOfGainsBeatsAtTheDerivedFrequency) {
  const double w1 = 6.0, w2 = 2.0, K1 = 1.0, K2 = 1.2, dt = 0.5e-3;
  Harness h;
  h.scene = two(w1, w2, K1, K2);
  ASSERT_TRUE(h.build()) << h.errors();
  // Times at which Phi = phi_a - phi_b passes multiples of 2 pi (linear interpolation).
  std::vector<double> crossings;
  double prev = h.sig("a.phase") - h.sig("b.phase");
  for (int i = 0; i < 120000; ++i) {
    ASSERT_TRUE(h.run(1, dt).ok);
    double Phi = h.sig("a.phase") - h.sig("b.phase");
    double k = std::floor(Phi / (2 * M_PI));
    if (std::floor(prev / (2 * M_PI)) != k) crossings.push_back(h.t - dt * (Phi - 2 * M_PI * k) / (Phi - prev));
    prev = Phi;
  }
  ASSERT_GE(crossings.size(), 10u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double want = std::sqrt((w1 - w2) * (w1 - w2) - (K1 + K2) * (K1 + K2));
  EXPECT_NEAR(2 * M_PI / period, want, 1e-3 * want);
}

}  // namespace
}  // namespace sp::network::testing
