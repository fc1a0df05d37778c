// The checker: syntax tree (with imports resolved) -> checked scene (spec::Scene), SI units,
// every name resolved, every error reported with its span.
#pragma once

#include <optional>
#include <utility>

#include "dsl/imports/program.h"
#include "dsl/source/diagnostics.h"
#include "dsl/spec/scene.h"
#include "dsl/spec/schema.h"

namespace sp::dsl {

struct CheckOptions {
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set NAME=VALUE
  const spec::SchemaRegistry* registry = nullptr;              ///< nullptr: spec::schemas()
  int max_depth = 200;
  long max_expansions = 200000;   ///< statements produced by for loops and templates
};

/// Checks a loaded program; nullopt when any error was reported.
std::optional<spec::Scene> check_program(const Program& program, const CheckOptions& opts, Diagnostics& diags);

}  // namespace sp::dsl
