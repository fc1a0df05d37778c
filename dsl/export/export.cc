#include "dsl/export/export.h"

#include "dsl/spec/principal_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sp::dsl {

namespace {

using K = spec::Shape::Kind;
using T = spec::Joint::Type;

// The shortest of 15, 16 and 17 significant digits that reads back as the same double.
std::string num(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
std::string vec(const spec::Vec3& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }
std::string list(const spec::Vec3& v) {
  std::string out = "[";
  out += num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
  return out;
}

std::string joint_name(const spec::Link& l) { return l.joint.name.empty() ? l.name : l.joint.name; }

// The scene block that puts the body's points back on the imported links.
std::string points_block(const spec::Body& b) {
  std::string out;
  for (const auto& l : b.links) {
    if (l.points.empty()) continue;
    out += "  link " + l.name + " {\n";
    for (const auto& p : l.points)
      out += std::string("    ") + (p.contact ? "contact " : "point ") + p.name + " = " + list(p.pos) + " m\n";
    out += "  }\n";
  }
  return out;
}

// URDF geometry elements (a capsule is a cylinder capped by two spheres: URDF has no capsule).
void urdf_shape(const spec::Shape& s, const spec::Vec3& o, const std::string& element, std::string& out) {
  // A turned shape's rpy (fixed axes x, y, z, URDF's convention) from its quaternion.
  std::string rpy = "0 0 0";
  if (s.turned()) {
    const double x = s.quat[0], y = s.quat[1], z = s.quat[2], w = s.quat[3];
    const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
    const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    rpy = num(roll) + " " + num(pitch) + " " + num(yaw);
  }
  auto one = [&](const spec::Vec3& at, const std::string& geometry) {
    out += "    <" + element + ">\n      <origin xyz=\"" + vec(at) + "\" rpy=\"" + rpy + "\"/>\n      <geometry>" + geometry +
           "</geometry>\n    </" + element + ">\n";
  };
  switch (s.kind) {
    case K::None: return;
    case K::Box: one(o, "<box size=\"" + vec(s.size) + "\"/>"); return;
    case K::Sphere: one(o, "<sphere radius=\"" + num(s.radius) + "\"/>"); return;
    case K::Cylinder:
      one(o, "<cylinder radius=\"" + num(s.radius) + "\" length=\"" + num(s.length) + "\"/>");
      return;
    case K::Capsule:
      one(o, "<cylinder radius=\"" + num(s.radius) + "\" length=\"" + num(s.length) + "\"/>");
      for (double sign : {1.0, -1.0})
        one({o[0], o[1], o[2] + sign * s.length / 2}, "<sphere radius=\"" + num(s.radius) + "\"/>");
      return;
  }
}

void urdf_geometry(const spec::Link& l, const std::string& element, std::string& out) {
  urdf_shape(l.shape, l.shape_offset, element, out);
  for (const auto& m : l.more_shapes) urdf_shape(m.shape, m.offset, element, out);
}

void mjcf_body(const spec::Body& b, int li, const std::vector<std::vector<int>>& children, int depth,
               std::string& out) {
  const spec::Link& l = b.links[li];
  const std::string in(2 * depth, ' ');
  const std::string p = b.name + ".";
  out += in + "<body name=\"" + p + l.name + "\" pos=\"" + vec(li == 0 ? b.base_pos : l.origin) + "\"";
  if (li == 0) {
    const auto& q = b.base_quat;
    out += " quat=\"" + num(q[3]) + " " + num(q[0]) + " " + num(q[1]) + " " + num(q[2]) + "\"";
  }
  out += ">\n";
  if (li == 0 && !b.fixed_base) out += in + "  <freejoint name=\"" + p + "base\"/>\n";
  const spec::Joint& j = l.joint;
  if (li > 0 && j.type != T::Fixed) {
    const char* type = j.type == T::Revolute ? "hinge" : j.type == T::Prismatic ? "slide" : "ball";
    out += in + "  <joint name=\"" + p + joint_name(l) + "\" type=\"" + type + "\"";
    if (j.type != T::Spherical) out += " axis=\"" + vec(j.axis) + "\"";
    if (j.limited) out += " limited=\"true\" range=\"" + num(j.lower) + " " + num(j.upper) + "\"";
    out += " damping=\"" + num(j.damping) + "\" armature=\"" + num(j.armature) + "\"/>\n";
  }
  const auto& I = l.inertia;
  std::array<double, 3> moments;
  std::array<double, 4> q;
  if ((I[1] != 0 || I[2] != 0 || I[5] != 0) && spec::principal_axes(I, moments, q))
    // A full tensor: its principal axes and moments, as the world builds the link (MuJoCo's own
    // diagonalisation of a fullinertia is good to ~1e-6 rad only: dsl/spec/principal_axes.h).
    out += in + "  <inertial pos=\"" + vec(l.com) + "\" quat=\"" + num(q[3]) + " " + num(q[0]) + " " + num(q[1]) + " " +
           num(q[2]) + "\" mass=\"" + num(l.mass) + "\" diaginertia=\"" + vec(moments) + "\"/>\n";
  else if (I[0] == 0 && I[4] == 0 && I[8] == 0)   // a point mass (MuJoCo refuses it as fullinertia)
    out += in + "  <inertial pos=\"" + vec(l.com) + "\" mass=\"" + num(l.mass) + "\" diaginertia=\"0 0 0\"/>\n";
  else
    out += in + "  <inertial pos=\"" + vec(l.com) + "\" mass=\"" + num(l.mass) + "\" fullinertia=\"" + num(I[0]) + " " +
           num(I[4]) + " " + num(I[8]) + " " + num(I[1]) + " " + num(I[2]) + " " + num(I[5]) + "\"/>\n";
  auto geom_of = [&](const spec::Shape& s, const spec::Vec3& at, const std::string& name) {
    const std::string geom = in + "  <geom name=\"" + name + "\" pos=\"" + vec(at) + "\" " +
                             (s.turned() ? "quat=\"" + num(s.quat[3]) + " " + num(s.quat[0]) + " " + num(s.quat[1]) + " " +
                                               num(s.quat[2]) + "\" "
                                         : std::string());
    switch (s.kind) {
      case K::None: break;
      case K::Box: out += geom + "type=\"box\" size=\"" + num(s.size[0] / 2) + " " + num(s.size[1] / 2) + " " +
                          num(s.size[2] / 2) + "\"/>\n"; break;
      case K::Sphere: out += geom + "type=\"sphere\" size=\"" + num(s.radius) + "\"/>\n"; break;
      case K::Capsule: out += geom + "type=\"capsule\" size=\"" + num(s.radius) + " " + num(s.length / 2) + "\"/>\n"; break;
      case K::Cylinder: out += geom + "type=\"cylinder\" size=\"" + num(s.radius) + " " + num(s.length / 2) + "\"/>\n"; break;
    }
  };
  geom_of(l.shape, l.shape_offset, p + l.name);
  for (size_t k = 0; k < l.more_shapes.size(); ++k)
    geom_of(l.more_shapes[k].shape, l.more_shapes[k].offset, p + l.name + "." + std::to_string(k + 1));
  for (const auto& pt : l.points)
    out += in + "  <site name=\"" + p + pt.name + "\" pos=\"" + vec(pt.pos) + "\" size=\"0.005\"" +
           (pt.contact ? " rgba=\"1 0 0 1\"" : "") + "/>\n";
  for (int c : children[li]) mjcf_body(b, c, children, depth + 1, out);
  out += in + "</body>\n";
}

}  // namespace

std::optional<std::string> body_to_urdf(const spec::Body& b, const std::string& source, std::string* error) {
  const std::string where = "body '" + b.name + "'";
  for (size_t i = 1; i < b.links.size(); ++i) {
    const spec::Joint& j = b.links[i].joint;
    if (j.type == T::Spherical) {
      *error = where + ", link '" + b.links[i].name + "': URDF has no spherical joint (export --mjcf can write it)";
      return std::nullopt;
    }
    if (j.armature != 0) {
      *error = where + ", link '" + b.links[i].name + "': URDF has no joint armature";
      return std::nullopt;
    }
  }
  std::string out = "<?xml version=\"1.0\"?>\n<!-- Body '" + b.name + "' of " + source +
                    ", written by `stylephase export --urdf` (docs/urdf.md).\n"
                    "     Link frames are parallel to the world's in the zero pose (every rpy is 0). -->\n";
  out += "<robot name=\"" + b.name + "\">\n";
  if (b.fixed_base)
    out += "  <link name=\"world\"/>\n  <joint name=\"world_to_" + b.links[0].name +
           "\" type=\"fixed\">\n    <origin xyz=\"" + vec(b.base_pos) +
           "\" rpy=\"0 0 0\"/>\n    <parent link=\"world\"/>\n    <child link=\"" + b.links[0].name +
           "\"/>\n  </joint>\n";
  for (size_t i = 0; i < b.links.size(); ++i) {
    const spec::Link& l = b.links[i];
    if (i > 0) {
      const spec::Joint& j = l.joint;
      const bool lin = j.type == T::Prismatic;
      const char* type = j.type == T::Fixed ? "fixed" : lin ? "prismatic" : j.limited ? "revolute" : "continuous";
      out += "  <joint name=\"" + joint_name(l) + "\" type=\"" + type + "\">\n";
      out += "    <origin xyz=\"" + vec(l.origin) + "\" rpy=\"0 0 0\"/>\n";
      out += "    <parent link=\"" + b.links[l.parent].name + "\"/>\n    <child link=\"" + l.name + "\"/>\n";
      if (j.type != T::Fixed) {
        out += "    <axis xyz=\"" + vec(j.axis) + "\"/>\n";
        // URDF needs a limit on revolute and prismatic joints; effort 0 means unlimited here.
        if (j.limited || lin)
          out += "    <limit lower=\"" + num(j.lower) + "\" upper=\"" + num(j.upper) + "\" effort=\"" +
                 num(j.effort_limit) + "\" velocity=\"0\"/>\n";
        else if (j.effort_limit != 0)
          out += "    <limit effort=\"" + num(j.effort_limit) + "\" velocity=\"0\"/>\n";
        if (j.damping != 0) out += "    <dynamics damping=\"" + num(j.damping) + "\" friction=\"0\"/>\n";
      }
      out += "  </joint>\n";
    }
    const auto& I = l.inertia;
    out += "  <link name=\"" + l.name + "\">\n";
    out += "    <inertial>\n      <origin xyz=\"" + vec(l.com) + "\" rpy=\"0 0 0\"/>\n      <mass value=\"" +
           num(l.mass) + "\"/>\n";
    out += "      <inertia ixx=\"" + num(I[0]) + "\" ixy=\"" + num(I[1]) + "\" ixz=\"" + num(I[2]) + "\" iyy=\"" +
           num(I[4]) + "\" iyz=\"" + num(I[5]) + "\" izz=\"" + num(I[8]) + "\"/>\n    </inertial>\n";
    urdf_geometry(l, "visual", out);
    urdf_geometry(l, "collision", out);
    out += "  </link>\n";
  }
  const std::string points = points_block(b);
  if (!points.empty())
    out += "  <!-- The body's points and contact points (URDF has no element for them), as the scene\n"
           "       block that adds them to the imported body:\n  body " + b.name + " = urdf(\"...\") {\n" +
           points + "  }\n  -->\n";
  out += "</robot>\n";
  return out;
}

std::optional<std::string> scene_to_mjcf(const spec::Scene& s, const std::string& source, std::string* error) {
  (void)error;   // a full inertia tensor is written as it is (fullinertia)
  std::string out = "<!-- The bodies of " + source + ", written by `stylephase export --mjcf` (docs/urdf.md). -->\n";
  out += "<mujoco model=\"stylephase\">\n  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  out += "  <option timestep=\"" + num(s.experiment.step > 0 ? s.experiment.step : 0.5e-3) + "\" gravity=\"" +
         vec(s.gravity) + "\" integrator=\"Euler\"/>\n";
  // Link geoms collide with the ground only (stylephase has no self-collision).
  out += "  <default>\n    <geom contype=\"1\" conaffinity=\"0\"/>\n  </default>\n  <worldbody>\n";
  if (s.ground.model != spec::Ground::Model::None)
    out += "    <geom name=\"ground\" type=\"plane\" pos=\"0 0 " + num(s.ground.height) +
           "\" size=\"0 0 1\" contype=\"0\" conaffinity=\"1\" friction=\"" + num(s.ground.friction) +
           " 0.005 0.0001\"/>\n";
  for (const auto& b : s.bodies) {
    if (b.links.empty()) continue;
    std::vector<std::vector<int>> children(b.links.size());
    for (size_t i = 1; i < b.links.size(); ++i) children[b.links[i].parent].push_back(static_cast<int>(i));
    mjcf_body(b, 0, children, 2, out);
  }
  out += "  </worldbody>\n</mujoco>\n";
  return out;
}

}  // namespace sp::dsl
