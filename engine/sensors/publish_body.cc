#include "engine/sensors/publish_body.h"

#include <cmath>

#include "engine/sensors/support_polygon.h"

namespace sp::sensors {
namespace {

using world::BodyModel;
using world::LinkState;

struct Writer {
  std::span<double> sig;
  void scalar(const engine::SignalSlot& s, double v) const { sig[s.offset] = v; }
  void vec(const engine::SignalSlot& s, const btVector3& v) const {
    sig[s.offset] = v.x();
    sig[s.offset + 1] = v.y();
    sig[s.offset + 2] = v.z();
  }
  void quat(const engine::SignalSlot& s, const btQuaternion& q) const {
    sig[s.offset] = q.x();
    sig[s.offset + 1] = q.y();
    sig[s.offset + 2] = q.z();
    sig[s.offset + 3] = q.w();
  }
  void xy(const engine::SignalSlot& s, const Point2& p) const {
    sig[s.offset] = p[0];
    sig[s.offset + 1] = p[1];
  }
};

// Link frame origin (the joint) of link i and its velocity.
btVector3 frame_origin(const BodyModel& b, const LinkState& l, int i) { return l.com - l.rot * world::to_bt(b.links[i].com); }

// CoP = sum p_xy fz / sum fz over `points` (paper Eq. 14 generalised to every contact
// point); with no vertical force, the mean of the points' ground projections.
Point2 centre_of_pressure(const BodyModel& b, const world::BodyKinematics& kin, const world::BodyContact& c,
                          const std::vector<int>& points) {
  double fz = 0, x = 0, y = 0, mx = 0, my = 0;
  for (int k : points) {
    const btVector3 p = kin.point(b.points[k].link, b.points[k].r_com);
    const double f = c.point_force[k].z();
    fz += f;
    x += p.x() * f;
    y += p.y() * f;
    mx += p.x();
    my += p.y();
  }
  if (std::abs(fz) > 1e-9) return {x / fz, y / fz};
  const double n = points.empty() ? 1.0 : static_cast<double>(points.size());
  return {mx / n, my / n};
}

void publish_contact(const BodyModel& b, const world::BodyKinematics& kin, const world::BodyContact& c,
                     const Writer& w) {
  const BodySignals& s = b.signals;
  std::vector<int> all;
  std::vector<Point2> touching;
  btVector3 total(0, 0, 0);
  for (size_t k = 0; k < b.points.size(); ++k) {
    if (!b.points[k].contact) continue;
    all.push_back(static_cast<int>(k));
    w.vec(s.point_force[k], c.point_force[k]);
    total += c.point_force[k];
    if (c.in_contact[k]) {
      const btVector3 p = kin.point(b.points[k].link, b.points[k].r_com);
      touching.push_back({p.x(), p.y()});
    }
  }
  for (size_t i = 0; i < b.contact_links.size(); ++i) {
    w.vec(s.contact_links[i].force, c.link_force[i]);
    w.scalar(s.contact_links[i].fz, c.link_force[i].z());
    w.xy(s.contact_links[i].cop, centre_of_pressure(b, kin, c, b.contact_links[i].points));
  }
  w.vec(s.contact_force, total);
  const Point2 cop = centre_of_pressure(b, kin, c, all);
  w.xy(s.cop, cop);
  {
    const LinkState& base = kin.links()[0];
    const btVector3 origin = frame_origin(b, base, 0);
    btScalar yaw, pitch, roll;
    base.rot.getEulerYPR(yaw, pitch, roll);
    const double dx = cop[0] - origin.x(), dy = cop[1] - origin.y();
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    w.xy(s.cop_heading, Point2{cy * dx + sy * dy, -sy * dx + cy * dy});
  }
  const std::vector<Point2> hull = support_polygon(touching);
  w.scalar(s.support_count, static_cast<double>(hull.size()));
  for (int k = 0; k < s.support_polygon.size; ++k) w.sig[s.support_polygon.offset + k] = 0.0;
  for (size_t k = 0; k < hull.size(); ++k) {
    w.sig[s.support_polygon.offset + 2 * k] = hull[k][0];
    w.sig[s.support_polygon.offset + 2 * k + 1] = hull[k][1];
  }
  w.scalar(s.support_area, polygon_area(hull));
  w.scalar(s.cop_margin, signed_distance(hull, cop));
}

}  // namespace

void publish_body(const BodyModel& b, const btMultiBody& mb, const world::BodyKinematics& kin,
                  const world::BodyContact* contact, const spec::Ground& ground, std::span<double> signals) {
  const Writer w{signals};
  const BodySignals& s = b.signals;
  const btScalar* v = mb.getVelocityVector();
  for (size_t i = 0; i < b.joints.size(); ++i) {
    const world::JointModel& j = b.joints[i];
    const double q = mb.getJointPosMultiDof(j.link - 1)[0];
    const double qd = v[6 + j.dof];
    w.scalar(s.joint_angle[i], q);
    w.scalar(s.joint_velocity[i], qd);
    signals[s.joints_angle.offset + i] = q;
    signals[s.joints_velocity.offset + i] = qd;
  }
  btVector3 com(0, 0, 0);
  for (size_t i = 0; i < kin.links().size(); ++i) {
    const LinkState& l = kin.links()[i];
    const btVector3 origin = frame_origin(b, l, static_cast<int>(i));
    const btVector3 vel = l.vel + l.omega.cross(origin - l.com);
    w.vec(s.links[i].position, origin);
    w.quat(s.links[i].quat, l.quat);
    w.vec(s.links[i].velocity, vel);
    w.vec(s.links[i].omega, l.omega);
    com += b.links[i].mass * l.com;
    if (i != 0) continue;
    w.vec(s.base_position, origin);
    w.scalar(s.base_height, origin.z() - ground.height);
    w.quat(s.base_quat, l.quat);
    btScalar yaw, pitch, roll;
    l.rot.getEulerYPR(yaw, pitch, roll);
    w.vec(s.base_rpy, btVector3(roll, pitch, yaw));
    w.vec(s.base_velocity, vel);
    w.vec(s.base_omega, l.omega);
  }
  w.vec(s.com, com / b.total_mass);
  w.scalar(s.mass, b.total_mass);
  if (contact && s.cop.valid()) publish_contact(b, kin, *contact, w);
}

}  // namespace sp::sensors
