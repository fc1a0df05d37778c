#include "dsl/parse/parser.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

spec::Span join(const spec::Span& a, const spec::Span& b) {
  spec::Span s = a;
  if (b.valid() && (b.end_line > a.end_line || (b.end_line == a.end_line && b.end_col > a.end_col))) {
    s.end_line = b.end_line;
    s.end_col = b.end_col;
  }
  return s;
}

std::string ast::NamePat::raw() const {
  std::string s;
  for (const auto& p : pieces) s += p.var ? "{" + p.text + "}" : p.text;
  return s;
}

namespace {

using ast::Expr;
using ast::ExprP;
using ast::Stmt;

// Keywords that start a declaration statement; the value says which parts follow.
enum class DeclForm { NameValueBlock, Block, NameParamsBlock };
const std::map<std::string, DeclForm>& decl_keywords() {
  static const std::map<std::string, DeclForm> k = {
      {"body", DeclForm::NameValueBlock},      {"link", DeclForm::NameValueBlock},
      {"coupling", DeclForm::NameValueBlock},  {"model", DeclForm::NameValueBlock},
      {"sensor", DeclForm::NameValueBlock},    {"estimator", DeclForm::NameValueBlock},
      {"controller", DeclForm::NameValueBlock}, {"oscillator", DeclForm::NameValueBlock},
      {"style", DeclForm::NameValueBlock},     {"experiment", DeclForm::NameValueBlock},
      {"param", DeclForm::NameValueBlock},     {"point", DeclForm::NameValueBlock},
      {"contact", DeclForm::NameValueBlock},   {"state", DeclForm::NameValueBlock},
      {"output", DeclForm::NameValueBlock},    {"world", DeclForm::Block},
      {"figure", DeclForm::NameValueBlock},
      {"ground", DeclForm::Block},             {"integrator", DeclForm::Block},
      {"template", DeclForm::NameParamsBlock}, {"oscillator_type", DeclForm::NameParamsBlock},
  };
  return k;
}

// Words that may directly follow a number without being taken for a unit.
bool number_follower(const std::string& w) {
  static const std::set<std::string> k = {"offset", "from", "to", "gain", "in", "when"};
  return k.count(w) > 0;
}

class Parser {
 public:
  Parser(std::vector<Token> toks, Diagnostics& diags, const ParseOptions& opts)
      : t_(std::move(toks)), diags_(diags), opts_(opts) {}

  std::vector<Stmt> file() {
    std::vector<Stmt> out;
    statements(out, nullptr);
    return out;
  }

  ExprP single_expression() {
    skip_newlines();
    ExprP e = expr(true);
    skip_newlines();
    if (!at(Tok::Eof) && !aborted_) error_here("expected end of value, found " + describe(cur()));
    return e;
  }

 private:
  // ---- token access -------------------------------------------------------------------
  const Token& cur() const { return t_[pos_]; }
  const Token& peek(size_t k = 1) const { return t_[std::min(pos_ + k, t_.size() - 1)]; }
  bool at(Tok k) const { return cur().kind == k; }
  bool at_ident(const char* w) const { return at(Tok::Ident) && cur().text == w; }
  const Token& take() {
    const Token& t = t_[pos_];
    if (pos_ + 1 < t_.size()) ++pos_;
    return t;
  }
  bool accept(Tok k) {
    if (!at(k)) return false;
    take();
    return true;
  }
  void skip_newlines() {
    while (at(Tok::Newline)) take();
  }
  void error_here(const std::string& msg, std::vector<std::string> notes = {}) {
    diags_.error(cur().span, msg, std::move(notes));
  }
  bool expect(Tok k, const char* what) {
    if (accept(k)) return true;
    error_here(std::string("expected ") + what + ", found " + describe(cur()));
    return false;
  }
  bool stop() const { return aborted_ || diags_.full(); }

  // Gives up on the rest of the file (nesting limit), so recursion stays bounded.
  void abort_file(const spec::Span& where) {
    if (!aborted_)
      diags_.error(where, "nesting too deep (limit " + std::to_string(opts_.max_depth) + " levels)");
    aborted_ = true;
    pos_ = t_.size() - 1;
  }

