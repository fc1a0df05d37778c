// Nodes (models, sensors, estimators, controllers) checked against their kind's schema,
// and couplings between bodies.
#include <cmath>
#include <filesystem>

#include "dsl/check/checker_impl.h"
#include "dsl/parse/parser.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

namespace {
const char* category_name(spec::Node::Category c) {
  switch (c) {
    case spec::Node::Category::Model: return "model";
    case spec::Node::Category::Sensor: return "sensor";
    case spec::Node::Category::Estimator: return "estimator";
    default: return "controller";
  }
}
bool numeric(spec::Value::Kind k) {
  return k == spec::Value::Kind::Expr || k == spec::Value::Kind::Vector || k == spec::Value::Kind::Matrix;
}
}  // namespace

void Checker::node(const ast::Stmt& s, const Env& env) {
  using C = spec::Node::Category;
  auto n = resolve(s.name, env);
  if (!n) return;
  spec::Node node;
  node.name = *n;
  node.span = join(s.keyword_span, s.name.span);
  node.category = s.keyword == "model" ? C::Model : s.keyword == "sensor" ? C::Sensor
                  : s.keyword == "estimator" ? C::Estimator : C::Controller;
  if (!claim(*n, s.name.span, s.keyword)) return;
  if (!s.value || s.value->kind != ast::Expr::Kind::Path || s.value->path.size() != 1) {
    diags_.error(s.value ? s.value->span : s.span, "a " + s.keyword + " is written `" + s.keyword + " " + *n +
                                                     " = kind { parameters }`");
    return;
  }
  auto kind = resolve(s.value->path[0], env);
  if (!kind) return;
  node.kind = *kind;
  const spec::NodeSchema* schema = reg_.find(*kind);
  if (!schema || schema->oscillator) {
    std::vector<std::string> kinds;
    for (const auto& k : reg_.kinds()) {
      const auto* sc = reg_.find(k);
      if (!sc->oscillator && sc->category == node.category) kinds.push_back(k);
    }
    diags_.error(s.value->span, "unknown " + s.keyword + " kind '" + *kind + "'", did_you_mean(*kind, kinds));
    return;
  }
  if (schema->category != node.category) {
    diags_.error(s.value->span, "'" + *kind + "' is a " + category_name(schema->category) + " kind, not " +
                                    (s.keyword == "estimator" ? "an " : "a ") + s.keyword,
                 {"write `" + std::string(category_name(schema->category)) + " " + *n + " = " + *kind + " { ... }`"});
    return;
  }
  auto& outs = outputs_[*n];
  for (const auto& o : schema->outputs) outs.push_back(o.name);
  schema_params(*schema, *n, s.block, env, node.span, node.params, nullptr);
  scene_.nodes.push_back(std::move(node));
}

void Checker::schema_params(const spec::NodeSchema& schema, const std::string& owner,
                            const std::vector<ast::Stmt>& block, const Env& env, const spec::Span& at,
                            std::map<std::string, spec::Value>& out,
                            const std::function<bool(const ast::Stmt&, const Env&)>& other) {
  std::map<std::string, spec::Span> seen;
  std::vector<std::string> names;
  for (const auto& p : schema.params) names.push_back(p.name);
  const std::string where = "'" + owner + "' (" + schema.kind + ")";
  each_assignment(block, env, where, other, [&](const std::string& key, const ast::Stmt& s, const Env& e) {
    const spec::ParamSchema* p = schema.param(key);
    if (!p) {
      diags_.error(s.name.span, "unknown parameter '" + key + "' for " + where, did_you_mean(key, names));
      return;
    }
    if (!first_setting(seen, key, s.name.span, where)) return;
    std::optional<spec::Dim> dim;
    if (numeric(p->kind)) dim = p->dim;
    QVal v = settable(owner + "." + key, s.value.get(), e, dim);
    if (auto val = schema_value(*p, v, key)) out[key] = std::move(*val);
  });
  for (const auto& p : schema.params) {
    if (seen.count(p.name)) continue;
    std::optional<spec::Dim> dim;
    if (numeric(p.kind)) dim = p.dim;
    std::string path = owner + "." + p.name;
    if (overrides_.count(path)) {
      QVal v = settable(path, nullptr, env, dim);
      if (auto val = schema_value(p, v, p.name)) out[p.name] = std::move(*val);
      continue;
    }
    if (dim) settables_[path] = {dim, at};
    if (p.required) {
      diags_.error(at, "missing parameter '" + p.name + "' for " + where);
    } else if (p.fallback) {
      out[p.name] = *p.fallback;
    }
  }
}

