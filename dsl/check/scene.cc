// The checker's driver: overrides, the pre-pass over templates and oscillator types, the
// top-level statements, and the small sections (param, world, ground, integrator).
#include <cmath>
#include <cstdio>

#include "dsl/check/checker_impl.h"
#include "dsl/parse/parser.h"
#include "dsl/source/source_registry.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

namespace {
std::string value_text(const QVal& v) {
  switch (v.k) {
    case QVal::K::Num: {
      std::string u = v.dim == spec::Dim{} ? "" : " " + dim_text(v.dim);
      return v.expr.is_const() ? number_text(v.num(), 15) + u : "(time-varying)" + u;
    }
    case QVal::K::Vec: case QVal::K::Mat: {
      std::string s = "[";
      for (size_t i = 0; i < v.nums.size(); ++i) s += (i ? ", " : "") + number_text(v.nums[i], 15);
      return s + "]" + (v.dim == spec::Dim{} ? "" : " " + dim_text(v.dim));
    }
    case QVal::K::Name: case QVal::K::Str: return v.text;
    case QVal::K::Bool: return v.flag ? "true" : "false";
    default: return describe(v);
  }
}
}  // namespace

Checker::Checker(const Program& prog, const CheckOptions& opts, Diagnostics& diags)
    : prog_(prog), opts_(opts), diags_(diags), reg_(opts.registry ? *opts.registry : spec::schemas()) {
  for (const auto& [name, value] : opts_.overrides) {
    std::string vpath = "<--set " + name + ">";
    register_source(vpath, value);
    if (overrides_.count(name)) {
      diags_.error(spec::Span{vpath, 1, 1, 1, 1}, "'" + name + "' is set twice on the command line");
      continue;
    }
    Override o;
    o.value = value;
    o.span = spec::Span{vpath, 1, 1, 1, static_cast<int>(std::max<size_t>(1, value.size()))};
    o.expr = parse_expression(value, vpath, diags_, ParseOptions{opts_.max_depth});
    if (!o.expr) o.used = true;  // already reported
    overrides_.emplace(name, std::move(o));
    scene_.overrides[name] = value;
  }
}

std::optional<spec::Scene> Checker::run() {
  // Templates and oscillator types first, so they may be used before their definition.
  for (const ast::Stmt* s : prog_.top) {
    if (s->kind != ast::Stmt::Kind::Decl) continue;
    if (s->keyword == "template") {
      auto n = resolve(s->name, globals_);
      if (!n) continue;
      auto [it, fresh] = templates_.emplace(*n, s);
      if (!fresh)
        diags_.error(s->name.span, "duplicate template '" + *n + "'", {"first defined at " + at_text(it->second->name.span)});
      for (const auto& a : s->params) {
        bool bare = a.name.empty() && a.value->kind == ast::Expr::Kind::Path && a.value->path.size() == 1;
        if (a.name.empty() && !bare) diags_.error(a.value->span, "a template parameter is `name` or `name = default`");
      }
    } else if (s->keyword == "oscillator_type") {
      custom_type(*s, globals_);
    } else if (s->keyword == "param" && s->name.pieces.size() == 1 && !s->name.pieces[0].var) {
      declared_params_.emplace(s->name.pieces[0].text, s->name.span);
    }
  }
  for (const ast::Stmt* s : prog_.top) {
    if (diags_.full() || expansion_reported_) break;
    if (!expansion_budget(s->span)) break;
    if (s->kind == ast::Stmt::Kind::For) {
      for_loop(*s, globals_, [this](const ast::Stmt& x, const Env& e) { top_statement(x, e); });
      continue;
    }
    top_statement(*s, globals_);
  }
  // `--set world.integrator=rk4` on a scene without a `world` block acts on an empty one.
  for (const char* section : {"world", "ground", "integrator"}) {
    if (seen_sections_.count(section)) continue;
    const std::string prefix = std::string(section) + ".";
    bool wanted = false;
    for (const auto& [k, _] : overrides_) wanted = wanted || k.rfind(prefix, 0) == 0;
    if (!wanted) continue;
    ast::Stmt empty;
    empty.kind = ast::Stmt::Kind::Decl;
    empty.keyword = section;
    top_statement(empty, globals_);
  }
  check_signals();
  check_overrides_and_sweeps();
  scene_.files = prog_.sources;
  scene_.files.insert(scene_.files.end(), urdf_files_.begin(), urdf_files_.end());
  if (!diags_.empty()) return std::nullopt;
  return std::move(scene_);
}

