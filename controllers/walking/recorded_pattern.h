// A periodic joint pattern taken from a recorded walk: the samples of a recording (time,
// phase, joint values) binned by their phase over one cycle and averaged, then evaluated at
// any phase by periodic cubic (Catmull-Rom) interpolation. The simulated user of Sec. 4.4
// replays such recordings as its *intended* motion (controllers/walking/recorded_pattern_node.cc).
#pragma once

#include <string>
#include <vector>

#include "controllers/pattern/csv.h"

namespace sp::walking {

/// What to take from a recording.
struct RecordingSelection {
  std::string time_column = "t";
  std::string phase_column = "walker.phase";
  std::string prefix = "walker.y";   ///< joint columns prefix[0], prefix[1], ...
  double from = 0.0;                 ///< [s] first sample used (the steady part)
  double to = 1e300;                 ///< [s] last sample used
  int bins = 100;                    ///< samples of the cycle
};

/// One cycle of a pattern: values[k][j] at phase 2 pi (k + 0.5) / bins.
class CyclePattern {
 public:
  /// Builds the cycle from a parsed recording. False + *error (naming the file, and the
  /// line for bad values) when columns are missing, values are not finite, or a phase bin
  /// has no sample (the recording covers too little of the cycle).
  static bool from_recording(const pattern::CsvTable& table, const RecordingSelection& sel,
                             CyclePattern* out, std::string* error);
  int size() const { return joints_; }
  int bins() const { return static_cast<int>(values_.size()); }
  /// The pattern at phase phi (any real number; 2 pi periodic) into y (size() values).
  void eval(double phi, double* y) const;
  /// y = (1 - g) from(phi) + g this(phi), without a buffer; `from` has the same size and bins.
  void eval_blend(double phi, const CyclePattern& from, double g, double* y) const;

 private:
  /// The four bins and Catmull-Rom weights of phase phi.
  struct Stencil {
    int k[4];
    double w[4];
  };
  Stencil stencil(double phi) const;
  double value(const Stencil& st, int j) const;

  int joints_ = 0;
  std::vector<std::vector<double>> values_;
};

}  // namespace sp::walking
