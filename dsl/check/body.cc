// Bodies: template instances, links, joints, shapes, inertia, named and contact points.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dsl/check/checker_impl.h"
#include "dsl/parse/parser.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

namespace {
// Masses (and inertia moments) beyond this make m*g, contact and joint forces overflow or lose
// all precision in the physics engine's double arithmetic (1e308 kg gave NaN at the first step).
constexpr double kMaxMass = 1e30;
}  // namespace

namespace {

// Inertia about the COM of a uniform solid, link-frame axes (capsules/cylinders along z).
spec::Mat3 shape_inertia(const spec::Shape& s, double m) {
  using K = spec::Shape::Kind;
  switch (s.kind) {
    case K::Box: {
      double x = s.size[0], y = s.size[1], z = s.size[2];
      return spec::diag3(m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12);
    }
    case K::Sphere: return spec::scalar3(0.4 * m * s.radius * s.radius);
    case K::Cylinder: {
      double r = s.radius, h = s.length;
      double ixx = m * (3 * r * r + h * h) / 12;
      return spec::diag3(ixx, ixx, 0.5 * m * r * r);
    }
    case K::Capsule: {
      // Cylinder plus two hemispheres, mass split by volume.
      double r = s.radius, h = s.length;
      double vc = M_PI * r * r * h, vh = 2.0 / 3.0 * M_PI * r * r * r;
      double mc = m * vc / (vc + 2 * vh), mh = m * vh / (vc + 2 * vh);
      double izz = 0.5 * mc * r * r + 2 * 0.4 * mh * r * r;
      double ixx = mc * (3 * r * r + h * h) / 12 +
                   2 * mh * (0.4 * r * r + 0.5 * h * h + 3.0 / 8.0 * h * r);
      return spec::diag3(ixx, ixx, izz);
    }
    default: return {};
  }
}

spec::Span decl_span(const ast::Stmt& s) { return join(s.keyword_span, s.name.span); }

}  // namespace

void Checker::body(const ast::Stmt& s, const Env& env) {
  auto n = resolve(s.name, env);
  if (!n) return;
  spec::Body b;
  b.name = *n;
  b.span = decl_span(s);
  if (!claim(*n, s.name.span, "body")) return;
  parents_.clear();
  urdf_links_.clear();
  // `urdf("file")`: the URDF's links; the block then overrides (dsl/check/urdf_body.cc).
  const bool from_urdf = s.value && s.value->kind == ast::Expr::Kind::Call && s.value->text == "urdf";
  if (from_urdf && !urdf_body(b, *s.value)) {
    failed_bodies_.insert(b.name);   // references to it would only repeat the URDF's errors
    return;
  }
  auto stmt = [&](const ast::Stmt& x, const Env& e) {
    if (!from_urdf || !urdf_setting(b, x, e)) body_statement(b, x, e);
  };
  if (s.value && !from_urdf) {
    const ast::Expr& v = *s.value;
    std::string tname;
    const std::vector<ast::Arg>* args = nullptr;
    static const std::vector<ast::Arg> no_args;
    if (v.kind == ast::Expr::Kind::Call) {
      tname = v.text;
      args = &v.args;
    } else if (v.kind == ast::Expr::Kind::Path && v.path.size() == 1) {
      auto t = resolve(v.path[0], env);
      if (!t) return;
      tname = *t;
      args = &no_args;
    } else {
      diags_.error(v.span, "expected a template instance `template_name(arg = value, ...)` after '='");
      return;
    }
    auto it = templates_.find(tname);
    if (it == templates_.end()) {
      std::vector<std::string> names;
      for (const auto& [k, _] : templates_) names.push_back(k);
      diags_.error(v.span, "unknown template '" + tname + "'", did_you_mean(tname, names));
      return;
    }
    const ast::Stmt& t = *it->second;
    Env tenv(&globals_);
    std::vector<std::string> pnames;
    for (const auto& p : t.params) {
      if (!p.name.empty()) pnames.push_back(p.name);
      else if (p.value->kind == ast::Expr::Kind::Path && p.value->path.size() == 1)
        pnames.push_back(p.value->path[0].raw());
    }
    std::map<std::string, QVal> given;
    size_t positional = 0;
    for (const auto& a : *args) {
      std::string pn;
      spec::Span at = a.name.empty() ? a.value->span : a.name_span;
      if (a.name.empty()) {
        if (positional >= pnames.size()) {
          diags_.error(a.value->span, "too many arguments for template '" + tname + "'");
          continue;
        }
        pn = pnames[positional++];
      } else {
        pn = a.name;
        if (std::find(pnames.begin(), pnames.end(), pn) == pnames.end()) {
          diags_.error(at, "template '" + tname + "' has no parameter '" + pn + "'", did_you_mean(pn, pnames));
          continue;
        }
      }
      if (given.count(pn)) {
        diags_.error(at, "argument '" + pn + "' given twice");
        continue;
      }
      QVal val = eval(*a.value, env);
      if (val.ok()) given[pn] = val;
    }
    bool ok = true;
    for (const auto& p : t.params) {
      bool has_default = !p.name.empty();
      if (!has_default && (p.value->kind != ast::Expr::Kind::Path || p.value->path.size() != 1)) {
        ok = false;   // neither `name` nor `name = default`: reported at the template
        continue;
      }
      std::string pn = has_default ? p.name : p.value->path[0].raw();
      QVal def;
      if (has_default) def = eval(*p.value, tenv);
      auto g = given.find(pn);
      if (g != given.end()) {
        if (has_default && def.ok() && def.k == QVal::K::Num && g->second.k == QVal::K::Num && !def.zero &&
            !g->second.zero && def.dim != g->second.dim) {
          diags_.error(g->second.span, "argument '" + pn + "' of template '" + tname + "': expected " +
                                           dim_text(def.dim) + ", got " + dim_text(g->second.dim),
                       {"the default is " + dim_text(def.dim) + " (at " + at_text(p.value->span) + ")"});
          ok = false;
        }
        tenv.bind(pn, g->second);
      } else if (has_default) {
        if (def.ok()) tenv.bind(pn, def);
        else ok = false;
      } else {
        diags_.error(v.span, "missing argument '" + pn + "' of template '" + tname + "'");
        ok = false;
      }
    }
    if (!ok) return;
    each_stmt(t.block, tenv, stmt);
  }
  if (s.has_block) each_stmt(s.block, env, stmt);
  if (from_urdf) urdf_finish(b);
  finish_body(b);
  scene_.bodies.push_back(std::move(b));
}

