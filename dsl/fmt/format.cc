#include "dsl/fmt/format.h"

#include <algorithm>
#include <set>

#include "dsl/lex/lexer.h"
#include "dsl/parse/parser.h"

namespace sp::dsl {

namespace {

bool before(const spec::Span& a, const spec::Span& b) { return a.line != b.line ? a.line < b.line : a.col < b.col; }

class Formatter {
 public:
  Formatter(const LexResult& lx) : t_(lx.tokens), c_(lx.comments) {
    t_.pop_back();  // Eof
    classify();
  }

  std::string run() {
    size_t ci = 0;
    for (size_t i = 0; i < t_.size(); ++i) {
      while (ci < c_.size() && before(c_[ci].span, t_[i].span)) comment(c_[ci++]);
      token(i);
    }
    while (ci < c_.size()) comment(c_[ci++]);
    end_line();
    while (!out_.empty() && out_.back() == '\n' && out_.size() >= 2 && out_[out_.size() - 2] == '\n') out_.pop_back();
    return out_;
  }

 private:
  enum class Brace { Block, Inline, Schedule, Interp };

  // Finds what each '{' is: an expanded block, an inline block, a schedule table or `{var}`.
  void classify() {
    kind_.assign(t_.size(), Brace::Block);
    std::vector<size_t> stack;
    for (size_t i = 0; i < t_.size(); ++i) {
      if (t_[i].kind == Tok::LBrace) {
        if (i + 2 < t_.size() && t_[i + 1].kind == Tok::Ident && !t_[i + 1].space_before &&
            t_[i + 2].kind == Tok::RBrace && !t_[i + 2].space_before) {
          kind_[i] = kind_[i + 2] = Brace::Interp;
          i += 2;
          continue;
        }
        bool sched = i >= 2 && t_[i - 2].kind == Tok::Ident && t_[i - 2].text == "schedule" && t_[i - 1].kind == Tok::Ident;
        kind_[i] = sched ? Brace::Schedule : Brace::Inline;
        stack.push_back(i);
      } else if (t_[i].kind == Tok::RBrace && !stack.empty()) {
        size_t open = stack.back();
        stack.pop_back();
        if (kind_[open] == Brace::Inline) {
          bool expand = false;
          int depth = 0;
          for (size_t k = open + 1; k < i && !expand; ++k) {
            Tok kk = t_[k].kind;
            if (kk == Tok::LBrace && kind_[k] != Brace::Interp) ++depth;
            else if (kk == Tok::RBrace && kind_[k] != Brace::Interp) --depth;
            else if (depth == 0 && (kk == Tok::Newline || kk == Tok::Semi)) expand = true;
          }
          for (const auto& c : c_)
            if (before(t_[open].span, c.span) && before(c.span, t_[i].span)) expand = true;
          // A block holding an expanded block is expanded too.
          for (size_t k = open + 1; k < i && !expand; ++k)
            expand = t_[k].kind == Tok::LBrace && kind_[k] == Brace::Block;
          kind_[open] = expand ? Brace::Block : Brace::Inline;
        }
        kind_[i] = kind_[open];
      }
    }
  }

  void end_line() {
    while (!line_.empty() && line_.back() == ' ') line_.pop_back();
    if (!line_.empty()) out_ += line_ + "\n";
    line_.clear();
    prev_ = nullptr;
  }

  void start(const spec::Span& at, int extra_indent = 0) {
    if (!line_.empty()) return;
    if (last_line_ > 0 && at.line > last_line_ + 1 && !just_opened_ && !out_.empty()) out_ += "\n";
    line_ = std::string(2 * (indent_ + extra_indent), ' ');
    just_opened_ = false;
  }

  void comment(const Comment& c) {
    if (!c.own_line && !line_.empty()) {
      while (!line_.empty() && line_.back() == ' ') line_.pop_back();
      line_ += "  " + c.text;
      end_line();
    } else {
      end_line();
      start(c.span, nest_ > 0 ? 2 : 0);
      line_ += c.text;
      end_line();
    }
    last_line_ = c.span.line;
    broke_in_nest_ = nest_ > 0;
  }

  static bool unary_context(const Token* p) {
    if (!p) return true;
    switch (p->kind) {
      case Tok::Ident: {
        static const std::set<std::string> kw = {"gain", "offset", "from", "to", "when", "in"};
        return kw.count(p->text) > 0;
      }
      case Tok::Number: case Tok::String: case Tok::RParen: case Tok::RBracket: case Tok::RBrace: return false;
      default: return true;
    }
  }

