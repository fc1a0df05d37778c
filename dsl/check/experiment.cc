// The experiment block: duration, step, recording, stop rules, metrics and sweeps.
#include <cmath>

#include "dsl/check/checker_impl.h"
#include "dsl/parse/parser.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

void Checker::experiment(const ast::Stmt& s, const Env& env) {
  auto [it, fresh] = seen_sections_.insert("experiment");
  if (!fresh) {
    diags_.error(s.keyword_span, "second 'experiment' block", {"a scene has one experiment"});
    return;
  }
  auto& x = scene_.experiment;
  auto n = resolve(s.name, env);
  if (!n) return;
  x.name = *n;
  x.span = join(s.keyword_span, s.name.span);
  auto time = [this](double* out, const char* what, bool positive) {
    return Field{[this, out, what, positive](const QVal& v) {
                   auto t = constant(v, spec::dims::time, what);
                   if (!t) return;
                   if (positive ? *t <= 0 : *t < 0)
                     diags_.error(v.span, std::string("'") + what + (positive ? "' must be positive" : "' must not be negative"));
                   else
                     *out = *t;
                 },
                 spec::dims::time};
  };
  Fields f;
  f["duration"] = time(&x.duration, "duration", true);
  f["step"] = time(&x.step, "step", true);
  f["record_every"] = time(&x.record_every, "record_every", false);
  f["seed"] = {[&](const QVal& v) {
                 auto d = constant(v, spec::dims::none, "seed");
                 if (!d) return;
                 if (*d < 0 || *d != std::floor(*d) || *d > 1.8e19) diags_.error(v.span, "'seed' must be a whole number >= 0");
                 else x.seed = static_cast<uint64_t>(*d);
               },
               spec::dims::none};
  f["record"] = {[&](const QVal& v) {
                   std::vector<QVal> items = v.k == QVal::K::List ? v.items : std::vector<QVal>{v};
                   for (const auto& i : items) {
                     auto sig = name(i, "record");
                     if (!sig) continue;
                     want_signal(*sig, i.span);
                     x.record.push_back(*sig);
                   }
                 },
                 std::nullopt};
  static const std::vector<std::string> reducers = {"mean", "rms", "max", "min", "final", "integral", "mean_abs"};
  assign_block(s.block, env, "experiment '" + *n + "'", f, "experiment", [&](const ast::Stmt& st, const Env& e) {
    using K = ast::Stmt::Kind;
    if (st.kind == K::Fall) {
      QVal c = eval(*st.value, e);
      auto ex = scalar(c, {}, "fall condition", true);
      if (ex) x.fall.push_back({*ex, span_text(st.value->span), st.span});
      return true;
    }
    if (st.kind == K::Metric) {
      auto mn = resolve(st.name, e);
      if (!mn) return true;
      for (const auto& m : x.metrics)
        if (m.name == *mn) {
          diags_.error(st.name.span, "duplicate metric '" + *mn + "'", {"first defined at " + at_text(m.span)});
          return true;
        }
      QVal v = eval(*st.value, e);
      if (!v.ok()) return true;
      if (v.k != QVal::K::Ctor || std::find(reducers.begin(), reducers.end(), v.text) == reducers.end() ||
          v.items.size() != 1 || !v.named.empty()) {
        std::string list;
        for (const auto& r : reducers) list += (list.empty() ? "" : ", ") + r;
        diags_.error(st.value->span, "a metric is `reducer(expression)` with one of: " + list,
                     v.k == QVal::K::Ctor ? did_you_mean(v.text, reducers) : std::vector<std::string>{});
        return true;
      }
      spec::Metric m;
      m.name = *mn;
      m.reducer = v.text;
      m.span = join(st.keyword_span, st.name.span);
      auto ex = to_expr(v.items[0]);
      if (!ex) return true;
      m.expr = *ex;
      if (st.from) {
        auto t = constant(eval(*st.from, e), spec::dims::time, "from");
        if (!t) return true;
        m.from = *t;
      }
      if (st.to) {
        auto t = constant(eval(*st.to, e), spec::dims::time, "to");
        if (!t) return true;
        m.to = *t;
      }
      if (m.to <= m.from) {
        diags_.error(st.span, "metric '" + *mn + "' has an empty time window (to <= from)");
        return true;
      }
      x.metrics.push_back(std::move(m));
      return true;
    }
    if (st.kind == K::Sweep) {
      // The swept name as written (not its value), with `{var}` pieces resolved.
      std::optional<std::string> path = std::string();
      for (const auto& part : st.target->path) {
        auto p = resolve(part, e);
        if (!p) return true;
        *path += (path->empty() ? "" : ".") + *p;
      }
      if (st.target->kind != ast::Expr::Kind::Path) {
        diags_.error(st.target->span, "a sweep names a parameter such as `pg.k_h`");
        return true;
      }
      // The values as text (each item with the list's unit), as `--set` would receive them.
      const ast::Expr* list = st.value.get();
      std::string unit;
      if (list->kind == ast::Expr::Kind::WithUnit) {
        unit = list->unit_text;
        list = list->items[0].get();
      }
      if (list->kind != ast::Expr::Kind::List || list->items.empty()) {
        diags_.error(st.value->span, "a sweep is `sweep name in [value, ...] unit`");
        return true;
      }
      SweepCheck sc{*path, {}, st.target->span};
      spec::Sweep sw;
      sw.param = *path;
      sw.span = st.span;
      bool ok = true;
      for (const auto& item : list->items) {
        QVal v = eval(*item, e);
        if (!v.ok()) {
          ok = false;
          continue;
        }
        if (!unit.empty()) {
          if (!v.is_const_num() || v.dim != spec::Dim{}) {
            diags_.error(v.span, "with a unit after the list, sweep values must be plain numbers");
            ok = false;
            continue;
          }
          v.expr.value *= list == st.value.get() ? 1.0 : st.value->unit_factor;
          v.dim = st.value->unit_dim;
          v.zero = false;
        }
        sc.values.push_back(v);
        sw.values.push_back(span_text(item->span) + (unit.empty() ? "" : " " + unit));
        sw.value_spans.push_back(item->span);
      }
      if (!ok) return true;
      for (const auto& prev : x.sweeps)
        if (prev.param == *path) diags_.error(st.target->span, "'" + *path + "' is swept twice");
      sweeps_.push_back(std::move(sc));
      x.sweeps.push_back(std::move(sw));
      return true;
    }
    return false;
  });
  if (x.step > x.duration) diags_.error(x.span, "experiment step is longer than its duration");
}

}  // namespace sp::dsl