  struct DepthGuard {
    Parser& p;
    explicit DepthGuard(Parser& parser) : p(parser) { ++p.depth_; }
    ~DepthGuard() { --p.depth_; }
  };
  bool too_deep() {
    if (depth_ <= opts_.max_depth) return false;
    abort_file(cur().span);
    return true;
  }

  ExprP node(Expr::Kind k, const spec::Span& s) {
    auto e = std::make_unique<Expr>();
    e->kind = k;
    e->span = s;
    return e;
  }
  ExprP error_node(const spec::Span& s) { return node(Expr::Kind::Error, s); }
  // Recomputes a node's depth from its children; aborts past the limit.
  ExprP finish(ExprP e) {
    int d = 0;
    for (auto& c : e->items) d = std::max(d, c ? c->depth : 0);
    for (auto& a : e->args) d = std::max(d, a.value ? a.value->depth : 0);
    for (auto& [x, y] : e->table) d = std::max({d, x ? x->depth : 0, y ? y->depth : 0});
    e->depth = d + 1;
    if (e->depth > opts_.max_depth) abort_file(e->span);
    return e;
  }

  // A block ran into the end of the file. The '{' missing its '}' is most plausibly the one
  // whose block a '}' indented less than the '{''s line closed (that '}' was meant for an
  // outer block): report where that block ends by indentation, before the misplaced '}'.
  void unclosed_block(const Token& open) {
    auto at_text = [](const spec::Span& sp) { return std::to_string(sp.line) + ":" + std::to_string(sp.col); };
    std::map<int, int> indent;   // line -> column of its first token
    for (const Token& t : t_)
      if (t.kind != Tok::Newline && t.kind != Tok::Eof) indent.emplace(t.span.line, t.span.col);
    std::vector<size_t> stack;   // indices of open '{'
    for (size_t i = 0; i < t_.size(); ++i) {
      if (t_[i].kind == Tok::LBrace && !interpolation_at(i)) stack.push_back(i);
      if (t_[i].kind != Tok::RBrace || stack.empty()) continue;
      if (i >= 2 && interpolation_at(i - 2)) continue;
      const Token& lb = t_[stack.back()];
      stack.pop_back();
      const Token& rb = t_[i];
      const bool first_on_line = indent[rb.span.line] == rb.span.col;
      if (!first_on_line || rb.span.line == lb.span.line || rb.span.col >= indent[lb.span.line]) continue;
      // The last token before the misplaced '}': where the unclosed block ends.
      size_t k = i;
      while (k > 0 && (t_[k - 1].kind == Tok::Newline || t_[k - 1].span.line >= rb.span.line)) --k;
      if (k == 0) break;
      spec::Span end = t_[k - 1].span;
      end.line = end.end_line;
      end.col = end.end_col + 1;
      end.end_col = end.col;
      diags_.error(end, "expected '}' to close '{' opened at " + at_text(lb.span),
                   {"the '}' at " + at_text(rb.span) + " is indented less than the line of that '{', so it closes an outer block "
                    "and the file ended with '{' at " + at_text(open.span) + " still open"});
      return;
    }
    diags_.error(cur().span, "expected '}', found end of file", {"to close '{' opened at " + at_text(open.span)});
  }

  // Skips to the end of the current statement, across nested brackets.
  void sync() {
    int nest = 0;
    while (!at(Tok::Eof)) {
      Tok k = cur().kind;
      if (nest == 0 && (k == Tok::Newline || k == Tok::Semi)) return;
      if (nest == 0 && k == Tok::RBrace) return;
      if (k == Tok::LBrace || k == Tok::LParen || k == Tok::LBracket) ++nest;
      if ((k == Tok::RBrace || k == Tok::RParen || k == Tok::RBracket) && nest > 0) --nest;
      take();
    }
  }

