// Parameter schemas of node kinds (sensors, estimators, controllers, models, oscillators).
// The checker validates every node's parameters against its kind's schema, so a plugin's
// parameters get the same diagnostics (with source locations) as built-ins.
// Built-in schemas live in dsl/spec/schemas/<area>.cc, one file per area.
#pragma once

#include <functional>
#include <optional>

#include "dsl/spec/node.h"

namespace sp::spec {

struct ParamSchema {
  std::string name;
  Value::Kind kind = Value::Kind::Expr;
  Dim dim;                       ///< for Expr / Vector / Matrix
  bool required = false;
  std::optional<Value> fallback; ///< default when not required and absent
  std::optional<double> min, max;  ///< inclusive bounds for numbers (SI)
  bool allow_time_varying = false; ///< Expr may depend on time or signals
  std::string doc;
};

/// A parameter schema with its name, kind, dimension, required flag and doc set; the shared
/// starting point of every area's schema builders (dsl/spec/schemas/*.cc).
inline ParamSchema make_param(std::string name, Value::Kind kind, Dim dim, bool required, std::string doc) {
  ParamSchema p;
  p.name = std::move(name);
  p.kind = kind;
  p.dim = dim;
  p.required = required;
  p.doc = std::move(doc);
  return p;
}

struct OutputSchema {
  std::string name;   ///< "phase", "style", ...
  int size = 1;       ///< -1: known only at compile time (e.g. the style dimension of a model)
  std::string doc;
};

struct NodeSchema {
  std::string kind;
  Node::Category category = Node::Category::Controller;  ///< oscillators use Controller
  bool oscillator = false;       ///< an oscillator kind (spec::Oscillator), not a Node
  std::vector<ParamSchema> params;
  std::vector<OutputSchema> outputs;
  std::string doc;
  /// Registered by a C++ plugin (engine/plugin/plugin_loader.cc sets it): its outputs are
  /// exactly `outputs` (a built-in oscillator also publishes phase and omega).
  bool from_plugin = false;

  const ParamSchema* param(const std::string& n) const {
    for (const auto& p : params)
      if (p.name == n) return &p;
    return nullptr;
  }
};

/// Registry of node kinds. Not thread-safe for registration; register before checking.
class SchemaRegistry {
 public:
  void add(NodeSchema s);
  const NodeSchema* find(const std::string& kind) const;
  std::vector<std::string> kinds() const;

 private:
  std::map<std::string, NodeSchema> schemas_;
};

/// The process-wide registry with every built-in kind registered (plugins add theirs).
SchemaRegistry& schemas();

// One registration function per area (dsl/spec/schemas/*.cc); schemas() calls them all.
void register_physics_schemas(SchemaRegistry&);
void register_network_schemas(SchemaRegistry&);
void register_pattern_schemas(SchemaRegistry&);
void register_estimation_schemas(SchemaRegistry&);
void register_controller_schemas(SchemaRegistry&);
void register_external_schemas(SchemaRegistry&);   ///< external_input (dsl/spec/schemas/external.cc)

}  // namespace sp::spec
