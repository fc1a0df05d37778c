// Expression evaluation while checking: constants are folded in SI, dimensions are checked,
// names become variables, signals or plain names depending on where they appear.
#include <cmath>

#include <map>

#include "dsl/check/checker_impl.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

using spec::Expr;
using Op = spec::Expr::Op;

std::string describe(const QVal& v) {
  switch (v.k) {
    case QVal::K::Num: return v.expr.is_const() ? "a number" : "a time-varying expression";
    case QVal::K::Vec: return "a " + std::to_string(v.nums.size()) + "-vector";
    case QVal::K::Mat: return "a " + std::to_string(v.rows) + "x" + std::to_string(v.cols) + " matrix";
    case QVal::K::Name: return "the name '" + v.text + "'";
    case QVal::K::Str: return "a string";
    case QVal::K::Bool: return "a boolean";
    case QVal::K::List: return "a list";
    case QVal::K::Tuple: return "a tuple";
    case QVal::K::Ctor: return "'" + v.text + "(...)'";
    case QVal::K::Block: return "'" + v.text + " { ... }'";
    case QVal::K::At: return "a point 'link @ offset'";
    default: return "an invalid value";
  }
}

namespace {

const std::vector<std::string>& math_functions() {
  static const std::vector<std::string> f = {"sin", "cos", "tan", "exp", "log", "sqrt", "abs", "atan2",
                                             "min", "max", "tanh", "floor", "wrap", "clamp", "sign"};
  return f;
}
int arity(const std::string& f) {
  if (f == "atan2" || f == "min" || f == "max") return 2;
  if (f == "clamp") return 3;
  return 1;
}
bool needs_dimensionless(const std::string& f) {
  return f == "sin" || f == "cos" || f == "tan" || f == "exp" || f == "log" || f == "tanh";
}
double wrap_pi(double x) {
  double y = std::fmod(x + M_PI, 2 * M_PI);
  if (y < 0) y += 2 * M_PI;
  return y - M_PI;
}
double fold(const std::string& f, const std::vector<double>& a) {
  if (f == "sin") return std::sin(a[0]);
  if (f == "cos") return std::cos(a[0]);
  if (f == "tan") return std::tan(a[0]);
  if (f == "exp") return std::exp(a[0]);
  if (f == "log") return std::log(a[0]);
  if (f == "sqrt") return std::sqrt(a[0]);
  if (f == "abs") return std::fabs(a[0]);
  if (f == "atan2") return std::atan2(a[0], a[1]);
  if (f == "min") return std::min(a[0], a[1]);
  if (f == "max") return std::max(a[0], a[1]);
  if (f == "tanh") return std::tanh(a[0]);
  if (f == "floor") return std::floor(a[0]);
  if (f == "wrap") return wrap_pi(a[0]);
  if (f == "clamp") return std::min(std::max(a[0], a[1]), a[2]);
  if (f == "sign") return a[0] > 0 ? 1.0 : a[0] < 0 ? -1.0 : 0.0;
  return 0.0;
}
double fold_binary(Op op, double a, double b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Pow: return std::pow(a, b);
    case Op::Lt: return a < b;
    case Op::Le: return a <= b;
    case Op::Gt: return a > b;
    case Op::Ge: return a >= b;
    case Op::Eq: return a == b;
    case Op::Ne: return a != b;
    case Op::And: return (a != 0) && (b != 0);
    case Op::Or: return (a != 0) || (b != 0);
    default: return 0.0;
  }
}
std::optional<Op> binary_op(const std::string& s) {
  static const std::map<std::string, Op> m = {
      {"+", Op::Add}, {"-", Op::Sub}, {"*", Op::Mul}, {"/", Op::Div}, {"^", Op::Pow},
      {"<", Op::Lt},  {"<=", Op::Le}, {">", Op::Gt},  {">=", Op::Ge}, {"==", Op::Eq},
      {"!=", Op::Ne}, {"&&", Op::And}, {"||", Op::Or}};
  auto it = m.find(s);
  if (it == m.end()) return std::nullopt;
  return it->second;
}

