// The pieces a network is made of: a Block is one oscillator or style adapter owning a
// slice of the state vector; a Param is a gain/frequency/offset that may be constant,
// scheduled, an expression or event-switched; a Source is an input read either from the
// state vector (another block of this network) or from a value held over the step.
#pragma once

#include <string>
#include <vector>

#include "engine/expr/expr.h"
#include "engine/network/network.h"

namespace sp::network {

/// What a right-hand side reads: time, the whole state, held inputs, the signals (for
/// expressions) and event latches. Built by NetworkSim for each callback.
struct RhsEnv {
  double t = 0.0;
  double t_step = 0.0;   ///< start of the current co-simulation step (discontinuous gains)
  const double* y = nullptr;
  const double* held = nullptr;
  const double* signals = nullptr;
  const engine::SignalSlot* inputs = nullptr;
  const double* latches = nullptr;
};

/// A scalar parameter: a constant is read without evaluating anything.
struct Param {
  expr::CompiledExpr expr;
  double constant = 0.0;
  bool is_const = true;
  int latch_offset = 0;   ///< first latch of this expression in the sim's latch vector
  bool held = false;      ///< discontinuous: sampled at the step start and held, like inputs

  double value(const RhsEnv& e) const {
    if (is_const) return constant;
    return expr.eval(expr::Env{held ? e.t_step : e.t, e.signals, e.inputs, nullptr, e.latches + latch_offset});
  }
  /// The value of an expression over locals (custom-oscillator right-hand sides).
  double value(const RhsEnv& e, const double* locals) const {
    if (is_const) return constant;
    return expr.eval(expr::Env{e.t, e.signals, e.inputs, locals, e.latches + latch_offset});
  }
  /// Its derivative with respect to local `wrt`.
  double derivative(const RhsEnv& e, const double* locals, int wrt) const {
    if (is_const || !expr.uses_local(wrt)) return 0.0;
    double d = 0.0;
    expr.eval_with_derivative(expr::Env{e.t, e.signals, e.inputs, locals, e.latches + latch_offset}, wrt, &d);
    return d;
  }
};

/// Accumulates Jacobian entries d ydot[row] / d y[col] (global indices) into a dense
/// column-major matrix.
struct JacobianSink {
  double* J = nullptr;
  int n = 0;
  void add(int row, int col, double v) const { J[row + col * n] += v; }
};

class Block;

/// An input value: element `state` of the state vector, output `output` of block `from`
/// computed from the current state vector (an output that is a function of that block's
/// states), or element `held` of the held inputs.
struct Source {
  int state = -1;
  int held = -1;
  const Block* from = nullptr;
  int output = -1;
  inline double value(const RhsEnv& e, int k = 0) const;
  /// Read from the state vector (a state, or an output computed from states).
  bool internal() const { return state >= 0 || from; }
  /// Adds `d` times d(this input)/dy into Jacobian row `row` (nothing for a held input).
  inline void add_jacobian(const RhsEnv& e, int row, double d, const JacobianSink& J) const;
};

/// Turns scene names into Sources and Params while compiling (engine/network/linker.cc).
class Linker {
 public:
  virtual ~Linker() = default;
  /// A scalar input (a phase or any scalar signal); internal when another block owns it.
  virtual Source scalar(const std::string& signal, const spec::Span& span) = 0;
  /// A vector input of `size` doubles (a style); internal when another block owns it.
  virtual Source vector(const std::string& signal, int size, const spec::Span& span) = 0;
  /// Compiles a parameter expression (time, signals, schedules, events allowed).
  /// `locals` resolves names local to a custom oscillator type.
  virtual Param param(const spec::Expr& e, const std::string& what,
                      const std::function<std::optional<int>(const std::string&)>& locals = {}) = 0;
  virtual engine::BuildContext& ctx() = 0;
};

/// One oscillator or style adapter. Immutable after compile; state lives in the sim.
class Block {
 public:
  virtual ~Block() = default;
  std::string name;     ///< scene name (errors and outputs)
  spec::Span span;      ///< where the scene declared it
  int offset = 0;       ///< first state element
  int size = 0;         ///< number of state elements

  /// Declares outputs and resolves inputs, once every block's layout is known.
  virtual void connect(Linker& link) = 0;
  /// Writes this block's initial state at y[offset ...].
  virtual void initial(double* y) const = 0;
  /// Writes ydot[offset ...]; returns 0, or nonzero with *error set (never throws).
  virtual int rhs(const RhsEnv& e, double* ydot, std::string* error) const = 0;
  /// Whether jacobian() is available (otherwise implicit methods use difference quotients).
  virtual bool has_jacobian() const { return false; }
  /// Adds d ydot / d y entries of this block's rows.
  virtual void jacobian(const RhsEnv& e, const JacobianSink& J) const {}
  /// Stiff blocks go to the implicit part of an ImEx method.
  virtual bool stiff() const { return false; }
  /// Writes outputs; `unwrap` holds unwrap_count() counters for wrapped phase outputs.
  virtual void publish(const RhsEnv& e, double* signals, double* unwrap) const = 0;
  /// Counters this block needs to unwrap phases computed by atan2-like expressions.
  virtual int unwrap_count() const { return 0; }
  int unwrap_offset = 0;
  /// Signals whose values live in this block's state: (name, first element, size).
  struct StateSignal { std::string name; int element; int size; };
  std::vector<StateSignal> state_signals;
  /// Scalar outputs that are functions of this block's states (and of t and its parameters,
  /// not of its inputs): other blocks read them through computed_value at the integrator's
  /// state, exactly like states, instead of holding them over the step. (name, index).
  struct ComputedSignal { std::string name; int index; };
  std::vector<ComputedSignal> computed_signals;
  /// The value of computed signal `index` at e.t and e.y.
  virtual double computed_value(const RhsEnv& e, int index) const { return 0.0; }
  /// Adds `scale` * d(computed signal `index`)/dy into Jacobian row `row`.
  virtual void computed_jacobian(const RhsEnv& e, int index, int row, double scale, const JacobianSink& J) const {}
};

double Source::value(const RhsEnv& e, int k) const {
  return state >= 0 ? e.y[state + k] : from ? from->computed_value(e, output) : e.held[held + k];
}
void Source::add_jacobian(const RhsEnv& e, int row, double d, const JacobianSink& J) const {
  if (d == 0.0) return;
  if (state >= 0) J.add(row, state, d);
  else if (from) from->computed_jacobian(e, output, row, d, J);
}

/// Makes the block for one spec::Oscillator of a built-in kind; null if the kind is not
/// built in. Errors (bad parameters) go to ctx.error.
std::unique_ptr<Block> make_builtin_block(const spec::Oscillator&, engine::BuildContext&);
/// The block of a style adapter of dimension `dim` with initial style `initial`.
std::unique_ptr<Block> make_style_block(const spec::Style&, int dim, std::vector<double> initial);
/// The block of an oscillator whose kind is a custom equation type of the scene.
std::unique_ptr<Block> make_custom_block(const spec::Oscillator&, const spec::CustomType&,
                                         engine::BuildContext&);
/// The block of an oscillator whose kind a loaded plugin registered; null if none did.
std::unique_ptr<Block> make_plugin_block(const spec::Oscillator&, engine::BuildContext&);

/// Unwraps a wrapped angle against the previous unwrapped value (for published phases).
double unwrap_next(double previous, double wrapped);

}  // namespace sp::network
