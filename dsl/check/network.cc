// The oscillator network: oscillators of built-in (schema) kinds or custom types, their
// inputs and named gains, style adapters, and custom oscillator types written as equations.
#include <cmath>

#include "dsl/check/checker_impl.h"
#include "dsl/parse/parser.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

namespace {
spec::Span decl_span(const ast::Stmt& s) { return join(s.keyword_span, s.name.span); }
}  // namespace

QVal Checker::gain_value(const std::string& owner, const ast::Stmt& s, const Env& env) {
  if (!s.gain) {
    diags_.error(s.span, "input needs a gain: `input " + span_text(s.target->span) + " gain 30 /s`");
    return QVal{};
  }
  if (s.gain_name.empty()) return eval(*s.gain, env);
  auto name = resolve(s.gain_name, env);
  if (!name) return QVal{};
  return settable(owner + "." + *name, s.gain.get(), env, spec::dims::frequency);
}

bool Checker::unique_gain_name(const ast::Stmt& x, const Env& env, std::set<std::string>& seen, const std::string& owner) {
  if (x.gain_name.empty()) return true;
  auto name = resolve(x.gain_name, env);
  if (!name) return false;
  if (seen.insert(*name).second) return true;
  diags_.error(x.gain_name.span, "duplicate gain name '" + *name + "' in " + owner);
  return false;
}

void Checker::oscillator(const ast::Stmt& s, const Env& env) {
  auto n = resolve(s.name, env);
  if (!n) return;
  if (!claim(*n, s.name.span, "oscillator")) return;
  spec::Oscillator o;
  o.name = *n;
  o.span = decl_span(s);
  auto& outs = outputs_[*n];
  outs = {"phase", "omega"};
  if (!s.value || s.value->kind != ast::Expr::Kind::Path || s.value->path.size() != 1) {
    diags_.error(s.value ? s.value->span : s.span, "an oscillator is written `oscillator " + *n + " = kind { ... }`");
    return;
  }
  auto kind = resolve(s.value->path[0], env);
  if (!kind) return;
  o.kind = *kind;
  std::set<std::string> gain_names;
  auto input = [&](const ast::Stmt& x, const Env& e) {
    if (x.kind != ast::Stmt::Kind::Input) return false;
    if (!unique_gain_name(x, e, gain_names, "oscillator '" + *n + "'")) return true;
    osc_input(o, x, e);
    return true;
  };
  for (const auto& t : scene_.network.types) {
    if (t.name != *kind) continue;
    // A custom type: parameters override the type's defaults; inputs are bound to expressions.
    for (const auto& st : t.states) outs.push_back(st.name);
    for (const auto& [k, _] : t.outputs) outs.push_back(k);
    std::vector<std::string> names;
    for (const auto& p : t.params) names.push_back(p.name);
    for (const auto& i : t.inputs) names.push_back(i);
    std::set<std::string> seen;
    each_stmt(s.block, env, [&](const ast::Stmt& x, const Env& e) {
      if (x.kind != ast::Stmt::Kind::Assign) return not_allowed(x, "oscillator '" + *n + "'");
      auto key = resolve(x.name, e);
      if (!key) return;
      bool is_input = std::find(t.inputs.begin(), t.inputs.end(), *key) != t.inputs.end();
      bool is_param = std::any_of(t.params.begin(), t.params.end(), [&](auto& p) { return p.name == *key; });
      if (!is_input && !is_param) {
        diags_.error(x.name.span, "oscillator type '" + t.name + "' has no parameter or input '" + *key + "'",
                     did_you_mean(*key, names));
        return;
      }
      if (!seen.insert(*key).second) {
        diags_.error(x.name.span, "'" + *key + "' is set twice in oscillator '" + *n + "'");
        return;
      }
      QVal v = is_param ? settable(*n + "." + *key, x.value.get(), e, spec::Dim{}) : eval(*x.value, e);
      if (!v.ok()) return;
      QVal probe = v;
      probe.any_dim = true;  // custom-type quantities are plain numbers in their own units
      auto ex = scalar(probe, {}, *key, is_input);
      if (!ex) return;
      spec::Value val;
      val.kind = spec::Value::Kind::Expr;
      val.expr = *ex;
      val.dim = v.dim;
      val.span = v.span;
      o.params[*key] = val;
    });
    scene_.network.oscillators.push_back(std::move(o));
    return;
  }
  const spec::NodeSchema* schema = reg_.find(*kind);
  if (!schema || !schema->oscillator) {
    std::vector<std::string> kinds;
    for (const auto& k : reg_.kinds())
      if (reg_.find(k)->oscillator) kinds.push_back(k);
    for (const auto& t : scene_.network.types) kinds.push_back(t.name);
    std::vector<std::string> notes = did_you_mean(*kind, kinds);
    if (notes.empty())
      notes.push_back("a kind implemented in a C++ plugin needs `--plugin path/to/lib.so` (on check and run)");
    diags_.error(s.value->span, "unknown oscillator kind '" + *kind + "'", notes);
    return;
  }
  if (schema->from_plugin) outs.clear();   // a plugin kind publishes its schema's outputs only
  for (const auto& out : schema->outputs)
    if (std::find(outs.begin(), outs.end(), out.name) == outs.end()) outs.push_back(out.name);
  schema_params(*schema, *n, s.block, env, o.span, o.params, input);
  scene_.network.oscillators.push_back(std::move(o));
}