void Checker::body_statement(spec::Body& b, const ast::Stmt& s, const Env& env) {
  const std::string where = "body '" + b.name + "'";
  if (s.kind == ast::Stmt::Kind::Decl && s.keyword == "link") return link(b, s, env);
  if (s.kind != ast::Stmt::Kind::Assign) return not_allowed(s, where);
  auto key = resolve(s.name, env);
  if (!key) return;
  QVal v = eval(*s.value, env);
  if (!v.ok()) return;
  if (*key == "fixed_base") {
    if (v.k != QVal::K::Bool) diags_.error(v.span, "'fixed_base' must be true or false, not " + describe(v));
    else b.fixed_base = v.flag;
  } else if (*key == "ground_contact") {
    // true/false, or a constant 0/1 so that a parameter can choose (`ground_contact = shoe < 0.5`)
    std::optional<double> x;
    if (v.k == QVal::K::Bool) x = v.flag ? 1.0 : 0.0;
    else if (v.k == QVal::K::Num) x = constant(v, spec::dims::none, "ground_contact");
    else diags_.error(v.span, "'ground_contact' must be true or false, not " + describe(v));
    if (x && *x != 0.0 && *x != 1.0) diags_.error(v.span, "'ground_contact' must be true or false (or 1 or 0), not " + number_text(*x));
    else if (x) b.ground_contact = *x != 0.0;
  } else if (*key == "position") {
    if (auto p = vec3(v, spec::dims::length, "position")) b.base_pos = *p;
  } else if (*key == "velocity") {
    if (auto p = vec3(v, spec::dims::velocity, "velocity")) b.base_lin_vel = *p;
  } else if (*key == "orientation") {
    if (v.k == QVal::K::Ctor && v.text == "rpy" && v.items.size() == 3 && v.named.empty()) {
      double a[3];
      for (int i = 0; i < 3; ++i) {
        auto x = constant(v.items[i], spec::dims::none, "orientation");
        if (!x) return;
        a[i] = *x;
      }
      // Roll about x, then pitch about y, then yaw about z (extrinsic), as a quaternion.
      double cr = std::cos(a[0] / 2), sr = std::sin(a[0] / 2), cp = std::cos(a[1] / 2), sp = std::sin(a[1] / 2),
             cy = std::cos(a[2] / 2), sy = std::sin(a[2] / 2);
      b.base_quat = {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
                     cr * cp * cy + sr * sp * sy};
    } else {
      diags_.error(v.span, "'orientation' must be rpy(roll, pitch, yaw), not " + describe(v));
    }
  } else {
    diags_.error(s.name.span, "unknown setting '" + *key + "' in " + where,
                 did_you_mean(*key, {"fixed_base", "ground_contact", "position", "velocity", "orientation"}));
  }
}

