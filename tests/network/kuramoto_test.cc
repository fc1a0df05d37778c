// A Kuramoto network of N = 100 all-to-all coupled oscillators (K_ij = K/N) with Lorentzian
// natural frequencies of width gamma reaches the order parameter r = sqrt(1 - 2 gamma/K)
// for K > 2 gamma (Kuramoto's self-consistency result), up to finite-size fluctuations of
// order 1/sqrt(N), and stays incoherent (r of order 1/sqrt(N)) below K = 2 gamma.
#include <cmath>
#include <cstdint>
#include <random>

#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

constexpr int kN = 100;

// Time-averaged r over [t_avg, t_end] for one seed.
double mean_order_parameter(double K, double gamma, uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&] { return (double(rng() >> 11) + 0.5) * 0x1.0p-53; };   // (0, 1)
  spec::Oscillator o;
  o.name = "net";
  o.kind = "kuramoto";
  spec::Value omega, Km, initial;
  omega.kind = Km.kind = initial.kind = spec::Value::Kind::Vector;
  for (int i = 0; i < kN; ++i) {
    omega.numbers.push_back(gamma * std::tan(M_PI * (uniform() - 0.5)));   // Lorentzian, centre 0
    initial.numbers.push_back(2 * M_PI * uniform());
  }
  Km.kind = spec::Value::Kind::Matrix;
  Km.rows = Km.cols = kN;
  Km.numbers.assign(kN * kN, K / kN);
  o.params["omega"] = omega;
  o.params["K"] = Km;
  o.params["initial"] = initial;
  Harness h;
  h.scene.network.oscillators.push_back(o);
  EXPECT_TRUE(h.build()) << h.errors();
  const double dt = 0.02;             // K dt <= 0.08: RK4 is accurate for the coupling
  EXPECT_TRUE(h.run(5000, dt).ok);    // 100 s transient
  double sum = 0.0;
  const int n = 5000;                 // average over the next 100 s
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(h.run(1, dt).ok);
    sum += h.sig("net.r");
  }
  return sum / n;
}

TEST(Kuramoto, OrderParameterAboveCriticalCouplingMatchesTheory) {
  const double gamma = 0.5;
  for (double K : {2.0, 4.0}) {
    const double want = std::sqrt(1.0 - 2.0 * gamma / K);
    double mean = 0.0;
    const int seeds = 4;
    for (uint64_t seed = 1; seed <= seeds; ++seed) {
      double r = mean_order_parameter(K, gamma, seed);
      EXPECT_NEAR(r, want, 1.0 / std::sqrt(double(kN))) << "K = " << K << ", seed " << seed;
      mean += r / seeds;
    }
    EXPECT_NEAR(mean, want, 0.5 / std::sqrt(double(kN))) << "K = " << K << ", mean over seeds";
  }
}

TEST(Kuramoto, BelowCriticalCouplingStaysIncoherent) {
  const double gamma = 0.5, K = 0.5;   // K < 2 gamma
  for (uint64_t seed = 1; seed <= 2; ++seed) EXPECT_LT(mean_order_parameter(K, gamma, seed), 0.25) << seed;
}

}  // namespace
}  // namespace sp::network::testing
