// The mutable run state (as MuJoCo's mjData or a Drake Context): plain vectors, cheap to
// copy, so a run can be checkpointed, forked or replayed. The Bullet world and the SUNDIALS
// memory are workspaces rebuilt from it (engine/run/run_loop.cc).
#pragma once

#include <vector>

#include "engine/run/model.h"

namespace sp::run {

struct State {
  double t = 0.0;
  long step = 0;
  std::vector<double> world;     ///< WorldSim::save_state
  std::vector<double> network;   ///< NetworkSim::save_state
  std::vector<double> nodes;     ///< every graph node's state block
  std::vector<double> signals;   ///< the signal vector (Model::signals)
};

/// The initial state of a model: scene initial positions, oscillator initial phases,
/// node initial states.
State make_state(const Model& model);

}  // namespace sp::run