void Checker::link(spec::Body& b, const ast::Stmt& s, const Env& env) {
  auto n = resolve(s.name, env);
  if (!n) return;
  if (s.value) diags_.error(s.value->span, "a link is written `link name { ... }`");
  int existing = b.find_link(*n);
  // A URDF body's link, changed once by the scene: it starts from the URDF's values.
  const bool overriding = existing >= 0 && urdf_links_.erase(*n) > 0;
  if (existing >= 0 && !overriding) {
    diags_.error(s.name.span, "duplicate link '" + *n + "' in body '" + b.name + "'",
                 {"first defined at " + at_text(b.links[existing].span, s.name.span)});
    return;
  }
  spec::Link l = overriding ? b.links[existing] : spec::Link{};
  l.name = *n;
  if (!overriding) l.span = decl_span(s);
  const std::string where = "link '" + *n + "'";
  bool has_mass = overriding, has_com = overriding, inertia_set = false, has_mass_given = false;
  const double urdf_mass = l.mass;
  std::string parent;
  spec::Span parent_span;
  Fields f;
  f["parent"] = {[&](const QVal& v) {
    if (auto p = name(v, "parent")) {
      parent = *p;
      parent_span = v.span;
    }
  }, std::nullopt};
  f["origin"] = {[&](const QVal& v) { if (auto p = vec3(v, spec::dims::length, "origin")) l.origin = *p; }, std::nullopt};
  f["shape_offset"] = {[&](const QVal& v) { if (auto p = vec3(v, spec::dims::length, "shape_offset")) l.shape_offset = *p; }, std::nullopt};
  f["com"] = {[&](const QVal& v) {
    if (auto p = vec3(v, spec::dims::length, "com")) {
      l.com = *p;
      has_com = true;
    }
  }, std::nullopt};
  f["mass"] = {[&](const QVal& v) {
    auto m = constant(v, spec::dims::mass, "mass");
    if (!m) {
      has_mass = true;  // reported
      return;
    }
    has_mass = true;
    has_mass_given = true;
    if (*m <= 0) diags_.error(v.span, "mass must be positive, got " + number_text(*m) + " kg");
    else if (*m > kMaxMass)
      diags_.error(v.span, "mass " + number_text(*m) + " kg is too large (at most " + number_text(kMaxMass) + " kg)",
                   {"forces such as m*g and contact forces must stay finite in double precision"});
    l.mass = *m;
  }, std::nullopt};
  f["inertia"] = {[&](const QVal& v) {
    QVal m = v;
    if (v.k == QVal::K::Vec && v.nums.size() == 3) {
      m.k = QVal::K::Mat;
      m.rows = m.cols = 3;
      m.nums = {v.nums[0], 0, 0, 0, v.nums[1], 0, 0, 0, v.nums[2]};
    }
    auto i = mat3(m, spec::dims::inertia, "inertia");
    if (!i) return;
    l.inertia = *i;
    l.inertia_given = true;
    inertia_set = true;
    const auto& I = *i;
    if (I[0] <= 0 || I[4] <= 0 || I[8] <= 0)
      diags_.error(v.span, "inertia must have positive diagonal elements");
    else if (std::max({I[0], I[4], I[8]}) > kMaxMass)
      diags_.error(v.span, "inertia is too large (moments at most " + number_text(kMaxMass) + " kg*m^2)");
    else if (I[1] != I[3] || I[2] != I[6] || I[5] != I[7])
      diags_.error(v.span, "inertia must be symmetric");
    else if (I[0] + I[4] < I[8] || I[0] + I[8] < I[4] || I[4] + I[8] < I[0])
      diags_.error(v.span, "inertia violates the triangle inequality (Ixx + Iyy >= Izz, ...)");
  }, std::nullopt};
  f["joint"] = {[&](const QVal& v) { joint(l, v, env); }, std::nullopt};
  bool has_shape = false;
  f["shape"] = {[&](const QVal& v) {
                  has_shape = true;
                  shape(l, v);
                },
                std::nullopt};
  assign_block(s.block, env, where, f, "", [&](const ast::Stmt& x, const Env& e) {
    if (x.kind != ast::Stmt::Kind::Decl || (x.keyword != "point" && x.keyword != "contact")) return false;
    auto pn = resolve(x.name, e);
    if (!pn) return true;
    if (!x.value || x.has_block) {
      diags_.error(x.span, "a point is written `" + x.keyword + " " + *pn + " = [x, y, z] m`");
      return true;
    }
    for (const auto& p : l.points)
      if (p.name == *pn) {
        diags_.error(x.name.span, "duplicate point '" + *pn + "' in " + where, {"first defined at " + at_text(p.span, x.name.span)});
        return true;
      }
    QVal v = eval(*x.value, e);
    auto pos = vec3(v, spec::dims::length, x.keyword);
    if (!pos) return true;
    l.points.push_back({*pn, *pos, x.keyword == "contact", decl_span(x)});
    return true;
  });
  if (overriding) {
    if (!parent.empty()) diags_.error(parent_span, "the parent of link '" + *n + "' is given by the URDF");
    if (has_shape) l.more_shapes.clear();   // the scene's shape replaces all the URDF's
    UrdfSet& set = urdf_set_[*n];
    set.mass = set.mass || l.mass != urdf_mass || has_mass_given;
    set.inertia = set.inertia || inertia_set;
    set.shape = set.shape || has_shape;
    // A new mass without a new inertia scales the URDF's inertia with it.
    if (l.mass != urdf_mass && !inertia_set && urdf_mass > 0)
      for (double& x : l.inertia) x *= l.mass / urdf_mass;
    b.links[existing] = std::move(l);
    return;
  }
  if (!has_mass) diags_.error(l.span, where + " has no mass", {"add `mass = ... kg`"});
  if (!has_com) l.com = l.shape_offset;
  if (!l.inertia_given) {
    if (l.shape.kind == spec::Shape::Kind::None) {
      if (has_mass && !has_shape) diags_.error(l.span, where + " needs a shape or an inertia");
    } else {
      l.inertia = shape_inertia(l.shape, l.mass);
    }
  }
  if (!parent.empty()) parents_.push_back({static_cast<int>(b.links.size()), parent, parent_span});
  else parents_.push_back({static_cast<int>(b.links.size()), "", l.span});
  b.links.push_back(std::move(l));
}