  // ---- statements ---------------------------------------------------------------------
  // Parses statements until '}' (when `open` is given) or end of file.
  void statements(std::vector<Stmt>& out, const Token* open) {
    while (!stop()) {
      while (at(Tok::Newline) || at(Tok::Semi)) take();
      if (at(Tok::Eof)) {
        if (open) unclosed_block(*open);
        return;
      }
      if (at(Tok::RBrace)) {
        if (open) return;
        error_here("unexpected '}' with no open block");
        take();
        continue;
      }
      size_t before = pos_;
      Stmt s;
      bool ok = statement(s);
      if (stop()) return;
      if (ok) out.push_back(std::move(s));
      if (!at(Tok::Newline) && !at(Tok::Semi) && !at(Tok::RBrace) && !at(Tok::Eof)) {
        if (ok) error_here("expected end of statement, found " + describe(cur()));
        sync();
      }
      if (pos_ == before) take();  // always make progress
    }
  }

  bool statement(Stmt& s) {
    const Token& first = cur();
    s.span = first.span;
    if (!at(Tok::Ident)) {
      if (interpolation_at(pos_)) return assignment(s);
      error_here("expected a statement, found " + describe(cur()));
      return false;
    }
    const std::string w = first.text;
    bool assign_next = peek().kind == Tok::Assign;
    if (!assign_next) {
      if (w == "import") return import_stmt(s);
      if (w == "for") return for_stmt(s);
      if (w == "input") return input_stmt(s);
      if (w == "fall") return fall_stmt(s);
      if (w == "metric") return metric_stmt(s);
      if (w == "sweep") return sweep_stmt(s);
      if (w == "d" && peek().kind == Tok::Ident) return deriv_stmt(s);
      auto it = decl_keywords().find(w);
      if (it != decl_keywords().end()) return decl(s, it->second);
    }
    return assignment(s);
  }

  bool assignment(Stmt& s) {
    s.kind = Stmt::Kind::Assign;
    if (!name_pattern(s.name)) return false;
    s.keyword_span = s.name.span;
    if (!at(Tok::Assign)) {
      std::vector<std::string> kws;
      for (auto& [k, _] : decl_keywords()) kws.push_back(k);
      for (const char* k : {"import", "for", "input", "fall", "metric", "sweep"}) kws.push_back(k);
      if (s.name.pieces.size() == 1 && !s.name.pieces[0].var) {
        auto notes = did_you_mean(s.name.pieces[0].text, kws);
        error_here("expected '=' after '" + s.name.raw() + "', found " + describe(cur()), notes);
      } else {
        error_here("expected '=' after '" + s.name.raw() + "', found " + describe(cur()));
      }
      return false;
    }
    take();
    s.value = expr(true);
    s.span = join(s.span, s.value->span);
    return s.value->kind != Expr::Kind::Error;
  }

  bool decl(Stmt& s, DeclForm form) {
    s.kind = Stmt::Kind::Decl;
    s.keyword = cur().text;
    s.keyword_span = cur().span;
    take();
    if (form != DeclForm::Block) {
      if (!name_pattern(s.name)) {
        return false;
      }
    }
    if (form == DeclForm::NameParamsBlock && at(Tok::LParen)) {
      s.has_params = true;
      if (!call_args(s.params)) return false;
    }
    if (form == DeclForm::NameValueBlock && accept(Tok::Assign)) {
      s.value = expr(false);
      if (s.value->kind == Expr::Kind::Error) return false;
      s.span = join(s.span, s.value->span);
    }
    if (at(Tok::LBrace)) {
      if (!block(s)) return false;
    } else if (form != DeclForm::NameValueBlock) {
      error_here("expected '{' after '" + s.keyword + (s.name.empty() ? "" : " " + s.name.raw()) +
                 "', found " + describe(cur()));
      return false;
    } else if (!s.value) {
      error_here("expected '=' or '{' after '" + s.keyword + " " + s.name.raw() + "', found " +
                 describe(cur()));
      return false;
    }
    return true;
  }

  bool block(Stmt& s) {
    DepthGuard g(*this);
    if (too_deep()) return false;
    const Token& open = cur();
    Token open_copy = open;
    s.has_block = true;
    s.block_span = open.span;
    take();
    statements(s.block, &open_copy);
    if (stop()) return false;
    if (at(Tok::RBrace)) {
      s.span = join(s.span, cur().span);
      take();
      return true;
    }
    return false;
  }