void Checker::top_statement(const ast::Stmt& s, const Env& env) {
  using K = ast::Stmt::Kind;
  if (s.kind == K::Assign) {
    diags_.error(s.name.span, "a setting '" + s.name.raw() + " = ...' must be inside a block",
                 {"a top-level value is declared with `param " + s.name.raw() + " = ...`"});
    return;
  }
  if (s.kind != K::Decl) {
    not_allowed(s, "the top level");
    return;
  }
  const std::string& k = s.keyword;
  if (k == "template" || k == "oscillator_type") {
    if (&env != &globals_) not_allowed(s, "a for loop");
    return;
  }
  if (k == "param") return param(s, env);
  if (k == "world") return world(s, env);
  if (k == "ground") return ground(s, env);
  if (k == "integrator") return integrator(s, env);
  if (k == "body") return body(s, env);
  if (k == "coupling") return coupling(s, env);
  if (k == "model" || k == "sensor" || k == "estimator" || k == "controller") return node(s, env);
  if (k == "oscillator") return oscillator(s, env);
  if (k == "style") return style(s, env);
  if (k == "experiment") return experiment(s, env);
  not_allowed(s, "the top level");
}

void Checker::param(const ast::Stmt& s, const Env& env) {
  auto n = resolve(s.name, env);
  if (!n) return;
  if (!s.value || s.has_block) {
    diags_.error(s.span, "a parameter is written `param " + *n + " = value`");
    return;
  }
  if (globals_.find(*n) || templates_.count(*n)) {
    diags_.error(s.name.span, "duplicate parameter '" + *n + "'");
    return;
  }
  QVal file = eval(*s.value, env);
  if (file.k == QVal::K::Name && declared_params_.count(file.text) && !globals_.find(file.text)) {
    unknown_name(file.text, file.span);   // `param a = b` above `param b = ...`: not the name "b"
    file = QVal{};
  }
  if (!file.ok()) {
    globals_.bind(*n, file);   // declared (its error is reported): later uses are not "unknown"
    return;
  }
  std::optional<spec::Dim> dim;
  if (file.k == QVal::K::Num || file.k == QVal::K::Vec || file.k == QVal::K::Mat) dim = file.dim;
  QVal v = file;
  auto it = overrides_.find(*n);
  if (it != overrides_.end()) {
    // A bad override is reported once; the scene goes on with the file's value, so that later
    // uses of the parameter do not report it as unknown.
    v = settable(*n, s.value.get(), env, dim);
    if (!v.ok()) {
      v = file;
    } else if (v.k != file.k && !(v.k == QVal::K::Num && file.k == QVal::K::Num)) {
      diags_.error(v.span, "--set " + *n + ": expected " + describe(file) + ", got " + describe(v));
      v = file;
    } else if (dim && !v.zero && v.dim != *dim) {
      diags_.error(v.span, "--set " + *n + ": expected " + dim_text(*dim) + ", got " + dim_text(v.dim));
      v = file;
    }
  } else {
    settables_[*n] = {dim, s.name.span};
  }
  scene_.parameters[*n] = value_text(v);
  globals_.bind(*n, v);
}

void Checker::world(const ast::Stmt& s, const Env& env) {
  auto [it, fresh] = seen_sections_.insert("world");
  if (!fresh) diags_.error(s.keyword_span, "second 'world' block");
  Fields f;
  f["gravity"] = {[this](const QVal& v) {
                    if (auto g = vec3(v, spec::dims::acceleration, "gravity")) scene_.gravity = *g;
                  },
                  spec::dims::acceleration};
  f["integrator"] = {[this](const QVal& v) {
                       auto n = name(v, "integrator");
                       if (!n) return;
                       if (*n == "semi_implicit_euler") scene_.physics_integrator = spec::Scene::PhysicsIntegrator::SemiImplicitEuler;
                       else if (*n == "rk4") scene_.physics_integrator = spec::Scene::PhysicsIntegrator::Rk4;
                       else diags_.error(v.span, "unknown physics integrator '" + *n + "'",
                                         did_you_mean(*n, {"semi_implicit_euler", "rk4"}));
                     },
                     std::nullopt, true};
  f["max_joint_speed"] = {[this](const QVal& v) {
                            auto x = constant(v, spec::dims::frequency, "max_joint_speed");
                            if (!x) return;
                            if (!(*x > 0) || !std::isfinite(*x))
                              diags_.error(v.span, "'max_joint_speed' must be positive and finite");
                            else scene_.max_joint_speed = *x;
                          },
                          spec::dims::frequency};
  assign_block(s.block, env, "world", f, "world", nullptr);
}

