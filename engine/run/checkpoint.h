// Checkpoints of a run (docs/long-runs.md): DIR/checkpoint.bin holds the whole run state at the
// start of a step (engine/run/state.h: world, network, node blocks, signals), the run's progress
// (metric accumulators, event latches) and where the recorder was (rows and bytes of
// signals.csv), so that `stylephase run --resume DIR` continues as if never stopped. The file:
// a first line "stylephase-checkpoint/1", a second line of JSON (the header: what the run was,
// the sizes of the vectors), then the vectors as raw little-endian doubles.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/run/run_loop.h"
#include "engine/run/state.h"

namespace sp::run {

struct Checkpoint {
  nlohmann::ordered_json header;   ///< the caller's fields, plus "step", "t" and "sizes"
  State state;
  RunProgress progress;
};

/// Writes `path` atomically. False and *error on failure.
bool write_checkpoint(const std::string& path, const Checkpoint& c, std::string* error);
/// Reads `path`. False and *error (naming the file) when absent, of another format or cut short.
bool read_checkpoint(const std::string& path, Checkpoint* c, std::string* error);

}  // namespace sp::run