QVal num(Expr e, spec::Dim d, const spec::Span& s, bool any = false) {
  QVal v;
  v.k = QVal::K::Num;
  v.expr = std::move(e);
  v.expr.span = s;
  v.dim = d;
  v.any_dim = any;
  v.span = s;
  return v;
}
QVal none_at(const spec::Span& s) {
  QVal v;
  v.span = s;
  return v;
}
bool fits(const QVal& a, const QVal& b) { return a.any_dim || b.any_dim || a.zero || b.zero || a.dim == b.dim; }
spec::Dim common(const QVal& a, const QVal& b) { return (a.zero && !b.zero) || a.any_dim ? b.dim : a.dim; }

}  // namespace

std::string at_text(const spec::Span& s) { return std::to_string(s.line) + ":" + std::to_string(s.col); }
std::string at_text(const spec::Span& s, const spec::Span& from) {
  return (s.file != from.file && !s.file.empty() ? s.file + ":" : std::string()) + at_text(s);
}

std::optional<std::string> Checker::resolve(const ast::NamePat& n, const Env& env) {
  std::string out;
  for (const auto& p : n.pieces) {
    if (!p.var) {
      out += p.text;
      continue;
    }
    const QVal* v = env.find(p.text);
    if (!v) {
      diags_.error(p.span, "unknown variable '" + p.text + "' in '{" + p.text + "}'", did_you_mean(p.text, env.names()));
      return std::nullopt;
    }
    if (v->k == QVal::K::Name || v->k == QVal::K::Str) {
      out += v->text;
    } else if (v->is_const_num() && v->dim == spec::Dim{} && std::isfinite(v->num())) {
      double x = v->num();
      if (x == std::floor(x) && std::fabs(x) < 1e15) {
        long long i = static_cast<long long>(x);
        out += i < 0 ? "m" + std::to_string(-i) : std::to_string(i);
      } else {
        diags_.error(p.span, "'{" + p.text + "}' is not a whole number and cannot be part of a name");
        return std::nullopt;
      }
    } else {
      diags_.error(p.span, "'{" + p.text + "}' is " + describe(*v) + " and cannot be part of a name");
      return std::nullopt;
    }
  }
  return out;
}

bool Checker::eval_items(const ast::Expr& e, const Env& env, std::vector<QVal>& out) {
  for (const auto& it : e.items) {
    out.push_back(eval(*it, env));
    if (!out.back().ok()) return false;
  }
  return true;
}

std::optional<spec::Expr> Checker::to_expr(const QVal& v) {
  switch (v.k) {
    case QVal::K::None: return std::nullopt;
    case QVal::K::Num: return v.expr;
    case QVal::K::Bool: return Expr::constant(v.flag ? 1.0 : 0.0, v.span);
    case QVal::K::Name: {
      if (v.text.find('.') == std::string::npos) {
        unknown_name(v.text, v.span);
        return std::nullopt;
      }
      want_signal(v.text, v.span);
      Expr e;
      e.op = Op::Signal;
      e.name = v.text;
      e.span = v.span;
      return e;
    }
    case QVal::K::Ctor:
      diags_.error(v.span, "unknown function '" + v.text + "'", did_you_mean(v.text, math_functions()));
      return std::nullopt;
    default:
      diags_.error(v.span, "expected a number, found " + describe(v));
      return std::nullopt;
  }
}

void Checker::unknown_name(const std::string& n, const spec::Span& at) {
  if (auto d = declared_params_.find(n); d != declared_params_.end() && !globals_.find(n)) {
    diags_.error(at, "parameter '" + n + "' is used before its declaration at " + at_text(d->second),
                 {"a `param` sees only the parameters declared above it (so parameters cannot refer to each other in a cycle)"});
    return;
  }
  if (is_unit_alias(n)) {
    diags_.error(at, "unknown name '" + n + "'", unit_notes(n));
    return;
  }
  diags_.error(at, "unknown name '" + n + "'", did_you_mean(n, globals_.names()));
}

