// The fixed-step run loop. The order of one step is written down once, in run_loop.cc.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/io/recorder.h"
#include "engine/run/state.h"

namespace sp::run {

struct Outcome {
  /// Interrupted: stopped by request_stop() (SIGTERM, SIGINT, SIGHUP) at the end of a step.
  enum class Kind { Completed, Fell, Diverged, Error, Interrupted };
  Kind kind = Kind::Completed;
  double t = 0.0;            ///< when it fell / diverged / was interrupted
  std::string message;       ///< the stop rule, or what diverged (body, quantity)
  spec::Span span;           ///< scene location of the stop rule or failing element, if known
  int signal = 0;            ///< Interrupted: the signal that asked for the stop (0: none named)
  bool complete() const { return kind == Kind::Completed || kind == Kind::Fell; }
  /// "completed", "fell at 3.2000 s (robot.base.height < 0.5 m)", "interrupted at 3.2000 s by signal 15", ...
  std::string describe() const;
};

struct MetricValue {
  std::string name;
  double value = 0.0;        ///< NaN when not defined
  bool defined = false;      ///< false when the window held no sample (or no whole step, for mean/rms/integral)
  /// NotReached: the run ended (fell, diverged, or its duration is shorter) before the window's
  /// start; Partial: it ended inside the window; Complete: it covered the window (up to the
  /// experiment's end when the window reaches past it).
  enum class Window { Complete, Partial, NotReached };
  Window window = Window::NotReached;
  long samples = 0;          ///< states sampled inside the window
  static const char* window_name(Window w) {
    return w == Window::Complete ? "complete" : w == Window::Partial ? "partial" : "not_reached";
  }
};

struct RunResult {
  Outcome outcome;
  std::vector<MetricValue> metrics;
  double wall_time = 0.0;    ///< [s]
};

/// What a run in progress holds beyond its State: the metrics' accumulators (kAccumulatorSize
/// doubles each) and the event latches of metrics and stop rules. With the State, a checkpoint.
struct RunProgress {
  static constexpr size_t kAccumulatorSize = 9;
  std::vector<double> accumulators;
  std::vector<std::vector<double>> metric_latches, stop_latches;
};

/// Checkpoints (docs/long-runs.md): `checkpoint` is called at the start of every step k > the
/// first with k % checkpoint_every == 0, and at the step where a stop request ends the run,
/// with the state then (world and network saved into it) and the progress; returning false
/// (with *error) ends the run with an error. `resume`: the progress saved with the state the
/// run starts from (else a run starts with empty accumulators).
struct RunHooks {
  long checkpoint_every = 0;   ///< [steps]; 0: only when interrupted
  std::function<bool(const State&, const RunProgress&, std::string* error)> checkpoint;
  const RunProgress* resume = nullptr;
};

/// A run advanced step by step: run() drives one to its end; the Python module's Simulation
/// steps one from outside, setting external inputs in the state between steps. A step is
/// observe() (stages 1-4 of run_loop.cc at the state's time t: sensors, estimators,
/// controllers, the recorder, stop rules, metrics) then advance() (stage 5: the network and the
/// world to t + dt, the state's step counting up). After observe() every signal is the value at t.
class Stepper {
 public:
  Stepper(const Model& model, State& state, io::Recorder& recorder, const RunHooks* hooks = nullptr);
  ~Stepper();
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;
  /// False when the run ends at this step (its duration, a stop rule, an error, a stop request).
  bool observe();
  /// False when the run diverged.
  bool advance();
  /// True once observe() or advance() returned false.
  bool ended() const;
  /// The outcome and the metrics; saves the world and the network into the state. Once; a run
  /// not ended is "interrupted" at the state's time (its metrics over the steps taken).
  RunResult finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs `model` from `state` until the experiment's duration, a stop rule or a failure.
/// `state` is advanced in place; `recorder` receives the recorded rows.
RunResult run(const Model& model, State& state, io::Recorder& recorder, const RunHooks* hooks = nullptr);

/// Asks every run of this process to end at its next step with Kind::Interrupted (a signal
/// handler may call it: lock-free atomic stores). Used for SIGTERM, SIGINT and SIGHUP; `signal`
/// is named in the outcome.
void request_stop(int signal = 0);
bool stop_requested();
int stop_signal();   ///< the signal given to request_stop (0: none)
/// Forgets a stop request (tests that interrupt a run and then run another).
void clear_stop_request();

/// The recorder's columns for a model.
io::Recorder make_recorder(const Model& model);

}  // namespace sp::run
