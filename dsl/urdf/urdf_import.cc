// URDF -> spec::Body. urdfdom reads the model; a TinyXML pass over the same text only finds
// the line of each element for diagnostics. stylephase's link frames are parallel to the
// world's in the zero pose (dsl/spec/body.h), so a URDF joint rotation (origin rpy) is folded
// into the vectors of the links below it: positions, axes, centres of mass and inertias are
// re-expressed in world-parallel frames, which is exact for any rotation. What cannot be
// re-expressed (an inertia that is not diagonal in those frames, a box or cylinder turned off
// the axes) is reported at its URDF line.
#include "dsl/urdf/urdf_import.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>

#include "dsl/source/source_registry.h"

namespace sp::dsl {

namespace {

using Mat = std::array<double, 9>;  // row-major 3x3
using V3 = spec::Vec3;

Mat identity() { return {1, 0, 0, 0, 1, 0, 0, 0, 1}; }
bool is_identity(const urdf::Rotation& r) { return r.x == 0 && r.y == 0 && r.z == 0 && r.w == 1; }

Mat rotation(const urdf::Rotation& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

Mat mul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}

Mat transpose(const Mat& a) { return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]}; }

// R v, exact (v unchanged) when R is the identity.
V3 apply(const Mat& r, const urdf::Vector3& v) {
  if (r == identity()) return {v.x, v.y, v.z};
  return {r[0] * v.x + r[1] * v.y + r[2] * v.z, r[3] * v.x + r[4] * v.y + r[5] * v.z,
          r[6] * v.x + r[7] * v.y + r[8] * v.z};
}

// Lines of the elements, from TinyXML (what urdfdom parses with).
struct Where {
  int row = 0, col = 0;
};
struct LinkLines {
  Where at, inertial;
  std::vector<Where> collisions;
};
struct Lines {
  Where robot;
  std::map<std::string, LinkLines> links;
  std::map<std::string, Where> joints;
  std::vector<std::string> link_order;  // file order
};

Where where(const TiXmlElement* e) { return e ? Where{e->Row(), e->Column()} : Where{}; }

Lines index_lines(const TiXmlElement* robot) {
  Lines out;
  out.robot = where(robot);
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (!name) continue;
    const std::string v = e->ValueStr();
    if (v == "link") {
      LinkLines& l = out.links[name];
      l.at = where(e);
      l.inertial = where(e->FirstChildElement("inertial"));
      for (const TiXmlElement* c = e->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision"))
        l.collisions.push_back(where(c));
      out.link_order.push_back(name);
    } else if (v == "joint") {
      out.joints[name] = where(e);
    }
  }
  return out;
}

// urdfdom reports through console_bridge; its messages are collected while it parses.
class Collect : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& text, std::vector<std::string>& errors) {
  static std::mutex m;  // console_bridge's handler is process-wide
  std::lock_guard<std::mutex> lock(m);
  Collect c;
  console_bridge::useOutputHandler(&c);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    c.errors.push_back(e.what());
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  errors = std::move(c.errors);
  return model;
}

class Importer {
 public:
  Importer(const std::string& path, const std::string& note, Diagnostics& diags)
      : path_(path), note_(note), diags_(diags) {}

  std::optional<UrdfBody> run(const std::string& text) {
    register_source(path_, text);
    TiXmlDocument doc;
    doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
    if (doc.Error()) {
      error({doc.ErrorRow(), doc.ErrorCol()}, std::string("not a well-formed XML file: ") + doc.ErrorDesc());
      return std::nullopt;
    }
    const TiXmlElement* robot = doc.FirstChildElement("robot");
    if (!robot) {
      error({1, 1}, "not a URDF file: no <robot> element");
      return std::nullopt;
    }
    lines_ = index_lines(robot);
    std::vector<std::string> messages;
    urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(text, messages);
    if (!model) {
      if (messages.empty()) messages.push_back("urdfdom could not read the model");
      for (const auto& m : messages) error(locate(m), "URDF: " + m);
      return std::nullopt;
    }
    UrdfBody out;
    out.text = text;
    if (!convert(*model, out)) return std::nullopt;
    return out;
  }

