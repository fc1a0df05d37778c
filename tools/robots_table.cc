// robots_table [--update docs/urdf.md] [ROBOTS_DIR]: imports every URDF under ROBOTS_DIR
// (default ../shared/data/robots) unmodified, swings each that imports with its base held in
// our world and in MuJoCo, and prints the markdown table, or with --update replaces the part
// of the page between its `<!-- robots-table -->` and `<!-- /robots-table -->` markers.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "tools/robot_check.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::string dir = "../shared/data/robots", update;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--update" && i + 1 < argc) update = argv[++i];
    else if (a == "-h" || a == "--help") {
      std::puts("usage: robots_table [--update docs/urdf.md] [ROBOTS_DIR]");
      return 0;
    } else dir = a;
  }
  const auto files = sp::tools::find_urdfs(dir);
  if (files.empty()) {
    std::fprintf(stderr, "robots_table: no .urdf files under %s\n", dir.c_str());
    return 1;
  }
  const std::string scratch = (fs::temp_directory_path() / "sp_robots_table").string();
  std::vector<sp::tools::RobotResult> rows;
  for (const auto& f : files) {
    std::fprintf(stderr, "robots_table: %s\n", f.c_str());
    rows.push_back(sp::tools::check_robot(f, fs::relative(f, dir).string(), scratch));
  }
  const std::string table = sp::tools::markdown_table(rows);
  if (update.empty()) {
    std::cout << table;
    return 0;
  }
  std::ifstream in(update);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string page = ss.str();
  const std::string open = "<!-- robots-table -->\n", close = "<!-- /robots-table -->";
  const size_t a = page.find(open), b = page.find(close);
  if (a == std::string::npos || b == std::string::npos || b < a) {
    std::fprintf(stderr, "robots_table: %s has no %s ... %s markers\n", update.c_str(), open.c_str(), close.c_str());
    return 1;
  }
  page.replace(a + open.size(), b - a - open.size(), table);
  const std::string tmp = update + ".tmp";
  std::ofstream(tmp) << page;
  fs::rename(tmp, update);
  std::fprintf(stderr, "robots_table: %zu robots written to %s\n", rows.size(), update.c_str());
  return 0;
}
