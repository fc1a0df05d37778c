// Node kinds of controllers/pattern, registered explicitly (see controllers/register.cc).
#include "engine/plugin/node.h"

namespace sp::controllers {

void register_pattern_nodes(engine::NodeRegistry& reg) { (void)reg; }

}  // namespace sp::controllers
