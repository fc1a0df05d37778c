// Learning on real treadmill running (../shared/data/gait/fukuchi2017_running, 60 trials):
// periods against the heel strikes, J and the energy share, leave-one-runner-out
// reconstruction. Skipped with a message when the data folder is absent.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numbers>

#include "controllers/pattern/holdout.h"
#include "controllers/pattern/learn.h"

namespace sp::pattern {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

const std::vector<std::string> kJoints = {
    "pelvis_tilt", "pelvis_list", "pelvis_rotation", "r_hip_flex", "r_hip_add", "r_hip_rot", "r_knee_flex",
    "r_ankle_dorsi", "l_hip_flex", "l_hip_add", "l_hip_rot", "l_knee_flex", "l_ankle_dorsi"};

LearnOptions running_options() {
  LearnOptions o;
  o.columns = kJoints;
  o.units = "deg";
  o.event_column = "r_hs";
  return o;
}

class FukuchiRunning : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::filesystem::path dir = std::filesystem::path(SP_SHARED_DATA_DIR) / "gait" / "fukuchi2017_running";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "real gait data not found at " << dir;
    std::vector<std::string> paths;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string().rfind("RBDS", 0) == 0) paths.push_back(e.path().string());
    std::sort(paths.begin(), paths.end());
    std::string err;
    ASSERT_TRUE(load_sequences(paths, running_options(), &data_, &err)) << err;
    ASSERT_EQ(data_.size(), 60u);
  }
  // Learns from all 60 trials (fails the test on error).
  std::optional<LearnedModel> learn_all(LearnReport* rep) {
    std::string err;
    auto m = learn(data_, running_options(), rep, &err);
    EXPECT_TRUE(m) << err;
    return m;
  }
  std::vector<Sequence> data_;
};

TEST_F(FukuchiRunning, AutocorrelationPeriodsAgreeWithTheHeelStrikes) {
  LearnReport rep;
  auto m = learn_all(&rep);
  ASSERT_TRUE(m);
  double worst = 0;
  for (size_t s = 0; s < data_.size(); ++s) {
    const auto& ev = data_[s].events;
    ASSERT_GE(ev.size(), 10u) << data_[s].source;
    double mean_cycle = double(ev.back() - ev.front()) / (ev.size() - 1);
    worst = std::max(worst, std::abs(rep.sequences[s].period_samples / mean_cycle - 1));
  }
  std::printf("periods: worst relative difference from the mean heel-strike interval %.4f %%\n", 100 * worst);
  EXPECT_LT(worst, 0.01);
}

TEST_F(FukuchiRunning, AllSixtyTrialsGiveJStylesKeeping98Percent) {
  LearnReport rep;
  auto m = learn_all(&rep);
  ASSERT_TRUE(m);
  double rms = 0;
  for (const auto& s : rep.sequences) rms += s.rmse * s.rmse;
  rms = std::sqrt(rms / rep.sequences.size());
  std::printf("60 trials, D = %d, C = %d: J = %d keeps %.3f %% of the energy; aligned-cycle RMSE %.3f deg\n",
              m->channels(), rep.samples, rep.styles, 100 * rep.energy_kept, rms * kDeg);
  EXPECT_GE(rep.energy_kept, 0.98);
  EXPECT_LT(rep.energy_kept - rep.energy[rep.styles - 1], 0.98);
  EXPECT_EQ(m->channels(), 13);
  EXPECT_LT(rms * kDeg, 6.0);
}

TEST_F(FukuchiRunning, LeaveOneRunnerOutReconstruction) {
  LearnOptions o = running_options();
  o.restarts = 1;  // 21 learnings: keep the test short
  std::vector<std::string> groups;
  std::vector<HoldoutGroup> out;
  std::string err;
  ASSERT_TRUE(group_sequences(data_, std::regex("RBDS[0-9]+"), &groups, &err)) << err;
  ASSERT_TRUE(leave_one_group_out(data_, groups, o, &out, &err)) << err;
  ASSERT_EQ(out.size(), 20u);
  double sq = 0, sq_own = 0;
  int n = 0;
  for (const auto& g : out)
    for (size_t i = 0; i < g.rmse.size(); ++i) {
      sq += g.rmse[i] * g.rmse[i];
      sq_own += g.rmse_own[i] * g.rmse_own[i];
      ++n;
    }
  const double held = std::sqrt(sq / n) * kDeg, own = std::sqrt(sq_own / n) * kDeg;
  std::printf("leave-one-runner-out: RMSE %.3f deg over %d held-out trials (%.3f deg with the runner in training)\n",
              held, n, own);
  EXPECT_EQ(n, 60);
  EXPECT_GE(held, own);   // unseen runners cannot be reconstructed better than seen ones
  EXPECT_LT(held, 8.0);   // a sanity bound: joint ranges here are 20-100 deg
}

}  // namespace
}  // namespace sp::pattern