  bool import_stmt(Stmt& s) {
    s.kind = Stmt::Kind::Import;
    s.keyword = "import";
    take();
    if (!at(Tok::String)) {
      error_here("expected a file name in quotes after 'import', found " + describe(cur()));
      return false;
    }
    s.value = node(Expr::Kind::String, cur().span);
    s.value->text = cur().text;
    s.span = join(s.span, cur().span);
    take();
    return true;
  }

  bool for_stmt(Stmt& s) {
    s.kind = Stmt::Kind::For;
    s.keyword = "for";
    take();
    auto var = [&]() -> bool {
      if (!at(Tok::Ident)) {
        error_here("expected a loop variable name, found " + describe(cur()));
        return false;
      }
      s.vars.push_back({cur().text, false, cur().span});
      take();
      return true;
    };
    if (accept(Tok::LParen)) {
      do {
        if (!var()) return false;
      } while (accept(Tok::Comma));
      if (!expect(Tok::RParen, "')' after the loop variables")) return false;
    } else if (!var()) {
      return false;
    }
    if (!at_ident("in")) {
      error_here("expected 'in' after the loop variables, found " + describe(cur()));
      return false;
    }
    take();
    s.value = expr(false);
    if (s.value->kind == Expr::Kind::Error) return false;
    if (!at(Tok::LBrace)) {
      error_here("expected '{' after the loop list, found " + describe(cur()));
      return false;
    }
    return block(s);
  }

  bool input_stmt(Stmt& s) {
    s.kind = Stmt::Kind::Input;
    s.keyword = "input";
    take();
    s.target = primary_path();
    if (!s.target) return false;
    s.span = join(s.span, s.target->span);
    if (at_ident("gain")) {
      take();
      if (t_[name_pattern_end(pos_)].kind == Tok::Assign && name_pattern_end(pos_) > pos_) {
        if (!name_pattern(s.gain_name)) return false;
        take();   // '='
      }
      s.gain = expr(false);
      if (s.gain->kind == Expr::Kind::Error) return false;
      s.span = join(s.span, s.gain->span);
    }
    if (at_ident("offset")) {
      take();
      s.offset = expr(false);
      if (s.offset->kind == Expr::Kind::Error) return false;
      s.span = join(s.span, s.offset->span);
    }
    return true;
  }

  bool fall_stmt(Stmt& s) {
    s.kind = Stmt::Kind::Fall;
    s.keyword = "fall";
    take();
    if (!at_ident("when")) {
      error_here("expected 'when' after 'fall', found " + describe(cur()));
      return false;
    }
    take();
    s.value = expr(false);
    s.span = join(s.span, s.value->span);
    return s.value->kind != Expr::Kind::Error;
  }

  bool metric_stmt(Stmt& s) {
    s.kind = Stmt::Kind::Metric;
    s.keyword = "metric";
    take();
    if (!name_pattern(s.name)) return false;
    if (!expect(Tok::Assign, "'=' after the metric name")) return false;
    s.value = expr(false);
    if (s.value->kind == Expr::Kind::Error) return false;
    s.span = join(s.span, s.value->span);
    if (at_ident("from")) {
      take();
      s.from = expr(false);
      if (s.from->kind == Expr::Kind::Error) return false;
      s.span = join(s.span, s.from->span);
    }
    if (at_ident("to")) {
      take();
      s.to = expr(false);
      if (s.to->kind == Expr::Kind::Error) return false;
      s.span = join(s.span, s.to->span);
    }
    return true;
  }

  bool sweep_stmt(Stmt& s) {
    s.kind = Stmt::Kind::Sweep;
    s.keyword = "sweep";
    take();
    s.target = primary_path();
    if (!s.target) return false;
    if (!at_ident("in")) {
      error_here("expected 'in' after the swept parameter, found " + describe(cur()));
      return false;
    }
    take();
    s.value = expr(false);
    s.span = join(s.span, s.value->span);
    return s.value->kind != Expr::Kind::Error;
  }

  bool deriv_stmt(Stmt& s) {
    s.kind = Stmt::Kind::Deriv;
    s.keyword = "d";
    take();
    if (!name_pattern(s.name)) return false;
    if (!expect(Tok::Slash, "'/' in 'd x / dt'")) return false;
    if (!at_ident("dt")) {
      error_here("expected 'dt' in 'd x / dt', found " + describe(cur()));
      return false;
    }
    take();
    if (!expect(Tok::Assign, "'=' after 'd x / dt'")) return false;
    s.value = expr(false);
    s.span = join(s.span, s.value->span);
    return s.value->kind != Expr::Kind::Error;
  }

