#include "engine/world/inverse_inertia.h"

#include <vector>

namespace sp::world {

void inverse_inertia_diagonal(btMultiBody& mb, std::span<double> out) {
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  // Fills Bullet's articulated-body caches (invD, h, base inertia) for the current q.
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r, scratch_v, scratch_m, false, false, false);
  const int n = mb.getNumDofs();
  std::vector<btScalar> force(6 + n, 0.0), accel(6 + n, 0.0);
  for (int d = 0; d < n; ++d) {
    force[6 + d] = 1.0;
    mb.calcAccelerationDeltasMultiDof(force.data(), accel.data(), scratch_r, scratch_v);
    out[d] = accel[6 + d];
    force[6 + d] = 0.0;
  }
}

}  // namespace sp::world