std::optional<spec::Value> Checker::schema_value(const spec::ParamSchema& p, const QVal& v, const std::string& what) {
  using VK = spec::Value::Kind;
  if (!v.ok()) return std::nullopt;
  spec::Value out;
  out.kind = p.kind;
  out.dim = p.dim;
  out.span = v.span;
  auto range = [&](double x, const spec::Span& sp) {
    if ((p.min && x < *p.min) || (p.max && x > *p.max)) {
      std::string lo = p.min ? number_text(*p.min) : "-inf", hi = p.max ? number_text(*p.max) : "inf";
      diags_.error(sp, "'" + what + "' = " + number_text(x) + " is out of range [" + lo + ", " + hi + "]" +
                           (p.dim == spec::Dim{} ? "" : " " + dim_text(p.dim)));
      return false;
    }
    return true;
  };
  switch (p.kind) {
    case VK::Expr: {
      auto e = scalar(v, p.dim, what, p.allow_time_varying);
      if (!e) return std::nullopt;
      if (e->is_const() && !range(e->value, v.span)) return std::nullopt;
      out.expr = *e;
      return out;
    }
    case VK::Vector: case VK::Matrix: {
      QVal x = v;
      if (x.is_const_num()) {
        x.k = QVal::K::Vec;
        x.nums = {v.num()};
      }
      bool vec = p.kind == VK::Vector;
      if (vec && x.k == QVal::K::List && x.items.empty()) {   // [] : an empty vector, of any unit
        out.rows = 0;
        out.cols = 1;
        return out;
      }
      if (x.k == QVal::K::List) {  // a list that did not fold to numbers: name the element
        for (size_t i = 0; i < x.items.size(); ++i) {
          const QVal& it = x.items[i];
          if (it.k == QVal::K::Num && it.expr.is_const()) continue;
          if (!it.ok()) return std::nullopt;  // already reported
          std::string why = it.k == QVal::K::Name ? " (no parameter of that name is in scope)" : "";
          diags_.error(it.span.valid() ? it.span : v.span, "element " + std::to_string(i + 1) + " of '" + what +
                                                                "' is " + describe(it) + ", not a number" + why);
          return std::nullopt;
        }
      }
      if (vec ? x.k != QVal::K::Vec : (x.k != QVal::K::Mat && x.k != QVal::K::Vec)) {
        diags_.error(v.span, "'" + what + "' must be a " + (vec ? "vector" : "matrix") + ", not " + describe(v));
        return std::nullopt;
      }
      bool ok = true;
      QVal probe = x;
      probe.zero = std::all_of(x.nums.begin(), x.nums.end(), [](double d) { return d == 0; });
      expect_dim(probe, p.dim, what, &ok);
      if (!ok) return std::nullopt;
      for (double d : x.nums)
        if (!std::isfinite(d) || !range(d, v.span)) return std::nullopt;
      out.numbers = x.nums;
      if (x.k == QVal::K::Mat) {
        out.rows = x.rows;
        out.cols = x.cols;
      } else if (vec) {
        out.rows = static_cast<int>(x.nums.size());
        out.cols = 1;
      } else {
        // A vector given for a matrix is its diagonal.
        size_t n = x.nums.size();
        out.numbers.assign(n * n, 0.0);
        for (size_t i = 0; i < n; ++i) out.numbers[i * n + i] = x.nums[i];
        out.rows = out.cols = static_cast<int>(n);
      }
      return out;
    }
    case VK::String: {
      if (v.k != QVal::K::Str && v.k != QVal::K::Name) {
        diags_.error(v.span, "'" + what + "' must be a string or a name, not " + describe(v));
        return std::nullopt;
      }
      out.str = v.text;
      bool is_path = p.name.find("file") != std::string::npos || p.name.find("path") != std::string::npos;
      if (is_path && v.k == QVal::K::Str && !out.str.empty() && !std::filesystem::path(out.str).is_absolute()) {
        auto dir = std::filesystem::path(v.span.file).parent_path();
        out.str = (dir / out.str).lexically_normal().string();
      }
      return out;
    }
    case VK::Signal: {
      auto n = name(v, what);
      if (!n) return std::nullopt;
      want_signal(*n, v.span, true);
      out.str = *n;
      return out;
    }
    case VK::SignalList: {
      std::vector<QVal> items = v.k == QVal::K::List ? v.items : std::vector<QVal>{v};
      for (const auto& it : items) {
        auto n = name(it, what);
        if (!n) return std::nullopt;
        if (*n != "all") want_signal(*n, it.span, true);
        out.list.push_back(*n);
      }
      return out;
    }
    case VK::Bool:
      if (v.k != QVal::K::Bool) {
        diags_.error(v.span, "'" + what + "' must be true or false, not " + describe(v));
        return std::nullopt;
      }
      out.flag = v.flag;
      return out;
  }
  return std::nullopt;
}

