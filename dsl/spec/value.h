// Parameter values of sensors, estimators, controllers and oscillators, and the physical
// dimension that the checker verifies them against.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "dsl/spec/common.h"

namespace sp::spec {

/// Physical dimension as exponents of metre, kilogram, second (angles are dimensionless,
/// so `rad/s` is 1/s). The checker converts every quantity to SI and compares Dims.
struct Dim {
  int8_t m = 0, kg = 0, s = 0;
  friend bool operator==(const Dim&, const Dim&) = default;
  Dim operator*(const Dim& o) const { return {int8_t(m + o.m), int8_t(kg + o.kg), int8_t(s + o.s)}; }
  Dim operator/(const Dim& o) const { return {int8_t(m - o.m), int8_t(kg - o.kg), int8_t(s - o.s)}; }
  static Dim none() { return {}; }
};

// Common dimensions, named for readability in schemas.
namespace dims {
inline constexpr Dim none{0, 0, 0};
inline constexpr Dim length{1, 0, 0};
inline constexpr Dim mass{0, 1, 0};
inline constexpr Dim time{0, 0, 1};
inline constexpr Dim frequency{0, 0, -1};          // rad/s, Hz, 1/s
inline constexpr Dim force{1, 1, -2};              // N
inline constexpr Dim torque{2, 1, -2};             // N m (per rad)
inline constexpr Dim stiffness_lin{0, 1, -2};      // N/m
inline constexpr Dim damping_lin{0, 1, -1};        // N s/m
inline constexpr Dim stiffness_rot{2, 1, -2};      // N m/rad
inline constexpr Dim damping_rot{2, 1, -1};        // N m s/rad
inline constexpr Dim inertia{2, 1, 0};             // kg m^2
inline constexpr Dim velocity{1, 0, -1};
inline constexpr Dim acceleration{1, 0, -2};
}  // namespace dims

/// A checked parameter value. Numbers are SI; `expr` holds any scalar that may vary in time
/// (a constant is an Expr of Op::Const).
struct Value {
  enum class Kind { Expr, Vector, Matrix, String, Signal, SignalList, Bool };
  Kind kind = Kind::Expr;
  Expr expr;                       ///< Kind::Expr
  std::vector<double> numbers;     ///< Vector (n) or Matrix (rows*cols, row-major)
  int rows = 0, cols = 0;
  std::string str;                 ///< String (file paths are resolved relative to the scene file), Signal
  std::vector<std::string> list;   ///< SignalList
  bool flag = false;               ///< Bool
  Dim dim;
  Span span;

  /// The constant value of an Expr; NaN when it varies in time.
  double number() const { return expr.is_const() ? expr.value : std::numeric_limits<double>::quiet_NaN(); }

  /// A constant number of dimension `d` (schema defaults).
  static Value constant(double v, Dim d = {}) {
    Value x;
    x.expr = Expr::constant(v);
    x.dim = d;
    return x;
  }
  /// A Bool value (schema defaults).
  static Value boolean(bool b) {
    Value x;
    x.kind = Kind::Bool;
    x.flag = b;
    return x;
  }
};

}  // namespace sp::spec
