// Phase-accuracy metrics for recorded data: the true phase interpolated between events
// (heel strikes), wrapped phase differences, RMSE in % of the gait cycle and the time to
// converge. Used by `stylephase estimate --truth` and the real-data table.
#pragma once

#include <optional>
#include <vector>

namespace sp::estimation {

/// a - b wrapped to [-pi, pi).
double phase_difference(double a, double b);

/// True phase at every sample from event flags (nonzero = event at that sample): 0 at an
/// event, rising linearly to 2 pi at the next. NaN before the first and after the last event.
std::vector<double> phase_from_events(const std::vector<double>& t, const std::vector<double>& flags);

/// Times of the events (samples with a nonzero flag).
std::vector<double> event_times(const std::vector<double>& t, const std::vector<double>& flags);

struct PhaseAccuracy {
  double rmse_percent = 0.0;    ///< RMSE of the wrapped error after `from`, % of the cycle
  double max_percent = 0.0;     ///< largest |error| after `from`, % of the cycle
  double mean_percent = 0.0;    ///< mean signed error after `from` (an offset), % of the cycle
  int samples = 0;              ///< samples that entered the RMSE
  std::optional<double> converge_time;  ///< first time after which |error| < threshold stays; none if never
};

/// Compares the estimated phase with the truth (NaN truth samples are skipped) from time
/// `from` on; the convergence time uses |error| < threshold_percent over the whole record.
PhaseAccuracy phase_accuracy(const std::vector<double>& t, const std::vector<double>& estimate,
                             const std::vector<double>& truth, double from,
                             double threshold_percent = 10.0);

}  // namespace sp::estimation
