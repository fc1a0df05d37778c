// URDF -> spec::Body. urdfdom reads the model; a TinyXML pass over the same text only finds
// the line of each element for diagnostics. stylephase's link frames are parallel to the
// world's in the zero pose (dsl/spec/body.h), so a URDF joint rotation (origin rpy) is folded
// into the vectors of the links below it: positions, axes, centres of mass and inertias are
// re-expressed in world-parallel frames, which is exact for any rotation. A full inertia
// tensor is kept as it is (the world turns Bullet's link frame to its principal axes). A link
// without mass on a fixed joint is merged into its parent (its frame kept as a point of its
// name), as MuJoCo and Pinocchio do. Every problem of the file is reported in one pass; those
// the scene's block can fix (a mass, an inertia, a contact shape) are left to the checker.
#include "dsl/urdf/urdf_import.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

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
  std::vector<Where> collisions, collision_meshes, visual_meshes;   // meshes: one per <collision>/<visual>
};
struct Lines {
  Where robot;
  std::map<std::string, LinkLines> links;
  std::map<std::string, Where> joints;
  std::vector<std::string> link_order;  // file order
};

Where where(const TiXmlElement* e) { return e ? Where{e->Row(), e->Column()} : Where{}; }

// The <mesh> element of a <collision> or <visual>, or the element itself.
Where mesh_where(const TiXmlElement* e) {
  const TiXmlElement* g = e->FirstChildElement("geometry");
  const TiXmlElement* m = g ? g->FirstChildElement("mesh") : nullptr;
  return where(m ? m : e);
}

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
      for (const TiXmlElement* c = e->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
        l.collisions.push_back(where(c));
        l.collision_meshes.push_back(mesh_where(c));
      }
      for (const TiXmlElement* c = e->FirstChildElement("visual"); c; c = c->NextSiblingElement("visual"))
        l.visual_meshes.push_back(mesh_where(c));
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

bool massless(const urdf::Link& l) { return !l.inertial || l.inertial->mass == 0.0; }

// The unit quaternion (x, y, z, w) of a rotation matrix.
std::array<double, 4> quat_of(const Mat& r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[3 * i + j];
  Eigen::Quaterniond q(m);
  q.normalize();
  return {q.x(), q.y(), q.z(), q.w()};
}

V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

// The principal moments of a symmetric tensor, ascending.
Eigen::Vector3d moments_of(const Mat& I) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = I[3 * i + j];
  if (!m.allFinite()) return Eigen::Vector3d::Constant(std::nan(""));
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m, Eigen::EigenvaluesOnly).eigenvalues();
}

// How far below zero a principal moment, or below the triangle inequality a sum of two, may
// fall by rounding: relative 1e-12, and 1e-15 kg m^2 (MuJoCo's mjMINVAL) for tensors of zeros.
double inertia_tolerance(const Eigen::Vector3d& e) { return std::max(1e-12 * e.cwiseAbs().maxCoeff(), 1e-15); }

// A rigid body's mass and inertia: positive mass, principal moments not negative and
// satisfying the triangle inequality (a + b >= c), up to rounding.
bool physical(const urdf::Link& l) {
  if (!l.inertial || !(l.inertial->mass > 0)) return false;
  const urdf::Inertial& in = *l.inertial;
  const Eigen::Vector3d e = moments_of({in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz});
  const double tol = inertia_tolerance(e);
  return e.allFinite() && e[0] >= -tol && e[0] + e[1] >= e[2] - tol;
}

