#include "engine/plugin/signals.h"

#include <algorithm>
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

static size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string SignalTable::closest(const std::string& name) const {
  std::string best;
  size_t best_d = std::max<size_t>(2, name.size() / 3) + 1;
  for (const auto& [n, _] : entries_) {
    size_t d = edit_distance(name, n);
    if (d < best_d) {
      best_d = d;
      best = n;
    }
  }
  return best;
}

}  // namespace sp::engine
