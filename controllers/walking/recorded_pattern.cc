#include "controllers/walking/recorded_pattern.h"

#include <cmath>
#include <algorithm>
#include <numbers>

namespace sp::walking {

bool CyclePattern::from_recording(const pattern::CsvTable& table, const RecordingSelection& sel,
                                  CyclePattern* out, std::string* error) {
  const std::string& file = table.path;
  const int it = table.find(sel.time_column), ip = table.find(sel.phase_column);
  if (it < 0 || ip < 0) {
    *error = file + ": no column '" + (it < 0 ? sel.time_column : sel.phase_column) + "'";
    return false;
  }
  std::vector<int> cols;
  for (int j = 0;; ++j) {
    const int c = table.find(sel.prefix + "[" + std::to_string(j) + "]");
    if (c < 0) break;
    cols.push_back(c);
  }
  if (cols.empty()) {
    *error = file + ": no joint columns '" + sel.prefix + "[0]', '" + sel.prefix + "[1]', ...";
    return false;
  }
  if (sel.bins < 8) {
    *error = file + ": at least 8 phase bins are needed";
    return false;
  }
  const double two_pi = 2 * std::numbers::pi;
  const int nb = sel.bins, nj = static_cast<int>(cols.size());
  std::vector<std::vector<double>> sum(nb, std::vector<double>(nj, 0.0));
  std::vector<int> count(nb, 0);
  std::vector<double> phase_sum(nb, 0.0);   // of each sample's phase within the cycle
  for (int r = 0; r < table.rows(); ++r) {
    const double t = table.columns[it][r];
    if (!(t >= sel.from && t <= sel.to)) continue;
    const double phi = table.columns[ip][r];
    if (!std::isfinite(phi)) {
      *error = file + ":" + std::to_string(table.lines[r]) + ": phase '" + sel.phase_column + "' is not finite";
      return false;
    }
    double u = std::fmod(phi, two_pi);
    if (u < 0) u += two_pi;
    const int k = std::min(nb - 1, static_cast<int>(u / two_pi * nb));
    for (int j = 0; j < nj; ++j) {
      const double v = table.columns[cols[j]][r];
      if (!std::isfinite(v)) {
        *error = file + ":" + std::to_string(table.lines[r]) + ": '" + table.names[cols[j]] + "' is not finite";
        return false;
      }
      sum[k][j] += v;
    }
    phase_sum[k] += u;
    ++count[k];
  }
  for (int k = 0; k < nb; ++k) {
    if (count[k] == 0) {
      *error = file + ": no sample with phase in bin " + std::to_string(k) + " of " + std::to_string(nb) +
               " between t = " + std::to_string(sel.from) + " s and the end: the recording must cover whole "
               "cycles (record longer or more often, or use fewer bins)";
      return false;
    }
    for (double& v : sum[k]) v /= count[k];
  }
  // A bin's mean sits at its samples' mean phase, not at its centre (a few samples per bin
  // and cycle): move it to the centre along the slope between the neighbouring bins' means.
  std::vector<double> at(nb);
  for (int k = 0; k < nb; ++k) at[k] = phase_sum[k] / count[k];
  std::vector<std::vector<double>> centred = sum;
  for (int k = 0; k < nb; ++k) {
    const int a = (k + nb - 1) % nb, b = (k + 1) % nb;
    double span = at[b] - at[a];
    if (span <= 0) span += two_pi;   // across the cycle's end
    const double shift = two_pi * (k + 0.5) / nb - at[k];
    for (int j = 0; j < nj; ++j) centred[k][j] += shift * (sum[b][j] - sum[a][j]) / span;
  }
  sum = std::move(centred);
  out->joints_ = nj;
  out->values_ = std::move(sum);
  return true;
}

CyclePattern::Stencil CyclePattern::stencil(double phi) const {
  const int nb = bins();
  const double two_pi = 2 * std::numbers::pi;
  double u = std::fmod(phi, two_pi);
  if (u < 0) u += two_pi;
  // Bin k's value sits at phase 2 pi (k + 0.5) / nb.
  const double x = u / two_pi * nb - 0.5;
  const double fl = std::floor(x);
  const double s = x - fl;
  const int k1 = ((static_cast<int>(fl) % nb) + nb) % nb;
  const double s2 = s * s, s3 = s2 * s;
  // Catmull-Rom weights.
  return {{(k1 + nb - 1) % nb, k1, (k1 + 1) % nb, (k1 + 2) % nb},
          {-0.5 * s3 + s2 - 0.5 * s, 1.5 * s3 - 2.5 * s2 + 1.0, -1.5 * s3 + 2.0 * s2 + 0.5 * s, 0.5 * s3 - 0.5 * s2}};
}

double CyclePattern::value(const Stencil& st, int j) const {
  return st.w[0] * values_[st.k[0]][j] + st.w[1] * values_[st.k[1]][j] + st.w[2] * values_[st.k[2]][j] +
         st.w[3] * values_[st.k[3]][j];
}

void CyclePattern::eval(double phi, double* y) const {
  const Stencil st = stencil(phi);
  for (int j = 0; j < joints_; ++j) y[j] = value(st, j);
}

void CyclePattern::eval_blend(double phi, const CyclePattern& from, double g, double* y) const {
  const Stencil st = stencil(phi);
  for (int j = 0; j < joints_; ++j) y[j] = (1.0 - g) * from.value(st, j) + g * value(st, j);
}

}  // namespace sp::walking
