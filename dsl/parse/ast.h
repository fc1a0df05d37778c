// The syntax tree of a scene file. Generic on purpose: statements are assignments,
// declarations (`keyword name ... { block }`) and a few special forms; the checker gives
// them meaning. Every node keeps its source span.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dsl/spec/value.h"

namespace sp::dsl::ast {

/// One piece of a name: literal text, or `{var}` interpolated from a for/template variable.
struct NamePiece {
  std::string text;
  bool var = false;
  spec::Span span;
};

/// A name that may interpolate variables: `{side}_hip_yaw`, `cuff_{l}`.
struct NamePat {
  std::vector<NamePiece> pieces;
  spec::Span span;
  bool empty() const { return pieces.empty(); }
  /// The name as written, e.g. "{side}_hip_yaw".
  std::string raw() const;
};

struct Expr;
struct Stmt;
using ExprP = std::unique_ptr<Expr>;

/// A call argument, positional (empty name) or named (`radius = 0.02 m`).
struct Arg {
  std::string name;
  spec::Span name_span;
  ExprP value;
};

struct Expr {
  enum class Kind {
    Number,    ///< number (SI after its unit), `unit` set when a unit follows
    String,    ///< text
    Path,      ///< a.b.c (components may interpolate); a single identifier is a Path of one
    Unary,     ///< op: "-", "!", "+"; items[0]
    Binary,    ///< op: + - * / ^ < <= > >= == != && || @; items[0], items[1]
    Call,      ///< text(args)
    List,      ///< [items]
    Tuple,     ///< (a, b, ...)
    Index,     ///< items[0][items[1]]
    WithUnit,  ///< items[0] (a list or call) followed by a unit: `[0, 0, 2] m`
    Construct, ///< text { block }: `revolute { axis = ... }`
    Schedule,  ///< schedule text { x: y, ... }: table
    Error,     ///< a parse error already reported
  };
  Kind kind = Kind::Error;
  spec::Span span;
  std::string text;          ///< op, call name, string value, schedule kind, number text
  double number = 0.0;       ///< Number: the literal (before the unit)
  std::string unit_text;     ///< "N*s/m" when a unit follows
  double unit_factor = 1.0;  ///< SI factor of the unit
  spec::Dim unit_dim;
  std::vector<NamePat> path;
  std::vector<ExprP> items;
  std::vector<Arg> args;
  std::vector<Stmt> block;
  std::vector<std::pair<ExprP, ExprP>> table;
  int depth = 1;             ///< nesting depth of this subtree (bounded by the parser)
};

struct Stmt {
  enum class Kind {
    Assign,  ///< name = value
    Decl,    ///< keyword [name] [(params)] [= value] [{ block }]
    For,     ///< for var in list { block } | for (a, b) in list { block }
    Import,  ///< import "path" (value is a String)
    Input,   ///< input signal [gain [name =] expr] [offset expr]
    Deriv,   ///< d name / dt = value
    Fall,    ///< fall when value
    Metric,  ///< metric name = value [from expr] [to expr]
    Sweep,   ///< sweep target in value
  };
  Kind kind = Kind::Assign;
  spec::Span span;
  std::string keyword;
  spec::Span keyword_span;
  NamePat name;
  bool has_params = false;
  std::vector<Arg> params;      ///< template / oscillator_type parameters with defaults
  ExprP value;
  bool has_block = false;
  std::vector<Stmt> block;
  spec::Span block_span;        ///< the opening '{'
  std::vector<NamePiece> vars;  ///< For
  ExprP target;                 ///< Input signal, Sweep parameter (a Path)
  NamePat gain_name;            ///< Input: `gain k_h = ...` (may interpolate: `gain k{i} = ...`)
  ExprP gain, offset;           ///< Input
  ExprP from, to;               ///< Metric
};

/// A parsed file.
struct File {
  std::string path;
  std::vector<Stmt> stmts;
};

}  // namespace sp::dsl::ast
