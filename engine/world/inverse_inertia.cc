#include "engine/world/inverse_inertia.h"

namespace sp::world {

void inverse_inertia_diagonal(btMultiBody& mb, std::span<double> out, InverseInertiaScratch& s) {
  // Fills Bullet's articulated-body caches (invD, h, base inertia) for the current q.
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, s.r, s.v, s.m, false, false, false);
  const int n = mb.getNumDofs();
  s.force.assign(6 + n, 0.0);
  s.accel.assign(6 + n, 0.0);
  for (int d = 0; d < n; ++d) {
    s.force[6 + d] = 1.0;
    mb.calcAccelerationDeltasMultiDof(s.force.data(), s.accel.data(), s.r, s.v);
    out[d] = s.accel[6 + d];
    s.force[6 + d] = 0.0;
  }
}

}  // namespace sp::world
