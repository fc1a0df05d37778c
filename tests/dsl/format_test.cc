// The formatter: canonical output, comments kept, idempotent, meaning unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/fmt/format.h"
#include "dsl/load.h"

namespace sp::dsl {
namespace {

std::string fmt(const std::string& text) {
  Diagnostics d;
  auto out = format_scene(text, "fmt.sps", d);
  EXPECT_TRUE(out.has_value()) << d.render();
  return out.value_or("");
}

TEST(Format, CanonicalSpacingIndentationAndComments) {
  std::string in =
      "# header\n\n\n"
      "ground {   kp_z=30000 N/m;kd_z = 1000 N*s/m   # damping\n"
      "}\n"
      "body p { link base {shape=sphere( radius=0.1 m ) ;mass = 1 kg}\n"
      "  link {s}_arm { parent = base; origin = [0,-0.1 m, 0]; mass = 2*3 kg; shape = sphere(0.1 m) } }\n"
      "param g = schedule linear {0 s: 0 /s, 5 s: 20 /s}\n";
  std::string want =
      "# header\n\n"
      "ground {\n"
      "  kp_z = 30000 N/m\n"
      "  kd_z = 1000 N*s/m  # damping\n"
      "}\n"
      "body p {\n"
      "  link base {\n"
      "    shape = sphere(radius = 0.1 m)\n"
      "    mass = 1 kg\n"
      "  }\n"
      "  link {s}_arm {\n"
      "    parent = base\n"
      "    origin = [0, -0.1 m, 0]\n"
      "    mass = 2*3 kg\n"  // `*`, `/` and `^` keep their spacing: units depend on it
      "    shape = sphere(0.1 m)\n"
      "  }\n"
      "}\n"
      "param g = schedule linear { 0 s: 0 /s, 5 s: 20 /s }\n";
  EXPECT_EQ(fmt(in), want);
  EXPECT_EQ(fmt(want), want);
}

TEST(Format, KeepsLineBreaksInsideListsAndUnitAdjacency) {
  std::string in = "experiment e {\n  record = [a.b,   # first\n    c.d,\n c.e]\n  sweep pg.k in [1, 2] /s\n}\n";
  std::string once = fmt(in);
  EXPECT_EQ(once, "experiment e {\n  record = [a.b,  # first\n      c.d,\n      c.e]\n  sweep pg.k in [1, 2] /s\n}\n");
  EXPECT_EQ(fmt(once), once);
}

TEST(Format, CommentsLoseTrailingBlanksAndCarriageReturnsOnce) {
  // Found by fuzz_front_end: `# a\r\r\n` lost one '\r' per pass, so fmt was not idempotent.
  EXPECT_EQ(fmt("# a\r\r\nparam x = 1 \t\r\n# b  \t\n"), "# a\nparam x = 1\n# b\n");
  EXPECT_EQ(fmt(fmt("# a\r\r\n")), fmt("# a\r\r\n"));
}

TEST(Format, RefusesTextWithSyntaxErrors) {
  Diagnostics d;
  EXPECT_FALSE(format_scene("body p {\n", "bad.sps", d).has_value());
  EXPECT_FALSE(d.empty());
}

// Every shipped scene: formatting is idempotent and the checked scene is unchanged.
TEST(Format, IdempotentAndMeaningPreservingOnShippedScenes) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const char* dir : {"examples", "scenes", "scenes/bodies", "tests/golden"}) {
    fs::path d = fs::path(SP_SOURCE_DIR) / dir;
    if (!fs::exists(d)) continue;
    for (const auto& e : fs::directory_iterator(d)) {
      if (e.path().extension() != ".sps") continue;
      std::ifstream f(e.path(), std::ios::binary);
      std::stringstream ss;
      ss << f.rdbuf();
      Diagnostics diags;
      auto once = format_scene(ss.str(), e.path().string(), diags);
      if (!once) continue;  // invalid golden scenes with syntax errors
      ++n;
      Diagnostics d2;
      auto twice = format_scene(*once, e.path().string(), d2);
      ASSERT_TRUE(twice.has_value()) << e.path() << "\n" << *once;
      EXPECT_EQ(*twice, *once) << e.path();
      // Virtual names next to the file (imports still resolve), not the file's own name.
      LoadResult a = load_scene_text(ss.str(), e.path().string() + ".orig");
      LoadResult b = load_scene_text(*once, e.path().string() + ".fmt");
      EXPECT_EQ(a.diagnostics.size(), b.diagnostics.size()) << e.path() << "\n" << *once;
      if (a.ok() && b.ok()) {
        EXPECT_EQ(a.scene->bodies.size(), b.scene->bodies.size());
        EXPECT_EQ(a.scene->parameters, b.scene->parameters);
      }
    }
  }
  EXPECT_GT(n, 10);
}

}  // namespace
}  // namespace sp::dsl
