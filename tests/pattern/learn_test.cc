// The whole pipeline on synthetic and on real running data.
#include "controllers/pattern/learn.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "controllers/pattern/model_file.h"
#include "tests/pattern/synthetic.h"

namespace sp::pattern {
namespace {

using testing::make_sequence;

std::vector<Sequence> synthetic_set() {
  std::vector<Sequence> data;
  for (int s = 0; s < 6; ++s)
    data.push_back(make_sequence(600, 90.0 + 7 * s, 3.0 * s, 4, 0.5 + 0.3 * std::cos(s), 0.3 * std::sin(s), 0.002, s,
                                 "syn" + std::to_string(s)));
  return data;
}

TEST(Learn, SyntheticSetIsReconstructedAndRoundTripsThroughAFile) {
  LearnOptions opt;
  opt.restarts = 1;
  opt.styles = 3;  // the synthetic family has exactly three dimensions
  LearnReport rep;
  std::string err;
  auto m = learn(synthetic_set(), opt, &rep, &err);
  ASSERT_TRUE(m) << err;
  EXPECT_GE(rep.energy_kept, 0.98);
  EXPECT_EQ(m->channels(), 4);
  EXPECT_EQ(rep.samples, 90);
  for (const auto& s : rep.sequences) EXPECT_LT(s.rmse, 0.02) << s.source;

  const std::string path = testing::temp_path("sp_learn_test.model");
  ASSERT_TRUE(save_model(*m, path, &err)) << err;
  auto back = load_model(path, &err);
  ASSERT_TRUE(back) << err;
  ASSERT_EQ(back->styles(), m->styles());
  Eigen::MatrixXd F1(4, m->styles()), F2(4, m->styles()), dF1, dF2;
  for (double phi : {-1.0, 0.0, 0.3, 2.0, 7.5}) {
    m->bases_exact(phi, F1, &dF1);
    back->bases_exact(phi, F2, &dF2);
    EXPECT_LT((F1 - F2).norm(), 1e-12 * (1 + F1.norm()));
    EXPECT_LT((dF1 - dF2).norm(), 1e-12 * (1 + dF1.norm()));
  }
  EXPECT_LT((m->mean_style() - back->mean_style()).norm(), 1e-14);
  std::filesystem::remove(path);
}

TEST(Learn, MismatchedColumnsNameTheFile) {
  auto data = synthetic_set();
  data[3].columns[1] = "other";
  std::string err;
  EXPECT_FALSE(learn(data, {}, nullptr, &err));
  EXPECT_NE(err.find("syn3"), std::string::npos) << err;
  EXPECT_NE(err.find("other"), std::string::npos) << err;
}

}  // namespace
}  // namespace sp::pattern
