// One file per subcommand (cmd_<name>.cc). Each adds its subcommand to the app and sets
// *exit_code from its callback: 0 fine, 1 scene/data errors, 2 usage errors.
#pragma once

#include <CLI/CLI.hpp>

namespace sp::cli {

void add_check_command(CLI::App& app, int* exit_code);
void add_fmt_command(CLI::App& app, int* exit_code);
void add_run_command(CLI::App& app, int* exit_code);
void add_learn_command(CLI::App& app, int* exit_code);
void add_estimate_command(CLI::App& app, int* exit_code);
void add_report_command(CLI::App& app, int* exit_code);
void add_export_command(CLI::App& app, int* exit_code);
void add_submit_command(CLI::App& app, int* exit_code);
void add_status_command(CLI::App& app, int* exit_code);

}  // namespace sp::cli
