#include "cli/report_files.h"

#include <filesystem>

#include "engine/io/atomic_file.h"
#include "engine/io/report.h"

namespace sp::cli {
namespace {

bool write_report(const std::string& dir, const std::string& path, std::string* err) {
  std::string html;
  return io::make_html_report(dir, &html, err) && io::write_file_atomic(path, html, err);
}

}  // namespace

int write_reports(const std::vector<std::string>& dirs, const std::string& out, std::string* message,
                  std::string* written) {
  std::string err;
  auto fail = [&] {
    *message = "stylephase report: error: " + err;
    return 1;
  };
  if (dirs.size() > 1) {
    for (const auto& d : dirs)
      if (io::is_sweep_dir(d)) {
        *message = "stylephase report: error: " + d + " is a sweep; compare run directories (a sweep's points)";
        return 2;
      }
    const std::string path = out.empty() ? dirs.front() + "/compare.html" : out;
    std::string html;
    if (!io::make_overlay_report(dirs, &html, &err) || !io::write_file_atomic(path, html, &err)) return fail();
    *message = "wrote " + path + " (" + std::to_string(dirs.size()) + " runs overlaid)";
    if (written) *written = path;
    return 0;
  }
  const std::string dir = dirs.front();
  const std::string path = out.empty() ? dir + "/report.html" : out;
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
    *message = "wrote " + path + " (and the reports of " + std::to_string(points.size()) + " points" +
               (compare ? ", compare.html overlaying them" : "") + ")";
  } else {
    if (!write_report(dir, path, &err)) return fail();
    *message = "wrote " + path;
  }
  if (written) *written = path;
  return 0;
}

}  // namespace sp::cli