// Converts an operand for arithmetic; names become signals (with an unknown dimension).
static bool operand(Checker& c, const QVal& in, QVal& out) {
  if (in.k == QVal::K::Num) {
    out = in;
    return true;
  }
  auto e = c.to_expr(in);
  if (!e) return false;
  out = num(*e, {}, in.span, in.k == QVal::K::Name);
  return true;
}

QVal Checker::eval(const ast::Expr& e, const Env& env) {
  using K = ast::Expr::Kind;
  switch (e.kind) {
    case K::Error: return none_at(e.span);
    case K::Number: {
      QVal v = num(Expr::constant(e.number * e.unit_factor), e.unit_dim, e.span);
      v.zero = e.number == 0 && e.unit_text.empty();
      return v;
    }
    case K::String: {
      QVal v;
      v.k = QVal::K::Str;
      v.text = e.text;
      v.span = e.span;
      return v;
    }
    case K::Path: {
      std::string full;
      for (size_t i = 0; i < e.path.size(); ++i) {
        auto part = resolve(e.path[i], env);
        if (!part) return none_at(e.span);
        full += (i ? "." : "") + *part;
      }
      bool plain = e.path.size() == 1 && !(e.path[0].pieces.size() == 1 && e.path[0].pieces[0].var);
      if (plain) {
        if (const QVal* v = env.find(full)) {
          QVal c = *v;
          c.span = e.span;
          if (c.k == QVal::K::Num) c.expr.span = e.span;
          return c;
        }
        if (full == "t") {
          Expr t;
          t.op = Op::Time;
          return num(t, spec::dims::time, e.span);
        }
        if (full == "pi") return num(Expr::constant(M_PI), {}, e.span);
        if (full == "true" || full == "false") {
          QVal b;
          b.k = QVal::K::Bool;
          b.flag = full == "true";
          b.span = e.span;
          return b;
        }
        if (in_custom_type_) {
          diags_.error(e.span, "unknown name '" + full + "'", did_you_mean(full, env.names()));
          return none_at(e.span);
        }
      } else if (in_custom_type_ && e.path.size() > 1) {
        diags_.error(e.span, "signals cannot be used inside an oscillator_type; declare an `input` instead");
        return none_at(e.span);
      }
      QVal n;
      n.k = QVal::K::Name;
      n.text = full;
      n.span = e.span;
      return n;
    }
    case K::Index: {
      QVal base = eval(*e.items[0], env);
      QVal idx = eval(*e.items[1], env);
      if (!base.ok() || !idx.ok()) return none_at(e.span);
      if (base.k != QVal::K::Name || base.text.find('.') == std::string::npos) {
        diags_.error(e.span, "only signals can be indexed, not " + describe(base));
        return none_at(e.span);
      }
      if (!idx.is_const_num() || idx.dim != spec::Dim{} || idx.num() < 0 || idx.num() != std::floor(idx.num()) ||
          idx.num() > 1e6) {
        diags_.error(idx.span, "an index must be a whole number >= 0");
        return none_at(e.span);
      }
      base.text += "[" + std::to_string(static_cast<long>(idx.num())) + "]";
      base.span = e.span;
      return base;
    }
    case K::Unary: {
      QVal a = eval(*e.items[0], env);
      if (!a.ok()) return a;
      if (e.text == "+") return a;
      if ((a.k == QVal::K::Vec || a.k == QVal::K::Mat) && e.text == "-") {
        for (auto& x : a.nums) x = -x;
        a.span = e.span;
        return a;
      }
      QVal x;
      if (!operand(*this, a, x)) return none_at(e.span);
      if (x.expr.is_const()) {
        double r = e.text == "-" ? -x.num() : (x.num() == 0 ? 1.0 : 0.0);
        QVal out = num(Expr::constant(r), e.text == "-" ? x.dim : spec::Dim{}, e.span, x.any_dim);
        out.zero = x.zero;
        return out;
      }
      Expr n;
      n.op = e.text == "-" ? Op::Neg : Op::Not;
      n.args.push_back(x.expr);
      return num(n, e.text == "-" ? x.dim : spec::Dim{}, e.span, x.any_dim);
    }
    case K::Binary: {
      QVal a = eval(*e.items[0], env);
      QVal b = eval(*e.items[1], env);
      if (!a.ok() || !b.ok()) return none_at(e.span);
      if (e.text == "@") {
        QVal at;
        at.k = QVal::K::At;
        at.items = {a, b};
        at.span = e.span;
        return at;
      }
      bool av = a.k == QVal::K::Vec || a.k == QVal::K::Mat, bv = b.k == QVal::K::Vec || b.k == QVal::K::Mat;
      if (av || bv) {
        // Vectors: scaling by a constant and element-wise sums.
        if (av && bv && (e.text == "+" || e.text == "-") && a.nums.size() == b.nums.size() && a.k == b.k) {
          if (!fits(a, b)) {
            diags_.error(e.span, "cannot add " + dim_text(a.dim) + " and " + dim_text(b.dim));
            return none_at(e.span);
          }
          for (size_t i = 0; i < a.nums.size(); ++i) a.nums[i] += (e.text == "+" ? 1 : -1) * b.nums[i];
          a.span = e.span;
          return a;
        }
        const QVal& vec = av ? a : b;
        const QVal& sc = av ? b : a;
        if ((e.text == "*" || (e.text == "/" && av)) && sc.is_const_num()) {
          QVal out = vec;
          for (auto& x : out.nums) x = e.text == "*" ? x * sc.num() : x / sc.num();
          out.dim = e.text == "*" ? vec.dim * sc.dim : vec.dim / sc.dim;
          out.span = e.span;
          return out;
        }
        diags_.error(e.span, "cannot apply '" + e.text + "' to " + describe(a) + " and " + describe(b));
        return none_at(e.span);
      }
      QVal x, y;
      if (!operand(*this, a, x) || !operand(*this, b, y)) return none_at(e.span);
      auto op = binary_op(e.text);
      if (!op) return none_at(e.span);
      spec::Dim d;
      bool any = x.any_dim || y.any_dim;
      switch (*op) {
        case Op::Add: case Op::Sub: case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
          if (!fits(x, y)) {
            std::string verb = *op == Op::Add ? "add" : *op == Op::Sub ? "subtract" : "compare";
            diags_.error(e.span, "cannot " + verb + " " + dim_text(x.dim) + " and " + dim_text(y.dim));
            return none_at(e.span);
          }
          d = (*op == Op::Add || *op == Op::Sub) ? common(x, y) : spec::Dim{};
          if (*op != Op::Add && *op != Op::Sub) any = false;
          break;
        case Op::Mul: d = x.dim * y.dim; break;
        case Op::Div: d = x.dim / y.dim; break;
        case Op::Pow:
          if (!y.any_dim && y.dim != spec::Dim{}) {
            diags_.error(y.span, "an exponent must have no unit, not " + dim_text(y.dim));
            return none_at(e.span);
          }
          if (x.dim != spec::Dim{} && !x.any_dim) {
            if (!y.expr.is_const() || y.num() != std::floor(y.num()) || std::fabs(y.num()) > 8) {
              diags_.error(y.span, "a quantity with a unit can only be raised to a whole constant power");
              return none_at(e.span);
            }
            int n = static_cast<int>(y.num());
            spec::Dim base = x.dim;
            for (int i = 0; i < std::abs(n); ++i) d = n > 0 ? d * base : d / base;
          }
          break;
        default:
          d = {};
          any = false;
          break;
      }
      if (x.expr.is_const() && y.expr.is_const()) return num(Expr::constant(fold_binary(*op, x.num(), y.num())), d, e.span, any);
      Expr n;
      n.op = *op;
      n.args.push_back(x.expr);
      n.args.push_back(y.expr);
      return num(n, d, e.span, any);
    }
    case K::Call: {
      const std::string& f = e.text;
      std::vector<QVal> args;
      for (const auto& a : e.args) {
        args.push_back(eval(*a.value, env));
        if (!args.back().ok()) return none_at(e.span);
      }
      bool named = false;
      for (const auto& a : e.args) named = named || !a.name.empty();
      bool is_math = std::find(math_functions().begin(), math_functions().end(), f) != math_functions().end();
      bool reducer_form = (f == "min" || f == "max") && args.size() == 1;
      if (is_math && !reducer_form) {
        if (named) {
          diags_.error(e.span, "'" + f + "' takes no named arguments");
          return none_at(e.span);
        }
        if (static_cast<int>(args.size()) != arity(f)) {
          diags_.error(e.span, "'" + f + "' takes " + std::to_string(arity(f)) + " argument" +
                                   (arity(f) > 1 ? "s" : "") + ", not " + std::to_string(args.size()));
          return none_at(e.span);
        }
        std::vector<QVal> xs(args.size());
        for (size_t i = 0; i < args.size(); ++i)
          if (!operand(*this, args[i], xs[i])) return none_at(e.span);
        spec::Dim d = xs[0].dim;
        bool any = xs[0].any_dim;
        if (needs_dimensionless(f) && !xs[0].any_dim && xs[0].dim != spec::Dim{}) {
          diags_.error(xs[0].span, "'" + f + "' needs an argument without a unit, not " + dim_text(xs[0].dim));
          return none_at(e.span);
        }
        if (needs_dimensionless(f)) d = {};
        for (size_t i = 1; i < xs.size(); ++i) {
          if (!fits(xs[0], xs[i])) {
            diags_.error(e.span, "the arguments of '" + f + "' have different units: " + dim_text(xs[0].dim) +
                                     " and " + dim_text(xs[i].dim));
            return none_at(e.span);
          }
          if (xs[0].zero) d = xs[i].dim;
          any = any || xs[i].any_dim;
        }
        if (f == "atan2" || f == "sign") d = {};
        if (f == "sqrt" && !any) {
          if (d.m % 2 || d.kg % 2 || d.s % 2) {
            diags_.error(e.span, "the square root of " + dim_text(d) + " has no unit");
            return none_at(e.span);
          }
          d = {int8_t(d.m / 2), int8_t(d.kg / 2), int8_t(d.s / 2)};
        }
        bool all_const = true;
        std::vector<double> cs;
        for (auto& x : xs) {
          all_const = all_const && x.expr.is_const();
          cs.push_back(x.num());
        }
        if (all_const) return num(Expr::constant(fold(f, cs)), d, e.span, any);
        Expr n;
        n.op = Op::Call;
        n.name = f;
        for (auto& x : xs) n.args.push_back(x.expr);
        return num(n, d, e.span, any);
      }
      if (f == "when" || f == "after") {
        size_t want = f == "when" ? 3 : 1;
        if (args.size() != want || named) {
          diags_.error(e.span, "'" + f + "' takes " + std::to_string(want) + " argument" + (want > 1 ? "s" : ""));
          return none_at(e.span);
        }
        std::vector<QVal> xs(args.size());
        for (size_t i = 0; i < args.size(); ++i)
          if (!operand(*this, args[i], xs[i])) return none_at(e.span);
        Expr n;
        n.op = f == "when" ? Op::If : Op::Latch;
        for (auto& x : xs) n.args.push_back(x.expr);
        if (f == "after") return num(n, {}, e.span);
        if (!fits(xs[1], xs[2])) {
          diags_.error(e.span, "the two values of 'when' have different units: " + dim_text(xs[1].dim) + " and " +
                                   dim_text(xs[2].dim));
          return none_at(e.span);
        }
        return num(n, common(xs[1], xs[2]), e.span, xs[1].any_dim && xs[2].any_dim);
      }
      if (f == "diag") {
        QVal m;
        m.k = QVal::K::Mat;
        m.span = e.span;
        size_t n = args.size();
        if (n == 0 || named) {
          diags_.error(e.span, "'diag' takes the diagonal elements as arguments");
          return none_at(e.span);
        }
        m.rows = m.cols = static_cast<int>(n);
        m.nums.assign(n * n, 0.0);
        const QVal* ref = nullptr;
        for (size_t i = 0; i < n; ++i) {
          if (!args[i].is_const_num()) {
            diags_.error(args[i].span, "'diag' elements must be constant numbers, not " + describe(args[i]));
            return none_at(e.span);
          }
          if (!args[i].zero) {
            if (ref && ref->dim != args[i].dim) {
              diags_.error(args[i].span, "'diag' elements have different units: " + dim_text(ref->dim) + " and " +
                                             dim_text(args[i].dim));
              return none_at(e.span);
            }
            ref = &args[i];
          }
          m.nums[i * n + i] = args[i].num();
        }
        m.dim = ref ? ref->dim : spec::Dim{};
        return m;
      }
      if (f == "range") {
        if (args.empty() || args.size() > 2 || named) {
          diags_.error(e.span, "'range' takes (n) or (first, end)");
          return none_at(e.span);
        }
        for (auto& a : args)
          if (!a.is_const_num() || a.dim != spec::Dim{} || a.num() != std::floor(a.num())) {
            diags_.error(a.span, "'range' needs whole numbers without units");
            return none_at(e.span);
          }
        double lo = args.size() == 2 ? args[0].num() : 0, hi = args.back().num();
        if (hi - lo > 10000) {
          diags_.error(e.span, "'range' is limited to 10000 elements");
          return none_at(e.span);
        }
        QVal l;
        l.k = QVal::K::List;
        l.span = e.span;
        for (double i = lo; i < hi; ++i) l.items.push_back(num(Expr::constant(i), {}, e.span));
        return l;
      }
      QVal c;
      c.k = QVal::K::Ctor;
      c.text = f;
      c.span = e.span;
      for (size_t i = 0; i < args.size(); ++i) {
        if (e.args[i].name.empty()) {
          c.items.push_back(args[i]);
        } else {
          c.named.push_back(args[i]);
          c.named_keys.push_back(e.args[i].name);
          c.named_spans.push_back(e.args[i].name_span);
        }
      }
      return c;
    }
    case K::List: {
      QVal l;
      l.k = QVal::K::List;
      l.span = e.span;
      if (!eval_items(e, env, l.items)) return none_at(e.span);
      if (l.items.empty()) return l;
      bool all_num = true, all_vec = true;
      for (const auto& it : l.items) {
        all_num = all_num && it.is_const_num() && !it.any_dim;
        all_vec = all_vec && it.k == QVal::K::Vec && it.nums.size() == l.items[0].nums.size();
      }
      if (all_num) {
        QVal v;
        v.k = QVal::K::Vec;
        v.span = e.span;
        const QVal* ref = nullptr;
        for (const auto& it : l.items) {
          if (!it.zero) {
            if (ref && ref->dim != it.dim) {
              diags_.error(it.span, "vector elements have different units: " + dim_text(ref->dim) + " and " +
                                        dim_text(it.dim));
              return none_at(e.span);
            }
            ref = &it;
          }
          v.nums.push_back(it.num());
        }
        v.dim = ref ? ref->dim : spec::Dim{};
        v.rows = static_cast<int>(v.nums.size());
        v.cols = 1;
        return v;
      }
      if (all_vec) {
        QVal m;
        m.k = QVal::K::Mat;
        m.span = e.span;
        m.rows = static_cast<int>(l.items.size());
        m.cols = static_cast<int>(l.items[0].nums.size());
        const QVal* ref = nullptr;
        for (const auto& it : l.items) {
          bool zeros = true;
          for (double x : it.nums) zeros = zeros && x == 0;
          if (!zeros) {
            if (ref && ref->dim != it.dim) {
              diags_.error(it.span, "matrix rows have different units: " + dim_text(ref->dim) + " and " +
                                        dim_text(it.dim));
              return none_at(e.span);
            }
            ref = &it;
          }
          m.nums.insert(m.nums.end(), it.nums.begin(), it.nums.end());
        }
        m.dim = ref ? ref->dim : spec::Dim{};
        return m;
      }
      return l;
    }
    case K::Tuple: {
      QVal t;
      t.k = QVal::K::Tuple;
      t.span = e.span;
      if (!eval_items(e, env, t.items)) return none_at(e.span);
      return t;
    }
    case K::WithUnit: {
      QVal v = eval(*e.items[0], env);
      if (!v.ok()) return v;
      if (v.k == QVal::K::Vec || v.k == QVal::K::Mat || v.is_const_num()) {
        if (v.k != QVal::K::Num && v.dim != spec::Dim{}) {
          diags_.error(e.span, "the elements already have units; put the unit on each element or on the list only");
          return none_at(e.span);
        }
        for (auto& x : v.nums) x *= e.unit_factor;
        if (v.k == QVal::K::Num) v.expr.value *= e.unit_factor;
        v.dim = v.dim * e.unit_dim;
        v.zero = false;
        v.span = e.span;
        return v;
      }
      if (v.k == QVal::K::Num) {
        Expr n;
        n.op = Op::Mul;
        n.args = {v.expr, Expr::constant(e.unit_factor)};
        return num(n, v.dim * e.unit_dim, e.span, v.any_dim);
      }
      diags_.error(e.span, "a unit can only follow numbers, not " + describe(v));
      return none_at(e.span);
    }
    case K::Construct: {
      QVal b;
      b.k = QVal::K::Block;
      b.text = e.text;
      b.block = &e.block;
      b.span = e.span;
      return b;
    }
    case K::Schedule: {
      bool linear = e.text == "linear";
      if (!linear && e.text != "step") {
        diags_.error(e.span, "unknown schedule '" + e.text + "'", did_you_mean(e.text, {"linear", "step"}));
        return none_at(e.span);
      }
      if (e.table.empty()) {
        diags_.error(e.span, "a schedule needs at least one 'time: value' entry");
        return none_at(e.span);
      }
      Expr s;
      s.op = linear ? Op::Piecewise : Op::Steps;
      Expr t;
      t.op = Op::Time;
      t.span = e.span;
      s.args.push_back(t);
      const QVal* ref = nullptr;
      std::vector<QVal> ys;
      for (const auto& [xe, ye] : e.table) {
        QVal x = eval(*xe, env), y = eval(*ye, env);
        if (!x.ok() || !y.ok()) return none_at(e.span);
        auto tx = constant(x, spec::dims::time, "schedule time");
        if (!tx) return none_at(e.span);
        if (!y.is_const_num()) {
          diags_.error(y.span, "schedule values must be constant numbers, not " + describe(y));
          return none_at(e.span);
        }
        if (!s.table.empty() && *tx <= s.table.back().first) {
          diags_.error(x.span, "schedule times must increase");
          return none_at(e.span);
        }
        ys.push_back(y);
        s.table.emplace_back(*tx, y.num());
      }
      for (const auto& y : ys) {
        if (y.zero) continue;
        if (ref && ref->dim != y.dim) {
          diags_.error(y.span, "schedule values have different units: " + dim_text(ref->dim) + " and " + dim_text(y.dim));
          return none_at(e.span);
        }
        ref = &y;
      }
      return num(s, ref ? ref->dim : spec::Dim{}, e.span);
    }
  }
  return none_at(e.span);
}

