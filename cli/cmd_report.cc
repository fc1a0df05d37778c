// stylephase report RUN_DIR [-o FILE]: a self-contained HTML report of a run directory.
#include <cstdio>

#include "cli/commands.h"
#include "engine/io/atomic_file.h"
#include "engine/io/report.h"

namespace sp::cli {

void add_report_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("report", "Write a self-contained HTML report (plots, 3D replay) of a run directory");
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  sub->add_option("run_dir", *dir, "run directory written by `stylephase run`")->required();
  sub->add_option("-o,--out", *out, "output file (default RUN_DIR/report.html)");
  sub->callback([dir, out, exit_code] {
    std::string html, err;
    if (!io::make_html_report(*dir, &html, &err)) {
      std::fprintf(stderr, "stylephase report: error: %s\n", err.c_str());
      *exit_code = 1;
      return;
    }
    const std::string path = out->empty() ? *dir + "/report.html" : *out;
    if (!io::write_file_atomic(path, html, &err)) {
      std::fprintf(stderr, "stylephase report: error: %s\n", err.c_str());
      *exit_code = 1;
      return;
    }
    std::printf("wrote %s\n", path.c_str());
    *exit_code = 0;
  });
}

}  // namespace sp::cli
