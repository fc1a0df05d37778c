// Golden diagnostics: every tests/golden/*.sps is an invalid scene whose full diagnostic text
// (locations, source lines, carets, notes) must equal tests/golden/*.expected.
// SP_UPDATE_GOLDEN=1 rewrites the expected files (review the diff before committing).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/load.h"
#include "tests/dsl/test_schemas.h"

namespace sp::dsl {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> golden_scenes() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(SP_SOURCE_DIR) / "tests/golden"))
    if (e.path().extension() == ".sps") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Golden, AtLeastFortyInvalidScenes) { EXPECT_GE(golden_scenes().size(), 40u); }

TEST(Golden, EveryInvalidSceneGivesItsExpectedDiagnostics) {
  ASSERT_EQ(chdir(SP_SOURCE_DIR), 0);
  bool update = std::getenv("SP_UPDATE_GOLDEN") != nullptr;
  for (const auto& name : golden_scenes()) {
    SCOPED_TRACE(name);
    std::string rel = "tests/golden/" + name + ".sps";
    LoadOptions o;
    o.registry = &testing::test_schemas();
    LoadResult r = load_scene(rel, o);
    EXPECT_FALSE(r.ok()) << name << " should be invalid";
    std::string got = r.rendered();
    fs::path expected = fs::path("tests/golden") / (name + ".expected");
    if (update) {
      std::ofstream(expected, std::ios::binary) << got;
      continue;
    }
    ASSERT_TRUE(fs::exists(expected)) << "missing " << expected;
    EXPECT_EQ(got, slurp(expected));
  }
}

}  // namespace
}  // namespace sp::dsl
