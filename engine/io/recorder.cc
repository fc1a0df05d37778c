#include "engine/io/recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace sp::io {

double wrap_phase(double phi) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double w = std::fmod(phi, two_pi);
  if (w < 0) w += two_pi;
  if (w >= two_pi) w = 0.0;   // fmod of a tiny negative can round up to 2 pi
  return w;
}

void Recorder::stream_to(std::unique_ptr<RowSink> sink, size_t chunk_rows, std::function<void(size_t, double)> on_flush) {
  sink_ = std::move(sink);
  chunk_rows_ = std::max<size_t>(1, std::min(chunk_rows, kMaxBufferedValues / std::max<size_t>(1, columns_.size() + 1)));
  on_flush_ = std::move(on_flush);
}

void Recorder::sample(double t, std::span<const double> signals) {
  times_.push_back(t);
  for (const auto& c : columns_) {
    double v = signals[c.offset];
    data_.push_back(c.phase ? wrap_phase(v) : v);
  }
  last_t_ = t;
  if (!sink_ || failed()) return;
  if (times_.size() >= chunk_rows_) flush();
}

bool Recorder::flush() {
  if (!sink_ || failed() || closed_) return !failed();
  if (!times_.empty()) {
    if (!sink_->write_rows(times_, data_, &error_) || !sink_->flush(&error_)) {
      if (error_.empty()) error_ = "cannot write " + sink_->file_name();
      return false;
    }
    written_ += times_.size();
    times_.clear();
    data_.clear();
  }
  if (on_flush_) on_flush_(written_, last_t_);
  return true;
}

bool Recorder::finish() {
  if (!sink_ || closed_) return !failed();
  const bool ok = flush();
  closed_ = true;
  std::string err;
  if (!sink_->close(&err) && ok) {
    error_ = err.empty() ? "cannot close " + sink_->file_name() : err;
    return false;
  }
  return ok;
}

void Recorder::set_written(size_t rows, double last_t) {
  times_.clear();
  data_.clear();
  written_ = rows;
  last_t_ = last_t;
}

static void append_number(std::string& out, double v) {
  char buf[40];
  int n = std::snprintf(buf, sizeof buf, "%.17g", v);
  out.append(buf, n);
}

std::string csv_header(const std::vector<Recorder::Column>& columns) {
  std::string out = "t";
  for (const auto& c : columns) {
    out += ',';
    out += c.name;
  }
  out += '\n';
  return out;
}

void append_csv_rows(std::string& out, std::span<const double> times, std::span<const double> data, size_t nc) {
  out.reserve(out.size() + times.size() * (nc + 1) * 20);
  for (size_t r = 0; r < times.size(); ++r) {
    append_number(out, times[r]);
    for (size_t c = 0; c < nc; ++c) {
      out += ',';
      append_number(out, data[r * nc + c]);
    }
    out += '\n';
  }
}

std::string Recorder::csv() const {
  std::string out = csv_header(columns_);
  append_csv_rows(out, times_, data_, columns_.size());
  return out;
}

}  // namespace sp::io
