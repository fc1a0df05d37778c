// The `sine_walker` controller node: the sinusoidal walking pattern (sine_pattern.h) of the
// phase signal it reads, as joint targets `y` for a `pd` node of the same body.
#include "controllers/walking/sine_walker_node.h"

#include <cmath>

#include "controllers/walking/node_params.h"
#include "controllers/walking/sine_pattern.h"

namespace sp::walking {
namespace {

class SineWalkerNode : public engine::Node {
 public:
  SineWalkerNode(SinePatternParams p, WalkerJoints j, std::vector<double> initial, engine::InputId phase,
                 engine::SignalSlot y)
      : p_(p), joints_(j), initial_(std::move(initial)), phase_(phase), y_(y) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  void init(std::span<double>, std::span<double> signals) const override {
    sine_pattern(p_, joints_, 0.0, 0.0, initial_, signals.subspan(y_.offset, y_.size));
  }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    const double phi = ctx.in1(phase_);
    if (!std::isfinite(phi)) return engine::StepStatus::fail("the phase input is not finite");
    sine_pattern(p_, joints_, phi, ctx.t, initial_, ctx.out(y_));
    return engine::StepStatus::fine();
  }

 private:
  SinePatternParams p_;
  WalkerJoints joints_;
  std::vector<double> initial_;
  engine::InputId phase_;
  engine::SignalSlot y_;
};

Ramp read_ramp(NodeParams& r, const std::string& prefix, Ramp fallback) {
  return {r.number(prefix + "_start", fallback.start), r.number(prefix + "_ramp", fallback.duration)};
}

}  // namespace

bool read_sine_pattern(NodeParams& r, SinePatternParams* p) {
  SinePatternParams d;
  p->roll_amplitude = r.number("roll_amplitude", d.roll_amplitude);
  p->lift_amplitude = r.number("lift_amplitude", d.lift_amplitude);
  p->step_amplitude = r.number("step_amplitude", d.step_amplitude);
  p->arm_swing = r.number("arm_swing", d.arm_swing);
  p->lift_offset = r.number("lift_offset", d.lift_offset);
  p->hip_pitch_bias = r.number("hip_pitch_bias", d.hip_pitch_bias);
  p->knee_bias = r.number("knee_bias", d.knee_bias);
  p->ankle_pitch_bias = r.number("ankle_pitch_bias", d.ankle_pitch_bias);
  p->lean = r.number("lean", d.lean);
  p->hip_roll_bias = r.number("hip_roll_bias", d.hip_roll_bias);
  p->torso_pitch_bias = r.number("torso_pitch_bias", d.torso_pitch_bias);
  p->shoulder_pitch_bias = r.number("shoulder_pitch_bias", d.shoulder_pitch_bias);
  p->shoulder_roll_bias = r.number("shoulder_roll_bias", d.shoulder_roll_bias);
  p->elbow_bias = r.number("elbow_bias", d.elbow_bias);
  p->posture = read_ramp(r, "posture", d.posture);
  p->sway = read_ramp(r, "sway", d.sway);
  p->step = read_ramp(r, "step", d.step);
  p->walk = read_ramp(r, "walk", d.walk);
  return r.ok();
}

std::unique_ptr<engine::Node> make_sine_walker(const spec::Node& n, engine::BuildContext& ctx) {
  NodeParams r(n, ctx);
  BodyJoints body;
  if (!body_joints(r, "body", &body)) return nullptr;
  WalkerJoints joints;
  std::string missing;
  if (!find_walker_joints(body.names, &joints, &missing)) {
    r.error("body", "body '" + r.text("body") + "' has no joint named '" + missing + "' (docs/walking.md lists the joints the pattern drives)");
    return nullptr;
  }
  SinePatternParams p;
  const std::string phase = r.required_text("phase");
  if (!read_sine_pattern(r, &p) || phase.empty()) return nullptr;
  engine::InputId in = ctx.input(phase, 1, r.span("phase"));
  engine::SignalSlot y = ctx.output(n.name, "y", static_cast<int>(body.names.size()), false, n.span);
  if (!y.valid()) return nullptr;
  return std::make_unique<SineWalkerNode>(p, joints, body.initial, in, y);
}

}  // namespace sp::walking
