// One demonstration: a sampled multi-joint trajectory in radians, loaded from a CSV file (a
// time column, then named joint columns) or from a run directory (its signals.csv).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace sp::pattern {

/// A demonstration sequence, uniform sampling, SI units.
struct Sequence {
  std::string source;                 ///< file it came from (messages, provenance)
  std::vector<std::string> columns;   ///< channel names, size D
  double dt = 0.0;                    ///< sample interval [s]
  Eigen::MatrixXd y;                  ///< L x D joint angles [rad]
  std::vector<int> events;            ///< sample indices where the event column is nonzero
  std::vector<int> lines;             ///< 1-based file line of every sample (messages)
  /// Plausibility warnings found while loading (units, time base, event spacing), each
  /// naming the file and the column; the caller prints them.
  std::vector<std::string> warnings;
};

/// Median spacing of the events [samples]; 0 with fewer than two events.
double median_event_interval(const Sequence& s);

/// Per channel of `s`: true if it is held at one value over the whole sequence (a joint held
/// still in a style, which the pattern keeps holding).
std::vector<bool> constant_channels(const Sequence& s);

/// How to read demonstrations.
struct SequenceOptions {
  std::vector<std::string> columns;   ///< channels to use; empty: every non-time, non-flag column
  std::string units;                  ///< "deg" or "rad"; empty: as stated in the file
  std::string event_column;           ///< e.g. "r_hs": phase 0 at its nonzero samples
};

/// Loads one sequence. The first column is time (uniform, increasing). Fails with a message
/// naming the file and column for: unknown columns, unknown or conflicting units, NaN,
/// non-uniform time (the first step off the median step, by its line), too few rows, a
/// sequence in which every column is constant, events on adjacent samples (a contact flag,
/// not an event), and, for columns picked automatically (no `columns`), values beyond a full
/// turn (2 pi rad: not a joint angle, e.g. a force). A single constant column is kept (a
/// joint held still is part of a style; see constant_channels). Warnings (Sequence::warnings)
/// for: a named column beyond a full turn, a column in deg that moves less than 2.5 deg while
/// another moves more than 10 (or every column less than 2 deg: rad read as deg?), a sampling
/// interval of 0.1 s or more (frame numbers or milliseconds as time?), and event intervals
/// off the median by more than 40 % (a missed or extra event).
bool load_sequence(const std::string& path, const SequenceOptions& opt, Sequence* out,
                   std::string* error);

/// Checks that every sequence has the same channels as the first; message names the file.
bool check_same_columns(const std::vector<Sequence>& data, std::string* error);

}  // namespace sp::pattern
