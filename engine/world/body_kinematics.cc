#include "engine/world/body_kinematics.h"

#include <limits>

namespace sp::world {

void BodyKinematics::set_needed(std::vector<char> needed) {
  needed_ = std::move(needed);
  for (int i = 0; i < static_cast<int>(links_.size()); ++i)
    if (!this->needed(i)) clear(i);
}

// The link poses are those of btMultiBody::forwardKinematics, computed here with the same
// operations in the same order (so the same bits) but without what it also does and no one
// reads: the parent-to-link rotation matrices and Bullet's cached link world transforms
// (stale after a direct step, as after stepSimulation; docs/physics.md). The chain of
// rotations and COM positions covers every link; the rotation matrix and world-frame
// velocities only the needed ones.
void BodyKinematics::refresh(btMultiBody& mb) {
  const int n = mb.getNumLinks() + 1;
  if (static_cast<int>(links_.size()) != n) {
    links_.resize(n);
    world_to_local_.resize(n);
    local_origin_.resize(n);
    omega_local_.resize(n);
    vel_local_.resize(n);
    for (int i = 0; i < n; ++i)
      if (!needed(i)) clear(i);
  }
  world_to_local_[0] = mb.getWorldToBaseRot();
  local_origin_[0] = mb.getBasePos();
  // getParent, getParentToLocalRot and getRVector read these fields (out of line)
  for (int k = 0; k + 1 < n; ++k) {
    const btMultibodyLink& link = mb.getLink(k);
    const int parent = link.m_parent;
    world_to_local_[k + 1] = link.m_cachedRotParentToThis * world_to_local_[parent + 1];
    local_origin_[k + 1] = local_origin_[parent + 1] + quatRotate(world_to_local_[k + 1].inverse(), link.m_cachedRVector);
  }
  link_velocities(mb, omega_local_.data(), vel_local_.data());
  for (int i = 0; i < n; ++i) {
    links_[i].com = local_origin_[i];
    if (needed(i)) finish(i);
    else if (completed_) clear(i);
  }
  completed_ = false;
}

// btMultiBody::compTreeLinkVelocities of Bullet 3.24 inline, with its operations in its
// order (its spatialTransform and getJointVelMultiDof are out-of-line calls per link):
// the same bits (test BodyKinematics.LinkVelocitiesAreBulletsBitForBit).
void link_velocities(const btMultiBody& mb, btVector3* omega, btVector3* vel) {
  const btQuaternion& base_rot = mb.getWorldToBaseRot();
  omega[0] = quatRotate(base_rot, mb.getBaseOmega());
  vel[0] = quatRotate(base_rot, mb.getBaseVel());
  const btScalar* v = mb.getVelocityVector();
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    const int parent = link.m_parent;
    // spatialTransform(btMatrix3x3(rot parent -> link), r, omega_p, vel_p, omega_i, vel_i)
    const btMatrix3x3 rot(link.m_cachedRotParentToThis);
    omega[i + 1] = rot * omega[parent + 1];
    vel[i + 1] = -link.m_cachedRVector.cross(omega[i + 1]) + rot * vel[parent + 1];
    // plus qdot_i * s_i
    const btScalar* joint_vel = v + 6 + link.m_dofOffset;
    for (int dof = 0; dof < link.m_dofCount; ++dof) {
      omega[i + 1] += joint_vel[dof] * link.getAxisTop(dof);
      vel[i + 1] += joint_vel[dof] * link.getAxisBottom(dof);
    }
  }
}

void BodyKinematics::complete() {
  for (int i = 0; i < static_cast<int>(links_.size()); ++i)
    if (!needed(i)) finish(i);
  completed_ = true;
}

void BodyKinematics::finish(int i) {
  LinkState& l = links_[i];
  l.quat = world_to_local_[i].inverse();
  l.rot = btMatrix3x3(l.quat);
  l.omega = l.rot * omega_local_[i];
  l.vel = l.rot * vel_local_[i];
}

void BodyKinematics::clear(int i) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  LinkState& l = links_[i];
  l.quat = btQuaternion(nan, nan, nan, nan);
  l.rot = btMatrix3x3(nan, nan, nan, nan, nan, nan, nan, nan, nan);
  l.omega = l.vel = btVector3(nan, nan, nan);
}

}  // namespace sp::world
