// The controller phase of a walking pattern node (sine_walker, lipm_walker): a phase signal
// (an oscillator of the scene's network), or the node's own phase oscillator
// dphi/dt = omega + k_r sin(phi_r - phi - offset) coupled to a CoP phase signal phi_r
// (Morimoto et al. 2008), integrated with the step (explicit Euler, state[0]).
#pragma once

#include <cmath>

#include "controllers/common/node_params.h"
#include "engine/plugin/node.h"

namespace sp::walking {

struct WalkerPhase {
  engine::InputId phase = -1;       ///< external phase signal, or -1
  engine::InputId cop_phase = -1;   ///< CoP phase for the internal oscillator, or -1 (free-running)
  double omega = 2 * M_PI, k_r = 0.0, offset = 0.0, initial = 0.0;

  /// The phase used at this step (the pattern at t uses the phase at t); the node's own
  /// oscillator then advances state[0] over the step. *rate: its rate [rad/s] (omega for an
  /// external phase).
  double take(const engine::StepContext& ctx, double* rate = nullptr) const;
};

/// Reads phase, cop_phase, omega, k_r, cop_offset, initial_phase; false after an error.
bool read_walker_phase(controllers::NodeParams& r, engine::BuildContext& ctx, WalkerPhase* out);

}  // namespace sp::walking
