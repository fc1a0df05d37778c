// Plain value types shared by every part of the checked scene (the Spec): source spans,
// small vectors and matrices, and the unit-free expression tree. SI units throughout.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sp::spec {

/// Where a spec object came from in the scene text (1-based line and column, end inclusive).
/// Every spec object keeps one so that errors found while compiling or running can point
/// back at the scene text.
struct Span {
  std::string file;  ///< path as the user wrote it on the command line or in `import`
  int line = 0;
  int col = 0;
  int end_line = 0;
  int end_col = 0;
  bool valid() const { return line > 0; }
};

using Vec3 = std::array<double, 3>;
/// Row-major 3x3 matrix.
using Mat3 = std::array<double, 9>;

inline Mat3 diag3(double a, double b, double c) { return {a, 0, 0, 0, b, 0, 0, 0, c}; }
inline Mat3 scalar3(double a) { return diag3(a, a, a); }

/// A scalar expression after checking: constants are in SI units, names are resolved to
/// one of the kinds below. The engine compiles it once into a fast evaluator
/// (engine/expr); it is never re-parsed while running.
struct Expr {
  enum class Op {
    Const,      ///< value
    Time,       ///< simulation time t [s]
    Signal,     ///< a signal of the run (name = "entity.signal" or "entity.signal[i]")
    Local,      ///< a name local to a custom oscillator: state, parameter or input (name)
    Neg, Add, Sub, Mul, Div, Pow,
    Lt, Le, Gt, Ge, Eq, Ne, And, Or, Not,
    If,         ///< args: cond, then, else
    Call,       ///< name = function (sin cos tan exp log sqrt abs atan2 min max tanh floor wrap clamp sign)
    Piecewise,  ///< piecewise-linear in args[0] (usually Time) through table (x, y); held flat outside
    Steps,      ///< step function of args[0]: y of the last x <= arg; table[0].y before the first
    Latch,      ///< 0 until args[0] first becomes nonzero, 1 from then on (an event)
  };
  Op op = Op::Const;
  double value = 0.0;
  std::string name;
  std::vector<Expr> args;
  std::vector<std::pair<double, double>> table;
  Span span;

  static Expr constant(double v, Span s = {}) {
    Expr e;
    e.value = v;
    e.span = std::move(s);
    return e;
  }
  bool is_const() const { return op == Op::Const; }
};

}  // namespace sp::spec