void Checker::joint(spec::Link& l, const QVal& v, const Env& env) {
  using T = spec::Joint::Type;
  static const std::map<std::string, T> types = {
      {"fixed", T::Fixed}, {"revolute", T::Revolute}, {"prismatic", T::Prismatic}, {"spherical", T::Spherical}};
  std::string kind;
  if (v.k == QVal::K::Name || v.k == QVal::K::Block) kind = v.text;
  auto it = types.find(kind);
  if (it == types.end()) {
    if (kind.empty())
      diags_.error(v.span, "'joint' must be fixed, revolute { ... }, prismatic { ... } or spherical { ... }, not " + describe(v));
    else
      diags_.error(v.span, "unknown joint type '" + kind + "'", did_you_mean(kind, {"fixed", "revolute", "prismatic", "spherical"}));
    return;
  }
  auto& j = l.joint;
  j.type = it->second;
  j.span = v.span;
  if (v.k != QVal::K::Block) return;
  bool lin = j.type == T::Prismatic;
  spec::Dim pos = lin ? spec::dims::length : spec::dims::none;
  spec::Dim damp = lin ? spec::dims::damping_lin : spec::dims::damping_rot;
  spec::Dim arm = lin ? spec::dims::mass : spec::dims::inertia;
  spec::Dim eff = lin ? spec::dims::force : spec::dims::torque;
  auto nonneg = [this](double* out, spec::Dim d, const char* what) {
    return Field{[this, out, d, what](const QVal& q) {
                   auto x = constant(q, d, what);
                   if (!x) return;
                   if (*x < 0) diags_.error(q.span, std::string("'") + what + "' must not be negative");
                   *out = *x;
                 },
                 std::nullopt};
  };
  Fields f;
  f["damping"] = nonneg(&j.damping, damp, "damping");
  f["armature"] = {[this, &j, arm](const QVal& q) {
                     auto x = constant(q, arm, "armature");
                     if (!x) return;
                     if (*x != 0)
                       diags_.error(q.span, "joint armature is not supported: Bullet's btMultiBody has no rotor inertia",
                                    {"add the rotor's inertia to the link's `inertia` instead, or write `armature = 0`"});
                     j.armature = *x;
                   },
                   std::nullopt};
  if (j.type == T::Revolute || j.type == T::Prismatic) {
    f["effort_limit"] = nonneg(&j.effort_limit, eff, "effort_limit");
    f["axis"] = {[&](const QVal& q) {
      auto a = vec3(q, spec::dims::none, "axis");
      if (!a) return;
      double n = std::sqrt((*a)[0] * (*a)[0] + (*a)[1] * (*a)[1] + (*a)[2] * (*a)[2]);
      if (n < 1e-12) {
        diags_.error(q.span, "joint axis must not be zero");
        return;
      }
      j.axis = {(*a)[0] / n, (*a)[1] / n, (*a)[2] / n};
    }, std::nullopt};
    f["initial"] = {[&, pos](const QVal& q) { if (auto x = constant(q, pos, "initial")) j.initial = *x; }, std::nullopt};
    f["limits"] = {[&, pos](const QVal& q) {
      if (q.k != QVal::K::Vec || q.nums.size() != 2) {
        diags_.error(q.span, "'limits' must be [lower, upper], not " + describe(q));
        return;
      }
      bool ok = true;
      QVal probe = q;
      probe.zero = q.nums[0] == 0 && q.nums[1] == 0;
      expect_dim(probe, pos, "limits", &ok);
      if (!ok) return;
      if (q.nums[0] > q.nums[1]) {
        std::string u = lin ? " m" : " rad";
        diags_.error(q.span, "reversed joint limits: lower " + number_text(q.nums[0]) + u + " > upper " +
                                 number_text(q.nums[1]) + u);
        return;
      }
      j.limited = true;
      j.lower = q.nums[0];
      j.upper = q.nums[1];
    }, std::nullopt};
  }
  std::string where = kind + " joint of link '" + l.name + "'";
  assign_block(*v.block, env, where, f, "", nullptr);
  if (j.limited && (j.initial < j.lower || j.initial > j.upper))
    diags_.error(v.span, "initial position of link '" + l.name + "' is outside its joint limits");
}

