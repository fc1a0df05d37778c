// Compiling the world-handled node kinds `pd` and `joint_torque` (schemas in
// dsl/spec/schemas/physics.cc) into actuator groups of the WorldModel.
#pragma once

#include "engine/world/world_model.h"

namespace sp::world {

/// Adds a PD servo group for node `n` (kind "pd"); reports errors at the node's spans.
bool compile_pd(const spec::Node& n, WorldModel& m, engine::BuildContext& ctx);
/// Adds a direct joint-torque group for node `n` (kind "joint_torque").
bool compile_joint_torque(const spec::Node& n, WorldModel& m, engine::BuildContext& ctx);

}  // namespace sp::world
