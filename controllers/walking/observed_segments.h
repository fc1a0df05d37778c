// The schedule of a synthetic observed walker: K segments, each with a style and a speed,
// switched at given times; the phase is continuous (integrated exactly, piecewise linear)
// and the style blends linearly from the previous segment's over `blend` seconds.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace sp::walking {

class ObservedSegments {
 public:
  /// The observed state at one time.
  struct Sample {
    double phase = 0.0;       ///< unwrapped [rad]
    double omega = 0.0;       ///< [rad/s]
    Eigen::VectorXd style;
    int segment = 0;
  };
  /// Checks and builds: styles.size() == omegas.size() == switch_at.size() + 1 (or one omega
  /// for all), switch times increasing and positive, blend >= 0. False + *error otherwise.
  static bool make(std::vector<Eigen::VectorXd> styles, std::vector<double> omegas,
                   std::vector<double> switch_at, double blend, double phase0,
                   ObservedSegments* out, std::string* error);
  /// The state at time t >= 0.
  Sample at(double t) const;
  int segments() const { return static_cast<int>(styles_.size()); }

 private:
  std::vector<Eigen::VectorXd> styles_;
  std::vector<double> omegas_, starts_, phase_at_start_;
  double blend_ = 0.0;
};

}  // namespace sp::walking
