// Sweep point records and claims (engine/batch).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "engine/batch/claim.h"
#include "engine/batch/point_record.h"
#include "engine/io/atomic_file.h"

namespace sp::batch {
namespace {

std::string temp_dir() {
  auto d = std::filesystem::temp_directory_path() / ("sp_batch_test." + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

TEST(Claim, OneHolderAtATimeAndReleasedOnClose) {
  const std::string path = temp_dir() + "/a.claim";
  Claim a, b;
  std::string holder, err;
  ASSERT_TRUE(a.take(path, "host:1 (first)", &holder, &err)) << err;
  EXPECT_FALSE(b.take(path, "host:2", &holder, &err));
  EXPECT_EQ(holder, "host:1 (first)");
  std::string h2;
  EXPECT_TRUE(claimed_by_other(path, &h2));
  EXPECT_EQ(h2, "host:1 (first)");
  a.release();
  EXPECT_FALSE(claimed_by_other(path, &h2));
  EXPECT_TRUE(b.take(path, "host:2", &holder, &err)) << err;
}

TEST(Claim, AKilledHolderLeavesNoClaim) {
  const std::string path = temp_dir() + "/k.claim";
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  pid_t pid = fork();
  if (pid == 0) {
    Claim c;
    std::string holder, err;
    bool ok = c.take(path, "child", &holder, &err);
    char x = ok ? 'y' : 'n';
    (void)!write(ready[1], &x, 1);
    pause();
    _exit(0);
  }
  char x = 0;
  ASSERT_EQ(read(ready[0], &x, 1), 1);
  ASSERT_EQ(x, 'y');
  std::string holder, err;
  Claim mine;
  EXPECT_FALSE(mine.take(path, "parent", &holder, &err));
  EXPECT_EQ(holder, "child");
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  EXPECT_TRUE(mine.take(path, "parent", &holder, &err)) << err;
}

PointRecord sample() {
  PointRecord r;
  r.point = 3;
  r.dir = "k_h=30__s";
  r.params = {{"k_h", "30 /s", 30.0, "1/s"}, {"mode", "fast", std::nullopt, ""}};
  r.outcome = "diverged";
  r.complete = false;
  r.error = "diverged at 1.2 s: robot";
  r.metrics = {{"E", 0.25}, {"lock", std::nullopt}};
  r.inputs_sha256 = std::string(64, 'a');
  r.wall_s = 1.5;
  r.max_rss_mb = 42;
  return r;
}

TEST(PointRecord, RoundTripsThroughPointJson) {
  const std::string path = temp_dir() + "/point.json";
  std::string err;
  ASSERT_TRUE(io::write_file_atomic(path, point_json(sample()), &err));
  PointRecord r;
  ASSERT_TRUE(read_point_json(path, &r, &err)) << err;
  EXPECT_EQ(r.point, 3);
  EXPECT_EQ(r.outcome, "diverged");
  EXPECT_TRUE(r.final());
  EXPECT_EQ(r.error.value_or(""), "diverged at 1.2 s: robot");
  ASSERT_EQ(r.metrics.size(), 2u);
  EXPECT_EQ(r.metrics[0].second.value_or(-1), 0.25);
  EXPECT_FALSE(r.metrics[1].second.has_value());
  EXPECT_EQ(r.params[0].si.value_or(-1), 30.0);
  EXPECT_FALSE(r.params[1].si.has_value());
  EXPECT_EQ(r.inputs_sha256, std::string(64, 'a'));
  EXPECT_EQ(r.wall_s, 1.5);
}

TEST(PointRecord, ABrokenRecordIsAnErrorNotAResult) {
  const std::string path = temp_dir() + "/bad.json";
  std::string err;
  ASSERT_TRUE(io::write_file_atomic(path, "{\"point\": 1}", &err));
  PointRecord r;
  EXPECT_FALSE(read_point_json(path, &r, &err));
  EXPECT_NE(err.find("bad.json"), std::string::npos);
}

TEST(SweepRecords, CsvHasUnitsOutcomesAndEmptyUndefinedMetrics) {
  SweepHeader h{"s.sps", "abc", {"k_h", "mode"}, {"1/s", ""}, {"E", "lock", "absent"}};
  std::string csv = sweep_csv(h, {sample()});
  EXPECT_EQ(csv, "point,k_h [1/s],mode,outcome,complete,E,lock,absent\n3,30.0,,diverged,false,0.25,,\n");
  std::string js = sweep_json(h, {sample()});
  EXPECT_NE(js.find("\"absent\": null"), std::string::npos);  // every metric of the header, null when absent
  EXPECT_EQ(js.find("wall_s"), std::string::npos);           // nothing that differs between runs
  EXPECT_EQ(js.find("inputs_sha256"), std::string::npos);
}

}  // namespace
}  // namespace sp::batch
