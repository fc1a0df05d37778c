// TEMPORARY stand-in for cmd_run.cc while its dependencies land (see cli/CMakeLists.txt).
#include <cstdio>

#include "cli/commands.h"

namespace sp::cli {

void add_run_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("run", "Run a scene (not available in this build)");
  sub->allow_extras();
  sub->callback([exit_code] {
    std::fprintf(stderr, "stylephase run: not available in this build yet\n");
    *exit_code = 2;
  });
}

}  // namespace sp::cli
