// The whole pipeline on synthetic and on real running data.
#include "controllers/pattern/learn.h"

#include <gtest/gtest.h>

#include <cmath>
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

// Quick options with phase 0 at the events.
LearnOptions event_options() {
  LearnOptions opt;
  opt.restarts = 0;
  opt.styles = 2;
  opt.event_column = "hs";
  return opt;
}

TEST(Learn, ALongRecordingIsLearnedAtItsPeriod) {
  // Issue 18: 60000 rows (6.7 min at 150 Hz) of a 97.3-sample gait was learned at 194.6
  // samples without a word. Three long walks, events at each cycle start.
  std::vector<Sequence> data;
  for (int s = 0; s < 3; ++s)
    data.push_back(make_sequence(60000, 97.3 + 4 * s, 2.0 * s, 4, 0.5 + 0.2 * s, 0.2, 0.01, s, "long" + std::to_string(s)));
  LearnReport rep;
  std::string err;
  ASSERT_TRUE(learn(data, event_options(), &rep, &err)) << err;
  for (int s = 0; s < 3; ++s)
    EXPECT_NEAR(rep.sequences[s].period_samples, 97.3 + 4 * s, 0.003 * 97.3) << s;
  EXPECT_EQ(rep.samples, 97);
  EXPECT_TRUE(rep.warnings.empty()) << rep.warnings.front();
  for (const auto& q : rep.sequences) EXPECT_LT(q.rmse, 0.05) << q.source;
}

TEST(Learn, APeriodThatDisagreesWithTheEventsIsAWarning) {
  auto data = synthetic_set();
  for (int& e : data[2].events) e = static_cast<int>(std::lround(e * 1.2));   // every 1.2 T
  while (!data[2].events.empty() && data[2].events.back() >= data[2].y.rows()) data[2].events.pop_back();
  LearnReport rep;
  std::string err;
  ASSERT_TRUE(learn(data, event_options(), &rep, &err)) << err;
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("syn2: the period by autocorrelation"), std::string::npos) << rep.warnings[0];
  EXPECT_NE(rep.warnings[0].find("differs from the median interval between events"), std::string::npos);
}

TEST(Learn, MoreStylesThanDemonstrationsIsRefused) {
  LearnOptions opt;
  opt.styles = 7;
  std::string err;
  EXPECT_FALSE(learn(synthetic_set(), opt, nullptr, &err));
  EXPECT_NE(err.find("--styles 7 asks for more styles than the 6 demonstrations"), std::string::npos) << err;
  opt.styles = 2;
  opt.samples = 5000;
  EXPECT_FALSE(learn(synthetic_set(), opt, nullptr, &err));
  EXPECT_NE(err.find("--samples 5000 is out of range"), std::string::npos) << err;
}

}  // namespace
}  // namespace sp::pattern
