// Small helpers that build spec::Scene objects directly in C++ for world tests.
#pragma once

#include "dsl/spec/scene.h"

namespace sp::world::testing {

/// Inertia of a solid box of full edge lengths (x, y, z) and mass m about its centre.
spec::Mat3 box_inertia(double m, double x, double y, double z);

/// A link with mass, COM and diagonal inertia; joint fixed unless set afterwards.
spec::Link make_link(const std::string& name, int parent, spec::Vec3 origin, double mass, spec::Vec3 com,
                     spec::Vec3 inertia);

/// A revolute joint about `axis` starting at `initial` [rad].
spec::Joint revolute(spec::Vec3 axis, double initial = 0.0);

/// A free box of edge lengths `size` with a contact point at each of its 8 corners.
spec::Body contact_box(const std::string& name, double mass, spec::Vec3 size, spec::Vec3 position);

/// A joint_torque node `name` on every 1-DOF joint of `body`, reading the torques from `signal`.
spec::Node joint_torque_node(const std::string& name, const std::string& body, const std::string& signal);

/// The paper's ground model with the given gains.
spec::Ground spring_damper_ground(double kp_z, double kd_z, double kd_xy);

}  // namespace sp::world::testing
