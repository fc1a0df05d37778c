// Blocks of `key = value` settings, for-loop expansion and command-line overrides.
#include <cmath>

#include "dsl/check/checker_impl.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

bool Checker::expansion_budget(const spec::Span& at) {
  if (++expansions_ <= opts_.max_expansions) return true;
  if (!expansion_reported_)
    diags_.error(at, "the scene expands to too many statements (limit " + std::to_string(opts_.max_expansions) + ")");
  expansion_reported_ = true;
  return false;
}

void Checker::each_stmt(const std::vector<ast::Stmt>& block, const Env& env,
                        const std::function<void(const ast::Stmt&, const Env&)>& fn) {
  for (const auto& s : block) {
    if (diags_.full() || expansion_reported_) return;
    if (!expansion_budget(s.span)) return;
    if (s.kind != ast::Stmt::Kind::For) {
      fn(s, env);
      continue;
    }
    for_loop(s, env, fn);
  }
}

void Checker::for_loop(const ast::Stmt& s, const Env& env,
                       const std::function<void(const ast::Stmt&, const Env&)>& fn) {
  {
    QVal list = eval(*s.value, env);
    if (!list.ok()) return;
    std::vector<QVal> items;
    if (list.k == QVal::K::List || list.k == QVal::K::Tuple) {
      items = list.items;
    } else if (list.k == QVal::K::Vec) {
      for (double x : list.nums) {
        QVal n;
        n.k = QVal::K::Num;
        n.expr = spec::Expr::constant(x, list.span);
        n.dim = list.dim;
        n.span = list.span;
        items.push_back(n);
      }
    } else {
      diags_.error(list.span, "'for' needs a list to loop over, not " + describe(list));
      return;
    }
    for (const auto& item : items) {
      Env inner(&env);
      if (s.vars.size() == 1) {
        inner.bind(s.vars[0].text, item);
      } else if (item.k == QVal::K::Tuple && item.items.size() == s.vars.size()) {
        for (size_t i = 0; i < s.vars.size(); ++i) inner.bind(s.vars[i].text, item.items[i]);
      } else {
        diags_.error(item.span, "expected a tuple of " + std::to_string(s.vars.size()) + " values for (" +
                                    [&] {
                                      std::string v;
                                      for (size_t i = 0; i < s.vars.size(); ++i) v += (i ? ", " : "") + s.vars[i].text;
                                      return v;
                                    }() + "), found " + describe(item));
        break;
      }
      each_stmt(s.block, inner, fn);
      if (diags_.full() || expansion_reported_) return;
    }
  }
}

void Checker::not_allowed(const ast::Stmt& s, const std::string& where) {
  std::string what = s.keyword.empty() ? std::string("this statement") : "'" + s.keyword + "'";
  diags_.error(s.keyword_span.valid() ? s.keyword_span : s.span, what + " is not allowed in " + where);
}

namespace {
// The units written in an expression (and whether it mentions `pi`).
void written_units(const ast::Expr& e, std::vector<std::string>& units, bool& pi) {
  if (!e.unit_text.empty()) units.push_back(e.unit_text);
  if (e.kind == ast::Expr::Kind::Path && e.path.size() == 1 && e.path[0].raw() == "pi") pi = true;
  for (const auto& i : e.items) written_units(*i, units, pi);
  for (const auto& a : e.args) written_units(*a.value, units, pi);
}
bool any_unit(const std::vector<std::string>& units, const std::vector<std::string>& words) {
  for (const auto& u : units)
    for (const auto& w : words)
      if (u.find(w) != std::string::npos) return true;
  return false;
}
}  // namespace

