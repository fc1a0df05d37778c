// spec::Expr -> flat tape, with constant folding and name resolution (done once).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "engine/expr/expr.h"

namespace sp::expr {

using Code = Instr::Code;
using Op = spec::Expr::Op;

class Compiler {
 public:
  Compiler(const Names& n, const ErrorFn& e) : names_(n), on_error_(e) {}

  CompiledExpr finish(const spec::Expr& root) {
    emit(root);
    if (failed_) return CompiledExpr(std::numeric_limits<double>::quiet_NaN());
    compact();
    std::sort(out_.locals_used_.begin(), out_.locals_used_.end());
    out_.locals_used_.erase(std::unique(out_.locals_used_.begin(), out_.locals_used_.end()),
                            out_.locals_used_.end());
    return std::move(out_);
  }

 private:
  const Names& names_;
  const ErrorFn& on_error_;
  CompiledExpr out_{0.0};
  bool failed_ = false;
  bool started_ = false;

  // Drops instructions the result does not depend on (arguments of folded constants).
  void compact() {
    auto& tape = out_.tape_;
    std::vector<int> live(tape.size(), 0), renumber(tape.size(), -1);
    live.back() = 1;
    for (int i = int(tape.size()) - 1; i >= 0; --i) {
      if (!live[i]) continue;
      for (int s : {tape[i].a, tape[i].b, tape[i].c})
        if (s >= 0) live[s] = 1;
    }
    std::vector<Instr> kept;
    out_.locals_used_.clear();
    out_.uses_time_ = out_.uses_signals_ = false;
    for (size_t i = 0; i < tape.size(); ++i) {
      if (!live[i]) continue;
      Instr in = tape[i];
      for (int* s : {&in.a, &in.b, &in.c})
        if (*s >= 0) *s = renumber[*s];
      if (in.code == Code::Local) out_.locals_used_.push_back(in.index);
      if (in.code == Code::Time) out_.uses_time_ = true;
      if (in.code == Code::Signal) out_.uses_signals_ = true;
      renumber[i] = int(kept.size());
      kept.push_back(in);
    }
    tape = std::move(kept);
  }

  void fail(const spec::Span& s, const std::string& m) {
    failed_ = true;
    if (on_error_) on_error_(s, m);
  }

  int push(Instr in) {
    if (!started_) {
      out_.tape_.clear();
      started_ = true;
    }
    out_.tape_.push_back(in);
    return static_cast<int>(out_.tape_.size()) - 1;
  }
  bool is_const(int slot) const { return out_.tape_[slot].code == Code::Const; }

  // Emits an instruction; folds it into a constant when every argument is constant.
  int op(Code c, int a, int b = -1, int cc = -1, int index = -1) {
    Instr in{c, a, b, cc, index, 0.0};
    bool all_const = (a < 0 || is_const(a)) && (b < 0 || is_const(b)) && (cc < 0 || is_const(cc));
    if (!all_const || c == Code::Latch) return push(in);
    // Evaluate this single instruction on a scratch copy of the constant arguments.
    CompiledExpr tmp(0.0);
    tmp.tape_.clear();
    auto copy_arg = [&](int s) {
      if (s < 0) return -1;
      tmp.tape_.push_back(out_.tape_[s]);
      return static_cast<int>(tmp.tape_.size()) - 1;
    };
    Instr folded = in;
    folded.a = copy_arg(a);
    folded.b = copy_arg(b);
    folded.c = copy_arg(cc);
    tmp.tape_.push_back(folded);
    tmp.tables_ = out_.tables_;
    double v = tmp.eval(Env{});
    // The arguments stay in the tape (harmless); the folded value is a new constant.
    return push(Instr{Code::Const, -1, -1, -1, -1, v});
  }

