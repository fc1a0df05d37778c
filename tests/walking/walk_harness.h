// Runs a walking scene in-process (load, check, compile, run) and summarises the gait:
// outcome, forward and lateral travel, speed. Used by the walking tests.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tests/walking/mini_run.h"

namespace sp::walking::testing {

struct WalkSummary {
  bool loaded = false;          ///< the scene loaded and compiled
  std::string errors;           ///< diagnostics when not loaded
  MiniOutcome outcome;
  double forward = 0.0;         ///< base x at the end minus at the start [m]
  double lateral = 0.0;         ///< base y at the end minus at the start [m]
  double speed = 0.0;           ///< forward travel over the last 30 s / 30 s [m/s]
  double min_height = 0.0;      ///< lowest base height [m]
  /// "completed" or "fell at t" / "diverged at t: ..." for messages.
  std::string describe() const;
};

/// Runs `scene` (a path relative to the source tree) with `--set` overrides; `duration` > 0
/// shortens the experiment. Records base position and height plus `record`.
WalkSummary run_walk(const std::string& scene, const std::vector<std::pair<std::string, std::string>>& sets,
                     double duration = 0.0, const std::vector<std::string>& record = {},
                     MiniRecord* recorded = nullptr);

}  // namespace sp::walking::testing
