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
  std::vector<btScalar> jac;          // 3 Jacobian rows of a point (point_inverse_inertia)
  btAlignedObjectArray<btVector3> jv;
  btAlignedObjectArray<btMatrix3x3> jm;
};

/// Writes a_ii for every joint dof (Bullet dof order) at the multibody's current
/// configuration. Runs Bullet's articulated-body pass with dt = 0 (velocities unchanged).
void inverse_inertia_diagonal(btMultiBody& mb, std::span<double> out, InverseInertiaScratch& scratch);

/// Adds to out (3x3, row-major, world frame) the inverse inertia of the multibody at world
/// point p on `link` (Bullet index, -1 = base): W = J M^-1 J^T, so that a force f at p
/// changes p's velocity by dt W f over a step. Needs the articulated-body caches of the
/// current configuration (inverse_inertia_diagonal, or `aba = true` to fill them here).
void add_point_inverse_inertia(btMultiBody& mb, int link, const btVector3& p, double* out,
                               InverseInertiaScratch& scratch, bool aba);

}  // namespace sp::world
