#include "engine/run/build_context.h"

#include "dsl/spec/suggest.h"

#include <filesystem>

namespace sp::run {

engine::SignalSlot RunBuildContext::output(const std::string& node, const std::string& output, int size,
                                           bool phase, const spec::Span& span) {
  const std::string name = node + "." + output;
  engine::SignalSlot s = table_.add(name, size, phase, span);
  if (!s.valid()) error(span, "signal '" + name + "' is declared twice");
  return s;
}

engine::InputId RunBuildContext::input(const std::string& signal, int size, const spec::Span& span) {
  pending_.push_back({signal, size, span});
  return static_cast<engine::InputId>(pending_.size() - 1);
}

void RunBuildContext::error(const spec::Span& span, const std::string& message) {
  errors_.push_back({span, message, {}});
}

std::string RunBuildContext::resolve_path(const std::string& path, const spec::Span& span) const {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_absolute() || span.file.empty()) return p.string();
  return (fs::path(span.file).parent_path() / p).lexically_normal().string();
}

std::vector<engine::SignalSlot> RunBuildContext::resolve_inputs() {
  std::vector<engine::SignalSlot> out;
  out.reserve(pending_.size());
  for (const auto& p : pending_) {
    auto s = table_.find(p.signal);
    if (!s) {
      SceneError e{p.span, "unknown signal '" + p.signal + "'", {}};
      e.notes = spec::did_you_mean(p.signal, table_.names());
      errors_.push_back(std::move(e));
      out.push_back({});
      continue;
    }
    if (p.size >= 0 && s->size != p.size) {
      errors_.push_back({p.span,
                         "signal '" + p.signal + "' has " + std::to_string(s->size) + " element(s), expected " +
                             std::to_string(p.size),
                         {}});
    }
    out.push_back(*s);
  }
  return out;
}

std::set<std::string> RunBuildContext::entities_read_since(size_t mark) const {
  std::set<std::string> out;
  for (size_t i = mark; i < pending_.size(); ++i) {
    const std::string& s = pending_[i].signal;
    out.insert(s.substr(0, s.find('.')));
  }
  return out;
}

}  // namespace sp::run
