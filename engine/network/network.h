// The oscillator network of a scene (paper Sec. 2.2-2.3): every oscillator and style
// adapter is one block of a single SUNDIALS state vector, integrated over each
// co-simulation step with its external inputs held. The model is immutable; a NetworkSim
// is the mutable workspace of one run.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dsl/spec/scene.h"
#include "engine/expr/expr.h"
#include "engine/plugin/node.h"

namespace sp::network {

class Block;
class Integrator;
struct RhsEnv;

/// Hooks into other parts of the engine, passed as callbacks to avoid a dependency.
struct NetworkOptions {
  /// Style dimension J of the pattern-model node named in spec::Style::model.
  std::function<int(const std::string& model_node)> style_dim;
  /// Mean training style of that model (the default initial style); empty: zeros.
  std::function<std::vector<double>(const std::string& model_node)> style_mean;
};

/// The immutable network: the layout of the one state vector, compiled expressions, blocks.
class NetworkModel {
 public:
  ~NetworkModel();
  /// Size of the ODE state vector (all blocks).
  int ode_size() const { return ode_size_; }
  const std::vector<std::unique_ptr<Block>>& blocks() const { return blocks_; }
  const spec::Integrator& integrator() const { return integrator_; }

  // Internal layout used by the simulation (engine/network/*.cc).
  struct External { engine::InputId input; int held; int size; };
  int ode_size_ = 0;
  int held_size_ = 0;
  int latch_size_ = 0;
  int unwrap_size_ = 0;
  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<External> externals_;
  std::vector<std::pair<expr::CompiledExpr, int>> latch_exprs_;  ///< expressions with events, first latch
  spec::Integrator integrator_;
  bool has_jacobian_ = true;
  bool has_stiff_ = false;
  bool reads_signals_ = false;   ///< some parameter expression reads signals (may jump each step)
};

/// Compiles the scene's network; errors go to ctx.error with source spans and the result
/// is then still a consistent (possibly empty) model.
std::unique_ptr<const NetworkModel> compile_network(const spec::Scene&, engine::BuildContext&,
                                                    const NetworkOptions& = {});

/// The mutable workspace of one run: the SUNDIALS context, memory and state vector.
class NetworkSim {
 public:
  explicit NetworkSim(const NetworkModel&);
  ~NetworkSim();
  NetworkSim(const NetworkSim&) = delete;
  NetworkSim& operator=(const NetworkSim&) = delete;

  /// Doubles needed by save_state/load_state (ODE state, event latches, unwrap counters).
  int state_size() const;
  /// The initial state (what a new run starts from).
  void initial_state(std::span<double> out) const;
  /// Copies the current state out / in (loading restarts the integrator's history).
  void save_state(std::span<double> out) const;
  void load_state(std::span<const double> in);
  /// Writes every declared output (phases unwrapped; the recorder wraps).
  void publish(std::span<double> signals) const;
  /// Advances by dt with inputs held over the step (read once from signals at t), then
  /// publishes. Never throws; a failure names the oscillator, its source location and t.
  engine::StepStatus advance(double t, double dt, std::span<double> signals,
                             const std::vector<engine::SignalSlot>& inputs);
  /// Right-hand-side evaluations so far (for benchmarks and tests).
  long rhs_evaluations() const { return rhs_count_; }

  // Used by the integrator callbacks.
  int rhs(double t, const double* y, double* ydot);
  int jacobian(double t, const double* y, double* J, bool stiff_only);  ///< dense, column-major n x n
  int rhs_part(double t, const double* y, double* ydot, bool stiff_part);

 private:
  const NetworkModel& model_;
  std::unique_ptr<Integrator> integrator_;
  std::vector<double> y_, held_, prev_held_, latches_;
  mutable std::vector<double> unwrap_;
  std::span<double> signals_;
  const std::vector<engine::SignalSlot>* inputs_ = nullptr;
  double t_ = 0.0;        ///< time of the current state
  double t_step_ = 0.0;   ///< start of the step being integrated
  bool restart_ = true;
  long rhs_count_ = 0;
  std::string error_;
  RhsEnv env(double t, const double* y) const;
};

}  // namespace sp::network
