// CSV reader: units in the header or a comment, NaN cells, errors with file:line:col.
#include "controllers/pattern/csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace sp::pattern {
namespace {

using ::testing::HasSubstr;

TEST(Csv, ReadsNamesUnitsAndNumbers) {
  CsvTable t;
  std::string err;
  ASSERT_TRUE(parse_csv("# units: deg\ntime,knee[rad],hip (deg),ankle\n0,1,2,3\n0.1,4,nan,6\n", "x.csv", &t, &err)) << err;
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "knee", "hip", "ankle"}));
  EXPECT_EQ(t.unit_of(1), "rad");
  EXPECT_EQ(t.unit_of(2), "deg");
  EXPECT_EQ(t.unit_of(3), "deg");  // from the comment
  EXPECT_EQ(t.rows(), 2);
  EXPECT_EQ(t.columns[3][1], 6.0);
  EXPECT_TRUE(std::isnan(t.columns[2][1]));
  EXPECT_EQ(t.lines[1], 4);
  EXPECT_EQ(t.find("ankle"), 3);
  EXPECT_EQ(t.find("elbow"), -1);
}

TEST(Csv, AnIndexInBracketsIsPartOfTheName) {
  CsvTable t;
  std::string err;
  ASSERT_TRUE(parse_csv("t,robot.joints.angle[0],robot.joints.angle[1],x[rad]\n0,1,2,3\n", "r.csv", &t, &err)) << err;
  EXPECT_EQ(t.names, (std::vector<std::string>{"t", "robot.joints.angle[0]", "robot.joints.angle[1]", "x"}));
  EXPECT_EQ(t.unit_of(1), "");
  EXPECT_EQ(t.unit_of(3), "rad");
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  CsvTable t;
  std::string err;
  EXPECT_FALSE(parse_csv("time,a\n0,1\n0.1,x2\n", "d.csv", &t, &err));
  EXPECT_THAT(err, HasSubstr("d.csv:3:5: column 'a': 'x2' is not a number"));
  EXPECT_FALSE(parse_csv("time,a\n0,1,2\n", "d.csv", &t, &err));
  EXPECT_THAT(err, HasSubstr("d.csv:2:1: expected 2 cells, found 3"));
  EXPECT_FALSE(parse_csv("time,a,a\n", "d.csv", &t, &err));
  EXPECT_THAT(err, HasSubstr("duplicate column 'a'"));
  EXPECT_FALSE(parse_csv("", "e.csv", &t, &err));
  EXPECT_THAT(err, HasSubstr("e.csv: no header"));
  EXPECT_FALSE(read_csv("/nonexistent.csv", &t, &err));
  EXPECT_THAT(err, HasSubstr("cannot open"));
}

}  // namespace
}  // namespace sp::pattern
