// The `ankle_balance` controller node: y = target + the balance feedback of balance.h on the
// body's ankle roll and pitch joints, gated by a ramp (on from `start` over `ramp`). A
// replayed pattern (recorded_pattern) carries no feedback of the body's state; a user that
// replays its intention balances with this, as the sinusoidal walker that recorded it did.
#include <string>

#include "controllers/common/node_params.h"
#include "controllers/walking/balance.h"
#include "controllers/walking/body_joints.h"
#include "controllers/walking/sine_walker_node.h"

namespace sp::walking {
namespace {

class AnkleBalanceNode : public engine::Node {
 public:
  AnkleBalanceNode(WalkerJoints j, BalanceGains g, Ramp gate, engine::InputId target, engine::InputId rpy,
                   engine::InputId angvel, engine::SignalSlot y)
      : joints_(j), gains_(g), gate_(gate), target_(target), rpy_(rpy), angvel_(angvel), y_(y) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    std::span<const double> target = ctx.in(target_);
    std::span<double> y = ctx.out(y_);
    std::copy(target.begin(), target.end(), y.begin());
    add_ankle_balance(gains_, joints_, gate_.at(ctx.t), rpy_ >= 0 ? ctx.in(rpy_) : std::span<const double>{},
                      angvel_ >= 0 ? ctx.in(angvel_) : std::span<const double>{}, y);
    return engine::StepStatus::fine();
  }

 private:
  WalkerJoints joints_;
  BalanceGains gains_;
  Ramp gate_;
  engine::InputId target_, rpy_, angvel_;
  engine::SignalSlot y_;
};

}  // namespace

std::unique_ptr<engine::Node> make_ankle_balance(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  BodyJoints body;
  WalkerJoints joints;
  if (!walker_body(r, &body, &joints)) return nullptr;
  const std::string target = r.signal("target");
  const std::string rpy = r.text("base_rpy"), angvel = r.text("base_angvel");
  const BalanceGains g = read_balance_gains(r);
  const Ramp gate{r.number("start", 0.0), r.number("ramp", 0.0)};
  if (!r.ok()) return nullptr;
  if (rpy.empty() && angvel.empty()) {
    r.error("base_rpy", "give base_rpy (the body's base.rpy) and/or base_angvel (its base.angvel)");
    return nullptr;
  }
  const int size = static_cast<int>(body.names.size());
  engine::InputId it = ctx.input(target, size, r.span("target"));
  engine::InputId ir = rpy.empty() ? -1 : ctx.input(rpy, 3, r.span("base_rpy"));
  engine::InputId ia = angvel.empty() ? -1 : ctx.input(angvel, 3, r.span("base_angvel"));
  engine::SignalSlot y = ctx.output(n.name, "y", size, false, n.span);
  if (!y.valid()) return nullptr;
  return std::make_unique<AnkleBalanceNode>(joints, g, gate, it, ir, ia, y);
}

}  // namespace sp::walking
