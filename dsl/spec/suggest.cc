#include "dsl/spec/suggest.h"

#include <algorithm>

namespace sp::spec {

namespace {
size_t distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}
}  // namespace

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  if (name.size() > 64) return {};
  std::string best;
  size_t best_d = static_cast<size_t>(-1);
  for (const auto& c : candidates) {
    if (c == name || c.size() > 64) continue;
    size_t dist = distance(name, c);
    if (dist < best_d || (dist == best_d && c < best)) {
      best = c;
      best_d = dist;
    }
  }
  size_t limit = std::max<size_t>(1, std::min<size_t>(3, (name.size() + 1) / 3));
  return best_d <= limit ? best : std::string();
}

std::vector<std::string> did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  std::string c = closest_name(name, candidates);
  if (c.empty()) return {};
  return {"did you mean `" + c + "`?"};
}

}  // namespace sp::spec
