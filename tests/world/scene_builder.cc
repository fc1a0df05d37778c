#include "tests/world/scene_builder.h"

namespace sp::world::testing {

spec::Mat3 box_inertia(double m, double x, double y, double z) {
  return spec::diag3(m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12);
}

spec::Link make_link(const std::string& name, int parent, spec::Vec3 origin, double mass, spec::Vec3 com,
                     spec::Vec3 inertia) {
  spec::Link l;
  l.name = name;
  l.parent = parent;
  l.origin = origin;
  l.mass = mass;
  l.com = com;
  l.shape_offset = com;
  l.inertia = spec::diag3(inertia[0], inertia[1], inertia[2]);
  l.inertia_given = true;
  return l;
}

spec::Joint revolute(spec::Vec3 axis, double initial) {
  spec::Joint j;
  j.type = spec::Joint::Type::Revolute;
  j.axis = axis;
  j.initial = initial;
  return j;
}

spec::Body contact_box(const std::string& name, double mass, spec::Vec3 size, spec::Vec3 position) {
  spec::Body b;
  b.name = name;
  b.base_pos = position;
  spec::Link l;
  l.name = "box";
  l.mass = mass;
  l.shape.kind = spec::Shape::Kind::Box;
  l.shape.size = size;
  l.inertia = box_inertia(mass, size[0], size[1], size[2]);
  l.inertia_given = true;
  int k = 0;
  for (double sx : {-0.5, 0.5})
    for (double sy : {-0.5, 0.5})
      for (double sz : {-0.5, 0.5})
        l.points.push_back({"c" + std::to_string(k++), {sx * size[0], sy * size[1], sz * size[2]}, true, {}});
  b.links.push_back(l);
  return b;
}

spec::Node joint_torque_node(const std::string& name, const std::string& body, const std::string& signal) {
  spec::Node n;
  n.kind = "joint_torque";
  n.name = name;
  spec::Value b, torque;
  b.kind = spec::Value::Kind::String;
  b.str = body;
  torque.kind = spec::Value::Kind::Signal;
  torque.str = signal;
  n.params["body"] = b;
  n.params["torque"] = torque;
  return n;
}

spec::Ground spring_damper_ground(double kp_z, double kd_z, double kd_xy) {
  spec::Ground g;
  g.model = spec::Ground::Model::SpringDamper;
  g.kp_z = kp_z;
  g.kd_z = kd_z;
  g.kd_x = kd_xy;
  g.kd_y = kd_xy;
  return g;
}

}  // namespace sp::world::testing
