// Node kinds of controllers/pattern, registered explicitly (see controllers/register.cc).
// `pattern_model` nodes have no step: the run compiler skips Model nodes, and the nodes that
// name one load its file (load_model_cached).
#include "controllers/pattern/pattern_node.h"
#include "engine/plugin/node.h"

namespace sp::controllers {

void register_pattern_nodes(engine::NodeRegistry& reg) {
  reg.add("pattern", pattern::make_pattern_node);
}

}  // namespace sp::controllers
