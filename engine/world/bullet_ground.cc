#include "engine/world/bullet_ground.h"

#include "engine/world/link_axes.h"

namespace sp::world {
namespace {

constexpr int kGroundGroup = 1;
constexpr int kLinkGroup = 2;

// One shape placed at `at` in the link frame, as seen from the link's COM in Bullet's axes.
void add_shape(const LinkModel& l, const spec::Shape& s, const Vec3& at, btCompoundShape& compound,
               std::vector<std::unique_ptr<btCollisionShape>>& keep) {
  std::unique_ptr<btCollisionShape> child;
  switch (s.kind) {
    case spec::Shape::Kind::Box: child = std::make_unique<btBoxShape>(0.5 * to_bt(s.size)); break;
    case spec::Shape::Kind::Sphere: child = std::make_unique<btSphereShape>(s.radius); break;
    case spec::Shape::Kind::Capsule: child = std::make_unique<btCapsuleShapeZ>(s.radius, s.length); break;
    case spec::Shape::Kind::Cylinder:
      child = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
      break;
    case spec::Shape::Kind::None: return;
  }
  child->setMargin(0.001);
  btTransform offset;
  offset.setIdentity();
  offset.setOrigin(to_bullet_axes(l, to_bt(at) - to_bt(l.com)));
  // the shape is along the spec link's axes (or turned from them by its quat)
  const btQuaternion turn(s.quat[0], s.quat[1], s.quat[2], s.quat[3]);
  if (l.rotated) offset.setRotation(s.turned() ? axes_quat(l).inverse() * turn : axes_quat(l).inverse());
  else if (s.turned()) offset.setRotation(turn);
  compound.addChildShape(offset, child.get());
  keep.push_back(std::move(child));
}

// The link's shapes (its shape at shape_offset, and any further ones) in one compound; null
// without a shape.
std::unique_ptr<btCollisionShape> make_shape(const LinkModel& l, std::vector<std::unique_ptr<btCollisionShape>>& keep) {
  if (l.shape.kind == spec::Shape::Kind::None && l.more_shapes.empty()) return nullptr;
  auto compound = std::make_unique<btCompoundShape>();
  add_shape(l, l.shape, l.shape_offset, *compound, keep);
  for (const auto& m : l.more_shapes) add_shape(l, m.shape, m.offset, *compound, keep);
  return compound;
}

}  // namespace

BulletGround::BulletGround(const WorldModel& m, const std::vector<std::unique_ptr<btMultiBody>>& bodies,
                           btMultiBodyDynamicsWorld& world)
    : world_(world) {
  for (size_t bi = 0; bi < bodies.size(); ++bi) {
    btMultiBody* mb = bodies[bi].get();
    const BodyModel& b = m.bodies[bi];
    for (size_t li = 0; li < b.links.size(); ++li) {
      std::unique_ptr<btCollisionShape> shape = make_shape(b.links[li], shapes_);
      if (!shape) continue;
      const int link = static_cast<int>(li) - 1;
      auto col = std::make_unique<btMultiBodyLinkCollider>(mb, link);
      col->setCollisionShape(shape.get());
      col->setFriction(m.ground.friction);
      col->setRestitution(m.ground.restitution);
      col->setActivationState(DISABLE_DEACTIVATION);
      world_.addCollisionObject(col.get(), kLinkGroup, kGroundGroup);
      if (link < 0)
        mb->setBaseCollider(col.get());
      else
        mb->getLink(link).m_collider = col.get();
      shapes_.push_back(std::move(shape));
      colliders_.push_back(std::move(col));
    }
  }
  plane_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), m.ground.height);
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, plane_shape_.get());
  info.m_friction = m.ground.friction;
  info.m_restitution = m.ground.restitution;
  plane_ = std::make_unique<btRigidBody>(info);
  world_.addRigidBody(plane_.get(), kGroundGroup, kLinkGroup);
  sync_colliders(bodies);
}

BulletGround::~BulletGround() {
  world_.removeRigidBody(plane_.get());
  for (auto& c : colliders_) world_.removeCollisionObject(c.get());
}

void BulletGround::sync_colliders(const std::vector<std::unique_ptr<btMultiBody>>& bodies) {
  for (const auto& mb : bodies) mb->updateCollisionObjectWorldTransforms(world_to_local_, local_origin_);
}

}  // namespace sp::world
