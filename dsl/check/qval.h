// Values while checking: what an expression evaluates to before it becomes part of the spec
// (a number or time-varying scalar with its dimension, a constant vector or matrix, a name,
// a string, a list, a constructor call such as `capsule(...)`, a `kind { block }`).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dsl/parse/ast.h"

namespace sp::dsl {

struct QVal {
  enum class K { None, Num, Vec, Mat, Name, Str, Bool, List, Tuple, Ctor, Block, At };
  K k = K::None;                 ///< None: an error was already reported
  spec::Expr expr;               ///< Num: constant or time-varying, SI
  spec::Dim dim;                 ///< Num, Vec, Mat
  bool any_dim = false;          ///< dimension unknown until run time (signals)
  bool zero = false;             ///< a bare literal 0: fits any dimension
  std::vector<double> nums;      ///< Vec (size n), Mat (rows*cols, row-major)
  int rows = 0, cols = 0;
  std::string text;              ///< Name ("robot.cop[1]"), Str, Ctor and Block kind name
  bool flag = false;             ///< Bool
  std::vector<QVal> items;       ///< List, Tuple, Ctor positional args, At: [name, offset]
  std::vector<QVal> named;             ///< Ctor named args (values) ...
  std::vector<std::string> named_keys; ///< ... and their names
  std::vector<spec::Span> named_spans;
  const std::vector<ast::Stmt>* block = nullptr;    ///< Block
  spec::Span span;

  bool ok() const { return k != K::None; }
  bool is_const_num() const { return k == K::Num && expr.is_const(); }
  double num() const { return expr.value; }
};

/// Variables visible while checking: top-level params, template params, loop variables,
/// custom-oscillator locals. Scopes chain to their parent.
class Env {
 public:
  explicit Env(const Env* parent = nullptr) : parent_(parent) {}
  void bind(const std::string& n, QVal v) { vars_[n] = std::move(v); }
  const QVal* find(const std::string& n) const {
    auto it = vars_.find(n);
    if (it != vars_.end()) return &it->second;
    return parent_ ? parent_->find(n) : nullptr;
  }
  /// Every visible name, for suggestions.
  std::vector<std::string> names() const {
    std::vector<std::string> out = parent_ ? parent_->names() : std::vector<std::string>{};
    for (const auto& [k, _] : vars_) out.push_back(k);
    return out;
  }

 private:
  const Env* parent_;
  std::map<std::string, QVal> vars_;
};

/// Human description of a value's type for messages ("a name", "a 3-vector").
std::string describe(const QVal& v);

}  // namespace sp::dsl
