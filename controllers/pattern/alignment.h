// Phase alignment of demonstrations (paper Eq. 20, NOTES.md item 7): each sequence's period
// T^s, its offset h^s by cross-correlation against the shortest-period sequence b (or at the
// first event when an event column is given), and one period resampled to C phases, so that
// row c of every aligned cycle is phase 2 pi c / C.
#pragma once

#include <vector>

#include "controllers/pattern/sequence.h"

namespace sp::pattern {

/// The aligned data set.
struct AlignedData {
  int samples = 0;                      ///< C, phases per cycle
  int reference = -1;                   ///< b, the shortest-period sequence
  std::vector<double> periods;          ///< T^s [samples]
  std::vector<double> offsets;          ///< h^s [samples], fractional
  std::vector<Eigen::MatrixXd> cycles;  ///< per sequence, C x D
  /// Plausibility warnings naming the file: a period that disagrees with the events by more
  /// than 3 %, a period outside 0.2-5 s (not a human gait cycle: time base?).
  std::vector<std::string> warnings;
};

/// Samples y (L x D) at the fractional indices start + c * period / C, c = 0..C-1, by linear
/// interpolation (C x D).
Eigen::MatrixXd resample_period(const Eigen::MatrixXd& y, double start, double period, int C);

/// The mean of the resampled cycles starting at start + k period, k = 0, 1, ..., over every
/// whole period in y (at least one). Less noise and cycle-to-cycle variation than one cycle.
Eigen::MatrixXd average_cycle(const Eigen::MatrixXd& y, double start, double period, int C);

/// Offset h in [0, period) whose resampled cycle has the largest inner product with `ref`
/// (C x D), refined below one sample.
double best_offset(const Eigen::MatrixXd& y, double period, const Eigen::MatrixXd& ref);

/// At most this many phases per cycle unless asked for more (GP cost grows as C^3).
inline constexpr int kMaxDefaultSamples = 200;

/// Aligns every sequence. With `use_events` and at least three events, a sequence's period
/// is the autocorrelation peak within [0.7, 1.4] x its median event interval (the events
/// bound the period: a long recording cannot be given a multiple). `samples` = 0 takes C = round(T^b) (NOTES.md item 7), capped at
/// kMaxDefaultSamples for finely sampled data. Uses each sequence's first
/// event (Sequence::events) as its offset when `use_events`. With `average_cycles`, each row
/// is the mean over all whole periods from the offset on (an extension; the paper takes one).
/// False + *error naming the file.
bool align(const std::vector<Sequence>& data, int samples, bool use_events, AlignedData* out,
           std::string* error, bool average_cycles = false);

}  // namespace sp::pattern
