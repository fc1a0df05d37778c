// The expression compiler: folding, every operator, schedules, events, derivatives, errors.
#include "engine/expr/expr.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp::expr {
namespace {

using Op = spec::Expr::Op;

spec::Expr num(double v) { return spec::Expr::constant(v); }
spec::Expr node(Op op, std::vector<spec::Expr> args, std::string name = {}) {
  spec::Expr e;
  e.op = op;
  e.args = std::move(args);
  e.name = std::move(name);
  return e;
}
spec::Expr call(std::string f, std::vector<spec::Expr> args) { return node(Op::Call, std::move(args), std::move(f)); }
spec::Expr local(std::string n) { return node(Op::Local, {}, std::move(n)); }
spec::Expr time() { return node(Op::Time, {}); }
spec::Expr signal(std::string n) { return node(Op::Signal, {}, std::move(n)); }

struct Fixture {
  std::vector<std::string> errors;
  Names names;
  Fixture() {
    names.local = [](const std::string& n) -> std::optional<int> {
      if (n == "x") return 0;
      if (n == "y") return 1;
      return std::nullopt;
    };
    names.signal = [](const std::string& n, const spec::Span&) -> std::optional<engine::InputId> {
      if (n == "a.b") return 0;
      return std::nullopt;
    };
  }
  CompiledExpr make(const spec::Expr& e) {
    return compile(e, names, [this](const spec::Span&, const std::string& m) { errors.push_back(m); });
  }
};

TEST(Expr, ConstantSubtreesFoldToOneConstant) {
  Fixture f;
  auto e = f.make(node(Op::Mul, {num(2), call("sin", {num(0.5)})}));
  ASSERT_TRUE(f.errors.empty());
  EXPECT_TRUE(e.is_constant());
  EXPECT_DOUBLE_EQ(e.constant_value(), 2 * std::sin(0.5));
}

TEST(Expr, EvaluatesLocalsTimeAndSignals) {
  Fixture f;
  // x * y + t - a.b / 4
  auto e = f.make(node(Op::Sub, {node(Op::Add, {node(Op::Mul, {local("x"), local("y")}), time()}),
                                 node(Op::Div, {signal("a.b"), num(4)})}));
  ASSERT_TRUE(f.errors.empty());
  EXPECT_FALSE(e.is_constant());
  EXPECT_TRUE(e.uses_time());
  EXPECT_TRUE(e.uses_signals());
  double locals[2] = {3, 5}, signals[3] = {0, 8, 0};
  engine::SignalSlot slots[1] = {{1, 1, false}};
  EXPECT_DOUBLE_EQ(e.eval(Env{2.0, signals, slots, locals, nullptr}), 15 + 2 - 2);
}

TEST(Expr, OperatorsAndFunctionsMatchTheLibrary) {
  Fixture f;
  double locals[2] = {0.7, -1.3};
  Env env{0, nullptr, nullptr, locals, nullptr};
  auto x = local("x"), y = local("y");
  struct Case { spec::Expr e; double want; };
  std::vector<Case> cases = {
      {node(Op::Pow, {x, num(3)}), std::pow(0.7, 3)},
      {node(Op::Pow, {x, num(-2)}), std::pow(0.7, -2)},
      {node(Op::Pow, {x, y}), std::pow(0.7, -1.3)},
      {node(Op::Neg, {y}), 1.3},
      {node(Op::Lt, {y, x}), 1},
      {node(Op::Ge, {y, x}), 0},
      {node(Op::And, {x, num(0)}), 0},
      {node(Op::Or, {x, num(0)}), 1},
      {node(Op::Not, {x}), 0},
      {node(Op::If, {node(Op::Gt, {x, num(0.5)}), num(10), num(20)}), 10},
      {call("atan2", {y, x}), std::atan2(-1.3, 0.7)},
      {call("wrap", {y}), -1.3},   // wrap maps to [-pi, pi), as in the language reference
      {call("clamp", {y, num(-1), num(1)}), -1},
      {call("min", {x, y}), -1.3},
      {call("max", {x, y}), 0.7},
      {call("tanh", {y}), std::tanh(-1.3)},
      {call("sign", {y}), -1},
      {call("floor", {y}), -2},
      {call("abs", {y}), 1.3},
      {call("exp", {x}), std::exp(0.7)},
      {call("log", {x}), std::log(0.7)},
      {call("sqrt", {x}), std::sqrt(0.7)},
  };
  for (auto& c : cases) {
    auto e = f.make(c.e);
    ASSERT_TRUE(f.errors.empty());
    EXPECT_NEAR(e.eval(env), c.want, 1e-14);
  }
}

TEST(Expr, SchedulesInterpolateAndHold) {
  Fixture f;
  spec::Expr lin = node(Op::Piecewise, {time()});
  lin.table = {{0, 0}, {5, 20}, {10, 20}};
  spec::Expr step = node(Op::Steps, {time()});
  step.table = {{1, 3}, {2, 7}};
  auto l = f.make(lin), s = f.make(step);
  ASSERT_TRUE(f.errors.empty());
  EXPECT_DOUBLE_EQ(l.eval(Env{-1}), 0);
  EXPECT_DOUBLE_EQ(l.eval(Env{2.5}), 10);
  EXPECT_DOUBLE_EQ(l.eval(Env{7}), 20);
  EXPECT_DOUBLE_EQ(l.eval(Env{50}), 20);
  EXPECT_DOUBLE_EQ(s.eval(Env{0.5}), 3);   // before the first point: the first value
  EXPECT_DOUBLE_EQ(s.eval(Env{1.5}), 3);
  EXPECT_DOUBLE_EQ(s.eval(Env{2.0}), 7);
}

TEST(Expr, LatchSwitchesOnceAndStays) {
  Fixture f;
  // after(a.b > 1) * 30
  auto e = f.make(node(Op::Mul, {node(Op::Latch, {node(Op::Gt, {signal("a.b"), num(1)})}), num(30)}));
  ASSERT_TRUE(f.errors.empty());
  ASSERT_EQ(e.latch_count(), 1);
  double latch = 0, sig = 0.5;
  engine::SignalSlot slot{0, 1, false};
  Env env{0, &sig, &slot, nullptr, &latch};
  e.update_latches(env, {&latch, 1});
  EXPECT_EQ(e.eval(env), 0);
  sig = 2;
  e.update_latches(env, {&latch, 1});
  EXPECT_EQ(e.eval(env), 30);
  sig = 0;   // the event stays
  e.update_latches(env, {&latch, 1});
  EXPECT_EQ(e.eval(env), 30);
}

TEST(Expr, ForwardDerivativesMatchFiniteDifferences) {
  Fixture f;
  auto x = local("x"), y = local("y");
  // mu * (1 - x^2) * y - x, sin(x*y)/(1+x^2), atan2(-y, x), sqrt(exp(x)+y^2)
  std::vector<spec::Expr> exprs = {
      node(Op::Sub, {node(Op::Mul, {node(Op::Mul, {num(1000), node(Op::Sub, {num(1), node(Op::Pow, {x, num(2)})})}), y}), x}),
      node(Op::Div, {call("sin", {node(Op::Mul, {x, y})}), node(Op::Add, {num(1), node(Op::Pow, {x, num(2)})})}),
      call("atan2", {node(Op::Neg, {y}), x}),
      call("sqrt", {node(Op::Add, {call("exp", {x}), node(Op::Mul, {y, y})})}),
      node(Op::Pow, {call("abs", {x}), y}),
  };
  for (const auto& ex : exprs) {
    auto e = f.make(ex);
    ASSERT_TRUE(f.errors.empty());
    for (int wrt = 0; wrt < 2; ++wrt) {
      double l[2] = {0.8, -0.6}, d = 0;
      double v = e.eval_with_derivative(Env{0, nullptr, nullptr, l, nullptr}, wrt, &d);
      EXPECT_DOUBLE_EQ(v, e.eval(Env{0, nullptr, nullptr, l, nullptr}));
      const double h = 1e-6;
      double lp[2] = {l[0], l[1]}, lm[2] = {l[0], l[1]};
      lp[wrt] += h;
      lm[wrt] -= h;
      double fd = (e.eval(Env{0, nullptr, nullptr, lp, nullptr}) - e.eval(Env{0, nullptr, nullptr, lm, nullptr})) / (2 * h);
      EXPECT_NEAR(d, fd, 1e-6 * std::max(1.0, std::abs(fd))) << "wrt " << wrt;
    }
  }
}

TEST(Expr, UnknownNamesAndBadArityAreErrors) {
  Fixture f;
  auto e = f.make(node(Op::Add, {local("nope"), signal("no.signal")}));
  ASSERT_EQ(f.errors.size(), 2u);
  EXPECT_NE(f.errors[0].find("unknown name 'nope'"), std::string::npos);
  EXPECT_NE(f.errors[1].find("unknown signal 'no.signal'"), std::string::npos);
  EXPECT_TRUE(std::isnan(e.eval(Env{})));
  f.errors.clear();
  f.make(call("atan2", {num(1)}));
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_NE(f.errors[0].find("expects 2"), std::string::npos);
  f.errors.clear();
  f.make(call("frobnicate", {num(1)}));
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_NE(f.errors[0].find("unknown function 'frobnicate'"), std::string::npos);
}

TEST(Expr, LongTapesUseTheHeapBufferCorrectly) {
  Fixture f;
  spec::Expr e = local("x");
  for (int i = 0; i < 300; ++i) e = node(Op::Add, {e, local("y")});
  auto c = f.make(e);
  ASSERT_GT(c.size(), CompiledExpr::kStackSlots);
  double l[2] = {1, 0.5};
  EXPECT_DOUBLE_EQ(c.eval(Env{0, nullptr, nullptr, l, nullptr}), 1 + 150);
}

}  // namespace
}  // namespace sp::expr
