// stylephase report DIR... [-o FILE]: a self-contained HTML report of a run directory, or of a
// sweep directory (its index page, and each point's report beside the point's data); with
// several run directories, one page that overlays their figures.
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "engine/io/atomic_file.h"
#include "engine/io/report.h"

namespace sp::cli {
namespace {

bool write_report(const std::string& dir, const std::string& path, std::string* err) {
  std::string html;
  return io::make_html_report(dir, &html, err) && io::write_file_atomic(path, html, err);
}

}  // namespace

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
    std::string err;
    auto fail = [&] {
      std::fprintf(stderr, "stylephase report: error: %s\n", err.c_str());
      *exit_code = 1;
    };
    if (dirs->size() > 1) {
      for (const auto& d : *dirs)
        if (io::is_sweep_dir(d)) {
          std::fprintf(stderr, "stylephase report: error: %s is a sweep; compare run directories (a sweep's points)\n",
                       d.c_str());
          *exit_code = 2;
          return;
        }
      const std::string path = out->empty() ? dirs->front() + "/compare.html" : *out;
      std::string html;
      if (!io::make_overlay_report(*dirs, &html, &err) || !io::write_file_atomic(path, html, &err)) return fail();
      std::printf("wrote %s (%zu runs overlaid)\n", path.c_str(), dirs->size());
      *exit_code = 0;
      return;
    }
    const std::string dir = dirs->front();
    const std::string path = out->empty() ? dir + "/report.html" : *out;
    if (io::is_sweep_dir(dir)) {
      std::string html;
      std::vector<std::string> points;
      if (!io::make_sweep_report(dir, &html, &points, &err)) return fail();
      for (const auto& p : points) {
        if (!write_report(p, p + "/report.html", &err)) return fail();
      }
      // the points overlaid, for the index to pick from (beside it, as its links expect)
      const bool compare = points.size() >= 2 && points.size() <= io::kMaxOverlaidPoints;
      if (compare) {
        std::string overlay;
        const std::string cpath = (std::filesystem::path(path).parent_path() / "compare.html").string();
        if (!io::make_overlay_report(points, &overlay, &err) || !io::write_file_atomic(cpath, overlay, &err))
          return fail();
      }
      if (!io::write_file_atomic(path, html, &err)) return fail();
      std::printf("wrote %s (and the reports of %zu points%s)\n", path.c_str(), points.size(),
                  compare ? ", compare.html overlaying them" : "");
    } else {
      if (!write_report(dir, path, &err)) return fail();
      std::printf("wrote %s\n", path.c_str());
    }
    *exit_code = 0;
  });
}

}  // namespace sp::cli
