#include "controllers/walking/observed_segments.h"

#include <cmath>

namespace sp::walking {

bool ObservedSegments::make(std::vector<Eigen::VectorXd> styles, std::vector<double> omegas,
                            std::vector<double> switch_at, double blend, double phase0,
                            ObservedSegments* out, std::string* error) {
  const size_t k = styles.size();
  if (k == 0) return *error = "at least one style is required (training_rows or styles)", false;
  if (omegas.size() == 1) omegas.resize(k, omegas[0]);
  if (omegas.size() != k)
    return *error = "expected " + std::to_string(k) + " speeds in 'omega' (one per style), got " + std::to_string(omegas.size()), false;
  if (switch_at.size() + 1 != k)
    return *error = "expected " + std::to_string(k - 1) + " times in 'switch_at' for " + std::to_string(k) + " styles, got " + std::to_string(switch_at.size()), false;
  for (size_t i = 0; i < switch_at.size(); ++i)
    if (!(switch_at[i] > (i ? switch_at[i - 1] : 0.0)))
      return *error = "'switch_at' times must be positive and increasing", false;
  for (double w : omegas)
    if (!std::isfinite(w) || w <= 0) return *error = "every speed in 'omega' must be positive", false;
  if (!(blend >= 0)) return *error = "'blend' must be >= 0", false;
  for (const auto& s : styles)
    if (s.size() != styles[0].size() || !s.allFinite()) return *error = "every style must have the model's dimension and be finite", false;
  ObservedSegments o;
  o.styles_ = std::move(styles);
  o.omegas_ = std::move(omegas);
  o.blend_ = blend;
  o.starts_.push_back(0.0);
  o.phase_at_start_.push_back(phase0);
  for (size_t i = 0; i < switch_at.size(); ++i) {
    o.phase_at_start_.push_back(o.phase_at_start_[i] + o.omegas_[i] * (switch_at[i] - o.starts_[i]));
    o.starts_.push_back(switch_at[i]);
  }
  *out = std::move(o);
  return true;
}

ObservedSegments::Sample ObservedSegments::at(double t) const {
  size_t k = 0;
  while (k + 1 < starts_.size() && t >= starts_[k + 1]) ++k;
  Sample s;
  s.segment = static_cast<int>(k);
  s.omega = omegas_[k];
  s.phase = phase_at_start_[k] + omegas_[k] * (t - starts_[k]);
  const double since = t - starts_[k];
  if (k > 0 && blend_ > 0 && since < blend_) {
    const double a = since / blend_;
    s.style = (1.0 - a) * styles_[k - 1] + a * styles_[k];
  } else {
    s.style = styles_[k];
  }
  return s;
}

}  // namespace sp::walking
