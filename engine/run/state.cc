#include "engine/run/state.h"

namespace sp::run {

State make_state(const Model& model) {
  State s;
  s.signals.assign(model.signals.total_size(), 0.0);
  world::WorldSim world(*model.world);
  s.world.resize(world.state_size());
  world.initial_state(s.world);
  network::NetworkSim net(*model.network);
  s.network.resize(net.state_size());
  net.initial_state(s.network);
  net.load_state(s.network);
  net.publish(s.signals);
  s.nodes.assign(model.node_state_size, 0.0);
  for (auto* stage : {&model.estimators, &model.controllers})
    for (const auto& g : *stage)
      g.node->init(std::span<double>(s.nodes).subspan(g.state_offset, g.state_size), s.signals);
  return s;
}

}  // namespace sp::run
