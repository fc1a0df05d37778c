// The parser: tokens -> syntax tree, with error recovery (one run reports every independent
// syntax error) and a bound on nesting depth.
#pragma once

#include "dsl/lex/lexer.h"
#include "dsl/parse/ast.h"

namespace sp::dsl {

struct ParseOptions {
  int max_depth = 200;   ///< deepest allowed nesting of blocks and expressions
};

/// Parses a whole file.
ast::File parse_file(const std::string& text, const std::string& path, Diagnostics& diags,
                     const ParseOptions& opts = {});

/// Parses one expression (a `--set` value or a sweep value); nullptr after errors.
ast::ExprP parse_expression(const std::string& text, const std::string& path, Diagnostics& diags,
                            const ParseOptions& opts = {});

/// Span from the start of `a` to the end of `b`.
spec::Span join(const spec::Span& a, const spec::Span& b);

}  // namespace sp::dsl
