#include "engine/sensors/body_signals.h"

#include "engine/world/world_model.h"

namespace sp::sensors {

BodySignals declare_body_signals(const world::BodyModel& b, bool contact_sensors, engine::BuildContext& ctx) {
  BodySignals s;
  const std::string& n = b.name;
  auto out = [&](const std::string& name, int size) { return ctx.output(n, name, size, false, b.span); };
  const int nj = static_cast<int>(b.joints.size());
  s.joints_angle = out("joints.angle", nj);
  s.joints_velocity = out("joints.velocity", nj);
  s.joints_torque = out("joints.torque", nj);
  s.torque_total = out("torque_total", 1);
  for (const auto& j : b.joints) {
    s.joint_angle.push_back(ctx.output(n, j.name + ".angle", 1, false, j.span));
    s.joint_velocity.push_back(ctx.output(n, j.name + ".velocity", 1, false, j.span));
    s.joint_torque.push_back(ctx.output(n, j.name + ".torque", 1, false, j.span));
  }
  s.base_position = out("base.pos", 3);
  s.base_height = out("base.height", 1);
  s.base_quat = out("base.quat", 4);
  s.base_rpy = out("base.rpy", 3);
  s.base_velocity = out("base.linvel", 3);
  s.base_omega = out("base.angvel", 3);
  s.com = out("com", 3);
  s.mass = out("mass", 1);
  for (size_t i = 0; i < b.links.size(); ++i) {
    const std::string& l = b.links[i].name;
    if (i == 0 && l == "base")   // the base link called `base`: its frame signals are the body's base signals
      s.links.push_back({s.base_position, s.base_quat, s.base_velocity, s.base_omega});
    else
      s.links.push_back({out(l + ".pos", 3), out(l + ".quat", 4), out(l + ".linvel", 3), out(l + ".angvel", 3)});
  }
  if (!contact_sensors || b.n_contact_points == 0) return s;
  for (const auto& p : b.points)
    s.point_force.push_back(p.contact ? out(p.name + ".force", 3) : engine::SignalSlot{});
  for (const auto& cl : b.contact_links) {
    const std::string& ln = b.links[cl.link].name;
    s.contact_links.push_back({out(ln + ".force", 3), out(ln + ".fz", 1), out(ln + ".cop", 2)});
  }
  s.contact_force = out("contact_force", 3);
  s.cop = out("cop", 2);
  s.cop_heading = out("cop_heading", 2);
  s.support_count = out("support.count", 1);
  s.support_polygon = out("support.polygon", 2 * b.n_contact_points);
  s.support_area = out("support.area", 1);
  s.cop_margin = out("support.margin", 1);
  return s;
}

void keep_read_signals(BodySignals& s, std::span<const char> read, std::vector<engine::SignalSlot>& dropped) {
  auto keep = [&](engine::SignalSlot& slot) {
    if (!slot.valid()) return;
    for (int i = 0; i < slot.size; ++i)
      if (read[slot.offset + i]) return;
    dropped.push_back(slot);
    slot = {};
  };
  for (engine::SignalSlot* slot : {&s.joints_angle, &s.joints_velocity, &s.joints_torque, &s.torque_total,
                                   &s.base_position, &s.base_height, &s.base_quat, &s.base_rpy, &s.base_velocity,
                                   &s.base_omega, &s.com, &s.mass, &s.contact_force, &s.cop, &s.support_count,
                                   &s.support_polygon, &s.support_area, &s.cop_margin, &s.cop_heading})
    keep(*slot);
  for (auto* v : {&s.joint_angle, &s.joint_velocity, &s.joint_torque, &s.point_force})
    for (engine::SignalSlot& slot : *v) keep(slot);
  for (LinkSlots& l : s.links)
    for (engine::SignalSlot* slot : {&l.position, &l.quat, &l.velocity, &l.omega}) keep(*slot);
  for (ContactLinkSlots& c : s.contact_links)
    for (engine::SignalSlot* slot : {&c.force, &c.fz, &c.cop}) keep(*slot);
}

}  // namespace sp::sensors