void Checker::osc_input(spec::Oscillator& o, const ast::Stmt& s, const Env& env) {
  spec::OscInput in;
  in.span = s.span;
  QVal sig = eval(*s.target, env);
  auto n = name(sig, "input");
  if (!n) return;
  if (n->find('.') == std::string::npos) {
    diags_.error(sig.span, "an input is a signal such as `other.phase`, not '" + *n + "'");
    return;
  }
  want_signal(*n, sig.span);
  in.signal = *n;
  QVal g = gain_value(o.name, s, env);
  auto ge = scalar(g, spec::dims::frequency, "gain", true);
  if (!ge) return;
  in.gain = *ge;
  in.offset = spec::Expr::constant(0.0, s.span);
  if (s.offset) {
    auto off = constant(eval(*s.offset, env), spec::dims::none, "offset");
    if (!off) return;
    in.offset = spec::Expr::constant(*off, s.offset->span);
  }
  o.inputs.push_back(std::move(in));
}

void Checker::style(const ast::Stmt& s, const Env& env) {
  auto n = resolve(s.name, env);
  if (!n) return;
  if (!claim(*n, s.name.span, "style")) return;
  outputs_[*n] = {"w"};
  spec::Style st;
  st.name = *n;
  st.span = decl_span(s);
  if (s.value) diags_.error(s.value->span, "a style adapter is written `style " + *n + " { ... }`");
  Fields f;
  f["model"] = {[&](const QVal& v) {
                  if (auto m = name(v, "model")) {
                    st.model = *m;
                    want_signal(*m, v.span, true);
                  }
                },
                std::nullopt};
  f["dim"] = {[&](const QVal& v) {
                auto d = constant(v, spec::dims::none, "dim");
                if (!d) return;
                if (*d < 1 || *d > 1000 || *d != std::floor(*d)) {
                  diags_.error(v.span, "'dim' must be a whole number between 1 and 1000");
                  return;
                }
                st.dim = static_cast<int>(*d);
              },
              std::nullopt};
  f["initial"] = {[&](const QVal& v) {
                    if (v.k != QVal::K::Vec || v.dim != spec::Dim{}) {
                      diags_.error(v.span, "'initial' must be a vector of numbers, not " + describe(v));
                      return;
                    }
                    st.initial = v.nums;
                  },
                  std::nullopt};
  std::set<std::string> gain_names;
  assign_block(s.block, env, "style '" + *n + "'", f, "", [&](const ast::Stmt& x, const Env& e) {
    if (x.kind != ast::Stmt::Kind::Input) return false;
    if (x.offset) diags_.error(x.offset->span, "style inputs have no offset");
    if (!unique_gain_name(x, e, gain_names, "style '" + *n + "'")) return true;
    spec::StyleInput in;
    in.span = x.span;
    QVal sig = eval(*x.target, e);
    auto sn = name(sig, "input");
    if (!sn) return true;
    want_signal(*sn, sig.span);
    in.signal = *sn;
    QVal g = gain_value(*n, x, e);
    if (!g.ok()) return true;
    if (g.k == QVal::K::Vec) {
      bool ok = true;
      expect_dim(g, spec::dims::frequency, "gain", &ok);
      if (!ok) return true;
      for (double d : g.nums) in.gain.push_back(spec::Expr::constant(d, g.span));
    } else {
      auto ge = scalar(g, spec::dims::frequency, "gain", true);
      if (!ge) return true;
      in.gain.push_back(*ge);
    }
    st.inputs.push_back(std::move(in));
    return true;
  });
  if (st.model.empty() && st.dim == 0)
    diags_.error(st.span, "style '" + *n + "' needs `model = ...` (a pattern model) or `dim = ...`");
  scene_.network.styles.push_back(std::move(st));
}

