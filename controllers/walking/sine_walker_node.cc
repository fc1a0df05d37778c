// The `sine_walker` controller node: the sinusoidal walking pattern (sine_pattern.h) of the
// phase signal it reads, as joint targets `y` for a `pd` node of the same body.
#include "controllers/walking/sine_walker_node.h"

#include <algorithm>
#include <cmath>

#include "controllers/walking/balance.h"
#include "controllers/walking/body_joints.h"
#include "controllers/walking/sine_pattern.h"
#include "controllers/walking/walker_phase.h"

namespace sp::walking {
namespace {

// Balance feedback (controllers/walking/balance.h): on when base_rpy or base_angvel is given.
struct Balance {
  engine::InputId rpy = -1, angvel = -1;    ///< base.rpy (roll, pitch, yaw), base.angvel
  BalanceGains gains;
  bool active() const { return rpy >= 0 || angvel >= 0; }
};

class SineWalkerNode : public engine::Node {
 public:
  SineWalkerNode(SinePatternParams p, WalkerJoints j, std::vector<double> initial, WalkerPhase src,
                 Balance bal, engine::SignalSlot y, engine::SignalSlot pattern, engine::SignalSlot phase_out)
      : p_(p), joints_(j), initial_(std::move(initial)), src_(src), bal_(bal), y_(y), pattern_(pattern),
        phase_out_(phase_out) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  int state_size() const override { return 1; }
  void init(std::span<double> state, std::span<double> signals) const override {
    state[0] = src_.initial;
    signals[phase_out_.offset] = src_.initial;
    sine_pattern(p_, joints_, src_.initial, 0.0, initial_, signals.subspan(y_.offset, y_.size));
    sine_pattern(p_, joints_, src_.initial, 0.0, initial_, signals.subspan(pattern_.offset, pattern_.size));
  }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    const double phi = src_.take(ctx);
    if (!std::isfinite(phi)) return engine::StepStatus::fail("the controller phase is not finite");
    ctx.signals[phase_out_.offset] = phi;
    std::span<double> y = ctx.out(y_);
    sine_pattern(p_, joints_, phi, ctx.t, initial_, y);
    std::span<double> pattern = ctx.out(pattern_);
    std::copy(y.begin(), y.end(), pattern.begin());
    if (bal_.active()) add_balance(ctx, y);
    return engine::StepStatus::fine();
  }

 private:
  void add_balance(const engine::StepContext& ctx, std::span<double> y) const {
    // on with the sway, from a standing start
    add_ankle_balance(bal_.gains, joints_, p_.sway.at(ctx.t), bal_.rpy >= 0 ? ctx.in(bal_.rpy) : std::span<const double>{},
                      bal_.angvel >= 0 ? ctx.in(bal_.angvel) : std::span<const double>{}, y);
  }

  SinePatternParams p_;
  WalkerJoints joints_;
  std::vector<double> initial_;
  WalkerPhase src_;
  Balance bal_;
  engine::SignalSlot y_, pattern_, phase_out_;
};

}  // namespace

Ramp read_ramp(controllers::NodeParams& r, const std::string& prefix, Ramp fallback) {
  return {r.number(prefix + "_start", fallback.start), r.number(prefix + "_ramp", fallback.duration)};
}

BalanceGains read_balance_gains(controllers::NodeParams& r) {
  BalanceGains g;
  g.roll = r.number("balance_roll", 0.0);
  g.roll_rate = r.number("balance_roll_rate", 0.0);
  g.pitch = r.number("balance_pitch", 0.0);
  g.pitch_rate = r.number("balance_pitch_rate", 0.0);
  return g;
}

bool read_sine_pattern(controllers::NodeParams& r, SinePatternParams* p) {
  SinePatternParams d;
  p->roll_amplitude = r.number("roll_amplitude", d.roll_amplitude);
  p->lift_amplitude = r.number("lift_amplitude", d.lift_amplitude);
  p->step_amplitude = r.number("step_amplitude", d.step_amplitude);
  p->arm_swing = r.number("arm_swing", d.arm_swing);
  p->lift_offset = r.number("lift_offset", d.lift_offset);
  p->stride_offset = r.number("stride_offset", d.stride_offset);
  p->hip_pitch_bias = r.number("hip_pitch_bias", d.hip_pitch_bias);
  p->knee_bias = r.number("knee_bias", d.knee_bias);
  p->ankle_pitch_bias = r.number("ankle_pitch_bias", d.ankle_pitch_bias);
  p->lean = r.number("lean", d.lean);
  p->hip_roll_bias = r.number("hip_roll_bias", d.hip_roll_bias);
  p->torso_pitch_bias = r.number("torso_pitch_bias", d.torso_pitch_bias);
  p->shoulder_pitch_bias = r.number("shoulder_pitch_bias", d.shoulder_pitch_bias);
  p->shoulder_roll_bias = r.number("shoulder_roll_bias", d.shoulder_roll_bias);
  p->elbow_bias = r.number("elbow_bias", d.elbow_bias);
  p->lift_threshold = r.number("lift_threshold", d.lift_threshold);
  if (!(p->lift_threshold >= 0.0 && p->lift_threshold < 1.0))
    r.error("lift_threshold", "lift_threshold must be in [0, 1) (0: the leg lifts over its whole half-wave)");
  read_walker_ramps(r, p);
  return r.ok();
}

bool walker_body(controllers::NodeParams& r, BodyJoints* body, WalkerJoints* joints) {
  if (!body_joints(r, "body", body)) return false;
  std::string missing;
  if (!find_walker_joints(body->names, joints, &missing)) {
    r.error("body", "body '" + r.text("body") + "' has no joint named '" + missing + "' (docs/walking.md lists the joints the pattern drives)");
    return false;
  }
  return true;
}

std::unique_ptr<engine::Node> make_sine_walker(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  BodyJoints body;
  WalkerJoints joints;
  if (!walker_body(r, &body, &joints)) return nullptr;
  SinePatternParams p;
  if (!read_sine_pattern(r, &p)) return nullptr;
  WalkerPhase src;
  if (!read_walker_phase(r, ctx, &src)) return nullptr;
  Balance bal;
  bal.gains = read_balance_gains(r);
  if (const std::string s = r.text("base_rpy"); !s.empty()) bal.rpy = ctx.input(s, 3, r.span("base_rpy"));
  if (const std::string s = r.text("base_angvel"); !s.empty()) bal.angvel = ctx.input(s, 3, r.span("base_angvel"));
  if (!r.ok()) return nullptr;
  engine::SignalSlot y = ctx.output(n.name, "y", static_cast<int>(body.names.size()), false, n.span);
  engine::SignalSlot pat = ctx.output(n.name, "pattern", static_cast<int>(body.names.size()), false, n.span);
  engine::SignalSlot ph = ctx.output(n.name, "phase", 1, true, n.span);
  if (!y.valid() || !pat.valid() || !ph.valid()) return nullptr;
  return std::make_unique<SineWalkerNode>(p, joints, body.initial, src, bal, y, pat, ph);
}

}  // namespace sp::walking
