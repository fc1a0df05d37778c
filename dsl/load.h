// The front end's entry point: scene file (or text) -> checked spec::Scene + diagnostics.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dsl/source/diagnostics.h"
#include "dsl/spec/scene.h"
#include "dsl/spec/schema.h"

namespace sp::dsl {

struct LoadOptions {
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set NAME=VALUE
  const spec::SchemaRegistry* registry = nullptr;   ///< node kinds; nullptr: spec::schemas()
  int max_errors = 50;                              ///< stop after this many diagnostics
  int max_depth = 200;                              ///< nesting of blocks and expressions
  size_t max_file_bytes = size_t(16) << 20;         ///< per file
  int max_import_depth = 16;
  long max_expansions = 200000;                     ///< statements made by for loops and templates
};

struct LoadResult {
  std::optional<spec::Scene> scene;  ///< set when there are no errors
  Diagnostics diagnostics;
  bool ok() const { return scene.has_value() && diagnostics.empty(); }
  /// All diagnostics as text (empty when fine).
  std::string rendered() const { return diagnostics.render(); }
};

/// Reads, parses and checks a scene file and its imports.
LoadResult load_scene(const std::string& path, const LoadOptions& = {});
/// The same for an in-memory text known as `virtual_path` (imports are relative to it).
LoadResult load_scene_text(const std::string& text, const std::string& virtual_path, const LoadOptions& = {});

}  // namespace sp::dsl