void Checker::custom_type(const ast::Stmt& s, const Env& env) {
  auto n = resolve(s.name, env);
  if (!n) return;
  for (const auto& t : scene_.network.types)
    if (t.name == *n) {
      diags_.error(s.name.span, "duplicate oscillator_type '" + *n + "'", {"first defined at " + at_text(t.span)});
      return;
    }
  spec::CustomType t;
  t.name = *n;
  t.span = decl_span(s);
  Env locals(&globals_);
  std::set<std::string> names;
  auto local = [&](const std::string& name) {
    QVal v;
    v.k = QVal::K::Num;
    v.expr.op = spec::Expr::Op::Local;
    v.expr.name = name;
    v.any_dim = true;
    locals.bind(name, v);
  };
  auto fresh = [&](const std::string& name, const spec::Span& at) {
    if (names.insert(name).second) return true;
    diags_.error(at, "duplicate name '" + name + "' in oscillator_type '" + *n + "'");
    return false;
  };
  for (const auto& p : s.params) {
    std::string pn = p.name;
    double def = 0.0;
    spec::Span at = p.name_span;
    if (pn.empty()) {
      if (p.value->kind != ast::Expr::Kind::Path || p.value->path.size() != 1) {
        diags_.error(p.value->span, "a parameter is `name` or `name = default`");
        continue;
      }
      pn = p.value->path[0].raw();
      at = p.value->span;
    } else {
      QVal v = eval(*p.value, globals_);
      QVal probe = v;
      probe.any_dim = true;
      auto c = scalar(probe, {}, pn, false);
      if (!c) continue;
      def = c->value;
    }
    if (!fresh(pn, at)) continue;
    t.params.push_back({pn, def, at});
    local(pn);
  }
  // Declarations first, so equations may use names declared after them.
  for (const auto& x : s.block) {
    if (x.kind == ast::Stmt::Kind::Decl && x.keyword == "state") {
      auto sn = resolve(x.name, globals_);
      if (!sn || !fresh(*sn, x.name.span)) continue;
      double init = 0.0;
      if (x.value) {
        QVal v = eval(*x.value, globals_);
        v.any_dim = true;
        auto c = scalar(v, {}, "initial value of '" + *sn + "'", false);
        if (!c) continue;
        init = c->value;
      }
      t.states.push_back({*sn, init, join(x.keyword_span, x.name.span)});
      local(*sn);
    } else if (x.kind == ast::Stmt::Kind::Input) {
      if (x.gain || x.offset || x.target->kind != ast::Expr::Kind::Path || x.target->path.size() != 1) {
        diags_.error(x.span, "an oscillator_type input is declared as `input name`");
        continue;
      }
      std::string in = x.target->path[0].raw();
      if (!fresh(in, x.target->span)) continue;
      t.inputs.push_back(in);
      local(in);
    }
  }
  std::vector<std::optional<spec::Expr>> rhs(t.states.size());
  std::vector<bool> has_eq(t.states.size(), false);  // an equation was written (maybe wrong)
  in_custom_type_ = true;
  for (const auto& x : s.block) {
    if (x.kind == ast::Stmt::Kind::Decl && x.keyword == "state") continue;
    if (x.kind == ast::Stmt::Kind::Input) continue;
    if (x.kind == ast::Stmt::Kind::Deriv) {
      std::string sn = x.name.raw();
      auto it = std::find_if(t.states.begin(), t.states.end(), [&](auto& v) { return v.name == sn; });
      if (it == t.states.end()) {
        std::vector<std::string> sts;
        for (const auto& v : t.states) sts.push_back(v.name);
        diags_.error(x.name.span, "'d " + sn + " / dt' for '" + sn + "', which is not a state", did_you_mean(sn, sts));
        continue;
      }
      size_t i = it - t.states.begin();
      if (rhs[i] || has_eq[i]) {
        diags_.error(x.span, "second equation for state '" + sn + "'");
        continue;
      }
      has_eq[i] = true;
      QVal v = eval(*x.value, locals);
      if (!v.ok()) continue;
      QVal probe = v;
      probe.any_dim = true;
      if (auto e = scalar(probe, {}, "d " + sn + " / dt", true)) rhs[i] = *e;
      continue;
    }
    if (x.kind == ast::Stmt::Kind::Decl && x.keyword == "output") {
      auto on = resolve(x.name, globals_);
      if (!on || !x.value) continue;
      if (t.outputs.count(*on)) {
        diags_.error(x.name.span, "duplicate output '" + *on + "'");
        continue;
      }
      QVal v = eval(*x.value, locals);
      if (!v.ok()) continue;
      v.any_dim = true;
      if (auto e = scalar(v, {}, *on, true)) t.outputs[*on] = *e;
      continue;
    }
    not_allowed(x, "oscillator_type '" + *n + "'");
  }
  in_custom_type_ = false;
  if (t.states.empty()) diags_.error(t.span, "oscillator_type '" + *n + "' has no `state`");
  for (size_t i = 0; i < t.states.size(); ++i) {
    if (rhs[i]) t.rhs.push_back(*rhs[i]);
    else if (!has_eq[i]) diags_.error(t.states[i].span, "state '" + t.states[i].name + "' has no equation `d " + t.states[i].name + " / dt = ...`");
  }
  scene_.network.types.push_back(std::move(t));
}

}  // namespace sp::dsl