void Checker::expect_dim(const QVal& v, const spec::Dim& dim, const std::string& what, bool* ok) {
  if (v.any_dim || v.zero || v.dim == dim) return;
  *ok = false;
  if (v.dim == spec::Dim{})
    diags_.error(v.span, "missing unit for '" + what + "': expected " + dim_text(dim));
  else
    diags_.error(v.span, "wrong unit for '" + what + "': expected " + dim_text(dim) + ", got " + dim_text(v.dim));
}

std::optional<spec::Expr> Checker::scalar(const QVal& v, const spec::Dim& dim, const std::string& what,
                                          bool time_varying) {
  if (!v.ok()) return std::nullopt;
  if (v.k != QVal::K::Num && v.k != QVal::K::Name && v.k != QVal::K::Bool) {
    diags_.error(v.span, "'" + what + "' must be a number, not " + describe(v));
    return std::nullopt;
  }
  if (v.k == QVal::K::Name && !time_varying) {
    diags_.error(v.span, "'" + what + "' must be a constant, not the signal '" + v.text + "'");
    return std::nullopt;
  }
  QVal x;
  if (!operand(*this, v, x)) return std::nullopt;
  bool ok = true;
  expect_dim(x, dim, what, &ok);
  if (!ok) return std::nullopt;
  if (!time_varying && !x.expr.is_const()) {
    diags_.error(v.span, "'" + what + "' must be a constant");
    return std::nullopt;
  }
  if (x.expr.is_const() && !std::isfinite(x.num())) {
    diags_.error(v.span, "'" + what + "' is not a finite number");
    return std::nullopt;
  }
  return x.expr;
}

