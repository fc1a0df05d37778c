// The recorder: samples the requested signals every `every` seconds into memory and
// writes signals.csv (first column t, one column per element). Phase-valued signals are
// wrapped to [0, 2 pi) on output. Values print with 17 significant digits ("%.17g"), so the
// file is exact and byte-identical across runs of the same build.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/plugin/signals.h"

namespace sp::io {

class Recorder {
 public:
  struct Column {
    std::string name;   ///< "entity.signal" or "entity.signal[i]"
    int offset = 0;     ///< into the signal vector
    bool phase = false;
  };
  explicit Recorder(std::vector<Column> columns) : columns_(std::move(columns)) {}

  /// Appends one row at time t.
  void sample(double t, std::span<const double> signals);
  const std::vector<Column>& columns() const { return columns_; }
  size_t rows() const { return times_.size(); }
  /// Value of column c at row r (as written: phases wrapped).
  double value(size_t r, size_t c) const { return data_[r * columns_.size() + c]; }
  double time(size_t r) const { return times_[r]; }
  std::string csv() const;

 private:
  std::vector<Column> columns_;
  std::vector<double> times_;
  std::vector<double> data_;
};

/// Wraps an angle to [0, 2 pi).
double wrap_phase(double phi);

}  // namespace sp::io
