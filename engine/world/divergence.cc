#include "engine/world/divergence.h"

#include <cmath>
#include <cstdio>

namespace sp::world {
namespace {

std::string where(const BodyModel& b, int link) { return "body '" + b.name + "', link '" + b.links[link].name + "'"; }

std::string num(double v, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g %s", v, unit);
  return buf;
}

bool finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// True if every check of report() passes, by a cheaper route: the speed of a link whose
// world-frame velocity is not computed is its link-frame speed (a rotation keeps lengths;
// the margin covers rounding), and joint positions are read from the links directly.
// Anything doubtful fails here and is left to report().
bool quick_pass(const BodyModel& b, const btMultiBody& mb, const BodyKinematics& kin, const spec::Ground& ground) {
  const double cap = mb.getMaxCoordinateVelocity() * DivergenceLimits::pinned_fraction;
  const btQuaternion r = mb.getWorldToBaseRot();
  if (!finite(mb.getBasePos()) || !std::isfinite(r.x() + r.y() + r.z() + r.w())) return false;
  const btScalar* v = mb.getVelocityVector();
  bool ok = true;
  for (int k = b.fixed_base ? 6 : 0; k < 6 + b.n_dofs; ++k) ok &= std::abs(v[k]) < cap;   // false for NaN
  for (const JointModel& j : b.joints) ok &= std::isfinite(mb.getLink(j.link - 1).m_jointPos[0]);
  constexpr double margin = 1.0 - 1e-6;
  const double max_speed2 = DivergenceLimits::max_link_speed * DivergenceLimits::max_link_speed * margin;
  for (int i = 0; i < static_cast<int>(kin.links().size()); ++i) {
    const LinkState& l = kin.links()[i];
    ok &= finite(l.com);
    if (kin.needed(i)) {
      ok &= l.vel.length2() < max_speed2;   // false for NaN
    } else {
      const double q2 = kin.world_to_local(i).length2();
      ok &= q2 > 0.5 && q2 < 2.0 && kin.vel_local(i).length2() < max_speed2;
    }
  }
  if (!ok) return false;
  if (ground.model != spec::Ground::Model::SpringDamper || !b.ground_contact) return true;
  for (const PointModel& p : b.points)
    if (p.contact && !(ground.height - kin.point(p.link, p.r_com).z() <= DivergenceLimits::max_penetration)) return false;
  return true;
}

// Every check, in order, with the message of the first that fails (all links complete).
std::string report(const BodyModel& b, const btMultiBody& mb, const BodyKinematics& kin, const spec::Ground& ground) {
  const double cap = mb.getMaxCoordinateVelocity() * DivergenceLimits::pinned_fraction;
  const btQuaternion r = mb.getWorldToBaseRot();
  if (!finite(mb.getBasePos()) || !std::isfinite(r.x() + r.y() + r.z() + r.w()))
    return where(b, 0) + ": base pose is NaN";
  const char* base_names[6] = {"angular velocity x", "angular velocity y", "angular velocity z",
                               "velocity x", "velocity y", "velocity z"};
  const btScalar* v = mb.getVelocityVector();
  for (int k = 0; k < 6 && !b.fixed_base; ++k) {
    if (!std::isfinite(v[k])) return where(b, 0) + ": base " + base_names[k] + " is NaN";
    if (std::abs(v[k]) >= cap)
      return where(b, 0) + ": base " + base_names[k] + " pinned at Bullet's " +
             num(mb.getMaxCoordinateVelocity(), "cap") + " (" + num(v[k], "); `world { max_joint_speed = ... }` sets the cap");
  }
  for (const JointModel& j : b.joints) {
    const double q = mb.getJointPosMultiDof(j.link - 1)[0];
    const double qd = v[6 + j.dof];
    if (!std::isfinite(q)) return where(b, j.link) + ": angle of joint '" + j.name + "' is NaN";
    if (!std::isfinite(qd)) return where(b, j.link) + ": speed of joint '" + j.name + "' is NaN";
    if (std::abs(qd) >= cap)
      return where(b, j.link) + ": speed of joint '" + j.name + "' pinned at the " +
             num(mb.getMaxCoordinateVelocity(), "rad/s cap") + " (" + num(qd, "rad/s); `world { max_joint_speed = ... }` sets the cap");
  }
  for (int d = 0; d < b.n_dofs; ++d)
    if (!std::isfinite(v[6 + d]) || std::abs(v[6 + d]) >= cap)
      return "body '" + b.name + "': speed of a spherical joint dof diverged (" + num(v[6 + d], "rad/s)");
  for (size_t i = 0; i < kin.links().size(); ++i) {
    const LinkState& l = kin.links()[i];
    if (!finite(l.com) || !finite(l.vel)) return where(b, static_cast<int>(i)) + ": position or velocity is NaN";
    const double speed = l.vel.length();
    if (speed > DivergenceLimits::max_link_speed)
      return where(b, static_cast<int>(i)) + ": exploding velocity (" + num(speed, "m/s") + ", limit " +
             num(DivergenceLimits::max_link_speed, "m/s)");
  }
  if (ground.model != spec::Ground::Model::SpringDamper || !b.ground_contact) return {};
  for (const PointModel& p : b.points) {
    if (!p.contact) continue;
    const double depth = ground.height - kin.point(p.link, p.r_com).z();
    if (depth > DivergenceLimits::max_penetration)
      return where(b, p.link) + ": runaway penetration of contact point '" + p.name + "' (" + num(depth, "m") +
             " below the ground, limit " + num(DivergenceLimits::max_penetration, "m)");
  }
  return {};
}

}  // namespace

std::string check_divergence(const BodyModel& b, const btMultiBody& mb, BodyKinematics& kin,
                             const spec::Ground& ground) {
  if (quick_pass(b, mb, kin, ground)) return {};
  kin.complete();
  return report(b, mb, kin, ground);
}

}  // namespace sp::world
