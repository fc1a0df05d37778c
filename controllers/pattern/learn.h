// The learning pipeline (paper Sec. 2.1.2, Appendix 1): period and alignment of every
// demonstration, SVD into styles and bases, one GP per basis with hyperparameters by
// maximum marginal likelihood, and the model with its fast table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controllers/pattern/gp_fit.h"
#include "controllers/pattern/learned_model.h"
#include "controllers/pattern/sequence.h"

namespace sp::pattern {

/// Options of `stylephase learn`.
struct LearnOptions {
  double energy = 0.98;               ///< share of squared singular values kept (if styles = 0)
  int styles = 0;                     ///< J; 0 = chosen by energy
  std::vector<std::string> columns;   ///< channels read from the files; empty: all non-flag columns
  std::string units;                  ///< "deg"/"rad"; empty: as stated in the file
  std::string event_column;           ///< phase 0 at this column's first event (e.g. "r_hs")
  int restarts = 4;                   ///< GP hyperparameter restarts besides the first start
  int samples = 0;                    ///< C; 0 = the shortest period, rounded (NOTES.md item 7); <= kMaxSamples
  static constexpr int kMaxSamples = 1000;  ///< the GP fit costs O(C^3) per evaluation
  int table_points = 1024;            ///< phases of the fast table
  bool average_cycles = false;        ///< mean over all whole periods instead of one (extension)
  uint64_t seed = 1;                  ///< restart points
};

/// Per-sequence outcome of learning.
struct SequenceReport {
  std::string source;
  double period_samples = 0.0;        ///< T^s
  double period_s = 0.0;              ///< T^s dt [s]
  double offset_samples = 0.0;        ///< h^s
  Eigen::VectorXd style;              ///< w^s (size J)
  double rmse = 0.0;                  ///< |Y_a^s - F w^s| RMS over phases and channels [rad]
};

/// What learning found, for printing and tests.
struct LearnReport {
  int samples = 0;                    ///< C
  int reference = -1;                 ///< index of the shortest-period sequence b
  int styles = 0;                     ///< J
  Eigen::VectorXd energy;             ///< share per component (all of them)
  double energy_kept = 0.0;
  std::vector<GpFitResult> hyper;     ///< per basis
  std::vector<SequenceReport> sequences;
  std::vector<std::string> warnings;  ///< plausibility warnings of the alignment (file named)
};

/// Reads demonstration files or run directories with the options' columns, units and event.
/// Fails naming the file (and column) of the first bad one.
bool load_sequences(const std::vector<std::string>& paths, const LearnOptions& opt,
                    std::vector<Sequence>* out, std::string* error);

/// Learns the model from sequences with identical columns. Empty + *error on bad data.
std::optional<LearnedModel> learn(const std::vector<Sequence>& data, const LearnOptions& opt,
                                  LearnReport* report, std::string* error);

}  // namespace sp::pattern
