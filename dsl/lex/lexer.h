// The lexer: scene text -> tokens (and comments). Reports bad characters, bad numbers and
// unterminated strings, and never fails on any input.
#pragma once

#include "dsl/lex/token.h"
#include "dsl/source/diagnostics.h"

namespace sp::dsl {

struct LexResult {
  std::vector<Token> tokens;   ///< always ends with Tok::Eof
  std::vector<Comment> comments;
};

/// Tokenizes `text` (known as `path` in spans). Newlines inside ( ) and [ ] are dropped, so
/// lists may span lines; inside { } and at top level they end statements.
LexResult lex(const std::string& text, const std::string& path, Diagnostics& diags);

}  // namespace sp::dsl
