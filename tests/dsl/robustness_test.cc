// Hostile input never crashes, hangs or throws: empty, garbage, huge, deeply nested texts.
#include <gtest/gtest.h>

#include <random>

#include "dsl/load.h"

namespace sp::dsl {
namespace {

TEST(Robustness, EmptyFileIsAValidEmptyScene) {
  LoadResult r = load_scene_text("", "empty.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
}

TEST(Robustness, RandomBytesGiveDiagnosticsNotCrashes) {
  std::mt19937 rng(7);
  for (int n = 0; n < 200; ++n) {
    std::string text(rng() % 400, '\0');
    for (auto& c : text) c = static_cast<char>(rng() % 256);
    LoadResult r = load_scene_text(text, "garbage.sps");
    EXPECT_EQ(r.ok(), r.diagnostics.empty());
  }
}

TEST(Robustness, RandomTokenSoupGivesDiagnosticsNotCrashes) {
  const char* words[] = {"body", "link", "{", "}", "(", ")", "[", "]", "=", "1", "m", "/s", "for", "in", ",",
                         "template", "x", "@", ".", "\n", ";", "schedule", "linear", ":", "{x}", "param", "-",
                         "^", "2", "oscillator", "input", "gain", "experiment", "sweep", "\"s\"", "import"};
  std::mt19937 rng(11);
  for (int n = 0; n < 300; ++n) {
    std::string text;
    int len = static_cast<int>(rng() % 60);
    for (int i = 0; i < len; ++i) text += std::string(words[rng() % std::size(words)]) + " ";
    LoadResult r = load_scene_text(text, "soup.sps");
    EXPECT_EQ(r.ok(), r.diagnostics.empty()) << text;
  }
}

TEST(Robustness, DeepNestingIsReportedNotOverflowed) {
  for (const char* open : {"(", "[", "-", "ground { ", "f(", "x^"}) {
    std::string text = "param x = ";
    for (int i = 0; i < 100000; ++i) text += open;
    LoadResult r = load_scene_text(text, "deep.sps");
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.rendered().find("nesting too deep"), std::string::npos) << open;
  }
  std::string blocks;
  for (int i = 0; i < 100000; ++i) blocks += "world {\n";
  EXPECT_NE(load_scene_text(blocks, "blocks.sps").rendered().find("nesting too deep"), std::string::npos);
  std::string chain = "param x = 1";
  for (int i = 0; i < 100000; ++i) chain += " + 1";
  LoadResult r = load_scene_text(chain, "chain.sps");
  EXPECT_NE(r.rendered().find("nesting too deep"), std::string::npos);
}

TEST(Robustness, FileSizeLimit) {
  LoadOptions o;
  o.max_file_bytes = 1000;
  LoadResult r = load_scene_text(std::string(2000, '#'), "big.sps", o);
  EXPECT_NE(r.rendered().find("too large"), std::string::npos) << r.rendered();
}

TEST(Robustness, LoopExpansionLimit) {
  LoadOptions o;
  o.max_expansions = 1000;
  LoadResult r = load_scene_text(
      "for a in range(100) { for b in range(100) { for c in range(100) { param p = 1 } } }", "loops.sps", o);
  EXPECT_NE(r.rendered().find("too many statements"), std::string::npos) << r.rendered();
}

TEST(Robustness, MissingFileIsASceneError) {
  LoadResult r = load_scene("/nonexistent/scene.sps");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.rendered(), "/nonexistent/scene.sps: error: cannot open '/nonexistent/scene.sps': No such file or directory\n");
}

}  // namespace
}  // namespace sp::dsl
