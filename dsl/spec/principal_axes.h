// The principal axes of a link's inertia tensor: the frame Bullet's link takes (engine/world)
// and the one the MJCF export writes (dsl/export), so that MuJoCo, given them, does not
// diagonalise the tensor itself (its mju_eig3 stops at rotations below ~1.4e-6 rad, which
// leaves the axes off by up to that: relative inertia errors of 1e-6 in a turned frame).
// Header-only; needs Eigen.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cmath>

#include "dsl/spec/common.h"

namespace sp::spec {

/// Diagonalises the symmetric tensor I (row-major): `moments` about the principal axes, and
/// `quat` (x, y, z, w) turning a vector from principal axes into I's axes. The axes are
/// ordered and signed to stay closest to I's own (a tensor diagonal up to rounding keeps a
/// frame turned by rounding only) and form a proper rotation. False if I is not symmetric
/// (relative 1e-12) or the solver fails.
inline bool principal_axes(const Mat3& I, std::array<double, 3>& moments, std::array<double, 4>& quat) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = I[3 * i + j];
  const double scale = m.cwiseAbs().maxCoeff();
  if (!m.allFinite() || (m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (m + m.transpose()));
  if (eig.info() != Eigen::Success) return false;
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const Eigen::Matrix3d& v = eig.eigenvectors();
  int best = 0;
  double best_score = -1;
  for (int p = 0; p < 6; ++p) {
    double score = 0;
    for (int a = 0; a < 3; ++a) score += std::abs(v(a, perms[p][a]));
    if (score > best_score) {
      best_score = score;
      best = p;
    }
  }
  Eigen::Matrix3d r;
  for (int a = 0; a < 3; ++a) {
    r.col(a) = v.col(perms[best][a]);
    if (r(a, a) < 0) r.col(a) = -r.col(a);
    moments[a] = eig.eigenvalues()(perms[best][a]);
  }
  if (r.determinant() < 0) r.col(2) = -r.col(2);
  const Eigen::Quaterniond q(r);
  quat = {q.x(), q.y(), q.z(), q.w()};
  return true;
}

}  // namespace sp::spec
