// The `signal_blend` controller node: y = (1 - g(t)) a + g(t) b with g a smooth ramp from
// `start` over `ramp` seconds. Hands a robot over from one reference to another, e.g. from
// the sinusoidal walker that starts it walking to the learned pattern generator. With a
// constant `weight` it chooses between two signals by a parameter (the user's CoP: its own
// soles or, standing in the exoskeleton's shoes, the exoskeleton's; scenes/exo_setup.sps).
#include <cmath>
#include <optional>
#include <string>

#include "controllers/common/node_params.h"
#include "controllers/walking/sine_pattern.h"
#include "controllers/walking/sine_walker_node.h"

namespace sp::walking {
namespace {

class SignalBlendNode : public engine::Node {
 public:
  SignalBlendNode(engine::InputId a, engine::InputId b, Ramp g, double weight, engine::SignalSlot y)
      : a_(a), b_(b), g_(g), weight_(weight), y_(y) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    std::span<const double> a = ctx.in(a_), b = ctx.in(b_);
    if (a.size() != b.size() || static_cast<int>(a.size()) != y_.size)
      return engine::StepStatus::fail("inputs 'a' and 'b' must both have " + std::to_string(y_.size) + " elements");
    const double g = std::isnan(weight_) ? g_.at(ctx.t) : weight_;
    std::span<double> y = ctx.out(y_);
    for (size_t i = 0; i < y.size(); ++i) y[i] = (1.0 - g) * a[i] + g * b[i];
    return engine::StepStatus::fine();
  }

 private:
  engine::InputId a_, b_;
  Ramp g_;
  double weight_;   // NaN: the ramp
  engine::SignalSlot y_;
};

class SignalSumNode : public engine::Node {
 public:
  SignalSumNode(engine::InputId a, engine::InputId b, std::optional<engine::InputId> c, double gain, engine::SignalSlot y)
      : a_(a), b_(b), c_(c), gain_(gain), y_(y) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    std::span<const double> a = ctx.in(a_), b = ctx.in(b_);
    std::span<const double> c = c_ ? ctx.in(*c_) : std::span<const double>{};
    const size_t n = static_cast<size_t>(y_.size);
    if (a.size() != n || b.size() != n || (c_ && c.size() != n))
      return engine::StepStatus::fail("inputs 'a', 'b' and 'c' must all have " + std::to_string(n) + " elements");
    std::span<double> y = ctx.out(y_);
    for (size_t i = 0; i < n; ++i) y[i] = a[i] + gain_ * (b[i] - (c_ ? c[i] : 0.0));
    return engine::StepStatus::fine();
  }

 private:
  engine::InputId a_, b_;
  std::optional<engine::InputId> c_;
  double gain_;
  engine::SignalSlot y_;
};

}  // namespace

std::unique_ptr<engine::Node> make_signal_sum(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  const std::string a = r.required_text("a"), b = r.required_text("b");
  const int size = static_cast<int>(r.number("size", 0));
  const double gain = r.number("gain", 1.0);
  if (!r.ok()) return nullptr;
  if (size <= 0) {
    r.error("size", "'size' (elements of a, b, c and y) must be positive");
    return nullptr;
  }
  engine::InputId ia = ctx.input(a, size, r.span("a")), ib = ctx.input(b, size, r.span("b"));
  std::optional<engine::InputId> ic;
  if (n.param("c")) ic = ctx.input(r.required_text("c"), size, r.span("c"));
  engine::SignalSlot y = ctx.output(n.name, "y", size, false, n.span);
  if (!y.valid()) return nullptr;
  return std::make_unique<SignalSumNode>(ia, ib, ic, gain, y);
}

std::unique_ptr<engine::Node> make_signal_blend(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  const std::string a = r.required_text("a"), b = r.required_text("b");
  const int size = static_cast<int>(r.number("size", 0));
  Ramp g{r.number("start", 0.0), r.number("ramp", 1.0)};
  const double weight = n.param("weight") ? r.number("weight", 0.0) : std::nan("");   // in [0, 1]: the schema's bounds
  if (!r.ok()) return nullptr;
  if (size <= 0) {
    r.error("size", "'size' (elements of a, b and y) must be positive");
    return nullptr;
  }
  engine::InputId ia = ctx.input(a, size, r.span("a")), ib = ctx.input(b, size, r.span("b"));
  engine::SignalSlot y = ctx.output(n.name, "y", size, false, n.span);
  if (!y.valid()) return nullptr;
  return std::make_unique<SignalBlendNode>(ia, ib, g, weight, y);
}

}  // namespace sp::walking