class Importer {
 public:
  Importer(const std::string& path, const std::string& note, Diagnostics& diags, const UrdfSearch& search)
      : path_(path), note_(note), diags_(diags), search_(search) {}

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
    out.ok = convert(*model, out);
    return out;
  }

 private:
  spec::Span span(Where w) const {
    if (w.row <= 0) w = lines_.robot.row > 0 ? lines_.robot : Where{1, 1};
    return spec::Span{path_, w.row, std::max(w.col, 1), w.row, std::max(w.col, 1)};
  }
  void error(Where w, const std::string& message, std::vector<std::string> notes = {}) {
    notes.push_back(note_);
    diags_.error(span(w), message, notes);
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
  Where inertial_at(const std::string& n) const {
    auto it = lines_.links.find(n);
    return it != lines_.links.end() && it->second.inertial.row > 0 ? it->second.inertial : link_at(n);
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

  // Where a URDF link went: the spec link that carries it (itself, or the one it is merged
  // into), the position of its frame origin in that link's frame, and its axes (URDF link
  // axes -> the world-parallel zero-pose axes of every spec frame).
  struct Place {
    int owner = -1;
    bool merged = false;
    V3 offset{0, 0, 0};
    Mat frame = identity();
  };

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
    std::set<std::string> placed;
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
        if (is_root || placed.count(parent)) {
          placed.insert(*it);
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
    // Placement: a link on a fixed joint is merged into its parent's spec link when it has no
    // mass or an inertia no rigid body has (a point mass on a disc: hyq's feet), or when that
    // spec link has none so far (a massless root such as `base` or `base_footprint`, a 1e-6 kg
    // placeholder root, or a massless link moved by a joint, takes what is fixed to it).
    std::map<std::string, Place> place;
    std::vector<std::vector<const urdf::Link*>> members;   // URDF links of each spec link
    std::vector<bool> has_mass, physical_group;
    for (const auto& name : order) {
      const urdf::Link& ul = *model.getLink(name);
      Place pl;
      if (&ul == root) {
        pl.owner = 0;
      } else {
        const urdf::Joint& uj = *ul.parent_joint;
        const Place& pp = place.at(uj.parent_link_name);
        const auto& o = uj.parent_to_joint_origin_transform;
        const V3 at = pp.offset == V3{0, 0, 0} ? apply(pp.frame, o.position) : add(pp.offset, apply(pp.frame, o.position));
        pl.frame = is_identity(o.rotation) ? pp.frame : mul(pp.frame, rotation(o.rotation));
        if (uj.type == urdf::Joint::FIXED &&
            (massless(ul) || !physical(ul) || !has_mass[pp.owner] || !physical_group[pp.owner])) {
          pl.owner = pp.owner;
          pl.merged = true;
          pl.offset = at;
          out.merged.push_back({ul.name, members[pp.owner].front()->name});
        } else {
          pl.owner = static_cast<int>(members.size());
          spec::Link l;
          l.origin = at;
          l.parent = pp.owner;
          b.links.push_back(l);
        }
      }
      if (pl.owner == static_cast<int>(members.size())) {
        if (&ul == root) b.links.emplace_back();
        members.emplace_back();
        has_mass.push_back(false);
        physical_group.push_back(false);
      }
      members[pl.owner].push_back(&ul);
      has_mass[pl.owner] = has_mass[pl.owner] || !massless(ul);
      physical_group[pl.owner] = physical_group[pl.owner] || physical(ul);
      place[name] = pl;
    }
    for (size_t i = 0; i < b.links.size(); ++i) {
      spec::Link& l = b.links[i];
      const urdf::Link& ul = *members[i].front();
      const Place& pl = place.at(ul.name);
      l.name = ul.name;
      l.span = span(link_at(ul.name));
      if (i > 0) joint(*ul.parent_joint, pl.frame, l);
      inertial(members[i], place, l, i == 0, out);
      collision(members[i], place, l, out);
      for (size_t k = 1; k < members[i].size(); ++k) {
        const Place& mp = place.at(members[i][k]->name);
        spec::Point pt;
        pt.name = members[i][k]->name;
        pt.pos = mp.offset;
        pt.span = span(link_at(pt.name));
        l.points.push_back(pt);
      }
    }
    visual_meshes(model, out);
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
        error(at, "joint '" + uj.name + "': joint (Coulomb) friction is not modelled by stylephase yet (set "
                  "friction=\"0\" or remove it)");
    }
    if (uj.mimic)
      error(at, "joint '" + uj.name + "': <mimic> joints are not supported yet (stylephase has no gear "
                "constraint); make the joint independent or fixed");
  }

  // The mass, centre of mass and inertia of a spec link: its URDF link's, or with links merged
  // into it, the sum (parallel-axis theorem) about the common centre of mass.
  void inertial(const std::vector<const urdf::Link*>& ms, const std::map<std::string, Place>& place, spec::Link& l,
                bool base, UrdfBody& out) {
    const std::string& name = ms.front()->name;
    const spec::Span at = span(inertial_at(name));
    struct Part {
      double m;
      V3 c;
      Mat I;
    };
    std::vector<Part> parts;
    for (const urdf::Link* ul : ms) {
      if (!ul->inertial) continue;
      const urdf::Inertial& in = *ul->inertial;
      const Place& pl = place.at(ul->name);
      Part p;
      p.m = in.mass;
      p.c = pl.offset == V3{0, 0, 0} ? apply(pl.frame, in.origin.position) : add(pl.offset, apply(pl.frame, in.origin.position));
      const Mat local = {in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz};
      Mat r = pl.frame;
      if (!is_identity(in.origin.rotation)) r = mul(pl.frame, rotation(in.origin.rotation));
      p.I = r == identity() ? local : mul(mul(r, local), transpose(r));
      const double scale = std::abs(in.ixx) + std::abs(in.iyy) + std::abs(in.izz);
      if (!(in.mass >= 0) || !std::isfinite(in.mass) || !std::isfinite(scale)) {
        out.shape_problems.push_back({UrdfProblem::Fix::Mass, name, span(inertial_at(ul->name)),
                                      "link '" + ul->name + "': the mass must be finite and not negative"});
        continue;
      }
      if (in.mass == 0 && scale == 0) continue;
      parts.push_back(p);
    }
    l.inertia_given = true;
    if (parts.empty()) {
      l.mass = 0;
      l.inertia = {};
      const bool moving = !base && l.joint.type != spec::Joint::Type::Fixed;
      if (moving || base)
        out.shape_problems.push_back(
            {UrdfProblem::Fix::Mass, name, at,
             "link '" + name + "' has no mass (no <inertial>, or mass 0) and " +
                 (base ? std::string("is the base of a floating body (give it a mass and inertia, or fix the base)")
                       : "is moved by joint '" + (l.joint.name.empty() ? name : l.joint.name) + "'") +
                 "; links without mass on fixed joints are merged into their parent"});
      return;
    }
    if (parts.size() == 1) {
      l.mass = parts[0].m;
      l.com = parts[0].c;
      l.inertia = parts[0].I;
    } else {
      double m = 0;
      V3 c{0, 0, 0};
      for (const auto& p : parts) {
        m += p.m;
        for (int k = 0; k < 3; ++k) c[k] += p.m * p.c[k];
      }
      if (m > 0)
        for (double& x : c) x /= m;
      Mat I{};
      for (const auto& p : parts) {
        const double d[3] = {p.c[0] - c[0], p.c[1] - c[1], p.c[2] - c[2]};
        const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) I[3 * i + j] += p.I[3 * i + j] + p.m * ((i == j ? d2 : 0.0) - d[i] * d[j]);
      }
      l.mass = m;
      l.com = c;
      l.inertia = I;
    }
    // Symmetric (R I R^T is, up to rounding; the diagonal is unchanged by this).
    Mat& I = l.inertia;
    for (auto [a, b] : {std::pair{1, 3}, std::pair{2, 6}, std::pair{5, 7}}) I[a] = I[b] = 0.5 * (I[a] + I[b]);
    // Diagonal up to the rounding of a folded joint rotation (cos(pi/2) = 6e-17): diagonal.
    const double scale = std::abs(I[0]) + std::abs(I[4]) + std::abs(I[8]);
    if (std::abs(I[1]) <= 1e-12 * scale && std::abs(I[2]) <= 1e-12 * scale && std::abs(I[5]) <= 1e-12 * scale)
      for (int k : {1, 2, 3, 5, 6, 7}) I[k] = 0.0;
    // The checks (after the scene's block, which may replace the mass or the inertia).
    if (!(l.mass > 0))
      out.shape_problems.push_back({UrdfProblem::Fix::Mass, name, at, "link '" + name + "': the mass must be positive"});
    std::string why;
    if (!inertia_ok(l.inertia, why))
      out.shape_problems.push_back({UrdfProblem::Fix::Inertia, name, at, "link '" + name + "': the inertia " + why});
  }

  // A symmetric inertia tensor's principal moments must not be negative and must satisfy the
  // triangle inequality (a + b >= c), as MuJoCo requires, up to rounding. Zero moments (a point
  // mass) are accepted, as Pinocchio does: what a joint needs is that the subtree it moves has
  // inertia about its axis, which the world's divergence checks would catch.
  static bool inertia_ok(const Mat& I, std::string& why) {
    const Eigen::Vector3d e = moments_of(I);
    if (!e.allFinite()) {
      why = "must be finite";
      return false;
    }
    const double tol = inertia_tolerance(e);
    char buf[160];
    if (e[0] < -tol) {
      std::snprintf(buf, sizeof buf, "has a negative principal moment (%.6g, %.6g, %.6g kg m^2)", e[0], e[1], e[2]);
      why = buf;
      return false;
    }
    if (e[0] + e[1] < e[2] - tol) {
      std::snprintf(buf, sizeof buf,
                    "violates the triangle inequality (principal moments %.6g + %.6g < %.6g kg m^2)", e[0], e[1], e[2]);
      why = buf;
      return false;
    }
    return true;
  }

  // A URDF geometry turned into a spec shape in the link's frame; false with `why` if impossible.
  static bool shape_of(const urdf::Collision& c, const Mat& f, const V3& at, spec::Shape& s, V3& offset, std::string& why) {
    using K = spec::Shape::Kind;
    offset = at == V3{0, 0, 0} ? apply(f, c.origin.position) : add(at, apply(f, c.origin.position));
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
        bool permuted = true;
        for (int i = 0; i < 3 && permuted; ++i) {
          int found = -1;
          for (int j = 0; j < 3; ++j)
            if (exact(std::abs(r[3 * i + j]), 1.0)) found = j;
          if (found < 0) permuted = false;
          else s.size[i] = e[found];
        }
        if (!permuted) {   // turned otherwise: the box in its own axes, turned by quat
          s.size = {d.x, d.y, d.z};
          s.quat = quat_of(r);
        }
        return true;
      }
      case urdf::Geometry::CYLINDER: {
        const auto* cy = static_cast<const urdf::Cylinder*>(g);
        s.kind = K::Cylinder;
        s.radius = cy->radius;
        s.length = cy->length;
        if (!exact(std::abs(r[8]), 1.0)) s.quat = quat_of(r);   // along x, y or any other axis
        return true;
      }
      case urdf::Geometry::MESH:
        why = "is a mesh";
        return false;
    }
    why = "has an unknown geometry";
    return false;
  }

  // A mesh file named by the URDF must exist (resolved as resolve_mesh does).
  void check_mesh(const urdf::Geometry* g, Where at, const std::string& link, const char* what, UrdfBody& out) {
    if (!g || g->type != urdf::Geometry::MESH) return;
    const std::string& name = static_cast<const urdf::Mesh*>(g)->filename;
    std::vector<std::string> tried;
    const std::string file = resolve_mesh(name, path_, search_, &tried);
    if (!file.empty()) {
      if (std::find(out.meshes.begin(), out.meshes.end(), file) == out.meshes.end()) out.meshes.push_back(file);
      return;
    }
    std::vector<std::string> notes;
    if (name.rfind("package://", 0) == 0)
      notes.push_back("a package:// path is looked for in the folders of ROS_PACKAGE_PATH, then in the URDF's folder "
                      "and its parents and in the scene's folder, as the package's folder or a folder holding it");
    else
      notes.push_back("a relative path is looked for from the URDF's folder, then from the scene's");
    error(at, "link '" + link + "': the " + what + " mesh '" + name + "' does not exist", notes);
  }

  void collision(const std::vector<const urdf::Link*>& ms, const std::map<std::string, Place>& place, spec::Link& l,
                 UrdfBody& out) {
    std::vector<spec::Shape> shapes;
    std::vector<V3> offsets;
    std::string problem;
    spec::Span problem_at;
    for (const urdf::Link* ul : ms) {
      const auto it = lines_.links.find(ul->name);
      const Place& pl = place.at(ul->name);
      for (size_t k = 0; k < ul->collision_array.size(); ++k) {
        const bool known = it != lines_.links.end() && k < it->second.collisions.size();
        const Where at = known ? it->second.collisions[k] : link_at(ul->name);
        const urdf::Collision& c = *ul->collision_array[k];
        if (c.geometry && c.geometry->type == urdf::Geometry::MESH) {
          // A mesh is drawn, not used for contact: a mesh-only link has no contact shape.
          check_mesh(c.geometry.get(), known ? it->second.collision_meshes[k] : at, ul->name, "collision", out);
          continue;
        }
        spec::Shape sh;
        V3 off;
        std::string why;
        if (!shape_of(c, pl.frame, pl.offset, sh, off, why)) {
          if (problem.empty()) {
            problem = "link '" + l.name + "': the collision geometry " + why;
            problem_at = span(at);
          }
          continue;
        }
        sh.span = span(at);
        shapes.push_back(sh);
        offsets.push_back(off);
      }
    }
    if (!problem.empty()) {
      out.shape_problems.push_back({UrdfProblem::Fix::Shape, l.name, problem_at, problem});
      return;
    }
    if (shapes.empty()) return;
    if (shapes.size() == 1) {
      l.shape = shapes[0];
      l.shape_offset = offsets[0];
      return;
    }
    // A cylinder capped by two spheres of its radius at its ends is a capsule (how the exporter
    // writes one: URDF has no capsule).
    if (shapes.size() == 3) {
      using K = spec::Shape::Kind;
      int cyl = -1;
      for (int k = 0; k < 3; ++k)
        if (shapes[k].kind == K::Cylinder && !shapes[k].turned()) cyl = k;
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
    // Several shapes: the first is the link's shape, the others go with it.
    l.shape = shapes[0];
    l.shape_offset = offsets[0];
    for (size_t k = 1; k < shapes.size(); ++k) l.more_shapes.push_back({shapes[k], offsets[k]});
  }

  void visual_meshes(const urdf::ModelInterface& model, UrdfBody& out) {
    for (const auto& name : lines_.link_order) {
      const urdf::Link* ul = model.getLink(name).get();
      if (!ul) continue;
      const auto it = lines_.links.find(name);
      for (size_t k = 0; k < ul->visual_array.size(); ++k) {
        const bool known = it != lines_.links.end() && k < it->second.visual_meshes.size();
        check_mesh(ul->visual_array[k]->geometry.get(), known ? it->second.visual_meshes[k] : link_at(name), name,
                   "visual", out);
      }
    }
  }

  std::string path_, note_;
  Diagnostics& diags_;
  UrdfSearch search_;
  Lines lines_;
  bool failed_ = false;
};

}  // namespace