void Checker::shape(spec::Link& l, const QVal& v) {
  using K = spec::Shape::Kind;
  auto& sh = l.shape;
  sh.span = v.span;
  if (v.k == QVal::K::Name && v.text == "none") {
    sh.kind = K::None;
    return;
  }
  static const std::map<std::string, std::pair<K, std::vector<std::string>>> kinds = {
      {"box", {K::Box, {"x", "y", "z"}}},
      {"sphere", {K::Sphere, {"radius"}}},
      {"capsule", {K::Capsule, {"radius", "length"}}},
      {"cylinder", {K::Cylinder, {"radius", "length"}}}};
  auto it = v.k == QVal::K::Ctor ? kinds.find(v.text) : kinds.end();
  if (it == kinds.end()) {
    if (v.k == QVal::K::Ctor)
      diags_.error(v.span, "unknown shape '" + v.text + "'", did_you_mean(v.text, {"box", "sphere", "capsule", "cylinder"}));
    else
      diags_.error(v.span, "'shape' must be box(x, y, z), sphere(radius), capsule(radius, length) or "
                           "cylinder(radius, length), not " + describe(v));
    return;
  }
  const auto& names = it->second.second;
  std::vector<std::optional<double>> vals(names.size());
  if (v.items.size() > names.size()) {
    diags_.error(v.span, "'" + v.text + "' takes " + std::to_string(names.size()) + " arguments");
    return;
  }
  for (size_t i = 0; i < v.items.size(); ++i) vals[i] = constant(v.items[i], spec::dims::length, v.text + " " + names[i]);
  for (size_t i = 0; i < v.named.size(); ++i) {
    auto pos = std::find(names.begin(), names.end(), v.named_keys[i]);
    if (pos == names.end()) {
      diags_.error(v.named_spans[i], "'" + v.text + "' has no argument '" + v.named_keys[i] + "'",
                   did_you_mean(v.named_keys[i], names));
      return;
    }
    vals[pos - names.begin()] = constant(v.named[i], spec::dims::length, v.text + " " + names[pos - names.begin()]);
  }
  for (size_t i = 0; i < names.size(); ++i) {
    if (!vals[i]) {
      if (i >= v.items.size() && std::find(v.named_keys.begin(), v.named_keys.end(), names[i]) == v.named_keys.end())
        diags_.error(v.span, "'" + v.text + "' needs '" + names[i] + "'");
      return;
    }
    if (*vals[i] <= 0) {
      diags_.error(v.span, "'" + v.text + "' " + names[i] + " must be positive");
      return;
    }
  }
  sh.kind = it->second.first;
  if (sh.kind == K::Box) sh.size = {*vals[0], *vals[1], *vals[2]};
  else sh.radius = *vals[0];
  if (sh.kind == K::Capsule || sh.kind == K::Cylinder) sh.length = *vals[1];
}

