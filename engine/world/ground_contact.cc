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

// C += J^T D J for J = [I, N], N = -skew(r), D = diag(d), without the 6x6 product: J^T D J
// = [[D, D N], [N^T D, N^T D N]], and most of its terms are products with the exact zeros
// and ones of J. Each entry is the sum's only non-zero terms, formed as the product forms
// them ((J^T D) J: (J_ki d_k) J_kj), so C gets the same bits as with
// `C += J.transpose() * D.asDiagonal() * J` (test GroundContact.DampingTermHasTheBitsOfTheProduct):
// a sum of one non-zero term and zeros is that term, a sum of two is commutative.
void add_damping_term(const Eigen::Vector3d& d, const Eigen::Vector3d& r, Eigen::Matrix<double, 6, 6>& C) {
  // N = -skew(r): N(0,1) = r.z, N(0,2) = -r.y, N(1,0) = -r.z, N(1,2) = r.x, N(2,0) = r.y,
  // N(2,1) = -r.x, zero diagonal.
  const double n01 = r.z(), n02 = -r.y(), n10 = -r.z(), n12 = r.x(), n20 = r.y(), n21 = -r.x();
  for (int i = 0; i < 3; ++i) C(i, i) += d[i];
  // D N (top right) and N^T D (bottom left): d_i N(i,j) at (i, 3 + j) and at (3 + j, i).
  const double t01 = d[0] * n01, t02 = d[0] * n02, t10 = d[1] * n10, t12 = d[1] * n12, t20 = d[2] * n20,
               t21 = d[2] * n21;
  C(0, 4) += t01, C(4, 0) += t01;
  C(0, 5) += t02, C(5, 0) += t02;
  C(1, 3) += t10, C(3, 1) += t10;
  C(1, 5) += t12, C(5, 1) += t12;
  C(2, 3) += t20, C(3, 2) += t20;
  C(2, 4) += t21, C(4, 2) += t21;
  // N^T D N: entry (i, j) = sum_k (N(k,i) d_k) N(k,j); (N(k,i) d_k) = t_ki.
  C(3, 3) += t10 * n10 + t20 * n20;
  C(4, 4) += t01 * n01 + t21 * n21;
  C(5, 5) += t02 * n02 + t12 * n12;
  C(3, 4) += t20 * n21;   // k = 2
  C(4, 3) += t21 * n20;
  C(3, 5) += t10 * n12;   // k = 1
  C(5, 3) += t12 * n10;
  C(4, 5) += t01 * n02;   // k = 0
  C(5, 4) += t02 * n01;
}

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
      if (!(z < 0.0) || !b.ground_contact) continue;
      out.in_contact[k] = 1;
      const Eigen::Vector3d r = eig(p - ls.com);
      J[active] << Eigen::Matrix3d::Identity(), -skew(r);
      add_damping_term(damping, r, C);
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
