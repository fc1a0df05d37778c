// The node interface of the controller graph. A Node is part of the immutable compiled
// model: it holds configuration only. Everything that changes lives in the run state as a
// flat block of doubles that the node owns (Node::state_size), so run states copy cheaply.
// Physics sensors and actuators (PD servos) belong to the world (engine/world), the
// oscillators to the network (engine/network); nodes are estimators and controllers.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>

#include "dsl/spec/scene.h"
#include "engine/plugin/signals.h"

namespace sp::engine {

/// Where a node runs in the step (see engine/run/run_loop.cc for the whole order).
enum class Stage { Estimator, Controller };

/// Index of an input resolved after every node has declared its outputs.
using InputId = int;

/// Result of a step; never throw from a step.
struct StepStatus {
  bool ok = true;
  std::string message;   ///< what went wrong, for "diverged at t" reports
  static StepStatus fine() { return {}; }
  static StepStatus fail(std::string m) { return {false, std::move(m)}; }
};

struct StepContext {
  double t = 0.0;                    ///< time at the start of the step [s]
  double dt = 0.0;                   ///< step [s]
  std::span<double> signals;         ///< the whole signal vector
  std::span<double> state;           ///< this node's own state block
  const std::vector<SignalSlot>* inputs = nullptr;  ///< resolved InputIds

  std::span<const double> in(InputId id) const {
    const SignalSlot& s = (*inputs)[id];
    return {signals.data() + s.offset, static_cast<size_t>(s.size)};
  }
  double in1(InputId id) const { return signals[(*inputs)[id].offset]; }
  std::span<double> out(const SignalSlot& s) const {
    return {signals.data() + s.offset, static_cast<size_t>(s.size)};
  }
};

class Node {
 public:
  virtual ~Node() = default;
  virtual Stage stage() const = 0;
  virtual int state_size() const { return 0; }
  /// Writes the initial state block and may write initial outputs.
  virtual void init(std::span<double> state, std::span<double> signals) const {}
  virtual StepStatus step(const StepContext& ctx) const = 0;
};

/// Given to node factories while compiling: declares outputs, requests inputs, reports
/// errors at scene locations. Implemented by engine/run/compile.cc.
class BuildContext {
 public:
  virtual ~BuildContext() = default;
  /// Declares "node.output" of `size` doubles; reports a duplicate as an error.
  virtual SignalSlot output(const std::string& node, const std::string& output, int size,
                            bool phase, const spec::Span& span) = 0;
  /// Requests a signal by name; `size` = -1 accepts any size. Resolved (and checked) after
  /// all nodes are built; an unknown name becomes an error at `span`.
  virtual InputId input(const std::string& signal, int size, const spec::Span& span) = 0;
  /// Reports a scene error (the run does not start).
  virtual void error(const spec::Span& span, const std::string& message) = 0;
  virtual const spec::Scene& scene() const = 0;
  /// Directory of the scene file that declared `span`, for relative model paths.
  virtual std::string resolve_path(const std::string& path, const spec::Span& span) const = 0;
};

using NodeFactory = std::function<std::unique_ptr<Node>(const spec::Node&, BuildContext&)>;

/// Node kinds the run compiler can build. Built-ins register explicitly
/// (controllers/register.cc); plugins register from their entry point.
class NodeRegistry {
 public:
  void add(const std::string& kind, NodeFactory f);
  const NodeFactory* find(const std::string& kind) const;

 private:
  std::vector<std::pair<std::string, NodeFactory>> factories_;
};

NodeRegistry& node_registry();

}  // namespace sp::engine
