// Time-based phase from the previous heel strikes; see heel_strike_timer.h.
#include "controllers/estimation/heel_strike_timer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sp::estimation {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
enum : int { kLast, kPeriod, kEvents, kStart };
}  // namespace

HeelStrikeTimer::HeelStrikeTimer(double omega0) : omega0_(omega0) {
  if (!(omega0 > 0) || !std::isfinite(omega0))
    throw std::invalid_argument("time-based estimator: omega0 must be > 0");
}

void HeelStrikeTimer::init(std::span<double> s) const {
  s[kLast] = NAN;
  s[kPeriod] = kTwoPi / omega0_;
  s[kEvents] = 0;
  s[kStart] = NAN;
}

double HeelStrikeTimer::update(std::span<double> s, double t, bool event) const {
  if (std::isnan(s[kStart])) s[kStart] = t;
  if (event) {
    if (s[kEvents] > 0 && t > s[kLast]) s[kPeriod] = t - s[kLast];
    s[kLast] = t;
    s[kEvents] += 1;
  }
  if (s[kEvents] == 0) return std::fmod(omega0_ * (t - s[kStart]), kTwoPi);
  double phase = kTwoPi * (t - s[kLast]) / s[kPeriod];
  return std::clamp(phase, 0.0, std::nextafter(kTwoPi, 0.0));
}

double HeelStrikeTimer::omega(std::span<const double> s) const { return kTwoPi / s[kPeriod]; }

}  // namespace sp::estimation
