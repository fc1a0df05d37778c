// Node kinds of controllers/walking, registered explicitly (see controllers/register.cc).
#include "engine/plugin/node.h"

namespace sp::controllers {

void register_walking_nodes(engine::NodeRegistry& reg) { (void)reg; }

}  // namespace sp::controllers
