// Identification of the AR(1) model-error time; see error_model.h.
#include "controllers/estimation/error_model.h"

#include <cmath>
#include <string>

#include "controllers/estimation/phase_metrics.h"

namespace sp::estimation {

bool fit_error_model(const pattern::ObservationModel& model,
                     const std::vector<const pattern::Sequence*>& sequences, ErrorModelFit* out,
                     std::string* error, double max_lag_s) {
  const int D = model.channels(), J = model.styles();
  if (sequences.empty()) {
    *error = "error model: no sequences";
    return false;
  }
  const double dt = sequences[0]->dt;
  if (!(dt > 0)) {
    *error = sequences[0]->source + ": sample interval must be > 0";
    return false;
  }
  const int max_lag = std::max(1, static_cast<int>(std::lround(max_lag_s / dt)));
  std::vector<double> lagged(max_lag + 1, 0.0);
  double sq = 0.0;
  int samples = 0;
  Eigen::MatrixXd F(D, J);
  for (const pattern::Sequence* s : sequences) {
    if (s->y.cols() != D || std::abs(s->dt - dt) > 1e-3 * dt) {
      *error = s->source + ": channels or sampling interval differ from the model's / the first sequence's";
      return false;
    }
    if (s->events.size() < 2) {
      *error = s->source + ": needs at least two events for a true phase";
      return false;
    }
    const int n0 = s->events.front(), n1 = s->events.back(), n = n1 - n0;
    if (n <= max_lag) continue;
    std::vector<double> t(s->y.rows()), flags(s->y.rows(), 0.0);
    for (int i = 0; i < s->y.rows(); ++i) t[i] = i * dt;
    for (int e : s->events)
      if (e >= 0 && e < s->y.rows()) flags[e] = 1.0;
    std::vector<double> truth = phase_from_events(t, flags);
    // Best constant style at the true phase (least squares over the stretch).
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(J, J);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(J);
    for (int i = n0; i < n1; ++i) {
      model.bases(truth[i], F, nullptr);
      A.noalias() += F.transpose() * F;
      b.noalias() += F.transpose() * s->y.row(i).transpose();
    }
    A.diagonal().array() += 1e-12 * std::max(A.trace(), 1e-300);
    Eigen::VectorXd w = A.ldlt().solve(b);
    Eigen::MatrixXd E(n, D);
    for (int i = n0; i < n1; ++i) {
      model.bases(truth[i], F, nullptr);
      E.row(i - n0) = s->y.row(i) - (F * w).transpose();
    }
    for (int d = 0; d < D; ++d) {
      Eigen::VectorXd e = E.col(d).array() - E.col(d).mean();
      for (int l = 0; l <= max_lag; ++l) lagged[l] += e.head(n - l).dot(e.tail(n - l));
    }
    sq += E.squaredNorm();
    samples += n;
  }
  if (samples == 0 || !(lagged[0] > 0)) {
    *error = "error model: no sequence longer than the largest lag, or a perfect fit";
    return false;
  }
  ErrorModelFit fit;
  fit.samples = samples;
  fit.variance = sq / (static_cast<double>(samples) * D);
  for (int l = 0; l <= max_lag; ++l) fit.acf.push_back(lagged[l] / lagged[0]);
  const double level = std::exp(-1.0);
  for (int l = 1; l <= max_lag; ++l)
    if (fit.acf[l] < level) {
      double frac = (fit.acf[l - 1] - level) / (fit.acf[l - 1] - fit.acf[l]);   // linear between lags
      fit.correlation_time = (l - 1 + frac) * dt;
      *out = std::move(fit);
      return true;
    }
  *error = "error model: the residual's autocorrelation stays above 1/e for " + std::to_string(max_lag_s) + " s";
  return false;
}

}  // namespace sp::estimation
