// Tape evaluation: values, and forward-mode derivatives with respect to one local.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/expr/expr.h"

namespace sp::expr {

using Code = Instr::Code;

// [-pi, pi), as the language reference and the checker's constant folding define `wrap`,
// so that abs(wrap(a - b)) is the distance between two phases.
double wrap_angle(double x) {
  constexpr double pi = std::numbers::pi, two_pi = 2.0 * std::numbers::pi;
  double r = std::fmod(x + pi, two_pi);
  if (r < 0) r += two_pi;
  if (r >= two_pi) r = 0.0;
  return r - pi;
}

namespace {

// Piecewise-linear through (x, y), held flat outside; also returns the slope.
double piecewise(const std::vector<std::pair<double, double>>& t, double x, double* slope) {
  *slope = 0.0;
  if (x <= t.front().first) return t.front().second;
  if (x >= t.back().first) return t.back().second;
  auto it = std::upper_bound(t.begin(), t.end(), x,
                             [](double v, const std::pair<double, double>& p) { return v < p.first; });
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  *slope = (hi.second - lo.second) / (hi.first - lo.first);
  return lo.second + *slope * (x - lo.first);
}

// y of the last x <= arg; the first y before the first point.
double steps(const std::vector<std::pair<double, double>>& t, double x) {
  auto it = std::upper_bound(t.begin(), t.end(), x,
                             [](double v, const std::pair<double, double>& p) { return v < p.first; });
  return it == t.begin() ? t.front().second : (it - 1)->second;
}

double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// A scratch buffer: on the stack for small tapes, per thread otherwise.
struct Scratch {
  double stack[2 * CompiledExpr::kStackSlots];
  double* get(int n) {
    if (n <= CompiledExpr::kStackSlots) return stack;
    thread_local std::vector<double> big;
    if (big.size() < size_t(2 * n)) big.resize(2 * n);
    return big.data();
  }
};

}  // namespace

void CompiledExpr::run(const Env& env, double* v) const {
  const int n = static_cast<int>(tape_.size());
  for (int i = 0; i < n; ++i) {
    const Instr& in = tape_[i];
    const double a = in.a >= 0 ? v[in.a] : 0.0;
    const double b = in.b >= 0 ? v[in.b] : 0.0;
    double r = 0.0, slope;
    switch (in.code) {
      case Code::Const: r = in.k; break;
      case Code::Time: r = env.t; break;
      case Code::Signal: r = env.inputs ? env.signals[env.inputs[in.index].offset] : 0.0; break;
      case Code::Local: r = env.locals[in.index]; break;
      case Code::Latch: r = env.latches ? env.latches[in.index] : 0.0; break;
      case Code::Neg: r = -a; break;
      case Code::Add: r = a + b; break;
      case Code::Sub: r = a - b; break;
      case Code::Mul: r = a * b; break;
      case Code::Div: r = a / b; break;
      case Code::Pow: r = std::pow(a, b); break;
      case Code::PowInt: {
        int p = std::abs(in.index);
        double x = 1.0, base = a;
        while (p) {
          if (p & 1) x *= base;
          base *= base;
          p >>= 1;
        }
        r = in.index < 0 ? 1.0 / x : x;
        break;
      }
      case Code::Lt: r = a < b; break;
      case Code::Le: r = a <= b; break;
      case Code::Gt: r = a > b; break;
      case Code::Ge: r = a >= b; break;
      case Code::Eq: r = a == b; break;
      case Code::Ne: r = a != b; break;
      case Code::And: r = (a != 0) && (b != 0); break;
      case Code::Or: r = (a != 0) || (b != 0); break;
      case Code::Not: r = a == 0; break;
      case Code::If: r = a != 0 ? b : v[in.c]; break;
      case Code::Sin: r = std::sin(a); break;
      case Code::Cos: r = std::cos(a); break;
      case Code::Tan: r = std::tan(a); break;
      case Code::Exp: r = std::exp(a); break;
      case Code::Log: r = std::log(a); break;
      case Code::Sqrt: r = std::sqrt(a); break;
      case Code::Abs: r = std::abs(a); break;
      case Code::Tanh: r = std::tanh(a); break;
      case Code::Floor: r = std::floor(a); break;
      case Code::Wrap: r = wrap_angle(a); break;
      case Code::Sign: r = sign(a); break;
      case Code::Asin: r = std::asin(a); break;
      case Code::Acos: r = std::acos(a); break;
      case Code::Atan: r = std::atan(a); break;
      case Code::Atan2: r = std::atan2(a, b); break;
      case Code::Min: r = std::min(a, b); break;
      case Code::Max: r = std::max(a, b); break;
      case Code::Clamp: r = std::clamp(a, b, std::max(b, v[in.c])); break;
      case Code::Piecewise: r = piecewise(tables_[in.index], a, &slope); break;
      case Code::Steps: r = steps(tables_[in.index], a); break;
    }
    v[i] = r;
  }
}

void CompiledExpr::run_dual(const Env& env, int wrt, double* v, double* d) const {
  run(env, v);
  const int n = static_cast<int>(tape_.size());
  for (int i = 0; i < n; ++i) {
    const Instr& in = tape_[i];
    const double a = in.a >= 0 ? v[in.a] : 0.0, da = in.a >= 0 ? d[in.a] : 0.0;
    const double b = in.b >= 0 ? v[in.b] : 0.0, db = in.b >= 0 ? d[in.b] : 0.0;
    const double r = v[i];
    double dr = 0.0, slope;
    switch (in.code) {
      case Code::Local: dr = in.index == wrt ? 1.0 : 0.0; break;
      case Code::Neg: dr = -da; break;
      case Code::Add: dr = da + db; break;
      case Code::Sub: dr = da - db; break;
      case Code::Mul: dr = da * b + a * db; break;
      case Code::Div: dr = (da - r * db) / b; break;
      case Code::Pow:
        dr = (db == 0.0) ? b * std::pow(a, b - 1) * da : r * (db * std::log(a) + b * da / a);
        break;
      case Code::PowInt: {
        int p = in.index;
        dr = p == 0 ? 0.0 : p * std::pow(a, p - 1) * da;
        break;
      }
      case Code::If: dr = a != 0 ? db : d[in.c]; break;
      case Code::Sin: dr = std::cos(a) * da; break;
      case Code::Cos: dr = -std::sin(a) * da; break;
      case Code::Tan: dr = da / (std::cos(a) * std::cos(a)); break;
      case Code::Exp: dr = r * da; break;
      case Code::Log: dr = da / a; break;
      case Code::Sqrt: dr = da / (2.0 * r); break;
      case Code::Abs: dr = sign(a) * da; break;
      case Code::Tanh: dr = (1.0 - r * r) * da; break;
      case Code::Wrap: dr = da; break;
      case Code::Asin: dr = da / std::sqrt(1.0 - a * a); break;
      case Code::Acos: dr = -da / std::sqrt(1.0 - a * a); break;
      case Code::Atan: dr = da / (1.0 + a * a); break;
      case Code::Atan2: dr = (b * da - a * db) / (a * a + b * b); break;
      case Code::Min: dr = a <= b ? da : db; break;
      case Code::Max: dr = a >= b ? da : db; break;
      case Code::Clamp: {
        double hi = std::max(b, v[in.c]);
        dr = a < b ? db : (a > hi ? d[in.c] : da);
        break;
      }
      case Code::Piecewise: piecewise(tables_[in.index], a, &slope); dr = slope * da; break;
      default: dr = 0.0;  // constants, time, signals, events, comparisons, steps, floor, sign
    }
    d[i] = dr;
  }
}

double CompiledExpr::eval(const Env& env) const {
  if (tape_.size() == 1 && tape_[0].code == Code::Const) return tape_[0].k;
  Scratch s;
  double* v = s.get(size());
  run(env, v);
  return v[tape_.size() - 1];
}

double CompiledExpr::eval_with_derivative(const Env& env, int wrt, double* derivative) const {
  Scratch s;
  double* v = s.get(size());
  double* d = v + size();
  run_dual(env, wrt, v, d);
  *derivative = d[tape_.size() - 1];
  return v[tape_.size() - 1];
}

void CompiledExpr::update_latches(const Env& env, std::span<double> latches) const {
  if (latch_count_ == 0) return;
  Scratch s;
  double* v = s.get(size());
  Env e = env;
  e.latches = latches.data();
  run(e, v);
  for (const Instr& in : tape_)
    if (in.code == Code::Latch && v[in.a] != 0.0) latches[in.index] = 1.0;
}

}  // namespace sp::expr
