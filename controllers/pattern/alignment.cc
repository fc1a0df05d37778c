#include "controllers/pattern/alignment.h"

#include <cmath>
#include <cstdio>

#include "controllers/pattern/period.h"

namespace sp::pattern {

Eigen::MatrixXd resample_period(const Eigen::MatrixXd& y, double start, double period, int C) {
  const int L = static_cast<int>(y.rows());
  Eigen::MatrixXd out(C, y.cols());
  for (int c = 0; c < C; ++c) {
    double x = start + c * period / C;
    x = std::clamp(x, 0.0, static_cast<double>(L - 1));
    int i = std::min(static_cast<int>(std::floor(x)), L - 2);
    double f = x - i;
    out.row(c) = (1 - f) * y.row(i) + f * y.row(i + 1);
  }
  return out;
}

Eigen::MatrixXd average_cycle(const Eigen::MatrixXd& y, double start, double period, int C) {
  const double last = static_cast<double>(y.rows() - 1);
  Eigen::MatrixXd sum = resample_period(y, start, period, C);
  int n = 1;
  for (double s = start + period; s + period <= last; s += period, ++n) sum += resample_period(y, s, period, C);
  return sum / n;
}

double best_offset(const Eigen::MatrixXd& y, double period, const Eigen::MatrixXd& ref) {
  const int C = static_cast<int>(ref.rows());
  const int L = static_cast<int>(y.rows());
  const int n = std::max(1, static_cast<int>(std::ceil(period)));
  Eigen::MatrixXd refc = ref.rowwise() - ref.colwise().mean();
  // Score every integer offset in [0, n) (one period plus a margin on each side, so the
  // parabola at the ends sees neighbours); offsets past the data wrap by one period.
  Eigen::VectorXd score(n + 2);
  for (int k = -1; k <= n; ++k) {
    double h = k;
    if (h < 0) h += period;
    if (h + period > L - 1) h -= period;
    Eigen::MatrixXd cyc = resample_period(y, std::max(h, 0.0), period, C);
    score[k + 1] = (cyc.array() * refc.array()).sum();
  }
  int best = 1;
  for (int k = 1; k <= n; ++k)
    if (score[k] > score[best]) best = k;
  double a = score[best - 1], b = score[best], c = score[best + 1];
  double den = a - 2 * b + c;
  double d = den < 0 ? std::clamp(0.5 * (a - c) / den, -1.0, 1.0) : 0.0;
  double h = (best - 1) + d;
  if (h < 0) h += period;
  if (h >= period) h -= period;
  return h;
}

bool align(const std::vector<Sequence>& data, int samples, bool use_events, AlignedData* out,
           std::string* error, bool average_cycles) {
  AlignedData a;
  const int S = static_cast<int>(data.size());
  if (S == 0) {
    *error = "no sequences to learn from";
    return false;
  }
  for (const auto& s : data) {
    double T;
    std::string why;
    const double hint = use_events && s.events.size() >= 3 ? median_event_interval(s) : 0.0;
    if (!estimate_period(s.y, &T, &why, hint)) {
      *error = s.source + ": " + why;
      return false;
    }
    char buf[400];
    if (hint > 0 && std::abs(T - hint) > 0.03 * hint) {
      std::snprintf(buf, sizeof buf,
                    "%s: the period by autocorrelation, %.1f samples, differs from the median "
                    "interval between events, %.1f samples, by %.0f %% (irregular events or gait?)",
                    s.source.c_str(), T, hint, 100 * std::abs(T - hint) / hint);
      a.warnings.push_back(buf);
    }
    const double seconds = T * s.dt;
    if (seconds < 0.2 || seconds > 5.0) {
      std::snprintf(buf, sizeof buf,
                    "%s: the period is %.4g s (%.1f samples of %.4g s): a human gait cycle lasts "
                    "0.3 to 3 s; is the time column in seconds?",
                    s.source.c_str(), seconds, T, s.dt);
      a.warnings.push_back(buf);
    }
    a.periods.push_back(T);
  }
  a.reference = 0;
  for (int s = 1; s < S; ++s)
    if (a.periods[s] < a.periods[a.reference]) a.reference = s;
  a.samples = samples > 0 ? samples
                          : std::min(kMaxDefaultSamples, static_cast<int>(std::lround(a.periods[a.reference])));
  if (a.samples < 8) {
    *error = data[a.reference].source + ": period of " + std::to_string(a.periods[a.reference]) +
             " samples is too short to resample (need at least 8)";
    return false;
  }
  a.offsets.assign(S, 0.0);
  Eigen::MatrixXd ref;
  for (int s = 0; s < S; ++s) {
    const double T = a.periods[s];
    const int L = static_cast<int>(data[s].y.rows());
    if (use_events) {
      double h = -1;
      for (int e : data[s].events)
        if (e + T <= L - 1) {
          h = e;
          break;
        }
      if (h < 0) {
        *error = data[s].source + ": no event followed by a whole period (period " +
                 std::to_string(T) + " samples)";
        return false;
      }
      a.offsets[s] = h;
    }
  }
  if (!use_events) {
    ref = resample_period(data[a.reference].y, 0.0, a.periods[a.reference], a.samples);
    for (int s = 0; s < S; ++s)
      if (s != a.reference) a.offsets[s] = best_offset(data[s].y, a.periods[s], ref);
  }
  for (int s = 0; s < S; ++s)
    a.cycles.push_back(average_cycles ? average_cycle(data[s].y, a.offsets[s], a.periods[s], a.samples)
                                      : resample_period(data[s].y, a.offsets[s], a.periods[s], a.samples));
  *out = std::move(a);
  return true;
}

}  // namespace sp::pattern
