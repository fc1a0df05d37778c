// Loading demonstrations: units, columns, events and the bad-data messages.
#include "controllers/pattern/sequence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "tests/pattern/synthetic.h"

namespace sp::pattern {
namespace {

using ::testing::HasSubstr;

std::string write(const std::string& name, const std::string& text) {
  auto p = testing::temp_path(name);
  std::ofstream(p) << text;
  return p;
}

std::string wave(int rows, bool with_nan = false, bool constant = false) {
  std::string s = "time,a,b,flag\n";
  for (int i = 0; i < rows; ++i) {
    double a = 10 * std::sin(0.3 * i), b = constant ? 1.0 : std::cos(0.3 * i);
    s += std::to_string(0.01 * i) + "," + (with_nan && i == 7 ? std::string("nan") : std::to_string(a)) + "," +
         std::to_string(b) + "," + (i % 21 == 0 ? "1" : "0") + "\n";
  }
  return s;
}

TEST(Sequence, DegreesAreConvertedAndFlagsSkipped) {
  std::string p = write("sp_seq_ok.csv", wave(100));
  Sequence s;
  std::string err;
  ASSERT_TRUE(load_sequence(p, {{}, "deg", "flag"}, &s, &err)) << err;
  EXPECT_EQ(s.columns, (std::vector<std::string>{"a", "b"}));
  EXPECT_NEAR(s.dt, 0.01, 1e-9);
  EXPECT_NEAR(s.y(5, 0), 10 * std::sin(1.5) * std::numbers::pi / 180, 1e-6);
  EXPECT_EQ(s.events, (std::vector<int>{0, 21, 42, 63, 84}));
}

TEST(Sequence, AHeldJointIsKeptAndFlagged) {
  Sequence s;
  std::string err;
  std::string p = write("sp_seq_held.csv", wave(100, false, true));
  ASSERT_TRUE(load_sequence(p, {{"a", "b"}, "deg", ""}, &s, &err)) << err;
  EXPECT_EQ(constant_channels(s), (std::vector<bool>{false, true}));
  EXPECT_NEAR(s.y(7, 1), std::numbers::pi / 180, 1e-12);
}

TEST(Sequence, BadDataNamesTheFileAndColumn) {
  Sequence s;
  std::string err;
  std::string p = write("sp_seq_nan.csv", wave(100, true));
  EXPECT_FALSE(load_sequence(p, {{}, "deg", ""}, &s, &err));
  EXPECT_THAT(err, HasSubstr("sp_seq_nan.csv:9: column 'a' is NaN"));
  p = write("sp_seq_const.csv", wave(100, false, true));
  EXPECT_FALSE(load_sequence(p, {{"b"}, "deg", ""}, &s, &err));
  EXPECT_THAT(err, HasSubstr("sp_seq_const.csv: every column is constant"));
  p = write("sp_seq_ok2.csv", wave(100));
  EXPECT_FALSE(load_sequence(p, {{"a", "knee"}, "deg", ""}, &s, &err));
  EXPECT_THAT(err, HasSubstr("no column 'knee'"));
  EXPECT_FALSE(load_sequence(p, {{"a"}, "", ""}, &s, &err));
  EXPECT_THAT(err, HasSubstr("column 'a': units unknown"));
  EXPECT_FALSE(load_sequence(p, {{"a"}, "deg", "r_hs"}, &s, &err));
  EXPECT_THAT(err, HasSubstr("no event column 'r_hs'"));
  p = write("sp_seq_short.csv", wave(5));
  EXPECT_FALSE(load_sequence(p, {{"a"}, "deg", ""}, &s, &err));
  EXPECT_THAT(err, HasSubstr("too short"));
}

TEST(Sequence, StatedUnitsWinAndConflictsAreErrors) {
  std::string p = write("sp_seq_units.csv", "time,a[rad]\n0,1\n0.1,2\n0.2,1\n0.3,2\n0.4,1\n0.5,2\n0.6,1\n0.7,2\n");
  Sequence s;
  std::string err;
  ASSERT_TRUE(load_sequence(p, {{}, "", ""}, &s, &err)) << err;
  EXPECT_EQ(s.y(1, 0), 2.0);
  EXPECT_FALSE(load_sequence(p, {{}, "deg", ""}, &s, &err));
  EXPECT_THAT(err, HasSubstr("column 'a' is in rad but --units says deg"));
}

TEST(Sequence, MismatchedColumnsAreNamed) {
  std::vector<Sequence> v(2);
  v[0].source = "one.csv";
  v[0].columns = {"a", "b"};
  v[1].source = "two.csv";
  v[1].columns = {"a", "c"};
  std::string err;
  EXPECT_FALSE(check_same_columns(v, &err));
  EXPECT_THAT(err, HasSubstr("two.csv: columns do not match"));
  EXPECT_THAT(err, HasSubstr("'c' where one.csv has 'b'"));
}

}  // namespace
}  // namespace sp::pattern
