// Tokens of the scene language.
#pragma once

#include <string>
#include <vector>

#include "dsl/spec/common.h"

namespace sp::dsl {

enum class Tok {
  Ident, Number, String, Newline, Eof,
  LBrace, RBrace, LParen, RParen, LBracket, RBracket,
  Comma, Semi, Colon, Assign, Dot, At,
  Plus, Minus, Star, Slash, Caret,
  Lt, Le, Gt, Ge, EqEq, Ne, AndAnd, OrOr, Bang,
};

/// One token; `text` is the source text (a string token's text is its decoded value).
struct Token {
  Tok kind = Tok::Eof;
  std::string text;
  double number = 0.0;
  spec::Span span;
  size_t begin = 0, end = 0;   ///< byte offsets [begin, end) in the source
  bool space_before = false;   ///< whitespace, a comment or a line start precedes it
};

/// A `# comment` with its span (kept for the formatter).
struct Comment {
  std::string text;   ///< including the '#'
  spec::Span span;
  bool own_line = false;  ///< nothing but whitespace before it on its line
};

/// Short description of a token for messages: "'}'", "identifier 'foo'", "end of file".
std::string describe(const Token& t);

}  // namespace sp::dsl
