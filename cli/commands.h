// One file per subcommand (cmd_<name>.cc). Each adds its subcommand to the app and sets
// *exit_code from its callback: 0 fine, 1 scene/data errors, 2 usage errors.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace sp::cli {

/// An option validator: a finite decimal number in [lo, hi] (or (lo, hi] with lo_open).
/// CLI::Range lets NaN through and strtod reads "0x1A"; this refuses both (exit code 2).
inline CLI::Validator number_in(double lo, double hi, bool lo_open = false) {
  auto text = [](double v) { return (std::ostringstream() << v).str(); };
  std::string range = (lo_open ? "(" : "[") + text(lo) + ", " + text(hi) + "]";
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size() || s.find_first_of("xXpP") != std::string::npos)
          return "'" + s + "' is not a decimal number";
        if (!std::isfinite(v) || v < lo || v > hi || (lo_open && v == lo))
          return "'" + s + "' is outside " + range;
        return {};
      },
      "NUMBER in " + range);
}

void add_check_command(CLI::App& app, int* exit_code);
void add_fmt_command(CLI::App& app, int* exit_code);
void add_run_command(CLI::App& app, int* exit_code);
void add_learn_command(CLI::App& app, int* exit_code);
void add_estimate_command(CLI::App& app, int* exit_code);
void add_report_command(CLI::App& app, int* exit_code);
void add_export_command(CLI::App& app, int* exit_code);
void add_submit_command(CLI::App& app, int* exit_code);
void add_status_command(CLI::App& app, int* exit_code);
void add_completion_command(CLI::App& app, int* exit_code);

/// The subcommand nearest to a mistyped `word` (edit distance, prefixes close), or "".
std::string nearest_subcommand(const CLI::App& app, const std::string& word);

}  // namespace sp::cli