void Checker::coupling(const ast::Stmt& s, const Env& env) {
  auto n = resolve(s.name, env);
  if (!n) return;
  if (!claim(*n, s.name.span, "coupling")) return;
  outputs_[*n] = {"force"};
  spec::Coupling c;
  c.name = *n;
  c.span = join(s.keyword_span, s.name.span);
  size_t index = scene_.couplings.size();
  bool has_a = false, has_b = false, has_kp = false;
  auto end = [&](bool a) {
    return Field{[&, a](const QVal& v) {
                   (a ? has_a : has_b) = true;  // even when wrong: reported once, here
                   const QVal* target = &v;
                   spec::Vec3* point = a ? &c.point_a : &c.point_b;
                   if (v.k == QVal::K::At) {
                     target = &v.items[0];
                     auto off = vec3(v.items[1], spec::dims::length, a ? "a" : "b");
                     if (!off) return;
                     *point = *off;
                   }
                   if (target->k != QVal::K::Name || target->text.find('.') == std::string::npos) {
                     diags_.error(v.span, std::string("'") + (a ? "a" : "b") +
                                              "' must be body.link, body.link.point or body.link @ [x, y, z] m, not " +
                                              describe(*target));
                     return;
                   }
                   (a ? has_a : has_b) = true;
                   link_refs_.push_back({index, a, target->text, target->span});
                 },
                 std::nullopt};
  };
  Fields f;
  f["a"] = end(true);
  f["b"] = end(false);
  f["kp"] = {[&](const QVal& v) {
               has_kp = true;
               if (auto m = mat3(v, spec::dims::stiffness_lin, "kp")) {
                 c.kp = *m;
                 has_kp = true;
               }
             },
             std::nullopt};
  f["kd"] = {[&](const QVal& v) { if (auto m = mat3(v, spec::dims::damping_lin, "kd")) c.kd = *m; }, std::nullopt};
  f["damper"] = {[&](const QVal& v) {
                   auto d = name(v, "damper");
                   if (!d) return;
                   if (*d == "explicit") c.stable = false;
                   else if (*d == "stable") c.stable = true;
                   else diags_.error(v.span, "unknown coupling damper '" + *d + "'", did_you_mean(*d, {"explicit", "stable"}));
                 },
                 std::nullopt, true};
  assign_block(s.block, env, "coupling '" + *n + "'", f, "", nullptr);
  for (auto [ok, what] : {std::pair{has_a, "a"}, std::pair{has_b, "b"}, std::pair{has_kp, "kp"}})
    if (!ok) diags_.error(c.span, "coupling '" + *n + "' needs '" + what + "'");
  scene_.couplings.push_back(std::move(c));
}

}  // namespace sp::dsl
