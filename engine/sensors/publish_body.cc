#include "engine/sensors/publish_body.h"

#include <cmath>

#include "engine/sensors/support_polygon.h"
#include "engine/world/link_axes.h"

namespace sp::sensors {
namespace {

using world::BodyModel;
using world::LinkState;

// Writes a slot's values; a slot that no reader uses is invalid and not written
// (keep_read_signals, body_signals.h).
struct Writer {
  std::span<double> sig;
  void scalar(const engine::SignalSlot& s, double v) const {
    if (s.valid()) sig[s.offset] = v;
  }
  void vec(const engine::SignalSlot& s, const btVector3& v) const {
    if (!s.valid()) return;
    sig[s.offset] = v.x();
    sig[s.offset + 1] = v.y();
    sig[s.offset + 2] = v.z();
  }
  void quat(const engine::SignalSlot& s, const btQuaternion& q) const {
    if (!s.valid()) return;
    sig[s.offset] = q.x();
    sig[s.offset + 1] = q.y();
    sig[s.offset + 2] = q.z();
    sig[s.offset + 3] = q.w();
  }
  void xy(const engine::SignalSlot& s, const Point2& p) const {
    if (!s.valid()) return;
    sig[s.offset] = p[0];
    sig[s.offset + 1] = p[1];
  }
};

// Link frame origin (the joint) of link i and its velocity.
btVector3 frame_origin(const BodyModel& b, const LinkState& l, int i) {
  return l.com - l.rot * world::to_bullet_axes(b.links[i], world::to_bt(b.links[i].com));
}

// CoP = sum p_xy fz / sum fz over a set of contact points (paper Eq. 14 generalised to
// every contact point); with no vertical force, the mean of the points' ground projections.
struct CopSum {
  double fz = 0, x = 0, y = 0, mx = 0, my = 0;
  int n = 0;
  void add(const btVector3& p, double f) {
    fz += f;
    x += p.x() * f;
    y += p.y() * f;
    mx += p.x();
    my += p.y();
    ++n;
  }
  Point2 cop() const {
    if (std::abs(fz) > 1e-9) return {x / fz, y / fz};
    const double count = n == 0 ? 1.0 : static_cast<double>(n);
    return {mx / count, my / count};
  }
};

// Contact signals; `origin` and `yaw` are the base frame's (for cop_heading). Only the
// published slots are computed: the convex hull only if a support signal is read.
void publish_contact(const BodyModel& b, const world::BodyContact& c, const btVector3& origin, double yaw,
                     const Writer& w, PublishScratch& scratch) {
  const BodySignals& s = b.signals;
  const bool hull_read = s.support_count.valid() || s.support_polygon.valid() || s.support_area.valid() || s.cop_margin.valid();
  const bool cop_read = s.cop.valid() || s.cop_heading.valid() || s.cop_margin.valid();
  std::vector<Point2>& touching = scratch.touching;
  touching.clear();
  CopSum all;
  btVector3 total(0, 0, 0);
  for (size_t k = 0; k < b.points.size(); ++k) {
    if (!b.points[k].contact) continue;
    const btVector3& p = c.point_pos[k];
    w.vec(s.point_force[k], c.point_force[k]);
    total += c.point_force[k];
    all.add(p, c.point_force[k].z());
    if (hull_read && c.in_contact[k]) touching.push_back({p.x(), p.y()});
  }
  for (size_t i = 0; i < b.contact_links.size(); ++i) {
    const ContactLinkSlots& cs = s.contact_links[i];
    w.vec(cs.force, c.link_force[i]);
    w.scalar(cs.fz, c.link_force[i].z());
    if (!cs.cop.valid()) continue;
    CopSum link;
    for (int k : b.contact_links[i].points) link.add(c.point_pos[k], c.point_force[k].z());
    w.xy(cs.cop, link.cop());
  }
  w.vec(s.contact_force, total);
  if (!cop_read && !hull_read) return;
  const Point2 cop = all.cop();
  w.xy(s.cop, cop);
  if (s.cop_heading.valid()) {
    const double dx = cop[0] - origin.x(), dy = cop[1] - origin.y();
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    w.xy(s.cop_heading, Point2{cy * dx + sy * dy, -sy * dx + cy * dy});
  }
  if (!hull_read) return;
  std::vector<Point2>& hull = scratch.hull;
  support_polygon(touching, hull);
  w.scalar(s.support_count, static_cast<double>(hull.size()));
  if (s.support_polygon.valid()) {
    for (int k = 0; k < s.support_polygon.size; ++k) w.sig[s.support_polygon.offset + k] = 0.0;
    for (size_t k = 0; k < hull.size(); ++k) {
      w.sig[s.support_polygon.offset + 2 * k] = hull[k][0];
      w.sig[s.support_polygon.offset + 2 * k + 1] = hull[k][1];
    }
  }
  if (s.support_area.valid()) w.scalar(s.support_area, polygon_area(hull));
  if (s.cop_margin.valid()) w.scalar(s.cop_margin, signed_distance(hull, cop));
}

}  // namespace

void publish_body(const BodyModel& b, const btMultiBody& mb, const world::BodyKinematics& kin,
                  const world::BodyContact* contact, const spec::Ground& ground, std::span<double> signals,
                  PublishScratch& scratch) {
  const Writer w{signals};
  const BodySignals& s = b.signals;
  const btScalar* v = mb.getVelocityVector();
  const bool joints_angle = s.joints_angle.valid(), joints_velocity = s.joints_velocity.valid();
  for (size_t i = 0; i < b.joints.size(); ++i) {
    const world::JointModel& j = b.joints[i];
    const bool angle = joints_angle || s.joint_angle[i].valid(), velocity = joints_velocity || s.joint_velocity[i].valid();
    if (angle) {
      const double q = mb.getLink(j.link - 1).m_jointPos[0];
      w.scalar(s.joint_angle[i], q);
      if (joints_angle) signals[s.joints_angle.offset + i] = q;
    }
    if (velocity) {
      const double qd = v[6 + j.dof];
      w.scalar(s.joint_velocity[i], qd);
      if (joints_velocity) signals[s.joints_velocity.offset + i] = qd;
    }
  }
  const bool contact_read = contact && !s.contact_links.empty();
  // The base frame: its own signals, and origin and yaw for cop_heading.
  btVector3 base_origin(0, 0, 0);
  btScalar yaw = 0, pitch = 0, roll = 0;
  if (s.links[0].published() || s.base_position.valid() || s.base_height.valid() || s.base_quat.valid() ||
      s.base_rpy.valid() || s.base_velocity.valid() || s.base_omega.valid() || (contact_read && s.cop_heading.valid())) {
    const LinkState& l = kin.links()[0];
    base_origin = frame_origin(b, l, 0);
    const btVector3 vel = l.vel + l.omega.cross(base_origin - l.com);
    w.vec(s.links[0].position, base_origin);
    // the spec base frame's orientation (Bullet's is along the principal axes: link_axes.h)
    const btQuaternion quat = world::spec_orientation(b.links[0], l.quat);
    w.quat(s.links[0].quat, quat);
    w.vec(s.links[0].velocity, vel);
    w.vec(s.links[0].omega, l.omega);
    w.vec(s.base_position, base_origin);
    w.scalar(s.base_height, base_origin.z() - ground.height);
    w.quat(s.base_quat, quat);
    if (s.base_rpy.valid() || s.cop_heading.valid()) {
      if (b.links[0].rotated) btMatrix3x3(quat).getEulerYPR(yaw, pitch, roll);
      else l.rot.getEulerYPR(yaw, pitch, roll);
    }
    w.vec(s.base_rpy, btVector3(roll, pitch, yaw));
    w.vec(s.base_velocity, vel);
    w.vec(s.base_omega, l.omega);
  }
  for (size_t i = 1; i < kin.links().size(); ++i) {
    if (!s.links[i].published()) continue;
    const LinkState& l = kin.links()[i];
    const btVector3 origin = frame_origin(b, l, static_cast<int>(i));
    w.vec(s.links[i].position, origin);
    w.quat(s.links[i].quat, world::spec_orientation(b.links[i], l.quat));
    if (s.links[i].velocity.valid()) w.vec(s.links[i].velocity, l.vel + l.omega.cross(origin - l.com));
    w.vec(s.links[i].omega, l.omega);
  }
  if (s.com.valid()) {
    btVector3 com(0, 0, 0);
    for (size_t i = 0; i < kin.links().size(); ++i) com += b.links[i].mass * kin.links()[i].com;
    w.vec(s.com, com / b.total_mass);
  }
  w.scalar(s.mass, b.total_mass);
  if (contact_read) publish_contact(b, *contact, base_origin, yaw, w, scratch);
}

}  // namespace sp::sensors
