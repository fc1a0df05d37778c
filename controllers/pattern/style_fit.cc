#include "controllers/pattern/style_fit.h"

#include <cmath>
#include <numbers>

#include "controllers/pattern/alignment.h"
#include "controllers/pattern/period.h"

namespace sp::pattern {

bool event_phases(const Sequence& s, std::vector<int>* rows, Eigen::VectorXd* phases) {
  rows->clear();
  if (s.events.size() < 2) return false;
  std::vector<double> ph;
  for (size_t k = 0; k + 1 < s.events.size(); ++k) {
    const int a = s.events[k], b = s.events[k + 1];
    for (int n = a; n < b; ++n) {
      rows->push_back(n);
      ph.push_back(2.0 * std::numbers::pi * (n - a) / (b - a));
    }
  }
  *phases = Eigen::Map<Eigen::VectorXd>(ph.data(), ph.size());
  return true;
}

bool model_phases(const Sequence& s, const ObservationModel& m, std::vector<int>* rows,
                  Eigen::VectorXd* phases, std::string* error) {
  double T;
  if (!estimate_period(s.y, &T, error)) {
    *error = s.source + ": " + *error;
    return false;
  }
  const int C = std::max(16, static_cast<int>(std::lround(T)));
  Eigen::MatrixXd ref(C, m.channels());
  const Eigen::VectorXd w = m.mean_style();
  for (int c = 0; c < C; ++c) ref.row(c) = m.eval(2.0 * std::numbers::pi * c / C, w).transpose();
  const double h = best_offset(s.y, T, ref);
  const int L = static_cast<int>(s.y.rows());
  rows->resize(L);
  phases->resize(L);
  for (int n = 0; n < L; ++n) {
    (*rows)[n] = n;
    (*phases)[n] = 2.0 * std::numbers::pi * (n - h) / T;
  }
  return true;
}

Eigen::VectorXd fit_style(const ObservationModel& m, const Sequence& s, const std::vector<int>& rows,
                          const Eigen::VectorXd& phases, double* rmse) {
  const int D = m.channels(), J = m.styles();
  Eigen::MatrixXd F(D, J), AtA = Eigen::MatrixXd::Zero(J, J);
  Eigen::VectorXd Atb = Eigen::VectorXd::Zero(J);
  for (size_t n = 0; n < rows.size(); ++n) {
    m.bases(phases[n], F, nullptr);
    AtA.noalias() += F.transpose() * F;
    Atb.noalias() += F.transpose() * s.y.row(rows[n]).transpose();
  }
  Eigen::VectorXd w = AtA.ldlt().solve(Atb);
  if (rmse) {
    double sq = 0.0;
    for (size_t n = 0; n < rows.size(); ++n) {
      m.bases(phases[n], F, nullptr);
      sq += (s.y.row(rows[n]).transpose() - F * w).squaredNorm();
    }
    *rmse = rows.empty() ? 0.0 : std::sqrt(sq / (rows.size() * D));
  }
  return w;
}

}  // namespace sp::pattern
