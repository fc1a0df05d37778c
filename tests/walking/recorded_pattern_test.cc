// Tests of the recorded-pattern cycle (controllers/walking/recorded_pattern.h): a recording
// of known periodic functions of the phase is reproduced between the bins, whatever the
// phase column's wrapping; bad recordings give errors naming the file and line.
#include "controllers/walking/recorded_pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sp::walking {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// A recording of y0 = sin(phi), y1 = 0.3 cos(2 phi) + 0.1 at 1.3 cycles per second for
// `seconds`, sampled every 2 ms; the phase column wrapped to [0, 2 pi) or not.
pattern::CsvTable recording(double seconds, bool wrapped) {
  pattern::CsvTable t;
  t.path = "walk.csv";
  t.names = {"t", "walker.phase", "walker.y[0]", "walker.y[1]"};
  t.columns.assign(4, {});
  int line = 2;
  for (double s = 0; s <= seconds; s += 0.002) {
    const double phi = 1.3 * kTwoPi * s + 0.4;
    t.columns[0].push_back(s);
    t.columns[1].push_back(wrapped ? std::fmod(phi, kTwoPi) : phi);
    t.columns[2].push_back(std::sin(phi));
    t.columns[3].push_back(0.3 * std::cos(2 * phi) + 0.1);
    t.lines.push_back(line++);
  }
  return t;
}

TEST(RecordedPattern, ReproducesThePatternBetweenBinsWrappedOrNot) {
  for (bool wrapped : {true, false}) {
    CyclePattern c;
    std::string err;
    RecordingSelection sel;
    sel.from = 1.0;
    ASSERT_TRUE(CyclePattern::from_recording(recording(6.0, wrapped), sel, &c, &err)) << err;
    ASSERT_EQ(c.size(), 2);
    double worst = 0;
    for (double phi = -7.0; phi < 13.0; phi += 0.013) {
      double y[2];
      c.eval(phi, y);
      worst = std::max({worst, std::abs(y[0] - std::sin(phi)), std::abs(y[1] - 0.3 * std::cos(2 * phi) - 0.1)});
    }
    // Bin means of a smooth function (bin width 2 pi / 100) and cubic interpolation: the
    // bin-averaging bias is about f'' h^2 / 24 = 1.6e-4 for sin, 2.6e-4 for the second term.
    EXPECT_LT(worst, 5e-4) << "wrapped " << wrapped;
    EXPECT_GT(worst, 1e-6);   // it is an interpolation of bin means, not the function itself
  }
}

TEST(RecordedPattern, ARecordingThatMissesPartOfTheCycleIsAnError) {
  CyclePattern c;
  std::string err;
  RecordingSelection sel;
  sel.to = 0.5;   // 0.65 of a cycle
  EXPECT_FALSE(CyclePattern::from_recording(recording(6.0, true), sel, &c, &err));
  EXPECT_NE(err.find("walk.csv: no sample with phase in bin"), std::string::npos) << err;
}

TEST(RecordedPattern, NonFiniteValuesAndMissingColumnsNameTheFile) {
  pattern::CsvTable t = recording(3.0, true);
  t.columns[3][100] = NAN;
  CyclePattern c;
  std::string err;
  EXPECT_FALSE(CyclePattern::from_recording(t, RecordingSelection{}, &c, &err));
  EXPECT_NE(err.find("walk.csv:102: 'walker.y[1]' is not finite"), std::string::npos) << err;
  RecordingSelection sel;
  sel.prefix = "robot.joints.angle";
  EXPECT_FALSE(CyclePattern::from_recording(recording(3.0, true), sel, &c, &err));
  EXPECT_NE(err.find("no joint columns 'robot.joints.angle[0]'"), std::string::npos) << err;
}

}  // namespace
}  // namespace sp::walking
