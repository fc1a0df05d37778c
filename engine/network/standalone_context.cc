#include "engine/network/standalone_context.h"

namespace sp::network {

engine::SignalSlot StandaloneContext::output(const std::string& node, const std::string& out, int size,
                                             bool phase, const spec::Span& span) {
  auto slot = table.add(node + "." + out, size, phase, span);
  if (!slot.valid()) error(span, "duplicate output '" + node + "." + out + "'");
  return slot;
}

engine::InputId StandaloneContext::input(const std::string& signal, int size, const spec::Span& span) {
  requests_.push_back({signal, size, span});
  return int(requests_.size()) - 1;
}

void StandaloneContext::error(const spec::Span& span, const std::string& message) {
  errors.push_back(span.file + ":" + std::to_string(span.line) + ":" + std::to_string(span.col) + ": " + message);
}

std::vector<engine::SignalSlot> StandaloneContext::resolve() {
  std::vector<engine::SignalSlot> out;
  for (const auto& r : requests_) {
    auto s = table.find(r.signal);
    if (!s) {
      std::string near = table.closest(r.signal);
      error(r.span, "unknown signal '" + r.signal + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      out.push_back({});
      continue;
    }
    if (r.size >= 0 && s->size != r.size)
      error(r.span, "signal '" + r.signal + "' has " + std::to_string(s->size) + " elements, expected " +
                        std::to_string(r.size));
    out.push_back(*s);
  }
  return out;
}

}  // namespace sp::network
