// A checked scalar expression (spec::Expr) compiled once into a flat tape that is evaluated
// without allocation or re-parsing: gains, schedules, custom-oscillator right-hand sides,
// fall conditions and metrics. Forward-mode derivatives along the same tape give exact
// Jacobian entries for implicit integrators.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dsl/spec/common.h"
#include "engine/plugin/node.h"

namespace sp::expr {

/// Everything an evaluation reads. Pointers may be null when the expression does not use
/// that kind of value (e.g. no locals outside custom oscillators).
struct Env {
  double t = 0.0;                                  ///< simulation time [s]
  const double* signals = nullptr;                 ///< the whole signal vector
  const engine::SignalSlot* inputs = nullptr;      ///< resolved InputIds -> slots (null: signals read 0)
  const double* locals = nullptr;                  ///< custom-oscillator states, params, inputs
  const double* latches = nullptr;                 ///< event states (0 or 1), latch_count() of them
};

/// How names inside an expression are resolved while compiling.
struct Names {
  /// Signal name -> InputId (e.g. via BuildContext::input); nullopt makes it an error.
  std::function<std::optional<engine::InputId>(const std::string&, const spec::Span&)> signal;
  /// Local name (custom oscillator state/param/input) -> index into Env::locals.
  std::function<std::optional<int>(const std::string&)> local;
};

/// Called for every error found while compiling (unknown name, bad arity, ...).
using ErrorFn = std::function<void(const spec::Span&, const std::string&)>;

/// One instruction of the tape; its result is the value slot of the same index.
struct Instr {
  enum class Code : unsigned char {
    Const, Time, Signal, Local, Latch,
    Neg, Add, Sub, Mul, Div, Pow, PowInt,
    Lt, Le, Gt, Ge, Eq, Ne, And, Or, Not, If,
    Sin, Cos, Tan, Exp, Log, Sqrt, Abs, Tanh, Floor, Wrap, Sign, Asin, Acos, Atan,
    Atan2, Min, Max, Clamp, Piecewise, Steps,
  };
  Code code = Code::Const;
  int a = -1, b = -1, c = -1;  ///< argument slots (earlier instructions)
  int index = -1;              ///< signal InputId, local index, latch number, table, exponent
  double k = 0.0;              ///< Const value
};

/// An immutable compiled expression. Evaluation is const and allocation-free for tapes of
/// up to kStackSlots instructions (longer tapes use a per-thread buffer).
class CompiledExpr {
 public:
  /// A constant expression (the default is 0).
  explicit CompiledExpr(double value = 0.0);

  /// The value at `env`.
  double eval(const Env& env) const;
  /// The value and its derivative with respect to local `wrt` (forward mode).
  double eval_with_derivative(const Env& env, int wrt, double* derivative) const;
  /// Sets every latch whose condition is nonzero at `env` (called once per co-simulation
  /// step, so events switch at step boundaries). `latches` has latch_count() entries.
  void update_latches(const Env& env, std::span<double> latches) const;

  bool is_constant() const { return tape_.size() == 1 && tape_[0].code == Instr::Code::Const; }
  /// The value of a constant expression.
  double constant_value() const { return tape_.back().k; }
  bool uses_time() const { return uses_time_; }
  /// Whether the value may jump (steps, events, comparisons, if, floor, sign, wrap): such
  /// expressions of time are sampled once per co-simulation step by the network.
  bool is_discontinuous() const;
  bool uses_signals() const { return uses_signals_; }
  /// Whether the value may depend on local `i` (used to skip zero Jacobian entries).
  bool uses_local(int i) const;
  int latch_count() const { return latch_count_; }
  int size() const { return static_cast<int>(tape_.size()); }
  const std::vector<Instr>& tape() const { return tape_; }

  /// Largest tape evaluated on the stack.
  static constexpr int kStackSlots = 96;

 private:
  friend class Compiler;
  std::vector<Instr> tape_;
  std::vector<std::vector<std::pair<double, double>>> tables_;
  std::vector<int> locals_used_;
  int latch_count_ = 0;
  bool uses_time_ = false, uses_signals_ = false;

  void run(const Env& env, double* v) const;
  void run_dual(const Env& env, int wrt, double* v, double* d) const;
};

/// Compiles `e`; errors go to `on_error` and the result is then a NaN constant.
CompiledExpr compile(const spec::Expr& e, const Names& names, const ErrorFn& on_error);

/// Wraps an angle to [-pi, pi) (the language's `wrap`).
double wrap_angle(double x);

}  // namespace sp::expr
