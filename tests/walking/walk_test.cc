// The first milestone of the walking controller: the humanoid walks forward for 60 s on the
// paper's ground model at 0.5 ms with the paper's PD gains (scenes/walk.sps), and falls
// without the CoP coupling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "tests/walking/walk_harness.h"

namespace sp::walking::testing {
namespace {

TEST(WalkScene, WalksForwardSixtySecondsWithoutFalling) {
  WalkSummary s = run_walk("scenes/walk.sps", {});
  ASSERT_TRUE(s.loaded) << s.errors;
  EXPECT_FALSE(s.outcome.fell || s.outcome.diverged) << s.describe();
  EXPECT_GT(s.forward, 3.0) << "forward travel [m]";
  EXPECT_LT(std::abs(s.lateral), 1.0) << "lateral drift [m]";
  std::printf("walk.sps: %s, forward %.2f m, lateral %.2f m, speed %.3f m/s\n",
              s.describe().c_str(), s.forward, s.lateral, s.speed);
}

}  // namespace
}  // namespace sp::walking::testing

namespace sp::walking::testing {
namespace {

// A tuning aid, not part of the suite: runs scenes/walk.sps with the overrides in
// SP_WALK_SETS ("name=value name=value ...") and prints a trace every 0.5 s.
TEST(WalkScene, DISABLED_Probe) {
  std::vector<std::pair<std::string, std::string>> sets;
  if (const char* e = std::getenv("SP_WALK_SETS")) {
    std::istringstream in(e);
    std::string kv;
    while (in >> kv) {
      auto eq = kv.find('=');
      if (eq != std::string::npos) sets.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
    }
  }
  const char* dur = std::getenv("SP_WALK_DURATION");
  MiniRecord rec;
  const char* scene = std::getenv("SP_WALK_SCENE");
  const char* phase = std::getenv("SP_WALK_PHASE");   // the controller phase signal (default walker.phase)
  WalkSummary s = run_walk(scene ? scene : "scenes/walk.sps", sets, dur ? std::atof(dur) : 0.0,
                           {phase ? phase : "walker.phase", "cop.phase", "robot.cop", "robot.base.rpy", "robot.l_foot.fz",
                            "robot.r_foot.fz"},
                           &rec);
  ASSERT_TRUE(s.loaded) << s.errors;
  const int x = rec.column("robot.base.pos[0]"), y = rec.column("robot.base.pos[1]"), h = rec.column("robot.base.height"),
            pw = rec.column(phase ? phase : "walker.phase"), pc = rec.column("cop.phase"), cy = rec.column("robot.cop[1]"),
            roll = rec.column("robot.base.rpy[0]"), pitch = rec.column("robot.base.rpy[1]"),
            fl = rec.column("robot.l_foot.fz"), fr = rec.column("robot.r_foot.fz");
  const char* every = std::getenv("SP_WALK_EVERY");
  const size_t stride = every ? std::max(1, std::atoi(every)) : 50;
  for (size_t i = 0; i < rec.t.size(); i += stride) {
    const auto& r = rec.rows[i];
    std::printf("t %6.2f x %6.3f y %6.3f h %5.3f roll %6.3f pitch %6.3f copy %6.3f lock %6.2f sin %5.2f fzl %5.0f fzr %5.0f\n",
                rec.t[i], r[x], r[y], r[h], r[roll], r[pitch], r[cy], std::remainder(r[pc] - r[pw], 2 * M_PI),
                std::sin(r[pw]), r[fl], r[fr]);
  }
  std::printf("%s, forward %.2f m, lateral %.2f m, speed %.3f m/s\n", s.describe().c_str(), s.forward, s.lateral, s.speed);
}

}  // namespace
}  // namespace sp::walking::testing
