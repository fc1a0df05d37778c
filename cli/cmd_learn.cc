// stylephase learn
#include <cstdio>

#include "cli/commands.h"

namespace sp::cli {

void add_learn_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("learn", "(not implemented yet)");
  sub->callback([exit_code] {
    std::fprintf(stderr, "stylephase learn: not implemented yet\n");
    *exit_code = 2;
  });
}

}  // namespace sp::cli
