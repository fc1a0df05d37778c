#include "controllers/walking/walker_phase.h"

#include <cmath>
#include <string>

namespace sp::walking {

double WalkerPhase::take(const engine::StepContext& ctx, double* rate_out) const {
  if (phase >= 0) {
    if (rate_out) *rate_out = omega;
    return ctx.in1(phase);
  }
  const double phi = ctx.state[0];
  double rate = omega;
  if (cop_phase >= 0) rate += k_r * std::sin(ctx.in1(cop_phase) - phi - offset);
  ctx.state[0] = phi + rate * ctx.dt;
  if (rate_out) *rate_out = rate;
  return phi;
}

bool read_walker_phase(controllers::NodeParams& r, engine::BuildContext& ctx, WalkerPhase* src) {
  const std::string phase = r.text("phase"), cop = r.text("cop_phase");
  src->omega = r.number("omega", src->omega);
  src->k_r = r.number("k_r", 0.0);
  src->offset = r.number("cop_offset", 0.0);
  src->initial = r.number("initial_phase", 0.0);
  if (!phase.empty() && !cop.empty()) {
    r.error("cop_phase", "give either 'phase' (an oscillator) or 'cop_phase' (the node's own oscillator), not both");
    return false;
  }
  if (!r.ok()) return false;
  if (!phase.empty()) src->phase = ctx.input(phase, 1, r.span("phase"));
  if (!cop.empty()) src->cop_phase = ctx.input(cop, 1, r.span("cop_phase"));
  return r.ok();
}

}  // namespace sp::walking
