#include "dsl/spec/schema.h"

namespace sp::spec {

void SchemaRegistry::add(NodeSchema s) {
  std::string k = s.kind;
  schemas_[k] = std::move(s);
}

const NodeSchema* SchemaRegistry::find(const std::string& kind) const {
  auto it = schemas_.find(kind);
  return it == schemas_.end() ? nullptr : &it->second;
}

std::vector<std::string> SchemaRegistry::kinds() const {
  std::vector<std::string> out;
  for (const auto& [k, _] : schemas_) out.push_back(k);
  return out;
}

SchemaRegistry& schemas() {
  static SchemaRegistry* reg = [] {
    auto* r = new SchemaRegistry;
    register_physics_schemas(*r);
    register_network_schemas(*r);
    register_pattern_schemas(*r);
    register_estimation_schemas(*r);
    register_controller_schemas(*r);
    register_external_schemas(*r);
    return r;
  }();
  return *reg;
}

}  // namespace sp::spec
