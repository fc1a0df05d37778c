// Stepping a btMultiBody without btMultiBodyDynamicsWorld::stepSimulation: the calls the
// world makes for a multibody in Bullet 3.24, in its order, and nothing of what a world
// without collision objects or constraints does not need (docs/physics.md, "Step").
#pragma once

#include "engine/world/bullet.h"

namespace sp::world {

class DirectStepper {
 public:
  /// True if stepping every multibody of `world` with step() gives what world.stepSimulation
  /// gives: no collision objects, constraints or joint feedback, semi-implicit Euler
  /// (Bullet's RK4 path is not reproduced). The bodies stay owned by (added to) the world.
  static bool applies(const btMultiBodyDynamicsWorld& world);

  /// Advances `mb` (a multibody of `world`, whose gravity and solver settings are used) by
  /// dt, exactly as world.stepSimulation(dt, 0, dt) does: gravity is added to the forces
  /// already applied, the articulated-body pass steps the velocities, the positions follow,
  /// and the applied forces are cleared. Bullet's cached link transforms are left stale, as
  /// after stepSimulation.
  void step(const btMultiBodyDynamicsWorld& world, btMultiBody& mb, double dt);

 private:
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
};

}  // namespace sp::world