 private:
  spec::Span span(Where w) const {
    if (w.row <= 0) w = lines_.robot.row > 0 ? lines_.robot : Where{1, 1};
    return spec::Span{path_, w.row, std::max(w.col, 1), w.row, std::max(w.col, 1)};
  }
  void error(Where w, const std::string& message) {
    diags_.error(span(w), message, {note_});
    failed_ = true;
  }
  Where link_at(const std::string& n) const {
    auto it = lines_.links.find(n);
    return it == lines_.links.end() ? Where{} : it->second.at;
  }
  Where joint_at(const std::string& n) const {
    auto it = lines_.joints.find(n);
    return it == lines_.joints.end() ? Where{} : it->second;
  }
  // urdfdom names the element in brackets ("joint [r_knee] is missing ...").
  Where locate(const std::string& message) const {
    for (size_t a = message.find('['); a != std::string::npos; a = message.find('[', a + 1)) {
      const size_t b = message.find(']', a);
      if (b == std::string::npos) break;
      const std::string n = message.substr(a + 1, b - a - 1);
      if (lines_.joints.count(n) && message.find("oint") != std::string::npos) return joint_at(n);
      if (lines_.links.count(n)) return link_at(n);
      if (lines_.joints.count(n)) return joint_at(n);
    }
    return lines_.robot;
  }

  bool convert(const urdf::ModelInterface& model, UrdfBody& out) {
    spec::Body& b = out.body;
    const urdf::Link* root = model.getRoot().get();
    if (!root) {
      error(lines_.robot, "the URDF has no root link");
      return false;
    }
    // A massless root named "world" with one fixed joint: the body's base is fixed there.
    std::string skip;
    if (root->name == "world" && !root->inertial) {
      if (root->child_joints.size() != 1 || root->child_joints[0]->type != urdf::Joint::FIXED) {
        error(link_at(root->name), "the link 'world' must have exactly one fixed joint to the robot's base");
        return false;
      }
      const urdf::Joint& j = *root->child_joints[0];
      const auto& p = j.parent_to_joint_origin_transform;
      b.fixed_base = true;
      b.base_pos = {p.position.x, p.position.y, p.position.z};
      if (!is_identity(p.rotation)) {
        error(joint_at(j.name), "the joint fixing the base to 'world' must not be rotated (set the body's "
                                "orientation in the scene instead)");
        return false;
      }
      skip = root->name;
      root = model.getLink(j.child_link_name).get();
    }
    // Parents before children, otherwise in file order.
    std::vector<std::string> order;
    std::map<std::string, int> index;
    std::vector<std::string> pending;
    for (const auto& n : lines_.link_order)
      if (n != skip && model.getLink(n)) pending.push_back(n);
    for (const auto& [n, _] : model.links_)
      if (n != skip && std::find(pending.begin(), pending.end(), n) == pending.end()) pending.push_back(n);
    while (!pending.empty()) {
      size_t before = pending.size();
      for (auto it = pending.begin(); it != pending.end();) {
        const urdf::Link* l = model.getLink(*it).get();
        const bool is_root = l == root;
        const std::string parent = l->parent_joint ? l->parent_joint->parent_link_name : "";
        if (is_root || index.count(parent)) {
          index[*it] = static_cast<int>(order.size());
          order.push_back(*it);
          it = pending.erase(it);
        } else {
          ++it;
        }
      }
      if (pending.size() == before) {
        error(link_at(pending[0]), "link '" + pending[0] + "' is not connected to the root link '" + root->name + "'");
        return false;
      }
    }
    std::vector<Mat> frame(order.size(), identity());  // link axes in the world-parallel zero pose
    for (size_t i = 0; i < order.size(); ++i) {
      const urdf::Link& ul = *model.getLink(order[i]);
      spec::Link l;
      l.name = ul.name;
      l.span = span(link_at(ul.name));
      if (i > 0) {
        const urdf::Joint& uj = *ul.parent_joint;
        l.parent = index.at(uj.parent_link_name);
        const Mat& pf = frame[l.parent];
        const auto& o = uj.parent_to_joint_origin_transform;
        l.origin = apply(pf, o.position);
        frame[i] = is_identity(o.rotation) ? pf : mul(pf, rotation(o.rotation));
        joint(uj, frame[i], l);
      }
      inertial(ul, frame[i], l);
      collision(ul, frame[i], l, out);
      b.links.push_back(std::move(l));
    }
    return !failed_;
  }

