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

void add_point_inverse_inertia(btMultiBody& mb, int link, const btVector3& p, double* out,
                               InverseInertiaScratch& s, bool aba) {
  if (aba) mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, s.r, s.v, s.m, false, false, false);
  const int n = 6 + mb.getNumDofs();
  s.jac.assign(3 * n, 0.0);
  s.accel.assign(3 * n, 0.0);
  for (int k = 0; k < 3; ++k) {
    btVector3 dir(0, 0, 0);
    dir[k] = 1.0;
    mb.fillContactJacobianMultiDof(link, p, dir, s.jac.data() + k * n, s.r, s.jv, s.jm);
    mb.calcAccelerationDeltasMultiDof(s.jac.data() + k * n, s.accel.data() + k * n, s.r, s.v);
  }
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      double w = 0.0;
      for (int i = 0; i < n; ++i) w += s.jac[k * n + i] * s.accel[l * n + i];
      out[3 * k + l] += w;
    }
}

}  // namespace sp::world
