// stylephase export (--urdf | --mjcf) SCENE [--body NAME] [-o FILE] [--set NAME=VALUE]...:
// writes the checked scene's bodies as URDF (one body) or MJCF (every body), docs/urdf.md.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/commands.h"
#include "cli/scene_loading.h"
#include "dsl/export/export.h"

namespace sp::cli {

namespace {
struct ExportArgs {
  std::string file, out, body;
  std::vector<std::string> sets;
  bool urdf = false, mjcf = false;
};

int fail(const std::string& msg, int code) {
  std::fprintf(stderr, "stylephase export: error: %s\n", msg.c_str());
  return code;
}

// Writes under a temporary name and renames: never a half-written file under `path`.
bool write_whole(const std::string& path, const std::string& text, std::string* err) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) {
      *err = "cannot write '" + tmp + "'";
      std::filesystem::remove(tmp);
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    *err = "cannot rename '" + tmp + "' to '" + path + "': " + ec.message();
    std::filesystem::remove(tmp);
    return false;
  }
  return true;
}

int export_scene(const ExportArgs& a) {
  if (a.urdf == a.mjcf) return fail("give exactly one of --urdf and --mjcf", 2);
  LoadedScene ls = load_scene_only(a.file, a.sets);
  if (!ls.scene) return ls.exit_code ? ls.exit_code : 1;
  const spec::Scene& s = *ls.scene;
  std::string err;
  std::optional<std::string> text;
  if (a.urdf) {
    const spec::Body* b = nullptr;
    if (!a.body.empty()) {
      b = s.find_body(a.body);
      if (!b) return fail("scene '" + a.file + "' has no body '" + a.body + "'", 1);
    } else if (s.bodies.size() == 1) {
      b = &s.bodies[0];
    } else {
      std::string names;
      for (const auto& x : s.bodies) names += (names.empty() ? "" : ", ") + x.name;
      return fail("a URDF file holds one body: choose one with --body (" + (names.empty() ? "none" : names) + ")", 2);
    }
    text = dsl::body_to_urdf(*b, a.file, &err);
  } else {
    if (s.bodies.empty()) return fail("scene '" + a.file + "' has no bodies", 1);
    text = dsl::scene_to_mjcf(s, a.file, &err);
  }
  if (!text) return fail(err, 1);
  if (a.out.empty() || a.out == "-") {
    std::fputs(text->c_str(), stdout);
    return 0;
  }
  // Never overwrite an input: the scene or any file it read (imports, URDF bodies).
  std::error_code ec;
  for (const auto& f : s.files)
    if (std::filesystem::exists(a.out) && std::filesystem::equivalent(f.path, a.out, ec))
      return fail("'" + a.out + "' is an input of the scene; not overwritten", 1);
  if (!write_whole(a.out, *text, &err)) return fail(err, 1);
  return 0;
}
}  // namespace

void add_export_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ExportArgs>();
  auto* sub = app.add_subcommand("export", "Write a scene's bodies as URDF (one body) or MJCF (every body)");
  sub->add_option("scene", args->file, "Scene file (.sps)")->required();
  sub->add_flag("--urdf", args->urdf, "URDF of one body (--body NAME when the scene has several)");
  sub->add_flag("--mjcf", args->mjcf, "MJCF (MuJoCo) of every body, with gravity, step and ground plane");
  sub->add_option("--body", args->body, "The body to export as URDF");
  sub->add_option("-o,--output", args->out, "Output file (default: standard output)");
  sub->add_option("--set", args->sets, "Override a parameter, checked like the file: NAME=VALUE (repeatable)");
  sub->callback([args, exit_code] { *exit_code = export_scene(*args); });
}

}  // namespace sp::cli
