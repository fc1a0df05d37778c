// Identification of the model-error time (error_model.h) on synthetic sequences whose
// residual is an AR(1) process of known correlation time and variance.
#include "controllers/estimation/error_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tests/estimation/fourier_model.h"

namespace sp::estimation {
namespace {

constexpr double kPi = std::numbers::pi;

// Sequences of the model at a known style, events every period, plus AR(1) noise.
std::vector<pattern::Sequence> noisy_sequences(const pattern::ObservationModel& m, double tau, double sd,
                                               unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const double dt = 0.01, period = 0.8;
  const int D = m.channels();
  std::vector<pattern::Sequence> out;
  Eigen::MatrixXd F(D, m.styles());
  for (int k = 0; k < 4; ++k) {
    pattern::Sequence s;
    s.source = "synthetic" + std::to_string(k);
    s.dt = dt;
    const int L = 2000;
    s.y.resize(L, D);
    Eigen::VectorXd w = m.mean_style();
    w(1) = 0.2 * k;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(D);
    const double a = tau > 0 ? std::exp(-dt / tau) : 0.0;
    for (int i = 0; i < L; ++i) {
      m.bases(2 * kPi * i * dt / period, F, nullptr);
      for (int d = 0; d < D; ++d) v(d) = a * v(d) + sd * std::sqrt(1 - a * a) * n(gen);
      s.y.row(i) = (F * w + v).transpose();
      if (i % 80 == 0) s.events.push_back(i);
    }
    out.push_back(std::move(s));
  }
  return out;
}

TEST(ErrorModel, FindsTheCorrelationTimeAndVarianceOfAnAr1Residual) {
  testing::FourierModel m(6, 3);
  for (double tau : {0.03, 0.1}) {
    auto seqs = noisy_sequences(m, tau, 0.05, 5);
    std::vector<const pattern::Sequence*> p;
    for (const auto& s : seqs) p.push_back(&s);
    ErrorModelFit fit;
    std::string err;
    ASSERT_TRUE(fit_error_model(m, p, &fit, &err)) << err;
    EXPECT_NEAR(fit.correlation_time, tau, 0.15 * tau) << "tau " << tau;
    EXPECT_NEAR(fit.variance, 0.05 * 0.05, 0.2 * 0.05 * 0.05) << "tau " << tau;
    ASSERT_GT(fit.acf.size(), 1u);
    EXPECT_DOUBLE_EQ(fit.acf[0], 1.0);
  }
}

TEST(ErrorModel, WhiteResidualHasACorrelationTimeBelowOneSample) {
  testing::FourierModel m(6, 3);
  auto seqs = noisy_sequences(m, 0.0, 0.05, 6);
  std::vector<const pattern::Sequence*> p;
  for (const auto& s : seqs) p.push_back(&s);
  ErrorModelFit fit;
  std::string err;
  ASSERT_TRUE(fit_error_model(m, p, &fit, &err)) << err;
  EXPECT_LT(fit.correlation_time, 0.01);
}

TEST(ErrorModel, RefusesSequencesWithoutEventsWithTheirName) {
  testing::FourierModel m(6, 3);
  auto seqs = noisy_sequences(m, 0.05, 0.05, 7);
  seqs[2].events = {10};
  std::vector<const pattern::Sequence*> p;
  for (const auto& s : seqs) p.push_back(&s);
  ErrorModelFit fit;
  std::string err;
  EXPECT_FALSE(fit_error_model(m, p, &fit, &err));
  EXPECT_NE(err.find("synthetic2"), std::string::npos) << err;
  EXPECT_FALSE(fit_error_model(m, {}, &fit, &err));
}

}  // namespace
}  // namespace sp::estimation
