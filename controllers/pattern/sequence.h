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
};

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
/// non-uniform time, too few rows, and a sequence in which every column is constant. A single
/// constant column is kept (a joint held still is part of a style; see constant_channels).
bool load_sequence(const std::string& path, const SequenceOptions& opt, Sequence* out,
                   std::string* error);

/// Checks that every sequence has the same channels as the first; message names the file.
bool check_same_columns(const std::vector<Sequence>& data, std::string* error);

}  // namespace sp::pattern
