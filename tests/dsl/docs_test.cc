// Every ```sps block of docs/language.md is a complete scene that checks without errors
// and formats idempotently.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dsl/fmt/format.h"
#include "dsl/load.h"
#include "tests/dsl/test_schemas.h"

namespace sp::dsl {
namespace {

TEST(Docs, EveryLanguageExampleChecks) {
  std::ifstream in(std::string(SP_SOURCE_DIR) + "/docs/language.md");
  ASSERT_TRUE(in) << "docs/language.md missing";
  std::string line, block;
  bool inside = false;
  int n = 0, start = 0, lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!inside && line == "```sps") {
      inside = true;
      block.clear();
      start = lineno + 1;
      continue;
    }
    if (inside && line == "```") {
      inside = false;
      ++n;
      LoadOptions o;
      o.registry = &testing::test_schemas();
      // Virtual path inside docs/, so imports resolve relative to it.
      std::string name = std::string(SP_SOURCE_DIR) + "/docs/language.md.example" + std::to_string(start);
      LoadResult r = load_scene_text(block, name, o);
      EXPECT_TRUE(r.ok()) << "example at docs/language.md:" << start << "\n" << r.rendered();
      Diagnostics d, d2;
      auto once = format_scene(block, name, d);
      ASSERT_TRUE(once.has_value()) << d.render();
      auto twice = format_scene(*once, name + ".fmt", d2);
      ASSERT_TRUE(twice.has_value()) << d2.render();
      EXPECT_EQ(*twice, *once) << "formatting the example at docs/language.md:" << start << " is not idempotent";
      continue;
    }
    if (inside) block += line + "\n";
  }
  EXPECT_GE(n, 15);
}

}  // namespace
}  // namespace sp::dsl
