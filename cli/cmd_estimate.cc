// stylephase estimate
#include <cstdio>

#include "cli/commands.h"

namespace sp::cli {

void add_estimate_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("estimate", "(not implemented yet)");
  sub->callback([exit_code] {
    std::fprintf(stderr, "stylephase estimate: not implemented yet\n");
    *exit_code = 2;
  });
}

}  // namespace sp::cli
