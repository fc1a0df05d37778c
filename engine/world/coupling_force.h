// Coupling spring-dampers between points on two bodies (paper Eq. 19, the user-exoskeleton
// cuffs): force on b = kp (p_a - p_b) + kd (v_a - v_b), the opposite on a. Gains are 3x3
// (scalar gains are diagonal). Explicit: the cuff gains are soft next to the link inertias.
#pragma once

#include <vector>

#include "engine/world/body_kinematics.h"

namespace sp::world {

/// One coupling's force for the current state, with the world points it acts at.
struct CouplingForce {
  btVector3 force_b{0, 0, 0};   ///< on body b [N]; body a gets -force_b
  btVector3 point_a{0, 0, 0}, point_b{0, 0, 0};
};

/// Evaluates coupling c from the bodies' kinematics.
CouplingForce compute_coupling(const CouplingModel& c, const std::vector<BodyKinematics>& kin);

}  // namespace sp::world
