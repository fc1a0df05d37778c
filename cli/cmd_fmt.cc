// stylephase fmt FILE [--write] [--check]: canonical formatting (idempotent, comments kept).
#include <cstdio>
#include <fstream>

#include "cli/commands.h"
#include "dsl/fmt/format.h"
#include "dsl/source/source_registry.h"

namespace sp::cli {

namespace {
struct FmtArgs {
  std::string file;
  bool write = false;
  bool check = false;
};

int format_file(const FmtArgs& a) {
  std::string err;
  auto text = dsl::read_file(a.file, size_t(16) << 20, &err);
  if (!text) {
    std::fprintf(stderr, "%s: error: %s\n", a.file.c_str(), err.c_str());
    return 1;
  }
  dsl::register_source(a.file, *text);
  dsl::Diagnostics diags;
  auto out = dsl::format_scene(*text, a.file, diags);
  if (!out) {
    std::fputs(diags.render().c_str(), stderr);
    return 1;
  }
  if (a.check) {
    if (*out == *text) return 0;
    std::fprintf(stderr, "%s: not formatted (run `stylephase fmt %s --write`)\n", a.file.c_str(), a.file.c_str());
    return 1;
  }
  if (!a.write) {
    std::fputs(out->c_str(), stdout);
    return 0;
  }
  if (*out == *text) return 0;
  std::string tmp = a.file + ".fmt.tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << *out;
    if (!f) {
      std::fprintf(stderr, "%s: error: cannot write '%s'\n", a.file.c_str(), tmp.c_str());
      return 1;
    }
  }
  if (std::rename(tmp.c_str(), a.file.c_str()) != 0) {
    std::fprintf(stderr, "%s: error: cannot replace the file\n", a.file.c_str());
    std::remove(tmp.c_str());
    return 1;
  }
  return 0;
}
}  // namespace

void add_fmt_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<FmtArgs>();
  auto* sub = app.add_subcommand("fmt", "Print a scene file in canonical formatting (comments kept)");
  sub->add_option("file", args->file, "Scene file (.sps)")->required();
  auto* w = sub->add_flag("--write", args->write, "Rewrite the file in place instead of printing");
  sub->add_flag("--check", args->check, "Exit 1 if the file is not canonically formatted")->excludes(w);
  sub->callback([args, exit_code] { *exit_code = format_file(*args); });
}

}  // namespace sp::cli
