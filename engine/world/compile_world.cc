// spec::Scene -> WorldModel: checks what Bullet's Featherstone bodies can represent,
// resolves names to indices and declares every physics signal and actuator input.
#include <algorithm>
#include <cmath>


#include "dsl/spec/principal_axes.h"
#include "engine/world/actuator_compile.h"
#include "engine/world/link_axes.h"
#include "engine/world/world_model.h"

namespace sp::world {
namespace {

bool finite3(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

std::string link_label(const spec::Body& b, const spec::Link& l) { return "body '" + b.name + "', link '" + l.name + "'"; }

// A full inertia tensor: Bullet's link frame goes along its principal axes (Bullet's URDF
// importer and MuJoCo's compiler do the same). False if I is not symmetric.
bool principal_axes(const spec::Mat3& I, LinkModel& out) {
  if (!spec::principal_axes(I, out.inertia, out.axes)) return false;
  out.rotated = true;
  return true;
}

// Checks one link and converts it; reports problems at the link's span.
bool compile_link(const spec::Body& b, int index, engine::BuildContext& ctx, LinkModel& out) {
  const spec::Link& l = b.links[index];
  bool ok = true;
  auto fail = [&](const std::string& what) {
    ctx.error(l.span, link_label(b, l) + ": " + what);
    ok = false;
  };
  out.name = l.name;
  out.parent = l.parent;
  out.origin = l.origin;
  out.com = l.com;
  out.mass = l.mass;
  out.joint = l.joint;
  out.shape = l.shape;
  out.shape_offset = l.shape_offset;
  out.more_shapes = l.more_shapes;
  // A fixed base's mass is never used (a URDF's massless root fixed in the world).
  const bool massless_fixed_base = index == 0 && b.fixed_base && l.mass == 0.0;
  if (!massless_fixed_base && (!(l.mass > 0) || !std::isfinite(l.mass))) fail("mass must be positive and finite");
  if (!finite3(l.origin) || !finite3(l.com) || !finite3(l.shape_offset)) fail("origin, com and shape_offset must be finite");
  const auto& I = l.inertia;
  const double scale = std::abs(I[0]) + std::abs(I[4]) + std::abs(I[8]);
  bool diagonal = true;
  for (int k : {1, 2, 3, 5, 6, 7})
    if (std::abs(I[k]) > 1e-12 * std::max(scale, 1e-12)) diagonal = false;
  for (double v : I)
    if (!std::isfinite(v)) {
      fail("inertia must be finite");
      return false;
    }
  if (diagonal) {
    out.inertia = {I[0], I[4], I[8]};
  } else if (!principal_axes(I, out)) {
    fail("inertia must be symmetric");
  } else {
    // a principal moment that is zero up to rounding (a point mass): zero
    const double tol = std::max(1e-12 * std::max({out.inertia[0], out.inertia[1], out.inertia[2]}), 1e-15);
    for (double& v : out.inertia)
      if (v < 0 && v >= -tol) v = 0.0;
  }
  for (double v : out.inertia)
    if (!(v >= 0) || !std::isfinite(v)) fail("inertia moments must be non-negative and finite");
  if (out.rotated && index > 0 && l.joint.type == spec::Joint::Type::Spherical)
    fail("a spherical joint's link needs an inertia diagonal in its link frame (its joint quaternion is "
         "expressed in the principal axes otherwise)");
  if (index == 0) {
    if (l.parent != -1) fail("the first link is the base and has no parent");
    if (!b.fixed_base && !(out.inertia[0] > 0 && out.inertia[1] > 0 && out.inertia[2] > 0))
      fail("a floating base needs positive inertia moments");
    return ok;
  }
  if (l.parent < 0 || l.parent >= index) fail("parent must be a link declared before this one");
  const spec::Joint& j = l.joint;
  if (j.armature != 0.0)
    ctx.error(j.span.valid() ? j.span : l.span,
              link_label(b, l) + ": joint armature is not supported by Bullet's btMultiBody (use 0)");
  if (j.type == spec::Joint::Type::Revolute || j.type == spec::Joint::Type::Prismatic) {
    const double n = std::sqrt(j.axis[0] * j.axis[0] + j.axis[1] * j.axis[1] + j.axis[2] * j.axis[2]);
    if (!(std::abs(n - 1.0) < 1e-9)) fail("joint axis must be a unit vector");
    if (j.limited && !(j.lower <= j.upper)) fail("joint limits must satisfy lower <= upper");
    if (!(j.effort_limit >= 0) || !(j.damping >= 0)) fail("effort_limit and damping must be >= 0");
  }
  return ok;
}

int dof_count(spec::Joint::Type t) {
  switch (t) {
    case spec::Joint::Type::Revolute:
    case spec::Joint::Type::Prismatic: return 1;
    case spec::Joint::Type::Spherical: return 3;
    case spec::Joint::Type::Fixed: return 0;
  }
  return 0;
}

bool compile_body(const spec::Body& b, engine::BuildContext& ctx, BodyModel& out) {
  out.name = b.name;
  out.span = b.span;
  out.fixed_base = b.fixed_base;
  out.ground_contact = b.ground_contact;
  out.base_pos = b.base_pos;
  out.base_quat = b.base_quat;
  out.base_lin_vel = b.base_lin_vel;
  if (b.links.empty()) {
    ctx.error(b.span, "body '" + b.name + "' has no links");
    return false;
  }
  bool ok = true;
  const auto& q = b.base_quat;
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(std::abs(qn - 1.0) < 1e-6)) {
    ctx.error(b.span, "body '" + b.name + "': initial orientation is not a unit quaternion");
    ok = false;
  }
  out.links.resize(b.links.size());
  for (size_t i = 0; i < b.links.size(); ++i) ok = compile_link(b, static_cast<int>(i), ctx, out.links[i]) && ok;
  if (!ok) return false;
  int dof = 0;
  for (size_t i = 1; i < b.links.size(); ++i) {
    const spec::Joint& j = b.links[i].joint;
    const int n = dof_count(j.type);
    if (n == 1)
      out.joints.push_back({j.name.empty() ? b.links[i].name : j.name, static_cast<int>(i), dof, out.n_pos_vars,
                            j.effort_limit, j.damping, j.initial, j.span.valid() ? j.span : b.links[i].span,
                            j.limited, j.lower, j.upper});
    if (n == 3 && j.limited) {
      ctx.error(j.span.valid() ? j.span : b.links[i].span,
                link_label(b, b.links[i]) + ": limits on a spherical joint are not supported");
      ok = false;
    }
    dof += n;
    out.n_pos_vars += j.type == spec::Joint::Type::Spherical ? 4 : n;
  }
  out.n_dofs = dof;
  for (size_t i = 0; i < out.joints.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (out.joints[k].name == out.joints[i].name) {
        ctx.error(out.joints[i].span, "body '" + b.name + "': two joints are named '" + out.joints[i].name + "'");
        ok = false;
      }
  for (size_t i = 0; i < b.links.size(); ++i) {
    out.total_mass += b.links[i].mass;
    for (const spec::Point& p : b.links[i].points) {
      const Vec3& c = b.links[i].com;
      out.points.push_back({p.name, static_cast<int>(i),
                            to_bullet_axes(out.links[i], Vec3{p.pos[0] - c[0], p.pos[1] - c[1], p.pos[2] - c[2]}),
                            p.contact});
      if (!p.contact) continue;
      ++out.n_contact_points;
      ContactLink* cl = nullptr;
      for (auto& x : out.contact_links)
        if (x.link == static_cast<int>(i)) cl = &x;
      if (!cl) cl = &out.contact_links.emplace_back(ContactLink{static_cast<int>(i), {}});
      cl->points.push_back(static_cast<int>(out.points.size()) - 1);
      if (static_cast<int>(cl->points.size()) == kMaxContactPointsPerLink + 1) {
        ctx.error(p.span, link_label(b, b.links[i]) + ": more than " + std::to_string(kMaxContactPointsPerLink) +
                              " contact points on one link");
        ok = false;
      }
    }
  }
  return ok;
}

bool check_ground(const spec::Ground& g, engine::BuildContext& ctx) {
  if (g.model != spec::Ground::Model::SpringDamper) return true;
  for (double v : {g.kp_z, g.kd_z, g.kd_x, g.kd_y})
    if (!(v >= 0) || !std::isfinite(v)) {
      ctx.error(g.span, "ground: kp_z, kd_z, kd_x and kd_y must be finite and >= 0");
      return false;
    }
  return true;
}

// Resolves "body.link" of a coupling end; point is in the link frame.
bool resolve_end(const WorldModel& m, const spec::Scene& scene, const std::string& body, const std::string& link,
                 const Vec3& point, const spec::Span& span, engine::BuildContext& ctx, int& bi, int& li, Vec3& r) {
  bi = m.find_body(body);
  if (bi < 0) {
    ctx.error(span, "coupling: no body named '" + body + "'");
    return false;
  }
  const spec::Body& sb = *scene.find_body(body);
  li = sb.find_link(link);
  if (li < 0) {
    ctx.error(span, "coupling: body '" + body + "' has no link named '" + link + "'");
    return false;
  }
  const Vec3& c = sb.links[li].com;
  r = to_bullet_axes(m.bodies[bi].links[li], Vec3{point[0] - c[0], point[1] - c[1], point[2] - c[2]});
  return true;
}

}  // namespace

bool handles_node_kind(const std::string& kind) { return kind == "pd" || kind == "joint_torque"; }

std::unique_ptr<WorldModel> compile_world(const spec::Scene& scene, engine::BuildContext& ctx) {
  auto m = std::make_unique<WorldModel>();
  m->gravity = scene.gravity;
  m->step = scene.experiment.step;
  m->rk4 = scene.physics_integrator == spec::Scene::PhysicsIntegrator::Rk4;
  m->max_joint_speed = scene.max_joint_speed;
  m->ground = scene.ground;
  bool ok = check_ground(scene.ground, ctx);
  for (const spec::Body& b : scene.bodies) {
    if (m->find_body(b.name) >= 0) {
      ctx.error(b.span, "a body named '" + b.name + "' already exists");
      ok = false;
      continue;
    }
    if (!b.ground_contact && scene.ground.model != spec::Ground::Model::SpringDamper) {
      ctx.error(b.span, "body '" + b.name + "': ground_contact = false needs the spring-damper ground");
      ok = false;
    }
    BodyModel bm;
    ok = compile_body(b, ctx, bm) && ok;
    bm.state_offset = m->state_size;
    m->state_size += bm.state_size();
    m->bodies.push_back(std::move(bm));
  }
  if (!ok) return nullptr;
  const bool contact_sensors = m->ground.model == spec::Ground::Model::SpringDamper;
  for (BodyModel& b : m->bodies) b.signals = sensors::declare_body_signals(b, contact_sensors, ctx);
  for (const spec::Coupling& c : scene.couplings) {
    CouplingModel cm;
    cm.name = c.name;
    cm.kp = c.kp;
    cm.kd = c.kd;
    if (!resolve_end(*m, scene, c.body_a, c.link_a, c.point_a, c.span, ctx, cm.body_a, cm.link_a, cm.r_a) ||
        !resolve_end(*m, scene, c.body_b, c.link_b, c.point_b, c.span, ctx, cm.body_b, cm.link_b, cm.r_b)) {
      ok = false;
      continue;
    }
    cm.force = ctx.output(c.name, "force", 3, false, c.span);
    cm.stable = c.stable;
    if (cm.stable) {
      cm.cache_offset = m->state_size;
      m->state_size += 9;
    }
    m->couplings.push_back(std::move(cm));
  }
  for (const spec::Node& n : scene.nodes) {
    if (n.kind == "pd") ok = compile_pd(n, *m, ctx) && ok;
    if (n.kind == "joint_torque") ok = compile_joint_torque(n, *m, ctx) && ok;
  }
  if (!ok) return nullptr;
  return m;
}

void publish_only_read(WorldModel& m, std::span<const char> read) {
  for (BodyModel& b : m.bodies) sensors::keep_read_signals(b.signals, read, m.unpublished);
  for (CouplingModel& c : m.couplings) {
    bool any = false;
    for (int i = 0; c.force.valid() && i < c.force.size; ++i) any = any || read[c.force.offset + i];
    if (any || !c.force.valid()) continue;
    m.unpublished.push_back(c.force);
    c.force = {};
  }
}

}  // namespace sp::world