  // ---- names --------------------------------------------------------------------------
  bool interpolation_at(size_t i) const {
    if (i + 2 >= t_.size()) return false;
    return t_[i].kind == Tok::LBrace && t_[i + 1].kind == Tok::Ident && !t_[i + 1].space_before &&
           t_[i + 2].kind == Tok::RBrace && !t_[i + 2].space_before;
  }

  // The token after a name pattern starting at i (i itself when there is none).
  size_t name_pattern_end(size_t i) const {
    const size_t start = i;
    while (i < t_.size() && (i == start || !t_[i].space_before)) {
      if (t_[i].kind == Tok::Ident) ++i;
      else if (interpolation_at(i)) i += 3;
      else break;
    }
    return std::min(i, t_.size() - 1);
  }

  // name := (IDENT | '{' IDENT '}')+ with no whitespace between the pieces.
  bool name_pattern(ast::NamePat& n) {
    n.span = cur().span;
    bool first = true;
    while (true) {
      if (!first && cur().space_before) break;
      if (at(Tok::Ident)) {
        n.pieces.push_back({cur().text, false, cur().span});
        n.span = join(n.span, cur().span);
        take();
      } else if (interpolation_at(pos_)) {
        take();
        n.pieces.push_back({cur().text, true, cur().span});
        take();
        n.span = join(n.span, cur().span);
        take();
      } else {
        break;
      }
      first = false;
    }
    if (n.pieces.empty()) {
      error_here("expected a name, found " + describe(cur()));
      return false;
    }
    return true;
  }

  // a.b.c, where the last component may be '*' (a wildcard in record lists).
  ExprP primary_path() {
    auto e = node(Expr::Kind::Path, cur().span);
    ast::NamePat n;
    if (!name_pattern(n)) return nullptr;
    e->path.push_back(std::move(n));
    while (at(Tok::Dot)) {
      take();
      ast::NamePat part;
      if (at(Tok::Star)) {
        part.pieces.push_back({"*", false, cur().span});
        part.span = cur().span;
        take();
      } else if (!name_pattern(part)) {
        return nullptr;
      }
      e->span = join(e->span, part.span);
      e->path.push_back(std::move(part));
    }
    if (at(Tok::LBracket) && !cur().space_before) {
      auto idx = node(Expr::Kind::Index, e->span);
      take();
      auto i = expr(false);
      idx->span = join(idx->span, cur().span);
      if (!expect(Tok::RBracket, "']' after the index")) return nullptr;
      idx->items.push_back(std::move(e));
      idx->items.push_back(std::move(i));
      return finish(std::move(idx));
    }
    return e;
  }

  // ---- expressions --------------------------------------------------------------------
  ExprP expr(bool constructs) {
    DepthGuard g(*this);
    if (too_deep()) return error_node(cur().span);
    allow_construct_.push_back(constructs);
    auto e = binary(0);
    allow_construct_.pop_back();
    return e;
  }

  static int precedence(Tok k) {
    switch (k) {
      case Tok::At: return 1;
      case Tok::OrOr: return 2;
      case Tok::AndAnd: return 3;
      case Tok::EqEq: case Tok::Ne: case Tok::Lt: case Tok::Le: case Tok::Gt: case Tok::Ge: return 4;
      case Tok::Plus: case Tok::Minus: return 5;
      case Tok::Star: case Tok::Slash: return 6;
      default: return 0;
    }
  }

  ExprP binary(int min_prec) {
    auto lhs = unary();
    while (!stop() && lhs->kind != Expr::Kind::Error) {
      int p = precedence(cur().kind);
      if (p == 0 || p <= min_prec - 1 || p < min_prec) break;
      const Token op = cur();
      take();
      auto rhs = binary(p + 1);
      auto b = node(Expr::Kind::Binary, join(lhs->span, rhs->span));
      b->text = op.text;
      bool bad = rhs->kind == Expr::Kind::Error;
      b->items.push_back(std::move(lhs));
      b->items.push_back(std::move(rhs));
      lhs = finish(std::move(b));
      if (bad) return error_node(lhs->span);
    }
    return lhs;
  }

