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

/// Every link's angular and COM velocity in its own frame, base first: what
/// btMultiBody::compTreeLinkVelocities computes, bit for bit, without its per-link calls.
void link_velocities(const btMultiBody& mb, btVector3* omega, btVector3* vel);

class BodyKinematics {
 public:
  /// Restricts the world-frame rotation and velocities to the links marked in `needed` (per
  /// link, spec order; empty = every link). The other links get their COM position only, and
  /// their rot, quat, omega and vel are NaN until complete(): a consumer that reads a link
  /// it did not ask for sees NaN, never a stale value. Their link-frame velocities are kept.
  void set_needed(std::vector<char> needed);
  /// Recomputes every link's COM and the needed links' rotation and velocities from the
  /// multibody's current q and qdot.
  void refresh(btMultiBody& mb);
  /// Computes the links that refresh() skipped, for the current state (until the next refresh).
  void complete();
  /// True if link i's rotation and world-frame velocities are computed by every refresh().
  bool needed(int i) const { return needed_.empty() || needed_[i]; }
  /// Link states in spec order (index 0 = base).
  const std::vector<LinkState>& links() const { return links_; }
  /// Link i's angular and COM velocity in its own link frame (Bullet's), and its
  /// world-to-link rotation: for every link after every refresh().
  const btVector3& omega_local(int i) const { return omega_local_[i]; }
  const btVector3& vel_local(int i) const { return vel_local_[i]; }
  const btQuaternion& world_to_local(int i) const { return world_to_local_[i]; }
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
  void finish(int i);   // rot, quat, omega, vel of link i from the chain and the local velocities
  void clear(int i);    // the same set to NaN
  std::vector<LinkState> links_;
  std::vector<char> needed_;
  bool completed_ = false;   // complete() filled the skipped links (NaN again on refresh)
  btAlignedObjectArray<btQuaternion> world_to_local_;
  btAlignedObjectArray<btVector3> local_origin_;
  std::vector<btVector3> omega_local_, vel_local_;
};

}  // namespace sp::world
