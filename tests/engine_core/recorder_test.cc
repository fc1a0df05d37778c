#include "engine/io/recorder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "engine/io/atomic_file.h"
#include "engine/io/sha256.h"

namespace sp::io {
namespace {

TEST(WrapPhase, MapsIntoZeroToTwoPi) {
  const double two_pi = 2 * std::numbers::pi;
  EXPECT_DOUBLE_EQ(wrap_phase(0.5), 0.5);
  EXPECT_NEAR(wrap_phase(two_pi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_phase(-0.5), two_pi - 0.5, 1e-12);
  EXPECT_LT(wrap_phase(-1e-18), two_pi);
  EXPECT_GE(wrap_phase(-1e-18), 0.0);
  EXPECT_NEAR(wrap_phase(100 * two_pi + 1.0), 1.0, 1e-9);
}

TEST(Recorder, WritesExactCsvWithWrappedPhases) {
  Recorder r({{"a.x", 0, false}, {"pg.phase", 1, true}});
  std::vector<double> sig{0.1, 7.0};
  r.sample(0.0, sig);
  sig = {1.0 / 3.0, -1.0};
  r.sample(0.5, sig);
  EXPECT_EQ(r.rows(), 2u);
  const std::string csv = r.csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,a.x,pg.phase");
  // 17 significant digits: the value reads back exactly.
  EXPECT_EQ(std::stod(csv.substr(csv.rfind(",", csv.rfind(",") - 1) + 1)), 1.0 / 3.0);
  EXPECT_NEAR(r.value(0, 1), 7.0 - 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(r.value(1, 1), 2 * std::numbers::pi - 1.0, 1e-12);
}

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sp_atomic_test";
  fs::remove_all(dir);
  std::string err;
  ASSERT_TRUE(make_dirs(dir.string(), &err)) << err;
  const std::string path = (dir / "out.txt").string();
  ASSERT_TRUE(write_file_atomic(path, "hello\n", &err)) << err;
  std::string back;
  ASSERT_TRUE(read_file(path, &back, &err));
  EXPECT_EQ(back, "hello\n");
  int n = 0;
  for (auto& e : fs::directory_iterator(dir)) (void)e, ++n;
  EXPECT_EQ(n, 1);
  EXPECT_FALSE(write_file_atomic((dir / "missing" / "x.txt").string(), "x", &err));
  EXPECT_NE(err.find("missing"), std::string::npos);
  EXPECT_FALSE(read_file((dir / "nope").string(), &back, &err));
  EXPECT_NE(err.find("nope"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Sha256, MatchesKnownDigest) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_file("/nonexistent/file"), "");
  // A file is read in blocks: one larger than a block hashes as its content does.
  const std::string path = (std::filesystem::temp_directory_path() / "sp_sha256_test.bin").string();
  std::string content;
  for (int i = 0; i < 200000; ++i) content += char('a' + i % 26);
  std::string err;
  ASSERT_TRUE(write_file_atomic(path, content, &err)) << err;
  EXPECT_EQ(sha256_file(path), sha256_hex(content));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sp::io
