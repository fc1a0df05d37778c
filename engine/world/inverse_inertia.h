// The diagonal of the inverse joint-space mass matrix, a_ii = (M^-1)_ii, of one multibody:
// what the stabilised PD and joint damping need to stay stable at 0.5 ms on light links.
#pragma once

#include <span>
#include <vector>

#include "engine/world/bullet.h"

namespace sp::world {

/// Work arrays of inverse_inertia_diagonal, kept between calls (no allocation per call).
struct InverseInertiaScratch {
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  std::vector<btScalar> force, accel;
};

/// Writes a_ii for every joint dof (Bullet dof order) at the multibody's current
/// configuration. Runs Bullet's articulated-body pass with dt = 0 (velocities unchanged).
void inverse_inertia_diagonal(btMultiBody& mb, std::span<double> out, InverseInertiaScratch& scratch);

}  // namespace sp::world
