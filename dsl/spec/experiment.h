// The experiment block: how long, how finely, what to record, metrics, sweeps, stop rules.
#pragma once

#include <cstdint>
#include <limits>

#include "dsl/spec/common.h"

namespace sp::spec {

struct Metric {
  std::string name;
  std::string reducer = "mean";   ///< mean, rms, max, min, final, integral, mean_abs
  Expr expr;                      ///< the quantity reduced over time
  double from = 0.0;              ///< [s]
  double to = std::numeric_limits<double>::infinity();
  Span span;
};

struct Sweep {
  std::string param;              ///< a name that `--set` accepts
  std::vector<std::string> values;  ///< as text, checked like `--set` values
  std::vector<Span> value_spans;    ///< where each value is written
  Span span;
};

struct StopRule {
  Expr condition;                 ///< nonzero ends the run as "fell at t"
  std::string label;              ///< the condition's source text
  Span span;
};

struct Experiment {
  std::string name;
  double duration = 10.0;         ///< [s]
  double step = 0.5e-3;           ///< physics and control step [s]
  double record_every = 0.0;      ///< [s]; 0 = every step
  std::vector<std::string> record;  ///< signal names ("user.r_knee.angle", "pg.phase", "cop.*")
  std::vector<Metric> metrics;
  std::vector<Sweep> sweeps;
  std::vector<StopRule> fall;
  uint64_t seed = 1;
  Span span;
};

}  // namespace sp::spec
