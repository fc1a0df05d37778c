// SVD factorisation: exact reconstruction with all components; energy rule for J.
#include "controllers/pattern/style_svd.h"

#include <gtest/gtest.h>

#include <random>

namespace sp::pattern {
namespace {

std::vector<Eigen::MatrixXd> random_cycles(int S, int C, int D, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n;
  std::vector<Eigen::MatrixXd> out;
  for (int s = 0; s < S; ++s) {
    Eigen::MatrixXd m(C, D);
    for (int i = 0; i < m.size(); ++i) m.data()[i] = n(rng);
    out.push_back(m);
  }
  return out;
}

TEST(StyleSvd, AllComponentsReconstructTheStackedMatrix) {
  auto cycles = random_cycles(7, 20, 3, 1);
  StyleFactorization f = factorize(cycles, 1.0, 7);
  ASSERT_EQ(f.styles, 7);
  for (size_t s = 0; s < cycles.size(); ++s) {
    Eigen::MatrixXd rec = Eigen::MatrixXd::Zero(20, 3);
    for (int j = 0; j < f.styles; ++j) rec += f.w(s, j) * f.bases[j];
    EXPECT_LT((rec - cycles[s]).norm(), 1e-10 * cycles[s].norm());
  }
  EXPECT_NEAR(f.energy.sum(), 1.0, 1e-12);
  EXPECT_NEAR(f.energy_kept, 1.0, 1e-12);
  // W has orthonormal columns (the first J columns of U)
  EXPECT_LT((f.w.transpose() * f.w - Eigen::MatrixXd::Identity(7, 7)).norm(), 1e-10);
}

TEST(StyleSvd, EnergyShareChoosesTheSmallestSufficientJ) {
  // Rank-2 data plus a tiny third direction.
  auto base = random_cycles(3, 30, 2, 2);
  std::vector<Eigen::MatrixXd> cycles;
  for (int s = 0; s < 10; ++s)
    cycles.push_back(base[0] * (1 + 0.1 * s) + base[1] * std::sin(s) * 0.5 + base[2] * 1e-3 * s);
  StyleFactorization f = factorize(cycles, 0.98, 0);
  double acc = 0;
  for (int j = 0; j < f.styles; ++j) acc += f.energy[j];
  EXPECT_GE(acc, 0.98);
  EXPECT_LT(acc - f.energy[f.styles - 1], 0.98);  // one fewer would not do
  EXPECT_EQ(stack_cycles(cycles).rows(), 10);
  EXPECT_EQ(stack_cycles(cycles).cols(), 60);
}

}  // namespace
}  // namespace sp::pattern
