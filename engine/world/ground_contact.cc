#include "engine/world/ground_contact.h"

#include <Eigen/Dense>

namespace sp::world {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// The solve sees the contact link with half its mass and inertia. The link is not free:
// the stabilised PD damping of its joints acts on the same motion, and two dampers each
// stabilised up to the explicit bound add up past it (the standing humanoid diverged at
// t = 0.38 s in the foot-roll mode at the Nyquist frequency with the full inertia).
constexpr double kFootInertiaScale = 0.5;

Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

}  // namespace

void compute_ground_contact(const BodyModel& b, const BodyKinematics& kin, const spec::Ground& g, double dt,
                            BodyContact& out) {
  const size_t np = b.points.size();
  out.point_pos.resize(np);
  out.point_force.assign(np, btVector3(0, 0, 0));
  out.in_contact.assign(np, 0);
  out.link_force.assign(b.contact_links.size(), btVector3(0, 0, 0));
  out.link_torque.assign(b.contact_links.size(), btVector3(0, 0, 0));
  const Eigen::Vector3d damping(g.kd_x, g.kd_y, g.kd_z);
  for (size_t c = 0; c < b.contact_links.size(); ++c) {
    const ContactLink& cl = b.contact_links[c];
    const LinkState& ls = kin.links()[cl.link];
    // Velocity after the step under the dampers alone, (M + dt C) u' = M u, with
    // u = (v_com, omega), C = sum_k J_k^T D J_k and J_k u = v_com + omega x r_k.
    Mat6 C = Mat6::Zero();
    int active = 0;
    Eigen::Matrix<double, 3, 6> J[kMaxContactPointsPerLink];
    Eigen::Vector3d spring[kMaxContactPointsPerLink];
    int which[kMaxContactPointsPerLink];
    for (int k : cl.points) {
      const btVector3 p = kin.point(cl.link, b.points[k].r_com);
      out.point_pos[k] = p;
      const double z = p.z() - g.height;
      if (!(z < 0.0)) continue;
      out.in_contact[k] = 1;
      const Eigen::Vector3d r = eig(p - ls.com);
      J[active] << Eigen::Matrix3d::Identity(), -skew(r);
      C += J[active].transpose() * damping.asDiagonal() * J[active];
      spring[active] = {0.0, 0.0, -g.kp_z * z};
      which[active] = k;
      ++active;
    }
    if (active == 0) continue;
    Mat6 M = Mat6::Zero();
    const LinkModel& lm = b.links[cl.link];
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = ls.rot[i][j];
    M.topLeftCorner<3, 3>() = lm.mass * Eigen::Matrix3d::Identity();
    M.bottomRightCorner<3, 3>() = R * Eigen::Vector3d(lm.inertia[0], lm.inertia[1], lm.inertia[2]).asDiagonal() * R.transpose();
    Vec6 u;
    u << eig(ls.vel), eig(ls.omega);
    const Vec6 u_next = (kFootInertiaScale * M + dt * C).ldlt().solve(kFootInertiaScale * M * u);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    for (int a = 0; a < active; ++a) {
      const Eigen::Vector3d f = spring[a] - damping.cwiseProduct(J[a] * u_next);
      const btVector3& p = out.point_pos[which[a]];
      out.point_force[which[a]] = bt(f);
      force += f;
      torque += eig(p - ls.com).cross(f);
    }
    out.link_force[c] = bt(force);
    out.link_torque[c] = bt(torque);
  }
}

}  // namespace sp::world
