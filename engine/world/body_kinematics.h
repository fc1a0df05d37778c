// World-frame poses and velocities of every link of one btMultiBody, refreshed once per
// state change. Bullet keeps link velocities only in link coordinates and its cached world
// transforms are one step stale after stepping, so every consumer reads this cache instead.
#pragma once

#include <vector>

#include "engine/world/bullet.h"
#include "engine/world/world_model.h"

namespace sp::world {

/// Pose and twist of one link's centre-of-mass frame, world coordinates.
struct LinkState {
  btVector3 com;       ///< COM position [m]
  btMatrix3x3 rot;     ///< link axes -> world
  btQuaternion quat;   ///< the same rotation as a quaternion
  btVector3 omega;     ///< angular velocity [rad/s]
  btVector3 vel;       ///< COM velocity [m/s]
};

class BodyKinematics {
 public:
  /// Recomputes every link state from the multibody's current q and qdot.
  void refresh(btMultiBody& mb);
  /// Link states in spec order (index 0 = base).
  const std::vector<LinkState>& links() const { return links_; }
  /// World position of a point given relative to the link's COM in link axes.
  btVector3 point(int link, const Vec3& r_com) const {
    const LinkState& l = links_[link];
    return l.com + l.rot * to_bt(r_com);
  }
  /// World velocity of that point.
  btVector3 point_velocity(int link, const Vec3& r_com) const {
    const LinkState& l = links_[link];
    return l.vel + l.omega.cross(l.rot * to_bt(r_com));
  }

 private:
  std::vector<LinkState> links_;
  btAlignedObjectArray<btQuaternion> world_to_local_;
  btAlignedObjectArray<btVector3> local_origin_;
  std::vector<btVector3> omega_local_, vel_local_;
};

}  // namespace sp::world
