// What `stylephase report DIR... [-o FILE]` writes, shared by the command (cli/cmd_report.cc) and
// the Python module: a run's report, a sweep's index with every point's report and an overlay of
// the points, or one page overlaying several runs (docs/report.md).
#pragma once

#include <string>
#include <vector>

namespace sp::cli {

/// Writes the report(s) of `dirs` (`out`: the file, or "" for the default). Returns the exit
/// status (0; 1 a file could not be read or written; 2 a sweep among several directories) with
/// *message the line the command prints: on stdout for 0 ("wrote ..."), else on stderr.
int write_reports(const std::vector<std::string>& dirs, const std::string& out, std::string* message,
                  std::string* written = nullptr);

}  // namespace sp::cli
