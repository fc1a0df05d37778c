// The recorder: samples the requested signals every `every` seconds (first column t, one
// column per element). Phase-valued signals are wrapped to [0, 2 pi) on output. Values print
// with 17 significant digits ("%.17g"), so the file is exact and byte-identical across runs
// of the same build.
//
// Two modes. In memory (the default, for tests and benches): every row is kept and csv()
// returns the whole file. Streaming (stream_to): rows are buffered in chunks of a fixed number
// of rows (a flush interval of simulated time; at most kMaxBufferedValues values), then handed to a
// RowSink (signals.csv or signals.h5) and dropped, so memory stays bounded whatever the
// duration; a sink flush makes the rows readable by other processes and after a kill -9.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/plugin/signals.h"

namespace sp::io {

/// Where streamed rows go (engine/io/row_sinks.h: CSV, HDF5).
class RowSink {
 public:
  virtual ~RowSink() = default;
  /// Appends rows: times[r], values data[r * columns + c]. False and *error on failure.
  virtual bool write_rows(std::span<const double> times, std::span<const double> data, std::string* error) = 0;
  /// Makes what was written readable by another process (and kept after a kill -9).
  virtual bool flush(std::string* error) = 0;
  /// Last flush, fsync, close. Called once.
  virtual bool close(std::string* error) = 0;
  /// The file's name in the run directory ("signals.csv").
  virtual std::string file_name() const = 0;
  /// Bytes written so far, where a run can be continued from (-1: a format that cannot).
  virtual long bytes() const { return -1; }
};

class Recorder {
 public:
  struct Column {
    std::string name;   ///< "entity.signal" or "entity.signal[i]"
    int offset = 0;     ///< into the signal vector
    bool phase = false;
  };
  /// Rows buffered before a streaming recorder hands them to its sink, at most (values).
  static constexpr size_t kMaxBufferedValues = 1 << 20;

  explicit Recorder(std::vector<Column> columns) : columns_(std::move(columns)) {}

  /// Streams from now on: rows go to `sink` in chunks of `chunk_rows` rows (fewer when that
  /// many would exceed kMaxBufferedValues); `on_flush(rows written, time of the last row)` is
  /// called after each flush.
  void stream_to(std::unique_ptr<RowSink> sink, size_t chunk_rows,
                 std::function<void(size_t, double)> on_flush = {});
  /// The sink (null in memory).
  const RowSink* sink() const { return sink_.get(); }
  bool streaming() const { return sink_ != nullptr; }

  /// Appends one row at time t (streaming: flushes when the chunk is full).
  void sample(double t, std::span<const double> signals);
  const std::vector<Column>& columns() const { return columns_; }
  /// Rows recorded so far (streaming: written and buffered).
  size_t rows() const { return written_ + times_.size(); }
  /// Rows handed to the sink and flushed.
  size_t flushed_rows() const { return written_; }
  /// Value of column c at row r (as written: phases wrapped). In memory only.
  double value(size_t r, size_t c) const { return data_[r * columns_.size() + c]; }
  double time(size_t r) const { return times_[r]; }
  /// The rows held (in memory: all of them): times, and values row-major (rows x columns).
  std::span<const double> times() const { return times_; }
  std::span<const double> data() const { return data_; }
  /// Time of the last row recorded (0 before any).
  double last_time() const { return last_t_; }
  /// The whole CSV (in memory only).
  std::string csv() const;

  /// Streaming: hands the buffered rows to the sink and flushes it now.
  bool flush();
  /// Streaming: flushes and closes the sink. False (error()) on failure.
  bool finish();
  /// A write of the sink failed: the run should stop (error() names the file).
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }

  /// Resuming (checkpoints): forgets everything and counts `rows` rows as already written.
  void set_written(size_t rows, double last_t);

 private:
  std::vector<Column> columns_;
  std::vector<double> times_;
  std::vector<double> data_;
  std::unique_ptr<RowSink> sink_;
  size_t chunk_rows_ = 1;
  std::function<void(size_t, double)> on_flush_;
  size_t written_ = 0;
  double last_t_ = 0.0;
  std::string error_;
  bool closed_ = false;
};

/// Wraps an angle to [0, 2 pi).
double wrap_phase(double phi);

/// The CSV header line ("t,a.x,pg.phase\n") and rows as the recorder writes them.
std::string csv_header(const std::vector<Recorder::Column>& columns);
void append_csv_rows(std::string& out, std::span<const double> times, std::span<const double> data, size_t columns);

}  // namespace sp::io
