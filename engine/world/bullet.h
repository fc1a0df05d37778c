// The one header through which stylephase includes Bullet. Bullet's double-precision
// libraries (-float64) have a different btVector3 layout from the float ones: a translation
// unit compiled without BT_USE_DOUBLE_PRECISION can link against them silently and corrupt
// memory. CMake defines it for every target linking stylephase_bullet; this guard catches
// any file that includes Bullet another way.
#pragma once

#ifndef BT_USE_DOUBLE_PRECISION
#error "BT_USE_DOUBLE_PRECISION must be defined for Bullet's -float64 libraries (link stylephase_bullet)"
#endif

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include <array>

namespace sp::world {

/// Conversions between the spec's plain arrays and Bullet's vectors.
inline btVector3 to_bt(const std::array<double, 3>& v) { return btVector3(v[0], v[1], v[2]); }
inline std::array<double, 3> from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace sp::world
