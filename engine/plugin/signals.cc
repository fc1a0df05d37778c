#include "engine/plugin/signals.h"

#include "dsl/spec/suggest.h"

#include <charconv>

namespace sp::engine {

SignalSlot SignalTable::add(const std::string& name, int size, bool phase, spec::Span span) {
  for (const auto& [n, _] : entries_)
    if (n == name) return {};
  SignalSlot s{total_, size, phase};
  entries_.emplace_back(name, s);
  spans_.push_back(std::move(span));
  total_ += size;
  return s;
}

std::optional<SignalSlot> SignalTable::find(const std::string& name) const {
  std::string base = name;
  int index = -1;
  if (!name.empty() && name.back() == ']') {
    auto lb = name.rfind('[');
    if (lb == std::string::npos) return std::nullopt;
    int i = 0;
    auto [p, ec] = std::from_chars(name.data() + lb + 1, name.data() + name.size() - 1, i);
    if (ec != std::errc() || p != name.data() + name.size() - 1 || i < 0) return std::nullopt;
    base = name.substr(0, lb);
    index = i;
  }
  for (const auto& [n, s] : entries_) {
    if (n != base) continue;
    if (index < 0) return s;
    if (index >= s.size) return std::nullopt;
    return SignalSlot{s.offset + index, 1, s.phase};
  }
  return std::nullopt;
}

std::string SignalTable::closest(const std::string& name) const {
  return spec::closest_name(name, names());
}

std::vector<std::string> SignalTable::names() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& [n, _] : entries_) out.push_back(n);
  return out;
}

}  // namespace sp::engine
