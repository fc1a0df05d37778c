// Explicit registration of every built-in controller-graph node kind (one file, as in
// MuJoCo's plugin libraries). Each area adds its kinds to its own register_* function.
#include "controllers/register.h"

namespace sp::controllers {

void register_pattern_nodes(engine::NodeRegistry&);
void register_estimation_nodes(engine::NodeRegistry&);
void register_walking_nodes(engine::NodeRegistry&);

void register_builtin_nodes(engine::NodeRegistry& reg) {
  register_pattern_nodes(reg);
  register_estimation_nodes(reg);
  register_walking_nodes(reg);
}

}  // namespace sp::controllers
