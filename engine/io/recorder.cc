#include "engine/io/recorder.h"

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

void Recorder::sample(double t, std::span<const double> signals) {
  times_.push_back(t);
  for (const auto& c : columns_) {
    double v = signals[c.offset];
    data_.push_back(c.phase ? wrap_phase(v) : v);
  }
}

static void append_number(std::string& out, double v) {
  char buf[40];
  int n = std::snprintf(buf, sizeof buf, "%.17g", v);
  out.append(buf, n);
}

std::string Recorder::csv() const {
  std::string out = "t";
  for (const auto& c : columns_) {
    out += ',';
    out += c.name;
  }
  out += '\n';
  const size_t nc = columns_.size();
  out.reserve(out.size() + times_.size() * (nc + 1) * 20);
  for (size_t r = 0; r < times_.size(); ++r) {
    append_number(out, times_[r]);
    for (size_t c = 0; c < nc; ++c) {
      out += ',';
      append_number(out, data_[r * nc + c]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace sp::io