  void joint(const urdf::Joint& uj, const Mat& f, spec::Link& l) {
    using T = spec::Joint::Type;
    spec::Joint& j = l.joint;
    const Where at = joint_at(uj.name);
    j.span = span(at);
    if (uj.name != uj.child_link_name) j.name = uj.name;
    switch (uj.type) {
      case urdf::Joint::REVOLUTE: j.type = T::Revolute; j.limited = true; break;
      case urdf::Joint::CONTINUOUS: j.type = T::Revolute; break;
      case urdf::Joint::PRISMATIC: j.type = T::Prismatic; j.limited = true; break;
      case urdf::Joint::FIXED: j.type = T::Fixed; return;
      default:
        error(at, "joint '" + uj.name + "': unsupported joint type (stylephase imports revolute, continuous, "
                  "prismatic and fixed joints)");
        return;
    }
    const V3 a = apply(f, uj.axis);
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(n > 1e-12) || !std::isfinite(n)) {
      error(at, "joint '" + uj.name + "': the axis must not be zero");
      return;
    }
    j.axis = n == 1.0 ? a : V3{a[0] / n, a[1] / n, a[2] / n};
    if (uj.limits) {
      if (j.limited) {
        j.lower = uj.limits->lower;
        j.upper = uj.limits->upper;
        if (!(j.lower <= j.upper))
          error(at, "joint '" + uj.name + "': lower limit " + std::to_string(j.lower) + " is above the upper limit " +
                        std::to_string(j.upper));
      }
      j.effort_limit = uj.limits->effort;   // 0 = unlimited, as in the scene language
      if (!(j.effort_limit >= 0) || !std::isfinite(j.effort_limit))
        error(at, "joint '" + uj.name + "': the effort limit must be finite and not negative");
    }
    if (uj.dynamics) {
      j.damping = uj.dynamics->damping;
      if (!(j.damping >= 0) || !std::isfinite(j.damping))
        error(at, "joint '" + uj.name + "': damping must be finite and not negative");
      if (uj.dynamics->friction != 0)
        error(at, "joint '" + uj.name + "': joint friction is not modelled by stylephase (set friction=\"0\" or "
                  "remove it)");
    }
    if (uj.mimic) error(at, "joint '" + uj.name + "': <mimic> joints are not supported");
  }

  void inertial(const urdf::Link& ul, const Mat& f, spec::Link& l) {
    const auto it = lines_.links.find(ul.name);
    const Where at = it != lines_.links.end() && it->second.inertial.row > 0 ? it->second.inertial : link_at(ul.name);
    if (!ul.inertial) {
      error(link_at(ul.name), "link '" + ul.name + "' has no <inertial> (stylephase needs every link's mass and inertia)");
      return;
    }
    const urdf::Inertial& in = *ul.inertial;
    l.mass = in.mass;
    l.inertia_given = true;
    if (!(in.mass > 0) || !std::isfinite(in.mass)) error(at, "link '" + ul.name + "': mass must be positive");
    l.com = apply(f, in.origin.position);
    const Mat local = {in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz};
    Mat r = f;
    if (!is_identity(in.origin.rotation)) r = mul(f, rotation(in.origin.rotation));
    l.inertia = r == identity() ? local : mul(mul(r, local), transpose(r));
    const Mat& I = l.inertia;
    const double scale = std::abs(I[0]) + std::abs(I[4]) + std::abs(I[8]);
    for (int k : {1, 2, 5})
      if (std::abs(I[k]) > 1e-12 * std::max(scale, 1e-300)) {
        error(at, "link '" + ul.name + "': the inertia is not diagonal in the link's zero-pose frame (axes parallel "
                  "to the world's), which stylephase's bodies need (docs/urdf.md)");
        return;
      }
    for (int k : {1, 2, 3, 5, 6, 7}) l.inertia[k] = 0.0;
    if (!(I[0] > 0 && I[4] > 0 && I[8] > 0))
      error(at, "link '" + ul.name + "': the inertia must have positive diagonal elements");
    else if (I[0] + I[4] < I[8] || I[0] + I[8] < I[4] || I[4] + I[8] < I[0])
      error(at, "link '" + ul.name + "': the inertia violates the triangle inequality (Ixx + Iyy >= Izz, ...)");
  }

  // A URDF geometry turned into a spec shape in the link's frame; false with `why` if impossible.
  static bool shape_of(const urdf::Collision& c, const Mat& f, spec::Shape& s, V3& offset, std::string& why) {
    using K = spec::Shape::Kind;
    offset = apply(f, c.origin.position);
    const Mat r = is_identity(c.origin.rotation) ? f : mul(f, rotation(c.origin.rotation));
    const urdf::Geometry* g = c.geometry.get();
    if (!g) {
      why = "has no geometry";
      return false;
    }
    auto exact = [](double v, double want) { return std::abs(v - want) <= 1e-12; };
    switch (g->type) {
      case urdf::Geometry::SPHERE:
        s.kind = K::Sphere;
        s.radius = static_cast<const urdf::Sphere*>(g)->radius;
        return true;
      case urdf::Geometry::BOX: {
        // A box turned by a multiple of 90 degrees is a box along the axes with permuted edges.
        const auto& d = static_cast<const urdf::Box*>(g)->dim;
        const double e[3] = {d.x, d.y, d.z};
        s.kind = K::Box;
        for (int i = 0; i < 3; ++i) {
          int found = -1;
          for (int j = 0; j < 3; ++j)
            if (exact(std::abs(r[3 * i + j]), 1.0)) found = j;
          if (found < 0) {
            why = "is a box turned off the link's axes (only multiples of 90 degrees can be used)";
            return false;
          }
          s.size[i] = e[found];
        }
        return true;
      }
      case urdf::Geometry::CYLINDER: {
        if (!exact(std::abs(r[8]), 1.0)) {
          why = "is a cylinder whose axis is not the link's z axis";
          return false;
        }
        const auto* cy = static_cast<const urdf::Cylinder*>(g);
        s.kind = K::Cylinder;
        s.radius = cy->radius;
        s.length = cy->length;
        return true;
      }
      case urdf::Geometry::MESH:
        why = "is a mesh (stylephase's contact geometry is a box, sphere, cylinder or capsule)";
        return false;
    }
    why = "has an unknown geometry";
    return false;
  }

  void collision(const urdf::Link& ul, const Mat& f, spec::Link& l, UrdfBody& out) {
    const auto& cs = ul.collision_array;
    if (cs.empty()) return;
    const auto it = lines_.links.find(ul.name);
    auto at = [&](size_t k) {
      return span(it != lines_.links.end() && k < it->second.collisions.size() ? it->second.collisions[k]
                                                                               : link_at(ul.name));
    };
    std::vector<spec::Shape> shapes(cs.size());
    std::vector<V3> offsets(cs.size());
    for (size_t k = 0; k < cs.size(); ++k) {
      std::string why;
      if (!shape_of(*cs[k], f, shapes[k], offsets[k], why)) {
        out.shape_problems.push_back({ul.name, at(k), "link '" + ul.name + "': the collision geometry " + why});
        return;
      }
      shapes[k].span = at(k);
    }
    if (cs.size() == 1) {
      l.shape = shapes[0];
      l.shape_offset = offsets[0];
      return;
    }
    // A cylinder capped by two spheres of its radius at its ends is a capsule (how the exporter
    // writes one: URDF has no capsule).
    if (cs.size() == 3) {
      using K = spec::Shape::Kind;
      int cyl = -1;
      for (int k = 0; k < 3; ++k)
        if (shapes[k].kind == K::Cylinder) cyl = k;
      if (cyl >= 0) {
        const spec::Shape& c = shapes[cyl];
        const V3& o = offsets[cyl];
        int caps = 0;
        for (int k = 0; k < 3; ++k) {
          if (k == cyl || shapes[k].kind != K::Sphere || shapes[k].radius != c.radius) continue;
          const V3& p = offsets[k];
          const double tol = 1e-12 * (1 + c.length);
          if (std::abs(p[0] - o[0]) <= tol && std::abs(p[1] - o[1]) <= tol &&
              std::abs(std::abs(p[2] - o[2]) - c.length / 2) <= tol)
            caps |= p[2] > o[2] ? 1 : 2;
        }
        if (caps == 3) {
          l.shape = c;
          l.shape.kind = K::Capsule;
          l.shape_offset = o;
          return;
        }
      }
    }
    out.shape_problems.push_back(
        {ul.name, at(1), "link '" + ul.name + "' has " + std::to_string(cs.size()) +
                             " collision elements; stylephase's links have one shape (or a cylinder capped by two "
                             "spheres: a capsule)"});
  }

  std::string path_, note_;
  Diagnostics& diags_;
  Lines lines_;
  bool failed_ = false;
};

}  // namespace

std::optional<UrdfBody> import_urdf_text(const std::string& text, const std::string& path,
                                         const std::string& origin_note, Diagnostics& diags) {
  return Importer(path, origin_note, diags).run(text);
}

std::optional<UrdfBody> import_urdf(const std::string& path, const std::string& origin_note, Diagnostics& diags) {
  std::string err;
  auto text = read_file(path, size_t(16) << 20, &err);
  if (!text) {
    diags.error(spec::Span{path, 0, 0, 0, 0}, err, {origin_note});
    return std::nullopt;
  }
  return import_urdf_text(*text, path, origin_note, diags);
}

}  // namespace sp::dsl
