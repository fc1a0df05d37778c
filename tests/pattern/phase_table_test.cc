// The fast table against the exact GP: accuracy of F and dF, wrap-around, NaN phase.
#include "controllers/pattern/phase_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controllers/pattern/learn.h"
#include "tests/pattern/synthetic.h"

namespace sp::pattern {
namespace {

LearnedModel model_with_table(int points) {
  std::vector<Sequence> data;
  for (int s = 0; s < 5; ++s)
    data.push_back(testing::make_sequence(500, 80.0 + 4 * s, 0.0, 4, 0.4 + 0.1 * s, 0.2 - 0.1 * s, 0.002, s, "t"));
  LearnOptions o;
  o.restarts = 1;
  o.styles = 3;
  o.table_points = points;
  std::string err;
  return *learn(data, o, nullptr, &err);
}

// Largest error of the table against the exact path over a fine phase grid, relative to the
// largest |F| (resp. |dF|).
std::pair<double, double> table_error(const LearnedModel& m) {
  Eigen::MatrixXd Fe(m.channels(), m.styles()), Ft = Fe, dFe, dFt;
  double ef = 0, ed = 0, nf = 0, nd = 0;
  for (int i = 0; i < 5000; ++i) {
    double phi = -7.0 + 21.0 * i / 5000;
    m.bases_exact(phi, Fe, &dFe);
    m.bases_table(phi, Ft, &dFt);
    ef = std::max(ef, (Fe - Ft).cwiseAbs().maxCoeff());
    ed = std::max(ed, (dFe - dFt).cwiseAbs().maxCoeff());
    nf = std::max(nf, Fe.cwiseAbs().maxCoeff());
    nd = std::max(nd, dFe.cwiseAbs().maxCoeff());
  }
  return {ef / nf, ed / nd};
}

TEST(PhaseTable, Default1024PointsMatchTheExactPath) {
  auto [ef, ed] = table_error(model_with_table(1024));
  std::printf("table 1024: max relative error F %.3g, dF %.3g\n", ef, ed);
  EXPECT_LT(ef, 1e-8);
  EXPECT_LT(ed, 1e-5);
}

TEST(PhaseTable, ErrorFallsWithTheFourthPowerOfTheSpacing) {
  auto [e1, d1] = table_error(model_with_table(64));
  auto [e2, d2] = table_error(model_with_table(128));
  std::printf("table 64 -> 128: F error %.3g -> %.3g, dF %.3g -> %.3g\n", e1, e2, d1, d2);
  EXPECT_GT(e1 / e2, 10.0);  // ~16 for a cubic Hermite
  EXPECT_GT(d1 / d2, 5.0);   // ~8 for its derivative
}

TEST(PhaseTable, NonFinitePhaseGivesNaNNotGarbage) {
  LearnedModel m = model_with_table(64);
  Eigen::MatrixXd F(m.channels(), m.styles()), dF;
  m.bases_table(std::nan(""), F, &dF);
  EXPECT_TRUE(F.array().isNaN().all());
  EXPECT_TRUE(dF.array().isNaN().all());
  m.bases_exact(INFINITY, F, &dF);
  EXPECT_TRUE(F.array().isNaN().all());
}

TEST(PhaseTable, EvaluationChoiceSelectsThePath) {
  LearnedModel m = model_with_table(16);  // coarse, so the paths differ visibly
  LearnedModel exact = m.with_evaluation(Evaluation::Exact);
  Eigen::MatrixXd F(m.channels(), m.styles()), Fe = F, Ft = F;
  exact.bases(0.37, F, nullptr);
  m.bases_exact(0.37, Fe, nullptr);
  m.bases_table(0.37, Ft, nullptr);
  EXPECT_EQ(F, Fe);
  EXPECT_GT((Fe - Ft).norm(), 0.0);
  m.bases(0.37, F, nullptr);
  EXPECT_EQ(F, Ft);
}

}  // namespace
}  // namespace sp::pattern
