// Coupling spring-dampers between points on two bodies (paper Eq. 19, the user-exoskeleton
// cuffs): force on b = kp (p_a - p_b) + kd (v_a - v_b), the opposite on a. Gains are 3x3
// (scalar gains are diagonal). Explicit by default (the paper's cuffs are soft next to the
// link inertias); `damper = stable` makes the damping linearly implicit:
//   f = kp dp + (I + dt kd' W)^-1 kd' dv,  kd' = kd + dt kp,
// W = W_a + W_b the two points' articulated inverse inertia (so that the step changes dv by
// -dt W f): the damper acts on the velocity after the step, as the stabilised PD does per
// joint. The stiffness stays explicit, so the static stiffness is exactly kp. The solve uses
// kStableCouplingMargin * W: each stabilised term (this damper, the joint PD, the contact
// dampers) is bounded alone, and two on one light link can sum past the explicit bound (the
// contact dampers halve the foot's inertia for the same reason, docs/physics.md).
#pragma once

#include <vector>

#include "engine/world/body_kinematics.h"

namespace sp::world {

/// Multiplies W in the stable damper's solve (measured: the exoskeleton's 11 cuffs x100
/// diverge at 1 and run at 2; docs/physics.md, Couplings).
inline constexpr double kStableCouplingMargin = 2.0;

/// One coupling's force for the current state, with the world points it acts at.
struct CouplingForce {
  btVector3 force_b{0, 0, 0};   ///< on body b [N]; body a gets -force_b
  btVector3 point_a{0, 0, 0}, point_b{0, 0, 0};
};

/// Evaluates coupling c from the bodies' kinematics; w (row-major 3x3 W, the pair's point
/// inverse inertia) and dt are used by a stable coupling only.
CouplingForce compute_coupling(const CouplingModel& c, const std::vector<BodyKinematics>& kin, double dt,
                               const double* w);

}  // namespace sp::world
