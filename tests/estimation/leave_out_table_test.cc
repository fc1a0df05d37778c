// The real-data evaluation on a few runners of the shared running data (skipped without it):
// the pipeline runs end to end, and the EM estimator beats the AFO and stays within a few %.
#include "controllers/estimation/leave_out_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace sp::estimation {
namespace {

std::string data_dir() {
  const char* env = std::getenv("SP_SHARED_DATA_DIR");
  return std::string(env ? env : SP_SHARED_DATA_DIR) + "/gait/fukuchi2017_running";
}

TEST(LeaveOutTable, EmBeatsAfoOnHeldOutRunners) {
  if (!std::filesystem::exists(data_dir())) GTEST_SKIP() << "no real data at " << data_dir();
  TableOptions opt;
  opt.data_dir = data_dir();
  const char* n = std::getenv("SP_EST_SUBJECTS");
  opt.max_subjects = n ? std::atoi(n) : 4;
  opt.start_offsets = n ? 6 : 2;
  TableResult result;
  std::string err;
  ASSERT_TRUE(run_leave_out_table(opt, &result, &err)) << err;
  const std::vector<TableRow>& rows = result.rows;
  std::string md = format_table(opt, result, "test");
  if (n) std::printf("%s\n", md.c_str());
  double em = 0, afo = 0;
  int k = 0;
  for (const auto& r : rows) {
    if (r.speed == 0.0) continue;
    if (r.method == Method::Em) em += r.acc.rmse_percent, ++k;
    if (r.method == Method::Afo) afo += r.acc.rmse_percent;
  }
  ASSERT_GT(k, 0);
  EXPECT_LT(em / k, afo / k);
  EXPECT_LT(em / k, 3.0);
  // Nested tuning: per fold, the model error was identified, the grid compares the white and
  // the AR(1) error models, and the chosen setting has the lowest inner score.
  ASSERT_EQ(result.tuning.size(), 2u);
  std::set<std::string> in_halves[2];
  for (const auto& t : result.tuning) {
    ASSERT_TRUE(t.fold == 0 || t.fold == 1);
    for (int h = 0; h < 2; ++h) {
      EXPECT_FALSE(t.half[h].empty());
      in_halves[t.fold].insert(t.half[h].begin(), t.half[h].end());
    }
    EXPECT_EQ(in_halves[t.fold].size(), t.half[0].size() + t.half[1].size()) << "a runner in both halves";
    EXPECT_GT(t.error_time, 0.005);
    EXPECT_LT(t.error_time, 0.5);
    ASSERT_EQ(t.score.size(), t.grid.size());
    ASSERT_GE(t.chosen, 0);
    EXPECT_EQ(*std::min_element(t.score.begin(), t.score.end()), t.score[t.chosen]);
    bool white = false, colored = false;
    for (const auto& g : t.grid) (g.error_time == 0.0 ? white : colored) = true;
    EXPECT_TRUE(white && colored);
  }
  // The tuning of a fold uses only its training runners: the two folds' tuning sets are
  // disjoint and together are every evaluated runner, so each fold's tuning set is exactly
  // the other fold's held-out runners.
  ASSERT_NE(result.tuning[0].fold, result.tuning[1].fold);
  std::set<std::string> all;
  for (const auto& r : rows) all.insert(r.subject);
  for (const auto& s : in_halves[0]) EXPECT_FALSE(in_halves[1].count(s)) << s << " tunes both folds";
  std::set<std::string> both = in_halves[0];
  both.insert(in_halves[1].begin(), in_halves[1].end());
  EXPECT_EQ(both, all);
  for (const auto& r : rows) {
    // The rows of the held-out fold come from the runners outside that fold's tuning set.
    bool in0 = in_halves[0].count(r.subject), in1 = in_halves[1].count(r.subject);
    EXPECT_NE(in0, in1) << r.subject;
  }
  EXPECT_NE(md.find("nested validation"), std::string::npos);
}

}  // namespace
}  // namespace sp::estimation
