// A stand-in for engine/run while it does not build: the same step order (sensors,
// estimators, controllers, record, network, world) on the pieces that exist, with a
// base-height fall check. Lets the walking tests find working parameters early.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dsl/spec/scene.h"

namespace sp::walking::testing {

struct MiniRecord {
  std::vector<std::string> names;      ///< recorded signal elements
  std::vector<double> t;               ///< sample times [s]
  std::vector<std::vector<double>> rows;
  /// Column index by name, -1 if absent.
  int column(const std::string& name) const;
};

struct MiniOutcome {
  bool compiled = false;
  std::string errors;
  bool fell = false;
  bool diverged = false;
  double t_end = 0.0;
  std::string message;
};

/// Runs `scene` for its experiment duration (or `duration` > 0), recording `record` (signal
/// names; vectors expand to [i]) every `record_every` seconds; falls when `body`.base.height
/// < fall_height.
MiniOutcome mini_run(const spec::Scene& scene, const std::vector<std::string>& record, double record_every,
                     double duration, const std::string& body, double fall_height, MiniRecord* out);

}  // namespace sp::walking::testing
