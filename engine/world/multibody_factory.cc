#include "engine/world/multibody_factory.h"

#include "engine/world/link_axes.h"

namespace sp::world {

std::unique_ptr<btMultiBody> make_multibody(const BodyModel& b, bool rk4, double max_speed) {
  const int n = static_cast<int>(b.links.size()) - 1;
  const LinkModel& base = b.links[0];
  auto mb = std::make_unique<btMultiBody>(n, base.mass, to_bt(base.inertia), b.fixed_base, BulletSettings::can_sleep);
  const btQuaternion identity(0, 0, 0, 1);
  for (int i = 1; i <= n; ++i) {
    const LinkModel& l = b.links[i];
    const LinkModel& p = b.links[l.parent];
    // Bullet's link frames sit at the COM along the principal axes; ours at the joint, parallel
    // to the world's in the zero pose. Without a rotated inertia the axes are the same
    // (link_axes.h: the vectors pass unchanged) and the parent-to-link rotation is the identity.
    const btVector3 parent_com_to_pivot = to_bullet_axes(p, to_bt(l.origin) - to_bt(p.com));
    const btVector3 pivot_to_com = to_bullet_axes(l, to_bt(l.com));
    const btVector3 inertia = to_bt(l.inertia);
    const btVector3 axis = to_bullet_axes(l, to_bt(l.joint.axis));
    // rotates points in the parent's Bullet frame into this one's, in the zero pose
    const btQuaternion rot = l.rotated || p.rotated ? axes_quat(l).inverse() * axes_quat(p) : identity;
    switch (l.joint.type) {
      case spec::Joint::Type::Revolute:
        mb->setupRevolute(i - 1, l.mass, inertia, l.parent - 1, rot, axis, parent_com_to_pivot, pivot_to_com, true);
        break;
      case spec::Joint::Type::Prismatic:
        mb->setupPrismatic(i - 1, l.mass, inertia, l.parent - 1, rot, axis, parent_com_to_pivot, pivot_to_com, true);
        break;
      case spec::Joint::Type::Spherical:
        mb->setupSpherical(i - 1, l.mass, inertia, l.parent - 1, rot, parent_com_to_pivot, pivot_to_com, true);
        break;
      case spec::Joint::Type::Fixed:
        mb->setupFixed(i - 1, l.mass, inertia, l.parent - 1, rot, parent_com_to_pivot, pivot_to_com);
        break;
    }
  }
  mb->finalizeMultiDof();
  // Bullet's hidden defaults, set explicitly (docs/physics.md).
  mb->setLinearDamping(BulletSettings::link_damping);
  mb->setAngularDamping(BulletSettings::link_damping);
  mb->setMaxCoordinateVelocity(max_speed);
  mb->setCanSleep(BulletSettings::can_sleep);
  mb->setUseGyroTerm(BulletSettings::gyro_term);
  mb->setHasSelfCollision(false);
  mb->useGlobalVelocities(false);
  mb->useRK4Integration(rk4);
  return mb;
}

void write_multibody_state(const BodyModel& b, std::span<const double> s, btMultiBody& mb) {
  mb.setBasePos(btVector3(s[0], s[1], s[2]));
  mb.setWorldToBaseRot(btQuaternion(s[3], s[4], s[5], s[6]).inverse());
  mb.setBaseOmega(btVector3(s[7], s[8], s[9]));
  mb.setBaseVel(btVector3(s[10], s[11], s[12]));
  const double* q = s.data() + 13;
  const double* qd = q + b.n_pos_vars;
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    const btMultibodyLink& l = mb.getLink(i);
    if (l.m_dofCount == 0) continue;
    mb.setJointPosMultiDof(i, q + l.m_cfgOffset);
    mb.setJointVelMultiDof(i, qd + l.m_dofOffset);
  }
}

void read_multibody_state(const BodyModel& b, const btMultiBody& mb, std::span<double> s) {
  const btVector3 p = mb.getBasePos();
  const btQuaternion r = mb.getWorldToBaseRot().inverse();
  const btVector3 w = mb.getBaseOmega(), v = mb.getBaseVel();
  const double head[13] = {p.x(), p.y(), p.z(), r.x(), r.y(), r.z(), r.w(), w.x(), w.y(), w.z(), v.x(), v.y(), v.z()};
  std::copy(head, head + 13, s.begin());
  double* q = s.data() + 13;
  double* qd = q + b.n_pos_vars;
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    const btMultibodyLink& l = mb.getLink(i);
    const btScalar* lq = mb.getJointPosMultiDof(i);
    const btScalar* lqd = mb.getJointVelMultiDof(i);
    for (int k = 0; k < l.m_posVarCount; ++k) q[l.m_cfgOffset + k] = lq[k];
    for (int k = 0; k < l.m_dofCount; ++k) qd[l.m_dofOffset + k] = lqd[k];
  }
}

void initial_body_state(const BodyModel& b, std::span<double> s) {
  std::fill(s.begin(), s.end(), 0.0);
  const btQuaternion spec_r(b.base_quat[0], b.base_quat[1], b.base_quat[2], b.base_quat[3]);
  const btVector3 com = to_bt(b.base_pos) + quatRotate(spec_r, to_bt(b.links[0].com));
  const btQuaternion r = bullet_orientation(b.links[0], spec_r);   // the state holds Bullet's base frame
  const double head[13] = {com.x(), com.y(), com.z(), r.x(), r.y(), r.z(), r.w(), 0, 0, 0,
                           b.base_lin_vel[0], b.base_lin_vel[1], b.base_lin_vel[2]};
  std::copy(head, head + 13, s.begin());
  double* q = s.data() + 13;
  int cfg = 0;
  for (size_t i = 1; i < b.links.size(); ++i) {
    const spec::Joint& j = b.links[i].joint;
    switch (j.type) {
      case spec::Joint::Type::Revolute:
      case spec::Joint::Type::Prismatic: q[cfg++] = j.initial; break;
      case spec::Joint::Type::Spherical:
        q[cfg + 3] = 1.0;  // identity quaternion (x, y, z, w)
        cfg += 4;
        break;
      case spec::Joint::Type::Fixed: break;
    }
  }
}

}  // namespace sp::world
