// stylephase: the command-line program. Subcommands live in cmd_*.cc.
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "stylephase_version.h"

int main(int argc, char** argv) {
  CLI::App app{"stylephase: adaptive rhythmic control of humanoids and exoskeletons"};
  app.set_version_flag("--version", std::string("stylephase ") + STYLEPHASE_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  sp::cli::add_check_command(app, &exit_code);
  sp::cli::add_fmt_command(app, &exit_code);
  sp::cli::add_run_command(app, &exit_code);
  sp::cli::add_learn_command(app, &exit_code);
  sp::cli::add_estimate_command(app, &exit_code);
  sp::cli::add_report_command(app, &exit_code);
  sp::cli::add_export_command(app, &exit_code);
  sp::cli::add_submit_command(app, &exit_code);
  sp::cli::add_status_command(app, &exit_code);
  sp::cli::add_completion_command(app, &exit_code);
  // An unknown first word is named, with the nearest subcommand (CLI11 would say only "A
  // subcommand is required", or print the main help for `study --help`).
  if (argc > 1 && argv[1][0] != '-' &&
      app.get_subcommands([&](const CLI::App* s) { return s->check_name(argv[1]); }).empty()) {
    const std::string near = sp::cli::nearest_subcommand(app, argv[1]);
    std::fprintf(stderr, "stylephase: unknown subcommand '%s'%s\nRun 'stylephase --help' for the subcommands.\n",
                 argv[1], near.empty() ? "" : ("; did you mean '" + near + "'?").c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stylephase: internal error: %s\n", e.what());
    return 3;
  }
  return exit_code;
}
