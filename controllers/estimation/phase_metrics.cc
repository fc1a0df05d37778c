// Phase-accuracy metrics; see phase_metrics.h.
#include "controllers/estimation/phase_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sp::estimation {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

double phase_difference(double a, double b) {
  double d = std::fmod(a - b + std::numbers::pi, kTwoPi);
  if (d < 0) d += kTwoPi;
  return d - std::numbers::pi;
}

std::vector<double> event_times(const std::vector<double>& t, const std::vector<double>& flags) {
  std::vector<double> ev;
  for (size_t i = 0; i < t.size() && i < flags.size(); ++i)
    if (flags[i] != 0.0 && !std::isnan(flags[i])) ev.push_back(t[i]);
  return ev;
}

std::vector<double> phase_from_events(const std::vector<double>& t, const std::vector<double>& flags) {
  std::vector<double> ev = event_times(t, flags);
  std::vector<double> phi(t.size(), std::numeric_limits<double>::quiet_NaN());
  size_t k = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    while (k + 1 < ev.size() && t[i] >= ev[k + 1]) ++k;
    if (k + 1 < ev.size() && t[i] >= ev[k])
      phi[i] = kTwoPi * (t[i] - ev[k]) / (ev[k + 1] - ev[k]);
    else if (!ev.empty() && k + 1 == ev.size() && t[i] == ev[k])
      phi[i] = 0.0;
  }
  return phi;
}

PhaseAccuracy phase_accuracy(const std::vector<double>& t, const std::vector<double>& estimate,
                             const std::vector<double>& truth, double from,
                             double threshold_percent) {
  PhaseAccuracy acc;
  double sum2 = 0.0, sum = 0.0;
  double last_bad = -INFINITY, first_good = INFINITY;
  bool any = false;
  for (size_t i = 0; i < t.size(); ++i) {
    if (std::isnan(truth[i])) continue;
    double signed_e = 100.0 * phase_difference(estimate[i], truth[i]) / kTwoPi;
    double e = std::abs(signed_e);
    if (std::isnan(estimate[i])) e = 50.0, signed_e = 0.0;
    if (!any) first_good = t[i], any = true;
    if (e >= threshold_percent) last_bad = t[i];
    if (t[i] < from) continue;
    sum2 += e * e;
    sum += signed_e;
    acc.max_percent = std::max(acc.max_percent, e);
    ++acc.samples;
  }
  if (acc.samples > 0) {
    acc.rmse_percent = std::sqrt(sum2 / acc.samples);
    acc.mean_percent = sum / acc.samples;
  }
  if (any) {
    // The first sample after the last bad one (or the first compared sample).
    if (last_bad == -INFINITY) {
      acc.converge_time = first_good;
    } else {
      for (size_t i = 0; i < t.size(); ++i)
        if (t[i] > last_bad && !std::isnan(truth[i])) {
          acc.converge_time = t[i];
          break;
        }
    }
  }
  return acc;
}

}  // namespace sp::estimation
