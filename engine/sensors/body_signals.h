// Signal slots a body publishes (docs/physics.md lists names, frames and units). Declared
// once by declare_body_signals while compiling; written by the sensors every step.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/plugin/node.h"

namespace sp::world {
struct BodyModel;
}

namespace sp::sensors {

/// Slots of one link's pose and velocity (link frame origin, world frame).
struct LinkSlots {
  engine::SignalSlot position, quat, velocity, omega;
  /// True if any of the link's signals is published (keep_read_signals).
  bool published() const { return position.valid() || quat.valid() || velocity.valid() || omega.valid(); }
};

/// Slots of one link that carries ground-contact points (a foot).
struct ContactLinkSlots {
  engine::SignalSlot force;   ///< total contact force on the link [N], world frame
  engine::SignalSlot fz;      ///< its vertical component [N]
  engine::SignalSlot cop;     ///< centre of pressure (x, y) [m]
};

struct BodySignals {
  // Joints (1-DOF), in the body's joint order; each also as a scalar per joint.
  engine::SignalSlot joints_angle, joints_velocity, joints_torque, torque_total;
  std::vector<engine::SignalSlot> joint_angle, joint_velocity, joint_torque;
  // Base link frame and whole-body quantities.
  engine::SignalSlot base_position, base_height, base_quat, base_rpy, base_velocity, base_omega;
  engine::SignalSlot com, mass;
  std::vector<LinkSlots> links;                 ///< per link, spec order
  // Ground contact (spring-damper model only).
  std::vector<engine::SignalSlot> point_force;  ///< per BodyModel::points entry (invalid if not a contact point) [N]
  std::vector<ContactLinkSlots> contact_links;  ///< per link with contact points
  engine::SignalSlot contact_force, cop, support_count, support_polygon, support_area, cop_margin;
  /// CoP relative to the base origin in the heading (yaw-only) frame: [forward, left] [m].
  /// A walker's lateral CoP swing without its drift and turning (what a CoP phase observer needs).
  engine::SignalSlot cop_heading;
};

/// Declares body `b`'s signals in ctx (node name = body name) and returns their slots.
BodySignals declare_body_signals(const world::BodyModel& b, bool contact_sensors, engine::BuildContext& ctx);

/// Keeps only the slots that some reader uses: a slot none of whose elements is marked in
/// `read` (one entry per element of the signal vector) becomes invalid, is not published,
/// and is appended to `dropped`.
void keep_read_signals(BodySignals& s, std::span<const char> read, std::vector<engine::SignalSlot>& dropped);

}  // namespace sp::sensors
