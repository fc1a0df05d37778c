#include "engine/io/report.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/io/atomic_file.h"

namespace sp::io {
namespace {

namespace fs = std::filesystem;

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / "sp_report_test").string();
    fs::remove_all(dir_);
    std::string err;
    ASSERT_TRUE(make_dirs(dir_, &err)) << err;
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::string err;
    ASSERT_TRUE(write_file_atomic(dir_ + "/" + name, text, &err)) << err;
  }
  std::string dir_;
};

TEST_F(ReportTest, EmbedsDataAndEscapesScriptEnd) {
  write("signals.csv", "t,pg.phase,robot.pelvis.pos[0]\n0,0.1,0\n0.5,1.2,0.1\n");
  write("manifest.json", R"({"outcome":"completed","outcome_text":"completed </script>","complete":true})");
  write("metrics.json", R"({"E":0.25})");
  std::string html, err;
  ASSERT_TRUE(make_html_report(dir_, &html, &err)) << err;
  EXPECT_NE(html.find("\"pg.phase\":[0.1,1.2]"), std::string::npos);
  EXPECT_NE(html.find("\"E\":0.25"), std::string::npos);
  EXPECT_EQ(html.find("completed </script>"), std::string::npos);
  EXPECT_EQ(html.find("__DATA__"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos) << "the report must be self-contained";
}

TEST_F(ReportTest, RejectsMalformedFilesNamingThem) {
  write("signals.csv", "t,a\n0,1\n0.5\n");
  write("manifest.json", "{}");
  std::string html, err;
  EXPECT_FALSE(make_html_report(dir_, &html, &err));
  EXPECT_NE(err.find("signals.csv: row 3 has 1 fields, expected 2"), std::string::npos) << err;
  write("manifest.json", "{not json");
  EXPECT_FALSE(make_html_report(dir_, &html, &err));
  EXPECT_NE(err.find("manifest.json is not valid JSON"), std::string::npos) << err;
  EXPECT_FALSE(make_html_report(dir_ + "/missing", &html, &err));
  EXPECT_NE(err.find("missing"), std::string::npos);
}

}  // namespace
}  // namespace sp::io