  ExprP unary() {
    if (at(Tok::Minus) || at(Tok::Bang) || at(Tok::Plus)) {
      DepthGuard g(*this);
      if (too_deep()) return error_node(cur().span);
      const Token op = cur();
      take();
      auto operand = unary();
      if (operand->kind == Expr::Kind::Error) return operand;
      auto u = node(Expr::Kind::Unary, join(op.span, operand->span));
      u->text = op.text;
      u->items.push_back(std::move(operand));
      return finish(std::move(u));
    }
    return power();
  }

  ExprP power() {
    auto base = postfix();
    if (at(Tok::Caret) && base->kind != Expr::Kind::Error) {
      DepthGuard g(*this);
      if (too_deep()) return error_node(cur().span);
      take();
      auto ex = unary();  // right-associative, binds tighter than unary minus on its left
      auto b = node(Expr::Kind::Binary, join(base->span, ex->span));
      b->text = "^";
      bool bad = ex->kind == Expr::Kind::Error;
      b->items.push_back(std::move(base));
      b->items.push_back(std::move(ex));
      if (bad) return error_node(b->span);
      return finish(std::move(b));
    }
    return base;
  }

  ExprP postfix() {
    auto e = primary();
    if (e->kind == Expr::Kind::Error) return e;
    if (e->kind == Expr::Kind::List || e->kind == Expr::Kind::Call || e->kind == Expr::Kind::Tuple) {
      Unit u;
      std::string text;
      spec::Span us;
      if (unit(u, text, us)) {
        auto w = node(Expr::Kind::WithUnit, join(e->span, us));
        w->unit_text = text;
        w->unit_factor = u.factor;
        w->unit_dim = u.dim;
        w->items.push_back(std::move(e));
        return finish(std::move(w));
      }
    }
    return e;
  }

  bool is_unit_word(const Token& t) const { return t.kind == Tok::Ident && find_unit(t.text).has_value(); }

  // unit := atom (('*'|'/') atom | '^' int)* | '/' atom ...; operators touch their operands.
  bool unit(Unit& u, std::string& text, spec::Span& span) {
    struct Part { Unit unit; int power; };
    std::vector<Part> parts;
    size_t start = pos_;
    auto atom_ok = [&](size_t i) {
      if (i >= t_.size() || !is_unit_word(t_[i])) return false;
      return !(i + 1 < t_.size() && t_[i + 1].kind == Tok::LParen);  // `min(` is a function
    };
    if (atom_ok(pos_)) {
      parts.push_back({*find_unit(cur().text), 1});
      take();
    } else if (at(Tok::Slash) && atom_ok(pos_ + 1) && !peek().space_before) {
      take();
      parts.push_back({*find_unit(cur().text), -1});
      take();
    } else {
      return false;
    }
    while (true) {
      if (at(Tok::Caret) && !cur().space_before) {
        size_t k = pos_ + 1;
        int sign = 1;
        if (k < t_.size() && t_[k].kind == Tok::Minus && !t_[k].space_before) {
          sign = -1;
          ++k;
        }
        if (k < t_.size() && t_[k].kind == Tok::Number && !t_[k].space_before &&
            t_[k].number == std::floor(t_[k].number) && t_[k].number <= 8) {
          parts.back().power *= sign * static_cast<int>(t_[k].number);
          while (pos_ <= k) take();
          continue;
        }
        break;
      }
      if ((at(Tok::Star) || at(Tok::Slash)) && !cur().space_before && atom_ok(pos_ + 1) &&
          !peek().space_before) {
        int sign = at(Tok::Star) ? 1 : -1;
        take();
        parts.push_back({*find_unit(cur().text), sign});
        take();
        continue;
      }
      // `rad/sec`: a touching `*` or `/` followed by a common unit name that is not one of ours.
      if ((at(Tok::Star) || at(Tok::Slash)) && !cur().space_before && pos_ + 1 < t_.size() &&
          t_[pos_ + 1].kind == Tok::Ident && !t_[pos_ + 1].space_before && is_unit_alias(t_[pos_ + 1].text)) {
        diags_.error(t_[pos_ + 1].span, "unknown unit '" + t_[pos_ + 1].text + "'", unit_notes(t_[pos_ + 1].text));
        take();
        take();
      }
      break;
    }
    u = Unit{};
    for (const auto& p : parts) {
      u.factor *= std::pow(p.unit.factor, p.power);
      for (int i = 0; i < std::abs(p.power); ++i)
        u.dim = p.power > 0 ? u.dim * p.unit.dim : u.dim / p.unit.dim;
    }
    span = t_[start].span;
    span = join(span, t_[pos_ - 1].span);
    text.clear();
    for (size_t i = start; i < pos_; ++i) text += t_[i].text;
    return true;
  }

