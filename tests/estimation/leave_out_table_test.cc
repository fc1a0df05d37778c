// The real-data evaluation on a few runners of the shared running data (skipped without it):
// the pipeline runs end to end, and the EM estimator beats the AFO and stays within a few %.
#include "controllers/estimation/leave_out_table.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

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
  std::vector<TableRow> rows;
  std::string err;
  ASSERT_TRUE(run_leave_out_table(opt, &rows, &err)) << err;
  std::string md = format_table(opt, rows, "test");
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
}

}  // namespace
}  // namespace sp::estimation
