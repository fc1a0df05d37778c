// Ground model (b): Bullet's own collision and friction between the links' shapes and a
// static ground plane. Collision filtering keeps only link-ground pairs (no self or
// body-body collision); deactivation is off so sleeping islands never skip applied forces.
#pragma once

#include <memory>
#include <vector>

#include "engine/world/bullet.h"
#include "engine/world/world_model.h"

namespace sp::world {

class BulletGround {
 public:
  BulletGround(const WorldModel& m, const std::vector<std::unique_ptr<btMultiBody>>& bodies,
               btMultiBodyDynamicsWorld& world);
  ~BulletGround();
  BulletGround(const BulletGround&) = delete;
  BulletGround& operator=(const BulletGround&) = delete;
  /// Moves the colliders to the multibodies' current poses (after a state load).
  void sync_colliders(const std::vector<std::unique_ptr<btMultiBody>>& bodies);

 private:
  btMultiBodyDynamicsWorld& world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::unique_ptr<btStaticPlaneShape> plane_shape_;
  std::unique_ptr<btRigidBody> plane_;
  btAlignedObjectArray<btQuaternion> world_to_local_;
  btAlignedObjectArray<btVector3> local_origin_;
};

}  // namespace sp::world
