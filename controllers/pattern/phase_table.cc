#include "controllers/pattern/phase_table.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace sp::pattern {

PhaseTable::PhaseTable(int rows, int cols, int points, const Exact& exact)
    : rows_(rows), cols_(cols), points_(std::max(points, 4)) {
  const int n = rows_ * cols_;
  data_.resize(static_cast<size_t>(points_) * 2 * n);
  Eigen::MatrixXd F(rows_, cols_), dF(rows_, cols_);
  for (int k = 0; k < points_; ++k) {
    exact(2.0 * std::numbers::pi * k / points_, F, dF);
    double* node = data_.data() + static_cast<size_t>(k) * 2 * n;
    Eigen::Map<Eigen::MatrixXd>(node, rows_, cols_) = F;
    Eigen::Map<Eigen::MatrixXd>(node + n, rows_, cols_) = dF;
  }
}

void PhaseTable::eval(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const {
  if (dF && (dF->rows() != rows_ || dF->cols() != cols_)) dF->resize(rows_, cols_);
  if (!std::isfinite(phi) || points_ == 0) {
    F.setConstant(std::numeric_limits<double>::quiet_NaN());
    if (dF) dF->setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const double h = 2.0 * std::numbers::pi / points_;
  double u = phi / h;
  double k = std::floor(u);
  const double t = u - k;
  long long ki = static_cast<long long>(std::fmod(k, static_cast<double>(points_)));
  if (ki < 0) ki += points_;
  const long long k1 = (ki + 1) % points_;
  const int n = rows_ * cols_;
  const double* a = data_.data() + ki * 2 * n;
  const double* b = data_.data() + k1 * 2 * n;
  // Cubic Hermite basis on [0, 1] and its derivative (per unit t).
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + t) * h;
  const double h01 = -2 * t3 + 3 * t2, h11 = (t3 - t2) * h;
  for (int c = 0; c < cols_; ++c)
    for (int r = 0; r < rows_; ++r) {
      const int i = c * rows_ + r;
      F(r, c) = h00 * a[i] + h10 * a[n + i] + h01 * b[i] + h11 * b[n + i];
    }
  if (!dF) return;
  const double g00 = (6 * t2 - 6 * t) / h, g10 = 3 * t2 - 4 * t + 1;
  const double g01 = (-6 * t2 + 6 * t) / h, g11 = 3 * t2 - 2 * t;
  double* d = dF->data();
  for (int i = 0; i < n; ++i) d[i] = g00 * a[i] + g10 * a[n + i] + g01 * b[i] + g11 * b[n + i];
}

}  // namespace sp::pattern
