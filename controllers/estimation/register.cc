// Node kinds of controllers/estimation, registered explicitly (see controllers/register.cc).
#include "engine/plugin/node.h"

namespace sp::controllers {

void register_estimation_nodes(engine::NodeRegistry& reg) { (void)reg; }

}  // namespace sp::controllers
