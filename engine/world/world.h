// The physics world of a run: the checked scene's bodies, ground, couplings and actuators
// compiled once into an immutable WorldModel, and a WorldSim that owns one run's
// btMultiBodyDynamicsWorld. The run loop (engine/run) calls exactly this API; Bullet types
// stay out of this header.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dsl/spec/scene.h"
#include "engine/plugin/node.h"
#include "engine/plugin/signals.h"

namespace sp::world {

// Immutable: layout, indices, gains, actuator and sensor configuration. Built once.
class WorldModel;

/// Declares every published physics signal in `ctx` (signal "robot.r_knee.angle" is output
/// "r_knee.angle" of node "robot"), requests actuator inputs, and reports scene errors at
/// their spans. Returns null after errors. The model publishes every signal it declares
/// until publish_only_read restricts it.
std::unique_ptr<WorldModel> compile_world(const spec::Scene& scene, engine::BuildContext& ctx);

/// Publishes only the world signals that some reader uses. `read` has one entry per element
/// of the signal vector, non-zero where an input, a recorded column or an expression reads
/// it (the run compiler marks them once every reader is known). A signal none of whose
/// elements is read is not computed or written; WorldSim sets its values to NaN once, so
/// an unpublished value can never be taken for a current one.
void publish_only_read(WorldModel& model, std::span<const char> read);

/// True for node kinds the world implements ("pd", "joint_torque"): the run compiler skips them.
bool handles_node_kind(const std::string& kind);

/// How WorldSim advances Bullet by one step.
enum class Stepping {
  /// Direct when the scene allows it, else World. Direct steps each btMultiBody itself with
  /// the calls btMultiBodyDynamicsWorld::stepSimulation makes for it (gravity, articulated-
  /// body velocity step, position step, force clearing) and skips what such a scene does not
  /// use (collision detection, islands, constraint solver, interpolation transforms): the
  /// same result bit for bit, faster. Used with the spring-damper ground and Bullet's
  /// semi-implicit Euler; a `bullet` ground or the RK4 integrator steps through the world.
  Auto,
  /// Always btMultiBodyDynamicsWorld::stepSimulation (the reference for tests and benchmarks).
  World,
};

/// Mutable workspace owning the btMultiBodyDynamicsWorld of one run. Everything that
/// determines the future lives in the flat state vector (save_state/load_state).
class WorldSim {
 public:
  explicit WorldSim(const WorldModel& model, Stepping stepping = Stepping::Auto);
  ~WorldSim();
  WorldSim(const WorldSim&) = delete;
  WorldSim& operator=(const WorldSim&) = delete;

  /// Doubles in the run state: base pose/twist, q and qdot of every body, PD inertia cache.
  int state_size() const;
  /// Copies the current state out (cheap: a flat vector).
  void save_state(std::span<double> out) const;
  /// Sets the simulation to a saved state and refreshes the kinematics.
  void load_state(std::span<const double> in);
  /// The state from the scene's initial positions and velocities.
  void initial_state(std::span<double> out) const;

  /// Stage 1 of the run loop: writes every sensor signal for the current state at time t.
  void publish_sensors(double t, std::span<double> signals);
  /// Stage 5: reads actuator inputs (InputIds resolved in `inputs`), applies joint torques,
  /// contact and coupling forces, steps Bullet by dt, and checks divergence (NaN, exploding
  /// velocity, speed pinned at the cap, runaway penetration), naming body, link and quantity.
  engine::StepStatus step(double t, double dt, std::span<double> signals,
                          const std::vector<engine::SignalSlot>& inputs);

  /// The model this simulation runs.
  const WorldModel& model() const;
  /// True if steps bypass btMultiBodyDynamicsWorld::stepSimulation (Stepping::Auto chose Direct).
  bool steps_directly() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sp::world
