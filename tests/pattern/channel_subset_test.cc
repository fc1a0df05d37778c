// A model's channel subset (controllers/pattern/channel_subset.h) is the full model's rows:
// the same bases at every phase on the chosen channels, the same styles, the chosen names.
#include "controllers/pattern/channel_subset.h"

#include <gtest/gtest.h>

#include "controllers/pattern/learn.h"
#include "tests/pattern/synthetic.h"

namespace sp::pattern {
namespace {

LearnedModel stacked_model() {
  std::vector<Sequence> data;
  for (int s = 0; s < 6; ++s) {
    Sequence q = testing::make_sequence(600, 90.0 + 7 * s, 3.0 * s, 4, 0.5 + 0.3 * std::cos(s), 0.3 * std::sin(s),
                                        0.002, s, "syn" + std::to_string(s));
    q.columns = {"cmd[0]", "cmd[1]", "meas[0]", "meas[1]"};   // two signals of two joints, stacked
    data.push_back(std::move(q));
  }
  LearnOptions opt;
  opt.restarts = 1;
  opt.styles = 3;
  LearnReport rep;
  std::string err;
  auto m = learn(data, opt, &rep, &err);
  EXPECT_TRUE(m) << err;
  return *m;
}

TEST(ChannelSubset, IsTheFullModelsRowsWithOneStyleSpace) {
  const LearnedModel full = stacked_model();
  LearnedModel meas;
  std::string err;
  ASSERT_TRUE(channel_subset(full, "meas", &meas, &err)) << err;
  ASSERT_EQ(meas.channels(), 2);
  EXPECT_EQ(meas.channel_names(), (std::vector<std::string>{"meas[0]", "meas[1]"}));
  EXPECT_EQ(meas.styles(), full.styles());
  EXPECT_TRUE(meas.training_styles().isApprox(full.training_styles(), 0.0));
  EXPECT_TRUE(meas.mean_style().isApprox(full.mean_style(), 0.0));
  Eigen::MatrixXd F(4, full.styles()), G(2, full.styles());
  double worst = 0;
  for (double phi = -3.0; phi < 9.0; phi += 0.0173) {
    full.bases_exact(phi, F, nullptr);
    meas.bases_exact(phi, G, nullptr);
    worst = std::max(worst, (G - F.bottomRows(2)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);   // the same GP posterior mean of the same values, refactorised
}

TEST(ChannelSubset, NoMatchingChannelNamesThePrefixAndTheChannels) {
  LearnedModel sub;
  std::string err;
  EXPECT_FALSE(channel_subset(stacked_model(), "robot.joints.angle", &sub, &err));
  EXPECT_NE(err.find("no channel of the model is named 'robot.joints.angle'"), std::string::npos) << err;
  EXPECT_NE(err.find("cmd[0], cmd[1], meas[0], meas[1]"), std::string::npos) << err;
  EXPECT_FALSE(channel_subset(stacked_model(), "cm", &sub, &err));   // a prefix of a name is not a match
}

}  // namespace
}  // namespace sp::pattern
