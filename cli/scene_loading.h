// Shared by the subcommands that run scenes: load + check (diagnostics printed), compile
// (late errors rendered at their scene location), plugin loading, failure reports.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/source/diagnostics.h"
#include "dsl/spec/scene.h"
#include "engine/run/compile.h"
#include "engine/run/model.h"
#include "engine/run/run_loop.h"

namespace sp::cli {

struct LoadedScene {
  std::optional<spec::Scene> scene;
  int exit_code = 0;   ///< 1 after scene errors (already printed)
};
struct CompiledScene {
  std::unique_ptr<const run::Model> model;
  int exit_code = 0;
};

/// A load, check and compile that prints nothing (the Python module): the check diagnostics
/// and compile errors as data, in the order the CLI prints them, and their text as the CLI
/// prints it. `model` is set when there is none; `scene` when the scene checks.
struct QuietCompile {
  std::optional<spec::Scene> scene;             ///< set when the scene checks (not when it only compiles)
  std::unique_ptr<const run::Model> model;
  std::vector<dsl::Diagnostic> diagnostics;     ///< a malformed --set: no span, the CLI's message
  std::string text;                             ///< what the CLI prints on stderr
  int exit_code = 0;                            ///< as load_and_compile's
};
/// Loads and checks (compile = false) or loads, checks and compiles FILE with --set overrides.
QuietCompile load_quietly(const std::string& file, const std::vector<std::string>& sets, bool compile,
                          int max_errors = 50);

/// The run compiler's options for a checked scene: the built-in node kinds registered, pattern
/// models' style sizes and mean styles read from their files (the scene must outlive them).
run::CompileOptions compile_options(const spec::Scene& scene);
/// Loads and checks FILE with --set overrides; prints diagnostics to stderr.
LoadedScene load_scene_only(const std::string& file, const std::vector<std::string>& sets);
/// Loads, checks and compiles; prints diagnostics and compile errors to stderr (and appends
/// them to *errors when given).
CompiledScene load_and_compile(const std::string& file, const std::vector<std::string>& sets,
                               std::string* errors = nullptr);
/// --set NAME=VALUE texts as pairs; prints an error and sets *ok = false for a malformed one.
std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& sets, bool* ok);
/// Loads oscillator plugins; prints a clear error and returns false on failure.
bool load_plugins(const std::vector<std::string>& paths);
/// Prints a diverged / error outcome to stderr, at its scene location when known.
void print_run_failure(const run::Outcome& outcome);

}  // namespace sp::cli
