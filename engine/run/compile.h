// compile_model: checked Spec -> compiled, immutable Model. The stage between the
// language front end and the run loop; it never sees the AST.
#pragma once

#include <functional>

#include "engine/run/model.h"

namespace sp::run {

struct CompileOptions {
  /// Style dimension of a pattern-model node (by node name), or -1 with *error set.
  /// Supplied by the caller (the CLI binds it to controllers/pattern), so the engine does
  /// not depend on the controllers.
  std::function<int(const std::string& model_node, std::string* error)> style_dim;
  /// Mean training style of a pattern-model node (the default initial style of adapters).
  std::function<std::vector<double>(const std::string& model_node)> style_mean;
  /// Node kinds the run compiler may build (default: engine::node_registry()).
  const engine::NodeRegistry* registry = nullptr;
};

struct CompileResult {
  std::unique_ptr<const Model> model;   ///< null when errors is not empty
  std::vector<SceneError> errors;
};

CompileResult compile_model(const spec::Scene& scene, const CompileOptions& options = {});

}  // namespace sp::run
