#include "engine/world/coupling_force.h"

namespace sp::world {
namespace {

btVector3 mul(const std::array<double, 9>& m, const btVector3& v) {
  return {m[0] * v.x() + m[1] * v.y() + m[2] * v.z(), m[3] * v.x() + m[4] * v.y() + m[5] * v.z(),
          m[6] * v.x() + m[7] * v.y() + m[8] * v.z()};
}

}  // namespace

CouplingForce compute_coupling(const CouplingModel& c, const std::vector<BodyKinematics>& kin) {
  CouplingForce f;
  const BodyKinematics& a = kin[c.body_a];
  const BodyKinematics& b = kin[c.body_b];
  f.point_a = a.point(c.link_a, c.r_a);
  f.point_b = b.point(c.link_b, c.r_b);
  const btVector3 dv = a.point_velocity(c.link_a, c.r_a) - b.point_velocity(c.link_b, c.r_b);
  f.force_b = mul(c.kp, f.point_a - f.point_b) + mul(c.kd, dv);
  return f;
}

}  // namespace sp::world
