// NOTES.md item 1 and paper Sec. 2.2, Eqs. 3-5: the step-by-step design of three coupled
// phase oscillators.
#include <cmath>

#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

// Eqs. 3-5 as printed (phi1 and phi2 share w* and the coupling to phi3): written as a network,
// phi2 takes phi3 with offset psi = Phi* so that sin(phi3 - phi1) = sin(phi3 - phi2 - Phi*).
TEST(ThreeOscillators, Eqs3to5ReachTheDerivedCompromiseFrequencyAndPhaseDifferences) {
  const double w1 = 4.2, w2 = 3.9, K1 = 1.0, K2 = 2.0;   // the pair {phi1, phi2}
  const double w3 = 4.6, K3 = 3.0, K4 = 1.5;             // phi3 joins the pair
  const double Phi_star = std::asin((w1 - w2) / (K1 + K2));
  const double w_star = (K2 * w1 + K1 * w2) / (K1 + K2);
  spec::Scene s;
  s.network.oscillators.push_back(phase_osc("p1", w_star, Phi_star, {{"p3.phase", K3}}));
  auto p2 = phase_osc("p2", w_star, 0.0, {{"p3.phase", K3}});
  p2.inputs[0].offset = num(Phi_star);
  s.network.oscillators.push_back(p2);
  s.network.oscillators.push_back(phase_osc("p3", w3, 2.0, {{"p1.phase", K4}}));
  Harness h;
  h.scene = s;
  ASSERT_TRUE(h.build()) << h.errors();
  const double dt = 0.5e-3;
  ASSERT_TRUE(h.run(40000, dt).ok);
  const double p1_0 = h.sig("p1.phase");
  ASSERT_TRUE(h.run(20000, dt).ok);
  // NOTES.md item 1: w** = (K4 w* + K3 w3)/(K3 + K4), sin(phi1 - phi3) = (w* - w3)/(K3 + K4).
  const double w_2star = (K4 * w_star + K3 * w3) / (K3 + K4);
  EXPECT_NEAR((h.sig("p1.phase") - p1_0) / 10.0, w_2star, 1e-6 * w_2star);
  EXPECT_NEAR(std::sin(h.sig("p1.phase") - h.sig("p3.phase")), (w_star - w3) / (K3 + K4), 1e-6);
  EXPECT_NEAR(h.sig("p1.phase") - h.sig("p2.phase"), Phi_star, 1e-9);
}

// The full three-oscillator network (phi1 coupled to both others, each coupled back to phi1)
// locks at the exact common frequency
//   W = (K2 K4 w1 + K1 K4 w2 + K2 K3 w3)/(K2 K4 + K1 K4 + K2 K3),
// with sin(phi1 - phi2) = (W - w2)/K2 and sin(phi1 - phi3) = (W - w3)/K4. The paper's step-by-step
// w** differs from W by the K1 K3 terms; it is the approximation of a weakly coupled pair.
TEST(ThreeOscillators, FullNetworkLocksAtTheExactCommonFrequency) {
  const double w1 = 4.2, w2 = 3.9, w3 = 4.6, K1 = 1.0, K2 = 2.0, K3 = 3.0, K4 = 1.5;
  spec::Scene s;
  s.network.oscillators.push_back(phase_osc("p1", w1, 0.0, {{"p2.phase", K1}, {"p3.phase", K3}}));
  s.network.oscillators.push_back(phase_osc("p2", w2, 1.0, {{"p1.phase", K2}}));
  s.network.oscillators.push_back(phase_osc("p3", w3, 2.0, {{"p1.phase", K4}}));
  Harness h;
  h.scene = s;
  ASSERT_TRUE(h.build()) << h.errors();
  const double dt = 0.5e-3;
  ASSERT_TRUE(h.run(60000, dt).ok);
  double p[3] = {h.sig("p1.phase"), h.sig("p2.phase"), h.sig("p3.phase")};
  ASSERT_TRUE(h.run(20000, dt).ok);
  const double W = (K2 * K4 * w1 + K1 * K4 * w2 + K2 * K3 * w3) / (K2 * K4 + K1 * K4 + K2 * K3);
  const char* names[3] = {"p1.phase", "p2.phase", "p3.phase"};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR((h.sig(names[i]) - p[i]) / 10.0, W, 1e-6 * W) << names[i];
  EXPECT_NEAR(std::sin(h.sig("p1.phase") - h.sig("p2.phase")), (W - w2) / K2, 1e-6);
  EXPECT_NEAR(std::sin(h.sig("p1.phase") - h.sig("p3.phase")), (W - w3) / K4, 1e-6);
}

}  // namespace
}  // namespace sp::network::testing