  int emit(const spec::Expr& e) {
    auto arity = [&](size_t n) {
      if (e.args.size() != n) {
        fail(e.span, "expression '" + e.name + "' expects " + std::to_string(n) +
                         " argument(s), got " + std::to_string(e.args.size()));
        return false;
      }
      return true;
    };
    auto arg = [&](size_t i) { return emit(e.args[i]); };
    switch (e.op) {
      case Op::Const: return push(Instr{Code::Const, -1, -1, -1, -1, e.value});
      case Op::Time: out_.uses_time_ = true; return push(Instr{Code::Time});
      case Op::Signal: {
        std::optional<engine::InputId> id;
        if (names_.signal) id = names_.signal(e.name, e.span);
        if (!id) {
          fail(e.span, "unknown signal '" + e.name + "' in expression");
          return push(Instr{Code::Const});
        }
        out_.uses_signals_ = true;
        return push(Instr{Code::Signal, -1, -1, -1, *id});
      }
      case Op::Local: {
        std::optional<int> id;
        if (names_.local) id = names_.local(e.name);
        if (!id) {
          fail(e.span, "unknown name '" + e.name + "' (not a state, parameter or input)");
          return push(Instr{Code::Const});
        }
        out_.locals_used_.push_back(*id);
        return push(Instr{Code::Local, -1, -1, -1, *id});
      }
      case Op::Neg: if (!arity(1)) return push({}); return op(Code::Neg, arg(0));
      case Op::Not: if (!arity(1)) return push({}); return op(Code::Not, arg(0));
      case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::Lt: case Op::Le:
      case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne: case Op::And: case Op::Or: {
        if (!arity(2)) return push({});
        static const std::map<Op, Code> codes{
            {Op::Add, Code::Add}, {Op::Sub, Code::Sub}, {Op::Mul, Code::Mul}, {Op::Div, Code::Div},
            {Op::Lt, Code::Lt},   {Op::Le, Code::Le},   {Op::Gt, Code::Gt},   {Op::Ge, Code::Ge},
            {Op::Eq, Code::Eq},   {Op::Ne, Code::Ne},   {Op::And, Code::And}, {Op::Or, Code::Or}};
        int a = arg(0), b = arg(1);
        return op(codes.at(e.op), a, b);
      }
      case Op::Pow: {
        if (!arity(2)) return push({});
        int a = arg(0), b = arg(1);
        if (is_const(b)) {
          double p = out_.tape_[b].k;
          if (p == std::round(p) && std::abs(p) <= 16) return op(Code::PowInt, a, -1, -1, int(p));
        }
        return op(Code::Pow, a, b);
      }
      case Op::If: {
        if (!arity(3)) return push({});
        int c = arg(0), a = arg(1), b = arg(2);
        return op(Code::If, c, a, b);
      }
      case Op::Piecewise: case Op::Steps: {
        if (!arity(1)) return push({});
        if (e.table.empty()) {
          fail(e.span, "a schedule needs at least one point");
          return push({});
        }
        for (size_t i = 1; i < e.table.size(); ++i)
          if (!(e.table[i].first > e.table[i - 1].first)) {
            fail(e.span, "schedule points must be in increasing order");
            return push({});
          }
        out_.tables_.push_back(e.table);
        int a = arg(0);
        return op(e.op == Op::Piecewise ? Code::Piecewise : Code::Steps, a, -1, -1,
                  int(out_.tables_.size()) - 1);
      }
      case Op::Latch: {
        if (!arity(1)) return push({});
        int a = arg(0);
        return op(Code::Latch, a, -1, -1, out_.latch_count_++);
      }
      case Op::Call: return call(e);
    }
    fail(e.span, "unsupported expression");
    return push({});
  }

  int call(const spec::Expr& e) {
    static const std::map<std::string, Code> unary{
        {"sin", Code::Sin},   {"cos", Code::Cos},     {"tan", Code::Tan},   {"exp", Code::Exp},
        {"log", Code::Log},   {"sqrt", Code::Sqrt},   {"abs", Code::Abs},   {"tanh", Code::Tanh},
        {"floor", Code::Floor}, {"wrap", Code::Wrap}, {"sign", Code::Sign}, {"asin", Code::Asin},
        {"acos", Code::Acos}, {"atan", Code::Atan}};
    static const std::map<std::string, Code> binary{
        {"atan2", Code::Atan2}, {"min", Code::Min}, {"max", Code::Max}, {"pow", Code::Pow}};
    auto want = [&](size_t n) {
      if (e.args.size() == n) return true;
      fail(e.span, "function '" + e.name + "' expects " + std::to_string(n) + " argument(s), got " +
                       std::to_string(e.args.size()));
      return false;
    };
    if (auto it = unary.find(e.name); it != unary.end()) {
      if (!want(1)) return push({});
      return op(it->second, emit(e.args[0]));
    }
    if (auto it = binary.find(e.name); it != binary.end()) {
      if (!want(2)) return push({});
      int a = emit(e.args[0]), b = emit(e.args[1]);
      return op(it->second, a, b);
    }
    if (e.name == "clamp") {
      if (!want(3)) return push({});
      int x = emit(e.args[0]), lo = emit(e.args[1]), hi = emit(e.args[2]);
      return op(Code::Clamp, x, lo, hi);
    }
    fail(e.span, "unknown function '" + e.name + "'");
    return push({});
  }
};

CompiledExpr::CompiledExpr(double value) { tape_.push_back(Instr{Code::Const, -1, -1, -1, -1, value}); }

bool CompiledExpr::uses_local(int i) const {
  return std::binary_search(locals_used_.begin(), locals_used_.end(), i);
}

bool CompiledExpr::is_discontinuous() const {
  for (const Instr& in : tape_)
    switch (in.code) {
      case Code::Steps: case Code::Latch: case Code::Lt: case Code::Le: case Code::Gt: case Code::Ge:
      case Code::Eq: case Code::Ne: case Code::And: case Code::Or: case Code::Not: case Code::If:
      case Code::Floor: case Code::Sign: case Code::Wrap:
        return true;
      default: break;
    }
  return false;
}

CompiledExpr compile(const spec::Expr& e, const Names& names, const ErrorFn& on_error) {
  Compiler c(names, on_error);
  return c.finish(e);
}

}  // namespace sp::expr
