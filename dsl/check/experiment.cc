// The experiment block: duration, step, recording, stop rules, metrics and sweeps.
#include <cmath>
#include <map>

#include "dsl/check/checker_impl.h"
#include "dsl/parse/parser.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

namespace {
// A stop rule must be a condition: a comparison, a logical operation, an event (`after`) or a
// `when` choosing between conditions. `b.base.height - 0.5 m` is a number, nonzero at t = 0.
bool is_condition(const spec::Expr& e, bool branch = false) {
  using Op = spec::Expr::Op;
  switch (e.op) {
    case Op::Const: return branch && (e.value == 0 || e.value == 1);   // when(c, x < 1 m, false)
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
    case Op::And: case Op::Or: case Op::Not: case Op::Latch:
      return true;
    case Op::If: return e.args.size() == 3 && is_condition(e.args[1], true) && is_condition(e.args[2], true);
    default: return false;
  }
}

// The number of steps of length `step` in `length`, if it is a whole number (to 1e-9 relative).
std::optional<double> whole_steps(double length, double step) {
  const double n = std::round(length / step);
  if (std::abs(n * step - length) > 1e-9 * std::max(length, step)) return std::nullopt;
  return n;
}
}  // namespace

// A setting that is a signal or a list of signals (each checked to exist), appended to *out.
Field Checker::signal_list(std::vector<std::string>* out, const std::string& what) {
  return {[this, out, what](const QVal& v) {
            std::vector<QVal> items = v.k == QVal::K::List ? v.items : std::vector<QVal>{v};
            for (const auto& i : items) {
              auto sig = name(i, what);
              if (!sig) continue;
              want_signal(*sig, i.span);
              out->push_back(*sig);
            }
          },
          std::nullopt};
}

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
  std::map<std::string, spec::Span> at;   // where duration, step, record_every were written
  auto time = [this, &at](double* out, const char* what, bool positive) {
    return Field{[this, out, what, positive, &at](const QVal& v) {
                   auto t = constant(v, spec::dims::time, what);
                   if (!t) return;
                   at[what] = v.span;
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
  f["record"] = signal_list(&x.record, "record");
  static const std::vector<std::string> reducers = {"mean", "rms", "max", "min", "final", "integral", "mean_abs"};
  assign_block(s.block, env, "experiment '" + *n + "'", f, "experiment", [&](const ast::Stmt& st, const Env& e) {
    using K = ast::Stmt::Kind;
    if (st.kind == K::Fall) {
      QVal c = eval(*st.value, e);
      auto ex = scalar(c, {}, "fall condition", true);
      if (ex && c.k != QVal::K::Bool && !is_condition(*ex)) {
        diags_.error(st.value->span, "'fall when' needs a condition (a comparison such as `x < 0.5 m`), not a number",
                     {"a number would count as true whenever it is not 0"});
        return true;
      }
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
    if (st.kind == K::Decl && st.keyword == "figure") {
      figure(st, e, x);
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
      if (list->kind == ast::Expr::Kind::List && list->items.empty()) {
        diags_.error(st.value->span, "the sweep of '" + *path + "' has an empty list of values",
                     {"give at least one value: `sweep " + *path + " in [1, 2, 3] unit`"});
        return true;
      }
      if (list->kind != ast::Expr::Kind::List) {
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
  if (x.step > x.duration) {
    diags_.error(x.span, "experiment step is longer than its duration");
    return;
  }
  // The run loop counts whole steps (t = k * step, exact for k < 2^53) and records every n-th.
  auto where = [&](const char* what) { return at.count(what) ? at[what] : x.span; };
  const double steps = x.duration / x.step;
  if (!(steps <= 9007199254740992.0)) {
    diags_.error(where("duration"), "experiment '" + x.name + "' would take " + number_text(steps, 3) +
                                        " steps (duration / step), more than the run's step counter holds (2^53)");
    return;
  }
  if (!whole_steps(x.duration, x.step))
    diags_.error(where("duration"), "duration " + number_text(x.duration, 15) + " s is not a whole number of steps of " +
                                        number_text(x.step, 15) + " s",
                 {"the run would stop after " + number_text(std::round(steps), 15) + " steps"});
  if (x.record_every > 0 && x.record_every < x.step * (1 - 1e-9))
    diags_.error(where("record_every"), "record_every (" + number_text(x.record_every, 15) +
                                            " s) is shorter than step (" + number_text(x.step, 15) + " s)",
                 {"rows are recorded at steps; use record_every = 0 (every step) or a multiple of step"});
  else if (x.record_every > 0 && !whole_steps(x.record_every, x.step))
    diags_.error(where("record_every"), "record_every (" + number_text(x.record_every, 15) +
                                            " s) is not a multiple of step (" + number_text(x.step, 15) + " s)");
  // A figure draws recorded data only: each of its signals must be in `record` (as itself,
  // as an element of a recorded vector, or under a recorded `entity.*`).
  for (const auto& fig : x.figures)
    for (const auto& sig : fig.signals) {
      bool recorded = false;
      for (const auto& r : x.record) {
        const bool all = r.size() > 2 && r.compare(r.size() - 2, 2, ".*") == 0;
        if (r == sig || sig.rfind(r + "[", 0) == 0 || (all && sig.rfind(r.substr(0, r.size() - 1), 0) == 0)) recorded = true;
      }
      if (!recorded)
        diags_.error(fig.span, "figure '" + fig.name + "' draws '" + sig + "', which the experiment does not record",
                     {"add it to `record = [...]`"});
    }
}

// figure NAME { title = "..."; signals = [a, b, ...]; differences = true }
void Checker::figure(const ast::Stmt& s, const Env& env, spec::Experiment& x) {
  auto n = resolve(s.name, env);
  if (!n) return;
  for (const auto& f : x.figures)
    if (f.name == *n) {
      diags_.error(s.name.span, "duplicate figure '" + *n + "'", {"first defined at " + at_text(f.span)});
      return;
    }
  spec::Figure fig;
  fig.name = *n;
  fig.span = join(s.keyword_span, s.name.span);
  if (s.value || !s.has_block) {
    diags_.error(s.span, "a figure is written `figure " + *n + " { title = \"...\"; signals = [...] }`");
    return;
  }
  Fields f;
  f["title"] = {[&](const QVal& v) {
                  if (v.k != QVal::K::Str) diags_.error(v.span, "'title' must be a string, not " + describe(v));
                  else fig.title = v.text;
                },
                std::nullopt};
  f["signals"] = signal_list(&fig.signals, "signals");
  f["differences"] = {[&](const QVal& v) {
                        if (v.k != QVal::K::Bool) diags_.error(v.span, "'differences' must be true or false, not " + describe(v));
                        else fig.differences = v.flag;
                      },
                      std::nullopt};
  assign_block(s.block, env, "figure '" + *n + "'", f, "", nullptr);
  if (fig.signals.empty()) {
    diags_.error(fig.span, "figure '" + *n + "' has no signals", {"write `signals = [pg.phase, ...]`"});
    return;
  }
  if (fig.differences && fig.signals.size() < 2)
    diags_.error(fig.span, "figure '" + *n + "': differences need at least two signals (each is drawn minus the first)");
  x.figures.push_back(std::move(fig));
}

}  // namespace sp::dsl
