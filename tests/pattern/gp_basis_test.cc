// GP basis: posterior mean against a dense solve, the marginal-likelihood gradient and
// d f / d phi against finite differences.
#include "controllers/pattern/gp_basis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "controllers/pattern/gp_fit.h"

namespace sp::pattern {
namespace {

struct Data {
  Eigen::VectorXd phases;
  Eigen::MatrixXd y;
};

Data noisy_basis(int C, int D, double noise, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  Data d{Eigen::VectorXd(C), Eigen::MatrixXd(C, D)};
  for (int c = 0; c < C; ++c) {
    d.phases[c] = 2 * std::numbers::pi * c / C;
    for (int k = 0; k < D; ++k)
      d.y(c, k) = std::sin(d.phases[c] + k) + 0.3 * std::cos(2 * d.phases[c] - k) + n(rng);
  }
  return d;
}

TEST(GpBasis, PosteriorMeanEqualsADenseSolve) {
  Data d = noisy_basis(40, 3, 0.05, 1);
  GpHyper h{1.3, 4.0, 200.0};
  GpBasis g;
  ASSERT_TRUE(g.fit(d.phases, d.y, h));
  Eigen::MatrixXd kinv = gram_matrix(d.phases, h).inverse();
  for (double phi : {-2.0, 0.0, 0.123, 1.0, 3.14, 9.0}) {
    Eigen::VectorXd k(40);
    for (int c = 0; c < 40; ++c) {
      double dz2 = std::pow(std::cos(phi) - std::cos(d.phases[c]), 2) + std::pow(std::sin(phi) - std::sin(d.phases[c]), 2);
      k[c] = h.b1 * std::exp(-h.b2 / 2 * dz2);
    }
    Eigen::VectorXd dense = d.y.transpose() * kinv * k;
    Eigen::VectorXd f(3);
    g.eval(phi, f);
    EXPECT_LT((f - dense).norm(), 1e-9 * (1 + dense.norm())) << phi;
  }
}

TEST(GpBasis, MarginalLikelihoodGradientMatchesFiniteDifferences) {
  Data d = noisy_basis(50, 4, 0.05, 2);
  for (GpHyper h : {GpHyper{1.0, 3.0, 100.0}, GpHyper{0.3, 20.0, 1000.0}, GpHyper{4.0, 0.5, 30.0}}) {
    Eigen::Vector3d g;
    log_marginal_likelihood(d.phases, d.y, h, &g);
    const double eps = 1e-5;
    for (int i = 0; i < 3; ++i) {
      GpHyper hp = h, hm = h;
      double* p = i == 0 ? &hp.b1 : i == 1 ? &hp.b2 : &hp.b3;
      double* m = i == 0 ? &hm.b1 : i == 1 ? &hm.b2 : &hm.b3;
      *p *= std::exp(eps);
      *m *= std::exp(-eps);
      double fd = (log_marginal_likelihood(d.phases, d.y, hp, nullptr) -
                   log_marginal_likelihood(d.phases, d.y, hm, nullptr)) / (2 * eps);
      EXPECT_NEAR(g[i], fd, 1e-5 * std::abs(fd)) << "component " << i;
    }
  }
}

TEST(GpBasis, PhaseDerivativeMatchesFiniteDifferences) {
  Data d = noisy_basis(60, 3, 0.02, 3);
  GpBasis g;
  ASSERT_TRUE(g.fit(d.phases, d.y, GpHyper{1.0, 5.0, 1e4}));
  const double eps = 1e-6;
  for (double phi : {-1.0, 0.0, 0.5, 2.5, 6.0, 40.0}) {
    Eigen::VectorXd f(3), df(3), fp(3), fm(3);
    g.eval(phi, f, df);
    g.eval(phi + eps, fp);
    g.eval(phi - eps, fm);
    Eigen::VectorXd fd = (fp - fm) / (2 * eps);
    EXPECT_LT((df - fd).norm(), 1e-7 * (1 + df.norm())) << phi;
  }
}

TEST(GpFit, OptimumBeatsTheStartAndHasAFlatGradient) {
  Data d = noisy_basis(60, 3, 0.05, 4);
  GpFitOptions o;
  o.restarts = 3;
  GpFitResult r = fit_hyperparameters(d.phases, d.y, o);
  EXPECT_GT(r.log_ml, log_marginal_likelihood(d.phases, d.y, GpHyper{1.0, 10.0, 100.0}, nullptr));
  Eigen::Vector3d g;
  log_marginal_likelihood(d.phases, d.y, r.hyper, &g);
  EXPECT_LT(g.norm(), 1e-3) << "gradient at the optimum, log ML " << r.log_ml;
  // The noise level it finds is near the true 0.05 (variance 2.5e-3).
  EXPECT_NEAR(std::sqrt(1.0 / r.hyper.b3), 0.05, 0.02);
}

}  // namespace
}  // namespace sp::pattern
