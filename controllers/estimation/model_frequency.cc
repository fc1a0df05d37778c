// Training frequencies of a learned model; see model_frequency.h.
#include "controllers/estimation/model_frequency.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "controllers/pattern/learned_model.h"

namespace sp::estimation {

std::optional<std::pair<double, double>> training_frequency_range(const pattern::ObservationModel& model) {
  const auto* learned = dynamic_cast<const pattern::LearnedModel*>(&model);
  if (!learned || !learned->valid()) return std::nullopt;
  auto j = nlohmann::json::parse(learned->info().provenance_json, nullptr, false);
  if (j.is_discarded() || !j.contains("sequences") || !j["sequences"].is_array()) return std::nullopt;
  double lo = INFINITY, hi = 0.0;
  for (const auto& s : j["sequences"]) {
    if (!s.contains("period_s") || !s["period_s"].is_number()) continue;
    double w = 2.0 * std::numbers::pi / s["period_s"].get<double>();
    if (!std::isfinite(w) || w <= 0) continue;
    lo = std::min(lo, w);
    hi = std::max(hi, w);
  }
  if (!(hi > 0)) return std::nullopt;
  return std::make_pair(lo, hi);
}

double initial_frequency(const pattern::ObservationModel& model, double fallback, double lo, double hi) {
  auto range = training_frequency_range(model);
  if (!range) return fallback;
  return std::clamp(0.5 * (range->first + range->second), lo, hi);
}

}  // namespace sp::estimation