std::vector<std::string> ros_package_path() {
  std::vector<std::string> out;
  const char* v = std::getenv("ROS_PACKAGE_PATH");
  if (!v) return out;
  std::string s = v;
  for (size_t a = 0; a <= s.size();) {
    size_t b = s.find(':', a);
    if (b == std::string::npos) b = s.size();
    if (b > a) out.push_back(s.substr(a, b - a));
    a = b + 1;
  }
  return out;
}

std::string resolve_mesh(const std::string& filename, const std::string& urdf_path, const UrdfSearch& search,
                         std::vector<std::string>* tried) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  const fs::path urdf_dir = fs::path(urdf_path).parent_path();
  if (filename.rfind("package://", 0) == 0) {
    const std::string rest = filename.substr(10);
    const size_t slash = rest.find('/');
    const std::string pkg = rest.substr(0, slash);
    const std::string sub = slash == std::string::npos ? "" : rest.substr(slash + 1);
    // ROS_PACKAGE_PATH: folders that are packages or hold them.
    for (const auto& d : search.package_path) {
      const fs::path p(d);
      if (p.filename() == pkg) candidates.push_back(p / sub);
      candidates.push_back(p / pkg / sub);
    }
    // The URDF's folder and its parents, then the scene's: a folder named like the package,
    // or one that holds it (a description copied without its ROS workspace).
    auto walk = [&](fs::path d) {
      for (int up = 0; up < 32 && !d.empty(); ++up) {
        if (d.filename() == pkg) candidates.push_back(d / sub);
        candidates.push_back(d / pkg / sub);
        if (d == d.parent_path()) break;
        d = d.parent_path();
      }
    };
    walk(fs::absolute(urdf_dir).lexically_normal());
    if (!search.scene_dir.empty()) walk(fs::absolute(search.scene_dir).lexically_normal());
  } else if (filename.rfind("file://", 0) == 0) {
    candidates.push_back(filename.substr(7));
  } else {
    const fs::path f(filename);
    if (f.is_absolute()) {
      candidates.push_back(f);
    } else {
      candidates.push_back(urdf_dir / f);
      if (!search.scene_dir.empty()) candidates.push_back(fs::path(search.scene_dir) / f);
    }
  }
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
  }
  if (tried)
    for (const auto& c : candidates) tried->push_back(c.lexically_normal().string());
  return {};
}

std::optional<UrdfBody> import_urdf_text(const std::string& text, const std::string& path,
                                         const std::string& origin_note, Diagnostics& diags, const UrdfSearch& search) {
  return Importer(path, origin_note, diags, search).run(text);
}

std::optional<UrdfBody> import_urdf(const std::string& path, const std::string& origin_note, Diagnostics& diags,
                                    const UrdfSearch& search) {
  std::string err;
  auto text = read_file(path, size_t(16) << 20, &err);
  if (!text) {
    diags.error(spec::Span{path, 0, 0, 0, 0}, err, {origin_note});
    return std::nullopt;
  }
  UrdfSearch s = search;
  if (s.package_path.empty()) s.package_path = ros_package_path();
  return import_urdf_text(*text, path, origin_note, diags, s);
}

}  // namespace sp::dsl