  ExprP primary() {
    const Token& t = cur();
    switch (t.kind) {
      case Tok::Number: {
        auto e = node(Expr::Kind::Number, t.span);
        e->number = t.number;
        e->text = t.text;
        take();
        Unit u;
        std::string text;
        spec::Span us;
        if (unit(u, text, us)) {
          e->unit_text = text;
          e->unit_factor = u.factor;
          e->unit_dim = u.dim;
          e->span = join(e->span, us);
        } else if (at(Tok::Ident) && cur().span.line == t.span.line && !number_follower(cur().text) &&
                   peek().kind != Tok::LParen) {
          diags_.error(cur().span, "unknown unit '" + cur().text + "'", unit_notes(cur().text));
          take();
          return error_node(e->span);
        }
        return e;
      }
      case Tok::String: {
        auto e = node(Expr::Kind::String, t.span);
        e->text = t.text;
        take();
        return e;
      }
      case Tok::LParen: return paren();
      case Tok::LBracket: return list();
      case Tok::Ident:
        if (t.text == "schedule" && peek().kind == Tok::Ident) return schedule();
        return path_or_call();
      case Tok::LBrace:
        if (interpolation_at(pos_)) return path_or_call();
        [[fallthrough]];
      default: {
        error_here("expected a value, found " + describe(t));
        auto e = error_node(t.span);
        if (!at(Tok::Newline) && !at(Tok::Eof) && !at(Tok::RBrace) && !at(Tok::Semi) &&
            !at(Tok::RParen) && !at(Tok::RBracket) && !at(Tok::Comma))
          take();
        return e;
      }
    }
  }

  ExprP path_or_call() {
    auto p = primary_path();
    if (!p) return error_node(cur().span);
    bool simple = p->kind == Expr::Kind::Path && p->path.size() == 1 && p->path[0].pieces.size() == 1 &&
                  !p->path[0].pieces[0].var;
    if (simple && at(Tok::LParen)) {
      auto c = node(Expr::Kind::Call, p->span);
      c->text = p->path[0].pieces[0].text;
      spec::Span close;
      if (!call_args(c->args, &close)) return error_node(p->span);
      c->span = join(c->span, close);
      return finish(std::move(c));
    }
    if (simple && at(Tok::LBrace) && allow_construct_.back() && !interpolation_at(pos_)) {
      auto c = node(Expr::Kind::Construct, p->span);
      c->text = p->path[0].pieces[0].text;
      Stmt holder;
      holder.span = p->span;
      if (!block(holder)) return error_node(p->span);
      c->block = std::move(holder.block);
      c->span = holder.span;
      return finish(std::move(c));
    }
    return p;
  }

  // '(' [name '='] expr, ... ')'
  bool call_args(std::vector<ast::Arg>& args, spec::Span* close = nullptr) {
    DepthGuard g(*this);
    if (too_deep()) return false;
    Token open = cur();
    take();
    if (!at(Tok::RParen)) {
      do {
        ast::Arg a;
        if (at(Tok::Ident) && peek().kind == Tok::Assign) {
          a.name = cur().text;
          a.name_span = cur().span;
          take();
          take();
        }
        a.value = expr(false);
        if (a.value->kind == Expr::Kind::Error) return false;
        args.push_back(std::move(a));
      } while (accept(Tok::Comma));
    }
    if (close) *close = cur().span;
    if (!at(Tok::RParen)) {
      error_here("expected ')' or ',', found " + describe(cur()),
                 {"to close '(' opened at " + std::to_string(open.span.line) + ":" + std::to_string(open.span.col)});
      return false;
    }
    take();
    return true;
  }

