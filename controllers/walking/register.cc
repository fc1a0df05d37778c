// Node kinds of controllers/walking, registered explicitly (see controllers/register.cc).
#include "controllers/walking/sine_walker_node.h"
#include "engine/plugin/node.h"

namespace sp::controllers {

void register_walking_nodes(engine::NodeRegistry& reg) {
  reg.add("sine_walker", walking::make_sine_walker);
  reg.add("lipm_walker", walking::make_lipm_walker);
  reg.add("observed_motion", walking::make_observed_motion);
  reg.add("tracking_error", walking::make_tracking_error);
  reg.add("signal_blend", walking::make_signal_blend);
  reg.add("signal_sum", walking::make_signal_sum);
  reg.add("recorded_pattern", walking::make_recorded_pattern);
  reg.add("ankle_balance", walking::make_ankle_balance);
}

}  // namespace sp::controllers