void Checker::ground(const ast::Stmt& s, const Env& env) {
  auto [it, fresh] = seen_sections_.insert("ground");
  if (!fresh) diags_.error(s.keyword_span, "second 'ground' block");
  auto& g = scene_.ground;
  g.span = s.span;
  g.model = spec::Ground::Model::SpringDamper;
  bool model_set = false;
  auto nonneg = [this](double* out, const spec::Dim& d, const char* what) {
    return Field{[this, out, d, what](const QVal& v) {
                   auto x = constant(v, d, what);
                   if (!x) return;
                   if (*x < 0) diags_.error(v.span, std::string("'") + what + "' must not be negative");
                   *out = *x;
                 },
                 d};
  };
  Fields f;
  f["model"] = {[&](const QVal& v) {
    auto n = name(v, "model");
    if (!n) return;
    model_set = true;
    if (*n == "spring_damper") g.model = spec::Ground::Model::SpringDamper;
    else if (*n == "bullet") g.model = spec::Ground::Model::Bullet;
    else if (*n == "none") g.model = spec::Ground::Model::None;
    else diags_.error(v.span, "unknown ground model '" + *n + "'", did_you_mean(*n, {"spring_damper", "bullet", "none"}));
  }, std::nullopt, true};
  f["height"] = {[&](const QVal& v) { if (auto x = constant(v, spec::dims::length, "height")) g.height = *x; },
                 spec::dims::length};
  f["kp_z"] = nonneg(&g.kp_z, spec::dims::stiffness_lin, "kp_z");
  f["kd_z"] = nonneg(&g.kd_z, spec::dims::damping_lin, "kd_z");
  f["kd_x"] = nonneg(&g.kd_x, spec::dims::damping_lin, "kd_x");
  f["kd_y"] = nonneg(&g.kd_y, spec::dims::damping_lin, "kd_y");
  f["friction"] = nonneg(&g.friction, spec::dims::none, "friction");
  f["restitution"] = {[&](const QVal& v) {
                        auto x = constant(v, spec::dims::none, "restitution");
                        if (!x) return;
                        if (*x < 0 || *x > 1) diags_.error(v.span, "'restitution' must be between 0 and 1");
                        g.restitution = *x;
                      },
                      spec::dims::none};
  assign_block(s.block, env, "ground", f, "ground", nullptr);
  (void)model_set;
}

void Checker::integrator(const ast::Stmt& s, const Env& env) {
  auto [it, fresh] = seen_sections_.insert("integrator");
  if (!fresh) diags_.error(s.keyword_span, "second 'integrator' block");
  auto& in = scene_.network.integrator;
  in.span = s.span;
  using M = spec::Integrator::Method;
  static const std::map<std::string, M> methods = {{"cvode_bdf", M::CvodeBdf},   {"cvode_adams", M::CvodeAdams},
                                                   {"arkode_erk", M::ArkodeErk}, {"arkode_dirk", M::ArkodeDirk},
                                                   {"arkode_imex", M::ArkodeImex}, {"rk4", M::Rk4}};
  auto positive = [this](double* out, const char* what) {
    return Field{[this, out, what](const QVal& v) {
                   auto x = constant(v, spec::dims::none, what);
                   if (!x) return;
                   if (*x <= 0) diags_.error(v.span, std::string("'") + what + "' must be positive");
                   *out = *x;
                 },
                 spec::dims::none};
  };
  Fields f;
  f["method"] = {[&](const QVal& v) {
    auto n = name(v, "method");
    if (!n) return;
    auto m = methods.find(*n);
    if (m != methods.end()) {
      in.method = m->second;
      return;
    }
    std::vector<std::string> names;
    for (const auto& [k, _] : methods) names.push_back(k);
    diags_.error(v.span, "unknown integration method '" + *n + "'", did_you_mean(*n, names));
  }, std::nullopt, true};
  f["rtol"] = positive(&in.rtol, "rtol");
  f["atol"] = positive(&in.atol, "atol");
  f["fixed_step"] = {[&](const QVal& v) {
                       auto x = constant(v, spec::dims::time, "fixed_step");
                       if (!x) return;
                       if (*x < 0) diags_.error(v.span, "'fixed_step' must not be negative");
                       in.fixed_step = *x;
                     },
                     spec::dims::time};
  assign_block(s.block, env, "integrator", f, "integrator", nullptr);
}

std::optional<spec::Scene> check_program(const Program& program, const CheckOptions& opts, Diagnostics& diags) {
  Checker c(program, opts, diags);
  return c.run();
}

}  // namespace sp::dsl
