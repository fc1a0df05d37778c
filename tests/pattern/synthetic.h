// Synthetic periodic demonstrations for the pattern tests: known periods, offsets and styles.
#pragma once

#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>

#include "controllers/pattern/sequence.h"

namespace sp::pattern::testing {

/// A file name in the temporary directory unique to this process (ctest runs tests in
/// parallel processes).
/// The files live in one directory per process, removed when the test program exits.
inline std::string temp_path(const std::string& name) {
  struct Dir {
    std::filesystem::path path;
    Dir() : path(std::filesystem::temp_directory_path() / ("sp_pattern_test_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return (dir.path / name).string();
}

/// Channel d of a style-s pattern at phase phi: a fundamental plus harmonics whose mix
/// depends on the style, so the cycles span a few styles.
inline double synthetic_channel(int d, double phi, double style_a, double style_b) {
  return (0.3 + 0.05 * d) * std::sin(phi + 0.4 * d) + style_a * 0.2 * std::cos(2 * phi + d) +
         style_b * 0.1 * std::sin(3 * phi - 0.3 * d) + 0.1 * d;
}

/// A sequence of L samples (dt = 0.01 s) with period T samples and phase 0 at sample h.
inline Sequence make_sequence(int L, double T, double h, int D, double a, double b,
                              double noise, uint64_t seed, const std::string& name) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  Sequence s;
  s.source = name;
  s.dt = 0.01;
  s.y.resize(L, D);
  for (int d = 0; d < D; ++d) s.columns.push_back("j" + std::to_string(d));
  for (int i = 0; i < L; ++i) {
    double phi = 2 * std::numbers::pi * (i - h) / T;
    for (int d = 0; d < D; ++d) s.y(i, d) = synthetic_channel(d, phi, a, b) + (noise > 0 ? n(rng) : 0.0);
  }
  for (double e = h; e < L; e += T) s.events.push_back(static_cast<int>(std::lround(e)));
  return s;
}

}  // namespace sp::pattern::testing
