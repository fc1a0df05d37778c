#include "engine/world/body_kinematics.h"

namespace sp::world {

// The link poses are those of btMultiBody::forwardKinematics, computed here with the same
// operations in the same order (so the same bits) but without what it also does and no one
// reads: the parent-to-link rotation matrices and Bullet's cached link world transforms
// (stale after a direct step, as after stepSimulation; docs/physics.md).
void BodyKinematics::refresh(btMultiBody& mb) {
  const int n = mb.getNumLinks() + 1;
  links_.resize(n);
  world_to_local_.resize(n);
  local_origin_.resize(n);
  omega_local_.resize(n);
  vel_local_.resize(n);
  world_to_local_[0] = mb.getWorldToBaseRot();
  local_origin_[0] = mb.getBasePos();
  for (int k = 0; k + 1 < n; ++k) {
    const int parent = mb.getParent(k);
    world_to_local_[k + 1] = mb.getParentToLocalRot(k) * world_to_local_[parent + 1];
    local_origin_[k + 1] = local_origin_[parent + 1] + quatRotate(world_to_local_[k + 1].inverse(), mb.getRVector(k));
  }
  mb.compTreeLinkVelocities(omega_local_.data(), vel_local_.data());
  for (int i = 0; i < n; ++i) {
    LinkState& l = links_[i];
    l.quat = world_to_local_[i].inverse();
    l.rot = btMatrix3x3(l.quat);
    l.com = local_origin_[i];
    l.omega = l.rot * omega_local_[i];
    l.vel = l.rot * vel_local_[i];
  }
}

}  // namespace sp::world
