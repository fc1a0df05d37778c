// A test-only `cop_phase` node over estimation::CopPhaseObserver, registered by the walking
// tests only while controllers/estimation registers no node of that kind.
#pragma once

#include "engine/plugin/node.h"

namespace sp::walking::testing {

/// Adds the stand-in to `reg` if it has no `cop_phase` kind.
void add_cop_phase_stand_in(engine::NodeRegistry& reg);

}  // namespace sp::walking::testing