  ExprP paren() {
    Token open = cur();
    take();
    auto first = expr(false);
    if (first->kind == Expr::Kind::Error) return first;
    if (accept(Tok::RParen)) return first;
    auto tup = node(Expr::Kind::Tuple, open.span);
    tup->items.push_back(std::move(first));
    while (accept(Tok::Comma)) {
      auto e = expr(false);
      if (e->kind == Expr::Kind::Error) return e;
      tup->items.push_back(std::move(e));
    }
    tup->span = join(tup->span, cur().span);
    if (!at(Tok::RParen)) {
      error_here("expected ')' or ',', found " + describe(cur()),
                 {"to close '(' opened at " + std::to_string(open.span.line) + ":" + std::to_string(open.span.col)});
      return error_node(open.span);
    }
    take();
    return finish(std::move(tup));
  }

  ExprP list() {
    Token open = cur();
    take();
    auto l = node(Expr::Kind::List, open.span);
    if (!at(Tok::RBracket)) {
      do {
        if (at(Tok::RBracket)) break;  // trailing comma
        auto e = expr(false);
        if (e->kind == Expr::Kind::Error) return e;
        l->items.push_back(std::move(e));
      } while (accept(Tok::Comma));
    }
    l->span = join(l->span, cur().span);
    if (!at(Tok::RBracket)) {
      error_here("expected ']' or ',', found " + describe(cur()),
                 {"to close '[' opened at " + std::to_string(open.span.line) + ":" + std::to_string(open.span.col)});
      return error_node(open.span);
    }
    take();
    return finish(std::move(l));
  }

  // schedule linear|step { x: y, x: y }
  ExprP schedule() {
    auto s = node(Expr::Kind::Schedule, cur().span);
    take();
    s->text = cur().text;
    take();
    if (!at(Tok::LBrace)) {
      error_here("expected '{' after 'schedule " + s->text + "', found " + describe(cur()));
      return error_node(s->span);
    }
    Token open = cur();
    take();
    while (true) {
      skip_newlines();
      if (at(Tok::RBrace)) break;
      auto x = expr(false);
      if (x->kind == Expr::Kind::Error) return x;
      if (!expect(Tok::Colon, "':' between time and value")) return error_node(s->span);
      auto y = expr(false);
      if (y->kind == Expr::Kind::Error) return y;
      s->table.emplace_back(std::move(x), std::move(y));
      skip_newlines();
      if (!accept(Tok::Comma)) break;
    }
    skip_newlines();
    s->span = join(s->span, cur().span);
    if (!at(Tok::RBrace)) {
      error_here("expected '}' or ',', found " + describe(cur()),
                 {"to close '{' opened at " + std::to_string(open.span.line) + ":" + std::to_string(open.span.col)});
      return error_node(s->span);
    }
    take();
    return finish(std::move(s));
  }

  std::vector<Token> t_;
  size_t pos_ = 0;
  Diagnostics& diags_;
  ParseOptions opts_;
  int depth_ = 0;
  bool aborted_ = false;
  std::vector<bool> allow_construct_{false};
};

}  // namespace

ast::File parse_file(const std::string& text, const std::string& path, Diagnostics& diags,
                     const ParseOptions& opts) {
  ast::File f;
  f.path = path;
  auto lexed = lex(text, path, diags);
  if (diags.full()) return f;
  Parser p(std::move(lexed.tokens), diags, opts);
  f.stmts = p.file();
  return f;
}

ast::ExprP parse_expression(const std::string& text, const std::string& path, Diagnostics& diags,
                            const ParseOptions& opts) {
  size_t before = diags.size();
  auto lexed = lex(text, path, diags);
  Parser p(std::move(lexed.tokens), diags, opts);
  auto e = p.single_expression();
  if (diags.size() != before || !e || e->kind == ast::Expr::Kind::Error) return nullptr;
  return e;
}

}  // namespace sp::dsl