  bool space_between(const Token& p, const Token& t, size_t i) const {
    if (p.kind == Tok::LParen || p.kind == Tok::LBracket || p.kind == Tok::Dot) return false;
    if (t.kind == Tok::RParen || t.kind == Tok::RBracket || t.kind == Tok::Comma || t.kind == Tok::Semi ||
        t.kind == Tok::Colon || t.kind == Tok::Dot)
      return false;
    if ((p.kind == Tok::LBrace || p.kind == Tok::RBrace) && kind_[i - 1] == Brace::Interp) return t.space_before;
    if ((t.kind == Tok::LBrace || t.kind == Tok::RBrace) && kind_[i] == Brace::Interp) return t.space_before;
    if (t.kind == Tok::Star || t.kind == Tok::Slash || t.kind == Tok::Caret) return t.space_before;
    if (p.kind == Tok::Star || p.kind == Tok::Slash || p.kind == Tok::Caret) return t.space_before;
    if ((p.kind == Tok::Minus || p.kind == Tok::Plus || p.kind == Tok::Bang) && unary_prev_) return false;
    if ((t.kind == Tok::LParen || t.kind == Tok::LBracket) &&
        (p.kind == Tok::Ident || p.kind == Tok::RParen || p.kind == Tok::RBracket))
      return t.space_before;
    if (t.kind == Tok::LBrace && kind_[i] == Brace::Inline && i + 1 < t_.size() && t_[i + 1].kind == Tok::RBrace) return true;
    if (p.kind == Tok::LBrace && t.kind == Tok::RBrace) return false;
    return true;
  }

  void token(size_t i) {
    const Token& t = t_[i];
    switch (t.kind) {
      case Tok::Newline:
        if (nest_ > 0 && !line_.empty()) broke_in_nest_ = true;  // a break inside a schedule table
        else end_line();
        return;
      case Tok::Semi:
        if (nest_ == 0) {
          end_line();
          return;
        }
        break;
      default: break;
    }
    if (t.kind == Tok::RBrace && kind_[i] == Brace::Block) {
      end_line();
      --indent_;
      just_opened_ = true;  // no blank line before a closing brace
      start(t.span);
      line_ += "}";
      prev_ = &t;
      last_line_ = t.span.line;
      return;
    }
    bool cont = nest_ > 0 && prev_ && (t.span.line > prev_line_ || broke_in_nest_);
    if (cont) end_line();
    if (line_.empty()) {
      start(t.span, nest_ > 0 ? 2 : 0);
    } else if (prev_ && space_between(*prev_, t, i)) {
      line_ += ' ';
    }
    broke_in_nest_ = false;
    bool unary_now = (t.kind == Tok::Minus || t.kind == Tok::Plus || t.kind == Tok::Bang) && unary_context(prev_);
    line_ += t.kind == Tok::String ? quote(t.text) : t.text;
    unary_prev_ = unary_now;
    prev_ = &t;
    prev_line_ = t.span.end_line;
    last_line_ = t.span.line;
    if (t.kind == Tok::LParen || t.kind == Tok::LBracket || (t.kind == Tok::LBrace && kind_[i] == Brace::Schedule)) ++nest_;
    if ((t.kind == Tok::RParen || t.kind == Tok::RBracket || (t.kind == Tok::RBrace && kind_[i] == Brace::Schedule)) && nest_ > 0)
      --nest_;
    if (t.kind == Tok::LBrace && kind_[i] == Brace::Block) {
      end_line();
      ++indent_;
      just_opened_ = true;
    }
  }

  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      if (c == '\n') out += "\\n";
      else if (c == '\t') out += "\\t";
      else out += c;
    }
    return out + "\"";
  }

  std::vector<Token> t_;
  const std::vector<Comment>& c_;
  std::vector<Brace> kind_;
  std::string out_, line_;
  const Token* prev_ = nullptr;
  int indent_ = 0, nest_ = 0, prev_line_ = 0, last_line_ = 0;
  bool just_opened_ = false, unary_prev_ = false, broke_in_nest_ = false;
};

}  // namespace

std::optional<std::string> format_scene(const std::string& text, const std::string& path, Diagnostics& diags) {
  size_t before_count = diags.size();
  parse_file(text, path, diags);
  if (diags.size() != before_count || diags.full()) return std::nullopt;
  Diagnostics quiet;
  LexResult lx = lex(text, path, quiet);
  return Formatter(lx).run();
}

}  // namespace sp::dsl
