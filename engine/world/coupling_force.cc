#include "engine/world/coupling_force.h"

#include <Eigen/Dense>

namespace sp::world {
namespace {

using Mat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btVector3 mul(const std::array<double, 9>& m, const btVector3& v) {
  return {m[0] * v.x() + m[1] * v.y() + m[2] * v.z(), m[3] * v.x() + m[4] * v.y() + m[5] * v.z(),
          m[6] * v.x() + m[7] * v.y() + m[8] * v.z()};
}

}  // namespace

CouplingForce compute_coupling(const CouplingModel& c, const std::vector<BodyKinematics>& kin, double dt,
                               const double* w) {
  CouplingForce f;
  const BodyKinematics& a = kin[c.body_a];
  const BodyKinematics& b = kin[c.body_b];
  f.point_a = a.point(c.link_a, c.r_a);
  f.point_b = b.point(c.link_b, c.r_b);
  const btVector3 dv = a.point_velocity(c.link_a, c.r_a) - b.point_velocity(c.link_b, c.r_b);
  if (!c.stable) {
    f.force_b = mul(c.kp, f.point_a - f.point_b) + mul(c.kd, dv);
    return f;
  }
  const Eigen::Map<const Mat3> kp(c.kp.data()), kd(c.kd.data());
  const Mat3 kdp = kd + dt * kp;
  const Mat3 lhs = Mat3::Identity() + kStableCouplingMargin * dt * kdp * Eigen::Map<const Mat3>(w);
  const Eigen::Vector3d damping = lhs.partialPivLu().solve(kdp * eig(dv));
  f.force_b = mul(c.kp, f.point_a - f.point_b) + btVector3(damping.x(), damping.y(), damping.z());
  return f;
}

}  // namespace sp::world
