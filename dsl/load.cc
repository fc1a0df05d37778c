#include "dsl/load.h"

#include <exception>

#include "dsl/check/checker.h"
#include "dsl/imports/program.h"

namespace sp::dsl {

namespace {
LoadResult finish(Program prog, LoadResult r, const LoadOptions& o) {
  // Syntax errors first; the checker runs on a syntactically clean program only, so its
  // errors are never consequences of statements the parser had to skip.
  if (!r.diagnostics.empty() || prog.files.empty()) return r;
  CheckOptions c;
  c.overrides = o.overrides;
  c.registry = o.registry;
  c.max_depth = o.max_depth;
  c.max_expansions = o.max_expansions;
  r.scene = check_program(prog, c, r.diagnostics);
  if (!r.diagnostics.empty()) r.scene.reset();
  return r;
}
ImportLimits limits(const LoadOptions& o) {
  return ImportLimits{o.max_file_bytes, o.max_import_depth, o.max_depth};
}
LoadResult internal_error(const std::string& path, const std::exception& e, int max_errors) {
  LoadResult r{std::nullopt, Diagnostics(max_errors)};
  r.diagnostics.error(spec::Span{path, 0, 0, 0, 0}, std::string("internal error while loading: ") + e.what());
  return r;
}
}  // namespace

LoadResult load_scene(const std::string& path, const LoadOptions& o) {
  try {
    LoadResult r{std::nullopt, Diagnostics(o.max_errors)};
    Program prog = load_program(path, limits(o), r.diagnostics);
    return finish(std::move(prog), std::move(r), o);
  } catch (const std::exception& e) {
    return internal_error(path, e, o.max_errors);
  }
}

LoadResult load_scene_text(const std::string& text, const std::string& virtual_path, const LoadOptions& o) {
  try {
    LoadResult r{std::nullopt, Diagnostics(o.max_errors)};
    Program prog = load_program_text(text, virtual_path, limits(o), r.diagnostics);
    return finish(std::move(prog), std::move(r), o);
  } catch (const std::exception& e) {
    return internal_error(virtual_path, e, o.max_errors);
  }
}

}  // namespace sp::dsl
