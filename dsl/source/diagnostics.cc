#include "dsl/source/diagnostics.h"

#include "dsl/source/source_registry.h"

namespace sp::dsl {

namespace {
constexpr size_t kMaxShown = 160;  // longest source excerpt shown under a header

// Printable copy of a source line: control and non-ASCII bytes become '?', tabs spaces.
std::string printable(const std::string& s) {
  std::string out = s;
  for (auto& c : out) {
    auto u = static_cast<unsigned char>(c);
    if (c == '\t') c = ' ';
    else if (u < 0x20 || u >= 0x7f) c = '?';
  }
  return out;
}
}  // namespace

void Diagnostics::error(const spec::Span& span, std::string message, std::vector<std::string> notes) {
  std::string key = span.file + ":" + std::to_string(span.line) + ":" + std::to_string(span.col) + ":" + message;
  if (!keys_.insert(key).second) return;  // the same error again (e.g. in every loop iteration)
  if (static_cast<int>(list_.size()) >= max_errors_) {
    overflow_ = true;
    return;
  }
  list_.push_back({span, std::move(message), std::move(notes)});
  if (static_cast<int>(list_.size()) >= max_errors_) overflow_ = true;
}

std::string Diagnostics::render() const {
  std::string out;
  for (const auto& d : list_) out += render_diagnostic(d);
  if (overflow_)
    out += "error: too many errors (limit " + std::to_string(max_errors_) + "), stopping\n";
  return out;
}

std::string render_diagnostic(const Diagnostic& d) {
  std::string out;
  const auto& s = d.span;
  if (s.valid())
    out += s.file + ":" + std::to_string(s.line) + ":" + std::to_string(s.col) + ": ";
  else if (!s.file.empty())
    out += s.file + ": ";
  out += "error: " + d.message + "\n";
  if (s.valid()) {
    auto src = find_source(s.file);
    if (src && static_cast<size_t>(s.line) <= src->line_starts.size()) {
      std::string line = printable(src->line(s.line));
      size_t col = static_cast<size_t>(s.col > 0 ? s.col - 1 : 0);
      size_t width = 1;
      if (s.end_line == s.line && s.end_col >= s.col) width = static_cast<size_t>(s.end_col - s.col + 1);
      else if (s.end_line > s.line && line.size() > col) width = line.size() - col;
      size_t first = 0;
      if (col > kMaxShown / 2) first = col - kMaxShown / 2;
      std::string shown = line.size() > first ? line.substr(first, kMaxShown) : std::string();
      std::string prefix = first > 0 ? "..." : "";
      if (line.size() > first + kMaxShown) shown += "...";
      std::string num = std::to_string(s.line);
      std::string pad(num.size(), ' ');
      out += " " + num + " | " + prefix + shown + "\n";
      size_t caret_at = prefix.size() + (col - first);
      width = std::max<size_t>(1, std::min(width, kMaxShown));
      out += " " + pad + " | " + std::string(caret_at, ' ') + "^" + std::string(width - 1, '~') + "\n";
    }
  }
  for (const auto& n : d.notes) out += "note: " + n + "\n";
  return out;
}

std::string render_error(const spec::Span& span, const std::string& message,
                         const std::vector<std::string>& notes) {
  return render_diagnostic(Diagnostic{span, message, notes});
}

}  // namespace sp::dsl
