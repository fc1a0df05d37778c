#include "tests/walking/cop_phase_stand_in.h"

#include <cmath>

#include "controllers/estimation/cop_phase_observer.h"
#include "controllers/walking/node_params.h"

namespace sp::walking::testing {
namespace {

class CopPhaseNode : public engine::Node {
 public:
  CopPhaseNode(estimation::CopPhaseConfig cfg, engine::InputId in, engine::SignalSlot phase, engine::SignalSlot amp)
      : obs_(cfg), in_(in), phase_(phase), amp_(amp) {}
  engine::Stage stage() const override { return engine::Stage::Estimator; }
  int state_size() const override { return estimation::CopPhaseObserver::state_size(); }
  void init(std::span<double> state, std::span<double> signals) const override { obs_.init(state); }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    estimation::CopPhaseOutput o;
    if (ctx.t > 0) obs_.update(ctx.state, ctx.in1(in_), ctx.dt, &o);
    else o = obs_.output(ctx.state);
    ctx.signals[phase_.offset] = o.phase;
    ctx.signals[amp_.offset] = o.amplitude;
    return engine::StepStatus::fine();
  }

 private:
  estimation::CopPhaseObserver obs_;
  engine::InputId in_;
  engine::SignalSlot phase_, amp_;
};

std::unique_ptr<engine::Node> make(const spec::Node& n, engine::BuildContext& ctx) {
  NodeParams r(n, ctx);
  estimation::CopPhaseConfig cfg;
  cfg.omega = r.number("omega", cfg.omega);
  cfg.cutoff = r.number("cutoff", cfg.cutoff);
  const std::string sig = r.required_text("signal");
  if (!r.ok()) return nullptr;
  engine::InputId in = ctx.input(sig, 1, r.span("signal"));
  auto ph = ctx.output(n.name, "phase", 1, true, n.span);
  auto amp = ctx.output(n.name, "amplitude", 1, false, n.span);
  return std::make_unique<CopPhaseNode>(cfg, in, ph, amp);
}

}  // namespace

void add_cop_phase_stand_in(engine::NodeRegistry& reg) {
  if (!reg.find("cop_phase")) reg.add("cop_phase", make);
}

}  // namespace sp::walking::testing
