#include "controllers/pattern/period.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <vector>

namespace sp::pattern {
namespace {

// Offset in (-1, 1) of the vertex of the parabola through r[p-1], r[p], r[p+1].
double parabolic_offset(const Eigen::VectorXd& r, int p) {
  double a = r[p - 1], b = r[p], c = r[p + 1];
  double den = a - 2 * b + c;
  if (!(den < 0)) return 0.0;
  double d = 0.5 * (a - c) / den;
  return std::clamp(d, -1.0, 1.0);
}

// Vertex of a least-squares parabola through r[p-w..p+w] (w >= 1): robust to noise on the
// broad peaks of long periods, where three points would not be. Falls back to p.
double refine_peak(const Eigen::VectorXd& r, int p, int w) {
  w = std::max(1, std::min({w, p, static_cast<int>(r.size()) - 1 - p}));
  if (w < 1) return p;
  Eigen::MatrixXd A(2 * w + 1, 3);
  Eigen::VectorXd b(2 * w + 1);
  for (int i = -w; i <= w; ++i) {
    A.row(i + w) << 1.0, i, double(i) * i;
    b[i + w] = r[p + i];
  }
  Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  if (!(c[2] < 0)) return p + parabolic_offset(r, p);
  return p + std::clamp(-c[1] / (2 * c[2]), -1.0, 1.0);
}

}  // namespace

namespace {

constexpr int kDirectMaxRows = 4096;

// sum_d sum_n x_d[n] x_d[n + j] (x = y - mean) for j = 0..max_lag by FFT (zero-padded to a power of two
// >= 2 L, so there is no wrap-around), one channel at a time to bound memory: two buffers of
// N doubles and the summed power spectrum.
Eigen::VectorXd lagged_sums_fft(const Eigen::MatrixXd& y, const Eigen::RowVectorXd& mean, int max_lag) {
  const Eigen::Index L = y.rows();
  Eigen::Index N = 2;
  while (N < 2 * L) N *= 2;
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<double> buf(static_cast<size_t>(N));
  std::vector<std::complex<double>> spec(static_cast<size_t>(N / 2 + 1));
  std::vector<double> power(spec.size(), 0.0);
  for (Eigen::Index d = 0; d < y.cols(); ++d) {
    std::fill(buf.begin(), buf.end(), 0.0);
    for (Eigen::Index n = 0; n < L; ++n) buf[n] = y(n, d) - mean[d];   // mean removed here: no copy of y
    fft.fwd(spec.data(), buf.data(), N);
    for (size_t k = 0; k < spec.size(); ++k) power[k] += std::norm(spec[k]);
  }
  for (size_t k = 0; k < spec.size(); ++k) spec[k] = power[k];
  fft.inv(buf.data(), spec.data(), N);
  return Eigen::Map<Eigen::VectorXd>(buf.data(), max_lag + 1);
}

}  // namespace

Eigen::VectorXd autocorrelation(const Eigen::MatrixXd& y, int max_lag) {
  const int L = static_cast<int>(y.rows());
  const Eigen::RowVectorXd mean = y.colwise().mean();
  Eigen::VectorXd r(max_lag + 1);
  if (L > kDirectMaxRows) {
    r = lagged_sums_fft(y, mean, max_lag);
    for (int j = 0; j <= max_lag; ++j) r[j] /= L - j;
  } else {
    Eigen::MatrixXd x = y.rowwise() - mean;
    for (int j = 0; j <= max_lag; ++j) {
      const int n = L - j;
      double acc = 0.0;
      for (int d = 0; d < x.cols(); ++d) acc += x.col(d).head(n).dot(x.col(d).segment(j, n));
      r[j] = acc / n;
    }
  }
  if (r[0] > 0) r /= r[0];
  return r;
}

bool estimate_period(const Eigen::MatrixXd& y, double* period, std::string* error, double hint) {
  const int L = static_cast<int>(y.rows());
  if (L < 8) {
    *error = "too short for two periods (" + std::to_string(L) + " samples)";
    return false;
  }
  const int half = L / 2;
  const int max_lag = std::max(half, (3 * L) / 4);
  Eigen::VectorXd r = autocorrelation(y, max_lag);
  int zero = 1;
  while (zero <= half && r[zero] > 0) ++zero;
  if (zero > half) {
    *error = "no period found: the autocorrelation stays positive up to half the length "
             "(too short for two periods, or not periodic)";
    return false;
  }
  std::vector<int> peaks;
  double best = -1.0;
  for (int j = zero + 1; j < half; ++j)
    if (r[j] > r[j - 1] && r[j] >= r[j + 1] && r[j] > 0) {
      peaks.push_back(j);
      best = std::max(best, r[j]);
    }
  if (peaks.empty()) {
    *error = "no period found: no autocorrelation peak within half the length "
             "(too short for two periods, or not periodic)";
    return false;
  }
  int p = -1;
  if (hint > 0)
    for (int j : peaks)
      if (j >= 0.7 * hint && j <= 1.4 * hint && (p < 0 || r[j] > r[p])) p = j;
  if (p < 0) {
    p = peaks.front();
    for (int j : peaks)
      if (r[j] >= 0.85 * best) {
        p = j;
        break;
      }
  }
  const int w = std::max(1, p / 10);  // a tenth of a period each side
  const double t1 = refine_peak(r, p, w);
  // Least squares through the peaks near k * T, weighted by the overlap (L - lag). Past the
  // 16th peak (long recordings only) each is looked for near k times the estimate so far,
  // so that a small error of t1 does not walk the +-2 sample search off the peaks; at most
  // 64 peaks.
  double num = 0.0, den = 0.0;
  for (int k = 1; k <= 64; ++k) {
    const double t_now = k > 16 && den > 0 ? num / den : t1;
    int c = static_cast<int>(std::lround(k * t_now));
    if (c + 3 > max_lag) break;
    int q = c;
    for (int j = std::max(1, c - 2); j <= c + 2; ++j)
      if (r[j] > r[q]) q = j;
    if (q <= 0 || q >= max_lag || r[q] < 0.5 * r[p]) break;
    double pk = refine_peak(r, q, w);
    double w = L - pk;
    num += w * k * pk;
    den += w * k * k;
  }
  *period = den > 0 ? num / den : t1;
  return true;
}

}  // namespace sp::pattern
