// Every ```sps block of docs/*.md is a complete scene that checks with the real node kinds,
// compiles and runs (tests/dsl/docs_test.cc only checks them against a fixed test registry):
// `check` accepting what `run` then rejects hid six failing examples of docs/language.md.
// Each example runs for at most kMaxRun seconds of its own experiment (the code paths are the
// same as for its whole duration); every point of its sweeps is checked and compiled.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli/scene_loading.h"
#include "dsl/load.h"
#include "engine/run/run_loop.h"

namespace sp::run {
namespace {

namespace fs = std::filesystem;
constexpr double kMaxRun = 0.25;   // [s]

struct Example {
  std::string doc, text;
  int line = 0;
};

std::vector<Example> doc_examples() {
  std::vector<Example> out;
  for (const auto& e : fs::directory_iterator(fs::path(SP_SOURCE_DIR) / "docs")) {
    if (e.path().extension() != ".md") continue;
    std::ifstream in(e.path());
    std::string line;
    Example cur;
    bool inside = false;
    int lineno = 0;
    while (std::getline(in, line)) {
      ++lineno;
      if (!inside && line == "```sps") {
        inside = true;
        cur = Example{e.path().filename().string(), "", lineno + 1};
      } else if (inside && line == "```") {
        inside = false;
        out.push_back(cur);
      } else if (inside) {
        cur.text += line + "\n";
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Example& a, const Example& b) {
    return std::tie(a.doc, a.line) < std::tie(b.doc, b.line);
  });
  return out;
}

// Loads an example as if it were a file in docs/ (so its imports and model files resolve).
dsl::LoadResult load(const Example& x, const std::vector<std::pair<std::string, std::string>>& sets = {}) {
  dsl::LoadOptions o;
  o.overrides = sets;
  return dsl::load_scene_text(x.text, std::string(SP_SOURCE_DIR) + "/docs/" + x.doc + ".example" + std::to_string(x.line), o);
}

void check_compile_and_run(const Example& x) {
  dsl::LoadResult r = load(x);
  ASSERT_TRUE(r.ok()) << r.rendered();
  spec::Scene scene = *r.scene;
  spec::Experiment& ex = scene.experiment;
  ex.duration = std::min(ex.duration, std::max(1.0, std::floor(kMaxRun / ex.step)) * ex.step);
  CompileResult c = compile_model(scene, cli::compile_options(scene));
  std::string errors;
  for (const auto& e : c.errors) errors += dsl::render_error(e.span, e.message, e.notes);
  ASSERT_TRUE(c.model) << errors;
  EXPECT_TRUE(errors.empty()) << errors;
  State state = make_state(*c.model);
  io::Recorder rec = make_recorder(*c.model);
  RunResult result = run(*c.model, state, rec);
  EXPECT_TRUE(result.outcome.complete()) << result.outcome.describe();
  EXPECT_GT(state.step, 0);
  // Every sweep point is a scene that checks and compiles.
  for (const auto& sw : r.scene->experiment.sweeps)
    for (const auto& v : sw.values) {
      SCOPED_TRACE("sweep point " + sw.param + "=" + v);
      dsl::LoadResult p = load(x, {{sw.param, v}});
      ASSERT_TRUE(p.ok()) << p.rendered();
      CompileResult pc = compile_model(*p.scene, cli::compile_options(*p.scene));
      EXPECT_TRUE(pc.model && pc.errors.empty());
    }
}

TEST(DocsRun, EveryExampleChecksCompilesAndRuns) {
  const auto examples = doc_examples();
  EXPECT_GE(examples.size(), 17u);
  for (const Example& x : examples) {
    SCOPED_TRACE("example at docs/" + x.doc + ":" + std::to_string(x.line));
    check_compile_and_run(x);
  }
}

}  // namespace
}  // namespace sp::run
