// stylephase fmt
#include <cstdio>

#include "cli/commands.h"

namespace sp::cli {

void add_fmt_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("fmt", "(not implemented yet)");
  sub->callback([exit_code] {
    std::fprintf(stderr, "stylephase fmt: not implemented yet\n");
    *exit_code = 2;
  });
}

}  // namespace sp::cli
