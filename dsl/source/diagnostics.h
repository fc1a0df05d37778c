// Diagnostics of the scene front end: one error with its source span and notes, a collector
// with an error limit, and rendering as `file:line:col: error: message`, source line, caret.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "dsl/spec/common.h"

namespace sp::dsl {

/// One error found in the scene text (or on the command line), with explanatory notes.
struct Diagnostic {
  spec::Span span;
  std::string message;
  std::vector<std::string> notes;  ///< "to close '{' opened at 3:12", "did you mean `r_knee`?"
};

/// Collects the errors of one load; stops accepting new ones past a limit.
class Diagnostics {
 public:
  explicit Diagnostics(int max_errors = 50) : max_errors_(max_errors) {}
  /// Records an error; ignored (but counted as overflow) once the limit is reached.
  void error(const spec::Span& span, std::string message, std::vector<std::string> notes = {});
  /// True once the error limit is reached: stages stop early.
  bool full() const { return overflow_; }
  bool empty() const { return list_.empty(); }
  size_t size() const { return list_.size(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  /// Every diagnostic rendered, in the order found, plus a line when the limit was hit.
  std::string render() const;

 private:
  std::vector<Diagnostic> list_;
  std::set<std::string> keys_;  ///< file:line:col:message of each, to drop repeats (loops)
  int max_errors_;
  bool overflow_ = false;
};

/// Renders one diagnostic: header line, the source line (when the text is known), a caret
/// under the span, then the notes.
std::string render_diagnostic(const Diagnostic& d);

/// Renders a late (compile/run-time) error the same way as the front end's diagnostics,
/// re-reading the source file or a registered virtual text.
std::string render_error(const spec::Span& span, const std::string& message,
                         const std::vector<std::string>& notes = {});

}  // namespace sp::dsl
