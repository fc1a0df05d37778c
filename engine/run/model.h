// The compiled, immutable model of one scene (as MuJoCo's mjModel or a Drake System):
// the world layout, the oscillator network, the controller graph and the experiment,
// all resolved to signal slots. Nothing in it changes while running; every run owns a
// separate State (engine/run/state.h), so many runs can share one Model.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dsl/spec/scene.h"
#include "engine/expr/expr.h"
#include "engine/network/network.h"
#include "engine/plugin/node.h"
#include "engine/plugin/signals.h"
#include "engine/world/world_model.h"

namespace sp::run {

/// One node of the controller graph with its state block and run-loop stage.
struct GraphNode {
  std::string name;
  std::string kind;
  spec::Span span;
  std::unique_ptr<const engine::Node> node;
  int state_offset = 0;
  int state_size = 0;
};

/// A scene error found while compiling or running, located in the scene text.
struct SceneError {
  spec::Span span;
  std::string message;
  std::vector<std::string> notes;
};

struct RecordColumn {
  std::string name;
  engine::SignalSlot slot;   // size 1
};

struct CompiledMetric {
  std::string name;
  std::string reducer;
  expr::CompiledExpr value;
  double from = 0.0, to = 0.0;
  spec::Span span;
};

struct CompiledStop {
  std::string label;
  expr::CompiledExpr condition;
  spec::Span span;
};

struct Model {
  spec::Scene scene;
  engine::SignalTable signals;
  std::vector<engine::SignalSlot> inputs;        ///< resolved InputIds of every stage
  std::unique_ptr<const world::WorldModel> world;
  std::unique_ptr<const network::NetworkModel> network;
  std::vector<GraphNode> estimators;              ///< stage 2, in dependency order
  std::vector<GraphNode> controllers;             ///< stage 4, in dependency order
  int node_state_size = 0;
  std::vector<RecordColumn> record;
  std::vector<CompiledMetric> metrics;
  std::vector<CompiledStop> stops;
  double step = 0.5e-3;
  long steps = 0;                                 ///< duration / step
  long record_stride = 1;                         ///< record every n-th step
};

}  // namespace sp::run
