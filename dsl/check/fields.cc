// Blocks of `key = value` settings, for-loop expansion and command-line overrides.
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
    QVal v = (!prefix.empty() && f->second.dim) ? settable(prefix + "." + key, s.value.get(), e, f->second.dim)
                                                : eval(*s.value, e);
    if (v.ok()) f->second.set(v);
  });
  if (prefix.empty()) return;
  for (const auto& [key, f] : fields) {
    if (!f.dim || seen.count(key)) continue;
    std::string path = prefix + "." + key;
    QVal v = settable(path, nullptr, env, f.dim);
    if (v.ok()) f.set(v);
  }
}

}  // namespace sp::dsl
