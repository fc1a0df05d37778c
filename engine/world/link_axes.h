// A link's Bullet frame (its principal axes of inertia) against its spec frame (parallel to
// the world's in the zero pose). They coincide for a diagonal inertia, the usual case: then
// every function here returns its input unchanged, bit for bit. A full inertia tensor turns
// the Bullet frame by LinkModel::axes (compile_world.cc), as Bullet's own URDF importer and
// MuJoCo's compiler place a body's inertial frame along its principal axes.
#pragma once

#include "engine/world/bullet.h"
#include "engine/world/world_model.h"

namespace sp::world {

/// Bullet link axes -> spec link axes.
inline btQuaternion axes_quat(const LinkModel& l) { return btQuaternion(l.axes[0], l.axes[1], l.axes[2], l.axes[3]); }

/// A vector in the spec link's axes expressed in the Bullet link's axes.
inline btVector3 to_bullet_axes(const LinkModel& l, const btVector3& v) {
  return l.rotated ? quatRotate(axes_quat(l).inverse(), v) : v;
}
inline Vec3 to_bullet_axes(const LinkModel& l, const Vec3& v) { return l.rotated ? from_bt(to_bullet_axes(l, to_bt(v))) : v; }

/// The spec link's orientation (spec axes -> world) from the Bullet link's (Bullet axes -> world).
inline btQuaternion spec_orientation(const LinkModel& l, const btQuaternion& bullet) {
  return l.rotated ? bullet * axes_quat(l).inverse() : bullet;
}
/// The Bullet link's orientation from the spec link's.
inline btQuaternion bullet_orientation(const LinkModel& l, const btQuaternion& spec) {
  return l.rotated ? spec * axes_quat(l) : spec;
}

}  // namespace sp::world
