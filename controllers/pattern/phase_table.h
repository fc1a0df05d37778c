// The fast evaluation path: F(phi) and dF/dphi (D x J) tabulated at N evenly spaced phases
// over one period and interpolated by cubic Hermite polynomials on the stored values and
// derivatives. dF is the derivative of the same cubic, so it is consistent with F.
// Accuracy is measured in tests/pattern/phase_table_test.cc and stated in docs/learning.md.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace sp::pattern {

/// A periodic table of F and dF.
class PhaseTable {
 public:
  /// Exact evaluator used to fill the table: F and dF (D x J, pre-sized) at phi.
  using Exact = std::function<void(double phi, Eigen::MatrixXd& F, Eigen::MatrixXd& dF)>;
  PhaseTable() = default;
  /// Tabulates `exact` at N >= 4 phases 2 pi k / N.
  PhaseTable(int rows, int cols, int points, const Exact& exact);
  /// F (pre-sized D x J) and, if dF is not null, dF at any real phi. No allocation when dF is
  /// pre-sized. Non-finite phi gives NaN.
  void eval(double phi, Eigen::Ref<Eigen::MatrixXd> F, Eigen::MatrixXd* dF) const;
  /// N, the number of tabulated phases.
  int points() const { return points_; }

 private:
  int rows_ = 0, cols_ = 0, points_ = 0;
  std::vector<double> data_;   // node k: F (rows*cols, column-major) then dF
};

}  // namespace sp::pattern