// Hz is 1/s, the same dimension as rad/s: `--set w=8Hz` for a value the scene writes in rad/s
// would silently be 8 rad/s. Such an override must say what it means (2*pi*8Hz or rad/s).
void Checker::check_frequency_units(const std::string& path, const ast::Expr& file_value, const Override& o,
                                    const QVal& v) {
  if (!v.is_const_num()) return;
  std::vector<std::string> file_units, set_units;
  bool file_pi = false, set_pi = false;
  written_units(file_value, file_units, file_pi);
  written_units(*o.expr, set_units, set_pi);
  const bool file_angle = any_unit(file_units, {"rad", "deg"}), set_angle = any_unit(set_units, {"rad", "deg"});
  const bool file_hz = any_unit(file_units, {"Hz"}), set_hz = any_unit(set_units, {"Hz"});
  const std::string x = number_text(v.num());
  if (file_angle && set_hz && !set_pi && !set_angle)
    diags_.error(o.span, "--set " + path + ": the scene writes '" + path + "' as an angular rate (" + file_units[0] +
                             " at " + at_text(file_value.span) + "); Hz is 1/s, so " + o.value + " is " + x +
                             " rad/s here, not 2*pi*" + x + " = " + number_text(2 * M_PI * v.num(), 4) + " rad/s",
                 {"write --set " + path + "=" + number_text(2 * M_PI * v.num(), 4) + "rad/s, or " + path + "=2*pi*" +
                  o.value + " (cycles per second)"});
  else if (file_hz && !file_pi && set_angle && !set_hz)
    diags_.error(o.span, "--set " + path + ": the scene writes '" + path + "' in Hz (1/s, at " +
                             at_text(file_value.span) + ") and " + o.value + " is an angular rate",
                 {"Hz is 1/s here, not 2 pi rad/s: write the value in Hz as the scene does"});
}

QVal Checker::settable(const std::string& path, const ast::Expr* file_value, const Env& env,
                       const std::optional<spec::Dim>& dim) {
  auto& st = settables_[path];
  st.dim = dim;
  if (file_value && !st.span.valid()) st.span = file_value->span;
  auto it = overrides_.find(path);
  if (it != overrides_.end()) {
    it->second.used = true;
    if (!it->second.expr) {
      QVal none;
      return none;
    }
    QVal v = eval(*it->second.expr, globals_);
    if (file_value) check_frequency_units(path, *file_value, it->second, v);
    if (v.is_const_num()) scene_.override_numbers[path] = {v.num(), v.dim};
    return v;
  }
  if (!file_value) return QVal{};
  return eval(*file_value, env);
}

void Checker::each_assignment(const std::vector<ast::Stmt>& block, const Env& env, const std::string& where,
                              const std::function<bool(const ast::Stmt&, const Env&)>& other,
                              const std::function<void(const std::string&, const ast::Stmt&, const Env&)>& fn) {
  each_stmt(block, env, [&](const ast::Stmt& s, const Env& e) {
    if (s.kind != ast::Stmt::Kind::Assign) {
      if (!other || !other(s, e)) not_allowed(s, where);
      return;
    }
    if (auto key = resolve(s.name, e)) fn(*key, s, e);
  });
}

bool Checker::first_setting(std::map<std::string, spec::Span>& seen, const std::string& key, const spec::Span& at,
                            const std::string& where) {
  auto [it, fresh] = seen.emplace(key, at);
  if (!fresh) diags_.error(at, "'" + key + "' is set twice in " + where, {"first set at " + at_text(it->second)});
  return fresh;
}

void Checker::assign_block(const std::vector<ast::Stmt>& block, const Env& env, const std::string& where,
                           const Fields& fields, const std::string& prefix,
                           const std::function<bool(const ast::Stmt&, const Env&)>& other) {
  std::map<std::string, spec::Span> seen;
  each_assignment(block, env, where, other, [&](const std::string& key, const ast::Stmt& s, const Env& e) {
    auto f = fields.find(key);
    if (f == fields.end()) {
      std::vector<std::string> keys;
      for (const auto& [k, _] : fields) keys.push_back(k);
      diags_.error(s.name.span, "unknown setting '" + key + "' in " + where, did_you_mean(key, keys));
      return;
    }
    if (!first_setting(seen, key, s.name.span, where)) return;
    QVal v = (!prefix.empty() && (f->second.dim || f->second.name_valued)) ? settable(prefix + "." + key, s.value.get(), e, f->second.dim)
                                                : eval(*s.value, e);
    if (v.ok()) f->second.set(v);
  });
  if (prefix.empty()) return;
  for (const auto& [key, f] : fields) {
    if ((!f.dim && !f.name_valued) || seen.count(key)) continue;
    std::string path = prefix + "." + key;
    QVal v = settable(path, nullptr, env, f.dim);
    if (v.ok()) f.set(v);
  }
}

}  // namespace sp::dsl
