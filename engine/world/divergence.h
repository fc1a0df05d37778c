// Divergence checks run after every Bullet step. Bullet clamps every coordinate velocity
// at maxCoordinateVelocity instead of producing NaN, so a blow-up shows as speeds pinned at
// the cap or a body drifting away: both are caught here and named (body, link, quantity).
#pragma once

#include <string>

#include "engine/world/body_kinematics.h"

namespace sp::world {

/// Empty if body b is healthy; otherwise what diverged, e.g. "body 'robot', link 'l_foot':
/// joint speed of 'l_ankle_roll' pinned at the 100 rad/s cap (99.9 rad/s)". A healthy body
/// passes a cheaper check first; only a doubtful one has its kinematics completed
/// (BodyKinematics::complete) and every check run in order.
std::string check_divergence(const BodyModel& b, const btMultiBody& mb, BodyKinematics& kin,
                             const spec::Ground& ground);

}  // namespace sp::world
