#include "dsl/lex/lexer.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace sp::dsl {

std::string describe(const Token& t) {
  switch (t.kind) {
    case Tok::Eof: return "end of file";
    case Tok::Newline: return "end of line";
    case Tok::Ident: return "identifier '" + t.text + "'";
    case Tok::Number: return "number '" + t.text + "'";
    case Tok::String: return "string";
    default: return "'" + t.text + "'";
  }
}

namespace {

bool ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }
bool ident_char(char c) { return ident_start(c) || digit(c); }

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& path, Diagnostics& diags)
      : s_(text), path_(path), diags_(diags) {}

  LexResult run() {
    LexResult out;
    bool space = true;
    while (pos_ < s_.size() && !diags_.full()) {
      char c = s_[pos_];
      if (c == ' ' || c == '\t' || c == '\r') {
        advance();
        space = true;
        continue;
      }
      if (c == '#') {
        size_t b = pos_;
        int l = line_, col = col_;
        bool own = line_start_;
        while (pos_ < s_.size() && s_[pos_] != '\n') advance();
        size_t e = pos_;
        // Trailing blanks and carriage returns are not part of a comment (`# a\r\r\n` kept
        // one '\r' per formatting pass: the fuzzer found fmt not idempotent).
        while (e > b && (s_[e - 1] == '\r' || s_[e - 1] == ' ' || s_[e - 1] == '\t')) --e;
        out.comments.push_back({s_.substr(b, e - b), span(l, col, line_, col_ - 1), own});
        space = true;
        continue;
      }
      if (c == '\n') {
        if (nesting_.empty() || nesting_.back() == '{') {
          Token t = make(Tok::Newline, pos_, pos_ + 1, line_, col_, space);
          t.text = "\\n";
          out.tokens.push_back(t);
        }
        advance();
        space = true;
        line_start_ = true;
        continue;
      }
      line_start_ = false;
      size_t b = pos_;
      int l = line_, col = col_;
      if (ident_start(c)) {
        while (pos_ < s_.size() && ident_char(s_[pos_])) advance();
        out.tokens.push_back(make(Tok::Ident, b, pos_, l, col, space));
      } else if (digit(c) || (c == '.' && pos_ + 1 < s_.size() && digit(s_[pos_ + 1]))) {
        out.tokens.push_back(number(b, l, col, space));
      } else if (c == '"') {
        out.tokens.push_back(string(b, l, col, space));
      } else if (!punct(out, space)) {
        // Group a run of invalid bytes into one error.
        advance();  // at least this byte, so the lexer always moves on
        while (pos_ < s_.size() && !valid_start(s_[pos_])) advance();
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
        std::string shown = (static_cast<unsigned char>(c) >= 0x21 && static_cast<unsigned char>(c) < 0x7f)
                                ? std::string(1, c) : std::string(buf);
        diags_.error(span(l, col, l, col), "unexpected character '" + shown + "'");
      }
      space = false;
    }
    Token eof = make(Tok::Eof, s_.size(), s_.size(), line_, col_, true);
    out.tokens.push_back(eof);
    return out;
  }

 private:
  bool valid_start(char c) const {
    static const std::string ok = " \t\r\n#\"{}()[],;:=.@+-*/^<>!&|";
    return ident_char(c) || ok.find(c) != std::string::npos;
  }

  void advance() {
    if (s_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }

  spec::Span span(int l, int c, int el, int ec) const { return spec::Span{path_, l, c, el, ec}; }

  Token make(Tok k, size_t b, size_t e, int l, int c, bool space) const {
    Token t;
    t.kind = k;
    t.text = s_.substr(b, e - b);
    t.begin = b;
    t.end = e;
    t.space_before = space;
    int len = static_cast<int>(e - b);
    t.span = span(l, c, l, c + (len > 0 ? len - 1 : 0));
    return t;
  }

  Token number(size_t b, int l, int c, bool space) {
    while (pos_ < s_.size() && digit(s_[pos_])) advance();
    if (pos_ < s_.size() && s_[pos_] == '.') {
      advance();
      while (pos_ < s_.size() && digit(s_[pos_])) advance();
    }
    // Exponent only when digits follow (so `2e` stays a number and an identifier).
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      size_t k = pos_ + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && digit(s_[k]))
        while (pos_ < k || (pos_ < s_.size() && digit(s_[pos_]))) advance();
    }
    Token t = make(Tok::Number, b, pos_, l, c, space);
    errno = 0;
    char* endp = nullptr;
    t.number = std::strtod(t.text.c_str(), &endp);
    if (errno == ERANGE && (t.number > 1.0 || t.number < -1.0))
      diags_.error(t.span, "number '" + t.text + "' is out of range");
    return t;
  }

  Token string(size_t b, int l, int c, bool space) {
    advance();  // opening quote
    std::string value;
    bool closed = false;
    while (pos_ < s_.size() && s_[pos_] != '\n') {
      char ch = s_[pos_];
      if (ch == '"') {
        advance();
        closed = true;
        break;
      }
      if (ch == '\\' && pos_ + 1 < s_.size() && s_[pos_ + 1] != '\n') {
        advance();
        char e = s_[pos_];
        value += e == 'n' ? '\n' : e == 't' ? '\t' : e;
        advance();
        continue;
      }
      value += ch;
      advance();
    }
    Token t = make(Tok::String, b, pos_, l, c, space);
    t.text = value;
    if (!closed) diags_.error(span(l, c, l, c), "unterminated string", {"a string ends with '\"' on the same line"});
    return t;
  }

  bool punct(LexResult& out, bool space) {
    size_t b = pos_;
    int l = line_, c = col_;
    char ch = s_[pos_];
    char nx = pos_ + 1 < s_.size() ? s_[pos_ + 1] : '\0';
    Tok k;
    size_t len = 1;
    switch (ch) {
      case '{': k = Tok::LBrace; break;
      case '}': k = Tok::RBrace; break;
      case '(': k = Tok::LParen; break;
      case ')': k = Tok::RParen; break;
      case '[': k = Tok::LBracket; break;
      case ']': k = Tok::RBracket; break;
      case ',': k = Tok::Comma; break;
      case ';': k = Tok::Semi; break;
      case ':': k = Tok::Colon; break;
      case '.': k = Tok::Dot; break;
      case '@': k = Tok::At; break;
      case '+': k = Tok::Plus; break;
      case '-': k = Tok::Minus; break;
      case '*': k = Tok::Star; break;
      case '/': k = Tok::Slash; break;
      case '^': k = Tok::Caret; break;
      case '=': if (nx == '=') { k = Tok::EqEq; len = 2; } else k = Tok::Assign; break;
      case '<': if (nx == '=') { k = Tok::Le; len = 2; } else k = Tok::Lt; break;
      case '>': if (nx == '=') { k = Tok::Ge; len = 2; } else k = Tok::Gt; break;
      case '!': if (nx == '=') { k = Tok::Ne; len = 2; } else k = Tok::Bang; break;
      case '&': if (nx == '&') { k = Tok::AndAnd; len = 2; } else return false; break;
      case '|': if (nx == '|') { k = Tok::OrOr; len = 2; } else return false; break;
      default: return false;
    }
    for (size_t i = 0; i < len; ++i) advance();
    out.tokens.push_back(make(k, b, pos_, l, c, space));
    track(ch);
    return true;
  }

  // Bracket nesting decides whether a newline ends a statement.
  void track(char ch) {
    if (ch == '{' || ch == '(' || ch == '[') {
      if (nesting_.size() < 100000) nesting_.push_back(ch);
    } else if (ch == '}' || ch == ')' || ch == ']') {
      char open = ch == '}' ? '{' : ch == ')' ? '(' : '[';
      if (!nesting_.empty() && nesting_.back() == open) nesting_.pop_back();
      else if (ch == '}') {
        // A '}' closes any unclosed ( or [ inside its block, so recovery keeps newlines.
        while (!nesting_.empty() && nesting_.back() != '{') nesting_.pop_back();
        if (!nesting_.empty()) nesting_.pop_back();
      }
    }
  }

  const std::string& s_;
  const std::string& path_;
  Diagnostics& diags_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  bool line_start_ = true;
  std::vector<char> nesting_;
};

}  // namespace

LexResult lex(const std::string& text, const std::string& path, Diagnostics& diags) {
  return Lexer(text, path, diags).run();
}

}  // namespace sp::dsl
