// The training data of Sec. 4.2 generated in-process (the same walks and learning as
// tools/make_training_data.sh, for while the stylephase CLI does not build): the 26 styles of
// scenes/training/styles.txt on scenes/walk.sps, the steady part t >= 30 s of each walk's
// joint angles, learned with 98 % of the energy into scenes/models/walk26.model.
// A generator, not part of the suite: run with --gtest_also_run_disabled_tests.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "controllers/pattern/learn.h"
#include "controllers/pattern/model_file.h"
#include "tests/walking/walk_harness.h"

namespace sp::walking::testing {
namespace {

std::vector<std::vector<std::pair<std::string, std::string>>> read_styles(const std::string& path) {
  std::vector<std::vector<std::pair<std::string, std::string>>> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    std::vector<std::pair<std::string, std::string>> sets;
    std::string kv;
    while (ls >> kv) {
      const auto eq = kv.find('=');
      if (eq != std::string::npos) sets.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
    }
    if (!sets.empty()) out.push_back(sets);
  }
  return out;
}

TEST(TrainingData, DISABLED_GenerateAndLearnWalk26) {
  const auto styles = read_styles(std::string(SP_SOURCE_DIR) + "/scenes/training/styles.txt");
  ASSERT_EQ(styles.size(), 26u);
  std::vector<pattern::Sequence> data;
  for (size_t s = 0; s < styles.size(); ++s) {
    MiniRecord rec;
    WalkSummary w = run_walk("scenes/walk.sps", styles[s], 0.0, {"robot.joints.angle"}, &rec);
    ASSERT_TRUE(w.loaded) << w.errors;
    ASSERT_FALSE(w.outcome.fell || w.outcome.diverged) << "style " << s + 1 << ": " << w.describe();
    pattern::Sequence q;
    q.source = "style" + std::to_string(s + 1);
    q.dt = rec.t[1] - rec.t[0];
    for (int j = 0; j < 22; ++j) q.columns.push_back("robot.joints.angle[" + std::to_string(j) + "]");
    std::vector<size_t> rows;
    for (size_t i = 0; i < rec.t.size(); ++i)
      if (rec.t[i] >= 30.0) rows.push_back(i);
    q.y.resize(static_cast<int>(rows.size()), 22);
    for (size_t r = 0; r < rows.size(); ++r)
      for (int j = 0; j < 22; ++j) q.y(static_cast<int>(r), j) = rec.rows[rows[r]][rec.column(q.columns[j])];
    std::printf("style %2zu: forward %.2f m, speed %.3f m/s\n", s + 1, w.forward, w.speed);
    data.push_back(std::move(q));
  }
  pattern::LearnOptions opt;
  opt.energy = 0.98;
  pattern::LearnReport report;
  std::string err;
  auto model = pattern::learn(data, opt, &report, &err);
  ASSERT_TRUE(model) << err;
  std::printf("J = %d styles keep %.3f %% of the energy; components:", report.styles, 100.0 * report.energy_kept);
  for (int k = 0; k < report.energy.size() && k < 10; ++k) std::printf(" %.4f", 100.0 * report.energy[k]);
  std::printf(" (%%)\n");
  ASSERT_TRUE(pattern::save_model(*model, std::string(SP_SOURCE_DIR) + "/scenes/models/walk26.model", &err)) << err;
}

}  // namespace
}  // namespace sp::walking::testing
