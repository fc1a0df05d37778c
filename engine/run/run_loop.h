// The fixed-step run loop. The order of one step is written down once, in run_loop.cc.
#pragma once

#include <string>

#include "engine/io/recorder.h"
#include "engine/run/state.h"

namespace sp::run {

struct Outcome {
  enum class Kind { Completed, Fell, Diverged, Error };
  Kind kind = Kind::Completed;
  double t = 0.0;            ///< when it fell / diverged
  std::string message;       ///< the stop rule, or what diverged (body, quantity)
  spec::Span span;           ///< scene location of the stop rule or failing element, if known
  bool complete() const { return kind == Kind::Completed || kind == Kind::Fell; }
  std::string describe() const;   ///< "completed", "fell at 3.2 s (robot.base.height < 0.5 m)", ...
};

struct MetricValue {
  std::string name;
  double value = 0.0;
  bool defined = false;      ///< false when the window held no sample
};

struct RunResult {
  Outcome outcome;
  std::vector<MetricValue> metrics;
  double wall_time = 0.0;    ///< [s]
};

/// Runs `model` from `state` until the experiment's duration, a stop rule or a failure.
/// `state` is advanced in place; `recorder` receives the recorded rows.
RunResult run(const Model& model, State& state, io::Recorder& recorder);

/// Asks every run of this process to end at its next step with Kind::Error "interrupted"
/// (a signal handler may call it: one lock-free atomic store). Used for SIGTERM.
void request_stop();
bool stop_requested();

/// The recorder's columns for a model.
io::Recorder make_recorder(const Model& model);

}  // namespace sp::run
