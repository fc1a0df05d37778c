#include "engine/world/body_kinematics.h"

namespace sp::world {

void BodyKinematics::refresh(btMultiBody& mb) {
  const int n = mb.getNumLinks() + 1;
  links_.resize(n);
  omega_local_.resize(n);
  vel_local_.resize(n);
  mb.forwardKinematics(world_to_local_, local_origin_);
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
