#include "engine/plugin/node.h"

namespace sp::engine {

void NodeRegistry::add(const std::string& kind, NodeFactory f) {
  for (auto& [k, existing] : factories_)
    if (k == kind) {
      existing = std::move(f);
      return;
    }
  factories_.emplace_back(kind, std::move(f));
}

const NodeFactory* NodeRegistry::find(const std::string& kind) const {
  for (const auto& [k, f] : factories_)
    if (k == kind) return &f;
  return nullptr;
}

NodeRegistry& node_registry() {
  static NodeRegistry reg;
  return reg;
}

}  // namespace sp::engine
