// The `tracking_error` controller node: E(t) = |a - b| / D (Sec. 4.3, Fig. 11), the averaged
// joint-angle error between the pattern generator's output and the observed motion.
#include <cmath>
#include <string>

#include "controllers/common/node_params.h"
#include "controllers/walking/sine_walker_node.h"

namespace sp::walking {
namespace {

class TrackingErrorNode : public engine::Node {
 public:
  TrackingErrorNode(engine::InputId a, engine::InputId b, engine::SignalSlot out) : a_(a), b_(b), out_(out) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    std::span<const double> a = ctx.in(a_), b = ctx.in(b_);
    if (a.size() != b.size() || a.empty())
      return engine::StepStatus::fail("inputs 'a' and 'b' have " + std::to_string(a.size()) + " and " +
                                      std::to_string(b.size()) + " elements; they must match");
    double sq = 0.0;
    for (size_t i = 0; i < a.size(); ++i) sq += (a[i] - b[i]) * (a[i] - b[i]);
    ctx.signals[out_.offset] = std::sqrt(sq) / static_cast<double>(a.size());
    return engine::StepStatus::fine();
  }

 private:
  engine::InputId a_, b_;
  engine::SignalSlot out_;
};

}  // namespace

std::unique_ptr<engine::Node> make_tracking_error(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  const std::string a = r.required_text("a"), b = r.required_text("b");
  if (!r.ok()) return nullptr;
  engine::InputId ia = ctx.input(a, -1, r.span("a")), ib = ctx.input(b, -1, r.span("b"));
  engine::SignalSlot out = ctx.output(n.name, "error", 1, false, n.span);
  if (!out.valid()) return nullptr;
  return std::make_unique<TrackingErrorNode>(ia, ib, out);
}

}  // namespace sp::walking