// Every signal name a body publishes (engine/sensors/body_signals.cc) must be unique: a link
// named `joints` with a joint, a contact point named like a foot link, or a second link
// `base` would publish one name twice. The first link may be called `base`: its frame
// signals are the body's base signals.
void Checker::unique_body_signals(const spec::Body& b) {
  std::map<std::string, std::string> owner;   // signal suffix -> what publishes it
  auto claim_signal = [&](const std::string& suffix, const std::string& what, const spec::Span& at) {
    auto [it, fresh] = owner.emplace(suffix, what);
    if (fresh) return true;
    diags_.error(at, "signal '" + b.name + "." + suffix + "' would be published twice: by " + it->second + " and by " + what,
                 {"rename " + what + (it->second == "the body" && suffix.rfind("base.", 0) == 0
                                          ? " (only the first link, the base, may be called 'base')" : "")});
    return false;
  };
  for (const char* s : {"joints.angle", "joints.velocity", "joints.torque", "torque_total", "base.pos", "base.height",
                        "base.quat", "base.rpy", "base.linvel", "base.angvel", "com", "mass", "contact_force", "cop",
                        "cop_heading", "support.count", "support.polygon", "support.area", "support.margin"})
    owner.emplace(s, "the body");
  for (size_t i = 0; i < b.links.size(); ++i) {
    const spec::Link& l = b.links[i];
    const std::string what = "link '" + l.name + "'";
    bool ok = true;
    if (!(i == 0 && l.name == "base"))
      for (const char* s : {".pos", ".quat", ".linvel", ".angvel"}) ok = ok && claim_signal(l.name + s, what, l.span);
    using T = spec::Joint::Type;
    if (i > 0 && (l.joint.type == T::Revolute || l.joint.type == T::Prismatic)) {
      const std::string j = l.joint.name.empty() ? l.name : l.joint.name;
      for (const char* s : {".angle", ".velocity", ".torque"}) ok = ok && claim_signal(j + s, what, l.span);
    }
    bool contact = false;
    for (const auto& p : l.points) contact = contact || p.contact;
    if (contact)
      for (const char* s : {".force", ".fz", ".cop"}) ok = ok && claim_signal(l.name + s, what, l.span);
  }
  for (const auto& l : b.links)
    for (const auto& p : l.points)
      if (p.contact) claim_signal(p.name + ".force", "contact point '" + p.name + "'", p.span);
}

void Checker::finish_body(spec::Body& b) {
  if (b.links.empty()) {
    diags_.error(b.span, "body '" + b.name + "' has no links");
    return;
  }
  unique_body_signals(b);
  std::vector<std::string> names;
  for (const auto& l : b.links) names.push_back(l.name);
  for (const auto& p : parents_) {
    auto& l = b.links[p.link];
    if (p.link == 0) {
      if (!p.name.empty())
        diags_.error(p.span, "link '" + l.name + "' is the base of body '" + b.name + "' (its first link) and cannot have a parent");
      continue;
    }
    if (p.name.empty()) {
      diags_.error(l.span, "link '" + l.name + "' needs a parent", {"only the first link of a body is its base"});
      continue;
    }
    int idx = b.find_link(p.name);
    if (idx < 0) {
      diags_.error(p.span, "unknown link '" + p.name + "' in body '" + b.name + "'", did_you_mean(p.name, names));
    } else if (idx >= p.link) {
      diags_.error(p.span, "parent '" + p.name + "' of link '" + l.name + "' must be defined before it",
                   {"'" + p.name + "' is defined at " + at_text(b.links[idx].span, p.span)});
    } else {
      l.parent = idx;
    }
  }
}

}  // namespace sp::dsl
