// stylephase check FILE... [--set NAME=VALUE]...: parse and check scenes, print diagnostics.
#include <algorithm>
#include <cstdio>

#include "cli/commands.h"
#include "cli/sweep.h"
#include "dsl/load.h"

namespace sp::cli {

namespace {
struct CheckArgs {
  std::vector<std::string> files;
  std::vector<std::string> sets;
  std::vector<std::string> sweeps;
  int max_errors = 50;
  bool quiet = false;
};

int check_files(const CheckArgs& a) {
  dsl::LoadOptions lo;
  lo.max_errors = a.max_errors;
  for (const auto& s : a.sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr, "stylephase check: error: --set expects NAME=VALUE, got '%s'\n", s.c_str());
      return 2;
    }
    lo.overrides.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  int status = 0;
  for (const auto& f : a.files) {
    dsl::LoadResult r = dsl::load_scene(f, lo);
    std::string text = r.rendered();
    if (!text.empty()) std::fputs(text.c_str(), stderr);
    if (!r.ok()) {
      status = 1;
      continue;
    }
    // Every point of a sweep is checked like the scene (a value may be fine as a number but
    // not for its parameter, e.g. a zero step).
    size_t points = 0;
    if (!r.scene->experiment.sweeps.empty() || !a.sweeps.empty()) {
      int code = 0;
      auto grid = build_grid(SweepArgs{f, a.sets, a.sweeps, {}}, &code);
      if (!grid) {
        status = std::max(status, code);
        continue;
      }
      points = grid->points.size();
    }
    if (!a.quiet) {
      const auto& s = *r.scene;
      std::printf("%s: ok (%zu bodies, %zu nodes, %zu oscillators, %zu couplings", f.c_str(), s.bodies.size(),
                  s.nodes.size(), s.network.oscillators.size(), s.couplings.size());
      if (points) std::printf("; %zu sweep points checked", points);
      std::printf(")\n");
    }
  }
  return status;
}
}  // namespace

void add_check_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<CheckArgs>();
  auto* sub = app.add_subcommand("check", "Parse and check scene files; print every error with its location");
  sub->add_option("files", args->files, "Scene files (.sps)")->required();
  sub->add_option("--set", args->sets, "Override a parameter, checked like the file: NAME=VALUE (repeatable)");
  sub->add_option("--sweep", args->sweeps, "Also check a sweep NAME=V1,V2,... as `run --sweep` would run it");
  sub->add_option("--max-errors", args->max_errors, "Stop after this many errors")->check(CLI::Range(1, 10000));
  sub->add_flag("-q,--quiet", args->quiet, "Print nothing when a scene is fine");
  sub->callback([args, exit_code] { *exit_code = check_files(*args); });
}

}  // namespace sp::cli