std::optional<double> Checker::constant(const QVal& v, const spec::Dim& dim, const std::string& what) {
  auto e = scalar(v, dim, what, false);
  if (!e) return std::nullopt;
  return e->value;
}

std::optional<spec::Vec3> Checker::vec3(const QVal& v, const spec::Dim& dim, const std::string& what) {
  if (!v.ok()) return std::nullopt;
  if (v.k != QVal::K::Vec || v.nums.size() != 3) {
    diags_.error(v.span, "'" + what + "' must be a 3-vector [x, y, z], not " + describe(v));
    return std::nullopt;
  }
  bool ok = true;
  QVal probe = v;
  probe.zero = true;
  for (double x : v.nums) probe.zero = probe.zero && x == 0;
  expect_dim(probe, dim, what, &ok);
  if (!ok) return std::nullopt;
  for (double x : v.nums)
    if (!std::isfinite(x)) {
      diags_.error(v.span, "'" + what + "' has a non-finite element");
      return std::nullopt;
    }
  return spec::Vec3{v.nums[0], v.nums[1], v.nums[2]};
}

std::optional<spec::Mat3> Checker::mat3(const QVal& v, const spec::Dim& dim, const std::string& what) {
  if (!v.ok()) return std::nullopt;
  if (v.k == QVal::K::Num || v.k == QVal::K::Name) {
    auto c = constant(v, dim, what);
    if (!c) return std::nullopt;
    return spec::scalar3(*c);
  }
  if (v.k != QVal::K::Mat || v.rows != 3 || v.cols != 3) {
    diags_.error(v.span, "'" + what + "' must be a number, diag(a, b, c) or a 3x3 matrix, not " + describe(v));
    return std::nullopt;
  }
  bool ok = true;
  expect_dim(v, dim, what, &ok);
  if (!ok) return std::nullopt;
  spec::Mat3 m{};
  for (int i = 0; i < 9; ++i) {
    m[i] = v.nums[i];
    if (!std::isfinite(m[i])) {
      diags_.error(v.span, "'" + what + "' has a non-finite element");
      return std::nullopt;
    }
  }
  return m;
}

std::optional<std::string> Checker::name(const QVal& v, const std::string& what) {
  if (!v.ok()) return std::nullopt;
  if (v.k != QVal::K::Name) {
    diags_.error(v.span, "'" + what + "' must be a name, not " + describe(v));
    return std::nullopt;
  }
  return v.text;
}

}  // namespace sp::dsl
