#include "controllers/pattern/style_svd.h"

namespace sp::pattern {

Eigen::MatrixXd stack_cycles(const std::vector<Eigen::MatrixXd>& cycles) {
  const int S = static_cast<int>(cycles.size());
  const Eigen::Index n = cycles.empty() ? 0 : cycles[0].size();
  Eigen::MatrixXd m(S, n);
  for (int s = 0; s < S; ++s) m.row(s) = Eigen::Map<const Eigen::RowVectorXd>(cycles[s].data(), n);
  return m;
}

StyleFactorization factorize(const std::vector<Eigen::MatrixXd>& cycles, double energy,
                             int styles) {
  StyleFactorization f;
  const Eigen::MatrixXd m = stack_cycles(cycles);
  Eigen::BDCSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  f.singular_values = svd.singularValues();
  const Eigen::Index K = f.singular_values.size();
  const double total = f.singular_values.squaredNorm();
  f.energy = total > 0 ? Eigen::VectorXd(f.singular_values.array().square() / total)
                       : Eigen::VectorXd::Zero(K);
  int rank = 0;
  for (Eigen::Index k = 0; k < K; ++k)
    if (f.singular_values[k] > 1e-12 * f.singular_values[0]) rank = static_cast<int>(k) + 1;
  int J = 0;
  if (styles > 0) {
    J = std::min(styles, std::max(rank, 1));
  } else {
    double acc = 0.0;
    while (J < K && acc < energy - 1e-12) acc += f.energy[J++];
    J = std::max(J, 1);
  }
  f.styles = J;
  f.energy_kept = f.energy.head(J).sum();
  f.w = svd.matrixU().leftCols(J);
  // SVD signs are arbitrary: make every style column sum non-negative (reproducible files).
  Eigen::VectorXd sign(J);
  for (int j = 0; j < J; ++j) sign[j] = f.w.col(j).sum() < 0 ? -1.0 : 1.0;
  f.w = f.w * sign.asDiagonal();
  const int C = static_cast<int>(cycles[0].rows()), D = static_cast<int>(cycles[0].cols());
  for (int j = 0; j < J; ++j) {
    Eigen::RowVectorXd b = sign[j] * f.singular_values[j] * svd.matrixV().col(j).transpose();
    f.bases.push_back(Eigen::Map<const Eigen::MatrixXd>(b.data(), C, D));
  }
  return f;
}

}  // namespace sp::pattern
