// The time-based phase estimator (the clinical standard): phase = 2 pi (t - t_last) / T,
// T the duration of the previous cycle between events (heel strikes); held just below 2 pi
// when a cycle lasts longer than the previous one. Before two events it runs at omega0.
#pragma once

#include <span>

namespace sp::estimation {

class HeelStrikeTimer {
 public:
  /// omega0 [rad/s] > 0 is used until two events have been seen.
  explicit HeelStrikeTimer(double omega0);
  static constexpr int state_size() { return 4; }
  void init(std::span<double> state) const;
  /// Advances by dt to time t (the sample's time); `event` marks an event at this sample.
  /// Returns the phase in [0, 2 pi).
  double update(std::span<double> state, double t, bool event) const;
  /// Current rate estimate 2 pi / T [rad/s].
  double omega(std::span<const double> state) const;

 private:
  double omega0_;
};

}  // namespace sp::estimation
