#pragma once
#include "engine/plugin/node.h"

namespace sp::controllers {
/// Adds every built-in node kind (pattern generator, estimators, walking controller).
void register_builtin_nodes(engine::NodeRegistry& reg);
}  // namespace sp::controllers
