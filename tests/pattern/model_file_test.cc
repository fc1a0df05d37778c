// Model files: round trip, and clear messages for another version, truncation, corruption,
// content errors and mismatched columns.
#include "controllers/pattern/model_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "controllers/pattern/learn.h"
#include "engine/io/atomic_file.h"
#include "tests/pattern/synthetic.h"

namespace sp::pattern {
namespace {

using ::testing::HasSubstr;

const LearnedModel& small_model() {
  static LearnedModel m = [] {
    std::vector<Sequence> data;
    for (int s = 0; s < 4; ++s)
      data.push_back(testing::make_sequence(400, 60.0 + 5 * s, 0.0, 3, 0.5 + 0.1 * s, 0.1, 0.001, s, "f" + std::to_string(s)));
    LearnOptions o;
    o.restarts = 0;
    o.styles = 2;
    o.table_points = 64;
    std::string err;
    return *learn(data, o, nullptr, &err);
  }();
  return m;
}

std::string text() { return serialize_model(small_model()); }

TEST(ModelFile, RoundTripKeepsMetadataAndArrays) {
  std::string err;
  auto m = parse_model(text(), "m.model", &err);
  ASSERT_TRUE(m) << err;
  EXPECT_EQ(m->channel_names(), small_model().channel_names());
  EXPECT_EQ(m->styles(), 2);
  EXPECT_EQ(m->table_points(), 64);
  EXPECT_EQ(m->info().samples, small_model().info().samples);
  EXPECT_FALSE(m->info().mean_removed);
  EXPECT_NEAR(m->info().energy_kept, small_model().info().energy_kept, 1e-15);
  EXPECT_THAT(m->info().provenance_json, HasSubstr("f3"));
  EXPECT_EQ(serialize_model(*m), text());  // byte for byte
}

TEST(ModelFile, AnotherVersionIsRefusedByName) {
  std::string t = text();
  t.replace(t.find(" 1\n"), 3, " 2\n");
  std::string err;
  EXPECT_FALSE(parse_model(t, "old.model", &err));
  EXPECT_THAT(err, HasSubstr("old.model"));
  EXPECT_THAT(err, HasSubstr("version 2 is not supported"));
}

TEST(ModelFile, TruncationIsReported) {
  std::string t = text();
  std::string err;
  EXPECT_FALSE(parse_model(t.substr(0, t.size() / 2), "cut.model", &err));
  EXPECT_THAT(err, HasSubstr("cut.model: truncated"));
  EXPECT_FALSE(parse_model(t.substr(0, 30), "cut.model", &err));
  EXPECT_THAT(err, HasSubstr("truncated"));
}

TEST(ModelFile, ACorruptByteFailsTheChecksum) {
  std::string t = text();
  size_t at = t.find("\"b2\"") + 8;
  t[at] = t[at] == '1' ? '2' : '1';
  std::string err;
  EXPECT_FALSE(parse_model(t, "bad.model", &err));
  EXPECT_THAT(err, HasSubstr("checksum"));
}

TEST(ModelFile, NotAModelFile) {
  std::string err;
  EXPECT_FALSE(parse_model("time,a,b\n0,1,2\n", "data.csv", &err));
  EXPECT_THAT(err, HasSubstr("not a stylephase pattern model"));
  EXPECT_FALSE(load_model("/nonexistent/x.model", &err));
  EXPECT_THAT(err, HasSubstr("/nonexistent/x.model: cannot open"));
}

TEST(ModelFile, ColumnsThatDoNotMatchTheSceneAreNamed) {
  std::string err;
  EXPECT_TRUE(check_model_columns(small_model(), {"j0", "j1", "j2"}, "m.model", &err));
  EXPECT_FALSE(check_model_columns(small_model(), {"j0", "knee", "j2"}, "m.model", &err));
  EXPECT_THAT(err, HasSubstr("channel 2 of the model is 'j1', the scene expects 'knee'"));
  EXPECT_FALSE(check_model_columns(small_model(), {"j0"}, "m.model", &err));
  EXPECT_THAT(err, HasSubstr("3 channels"));
}

// The model text with one edit of its payload and a checksum that matches again (a file
// that is intact as bytes but wrong as a model).
std::string edited(const std::string& from, const std::string& to, size_t count = 1) {
  std::string t = text();
  size_t nl2 = t.find('\n', t.find('\n') + 1);
  std::string payload = t.substr(nl2 + 1);
  size_t at = payload.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return t;
  payload.replace(at, from.size() * count, to);
  char head[128];
  std::snprintf(head, sizeof head, "%s %d\npayload %zu fnv1a64 %016llx\n", kModelMagic, kModelFormatVersion,
                payload.size(), static_cast<unsigned long long>(fnv1a64(payload)));
  return head + payload;
}

TEST(ModelFile, ContentOutOfRangeIsRefusedThoughTheChecksumMatches) {
  std::string err;
  ASSERT_TRUE(parse_model(edited("\"channels\": 3", "\"channels\": 3"), "same.model", &err)) << err;
  // 2^32 + 3 channels read as int would wrap to 3.
  EXPECT_FALSE(parse_model(edited("\"channels\": 3", "\"channels\": 4294967299"), "wrap.model", &err));
  EXPECT_THAT(err, HasSubstr("'channels' = 4294967299 is out of range"));
  EXPECT_FALSE(parse_model(edited("\"styles\": 2", "\"styles\": -2"), "neg.model", &err));
  EXPECT_THAT(err, HasSubstr("'styles' = -2 is out of range"));
  // Every phase 0 (the phase grid lost).
  {
    std::string t = text();
    size_t a = t.find("\"phases\": [") + 10, b = t.find(']', a);
    const int C = small_model().info().samples;
    std::string zeros = "[0";
    for (int c = 1; c < C; ++c) zeros += ",0";
    EXPECT_FALSE(parse_model(edited(t.substr(a, b - a + 1), zeros + "]"), "zero.model", &err));
    EXPECT_THAT(err, HasSubstr("'phases' must increase strictly"));
  }
  // A huge but finite value: the estimators' sums of squares would overflow into NaN.
  {
    std::string t = text();
    size_t a = t.find("\"values\":["), b = t.find(',', a);
    EXPECT_FALSE(parse_model(edited(t.substr(a, b - a), "\"values\":[1e300"), "huge.model", &err));
  }
  EXPECT_THAT(err, HasSubstr("magnitude above 1e6"));
}

TEST(ModelFile, ATerminatedWriteLeavesNoTemporaryFile) {
  // Issue 18: a SIGTERM during a large write left OUT.csv.tmp.PID forever. The child is
  // terminated in the middle of writing (the writer sends the signal itself).
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::temp_path("sigterm_dir"));
  fs::create_directories(dir);
  const std::string out = (dir / "out.csv").string();
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::string err;
    io::write_file_atomic(out, [](std::FILE* f) {
      std::fputs("t,phase\n0,0\n", f);
      std::fflush(f);
      ::kill(::getpid(), SIGTERM);
      return true;
    }, &err);
    ::_exit(0);   // not reached: SIGTERM ends the child
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child should end by the signal";
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir)) ADD_FAILURE() << "left behind: " << e.path();
  // save_model writes through the same function: a finished write leaves only the model.
  std::string err;
  ASSERT_TRUE(save_model(small_model(), out, &err)) << err;
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path() == out;
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(ModelFile, SaveLoadAndCacheShareOneModel) {
  const std::string path = testing::temp_path("sp_model_file_test.model");
  std::string err;
  ASSERT_TRUE(save_model(small_model(), path, &err)) << err;
  auto a = load_model_cached(path, &err);
  auto b = load_model_cached(path, &err);
  ASSERT_TRUE(a) << err;
  EXPECT_EQ(a.get(), b.get());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sp::pattern
