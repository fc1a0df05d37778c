// stylephase report DIR... [-o FILE]: a self-contained HTML report of a run directory, or of a
// sweep directory (its index page, and each point's report beside the point's data); with
// several run directories, one page that overlays their figures.
#include <cstdio>

#include "cli/commands.h"
#include "cli/report_files.h"

namespace sp::cli {

void add_report_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand(
      "report",
      "Write a self-contained HTML report (figures, 3D replay) of a run directory or a sweep directory; with "
      "several run directories, one page overlaying their figures");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  sub->add_option("run_dir", *dirs,
                  "run directory written by `stylephase run` (or a sweep's directory); several run directories: "
                  "one page comparing them (default output: the first's compare.html)")
      ->required();
  sub->add_option("-o,--out", *out, "output file (default DIR/report.html)");
  sub->callback([dirs, out, exit_code] {
    std::string message;
    *exit_code = write_reports(*dirs, *out, &message);
    std::fprintf(*exit_code ? stderr : stdout, "%s\n", message.c_str());
  });
}

}  // namespace sp::cli
