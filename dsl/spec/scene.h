// The checked scene (the Spec): what the language front end produces and the engine
// consumes. Plain data in SI units; every object keeps its source span.
#pragma once

#include "dsl/spec/body.h"
#include "dsl/spec/experiment.h"
#include "dsl/spec/network.h"
#include "dsl/spec/node.h"

namespace sp::spec {

struct SourceFile {
  std::string path;
  std::string sha256;
};

struct Scene {
  std::vector<SourceFile> files;      ///< the main file first, then imports
  Vec3 gravity{0, 0, -9.81};
  /// Bullet's integrator for the bodies: semi-implicit Euler (Bullet's default; what the
  /// stabilised PD and contact damping assume) or classical RK4 (forces held over the step).
  enum class PhysicsIntegrator { SemiImplicitEuler, Rk4 };
  PhysicsIntegrator physics_integrator = PhysicsIntegrator::SemiImplicitEuler;
  /// `world { max_joint_speed }`: Bullet clamps every joint and base speed to this (its
  /// default, 100, in rad/s for revolute joints, m/s for prismatic ones and the base).
  double max_joint_speed = 100.0;
  std::vector<Body> bodies;
  Ground ground;
  std::vector<Coupling> couplings;
  std::vector<Node> nodes;            ///< models, sensors, estimators, controllers
  Network network;
  Experiment experiment;
  std::map<std::string, std::string> parameters;  ///< resolved top-level parameters (for the manifest)
  std::map<std::string, std::string> overrides;   ///< `--set` values as given
  /// The `--set` values that are plain numbers, in SI units with their dimension (for sweep records).
  std::map<std::string, std::pair<double, Dim>> override_numbers;

  const Body* find_body(const std::string& n) const {
    for (const auto& b : bodies)
      if (b.name == n) return &b;
    return nullptr;
  }
  const Node* find_node(const std::string& n) const {
    for (const auto& x : nodes)
      if (x.name == n) return &x;
    return nullptr;
  }
};

}  // namespace sp::spec
