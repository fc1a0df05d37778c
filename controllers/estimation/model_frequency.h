// The gait frequencies a learned pattern model was trained on (its provenance records the
// period of every training sequence): the range checked by `stylephase estimate` and the
// estimators' initial frequency when none is given.
#pragma once

#include <optional>
#include <utility>

#include "controllers/pattern/observation_model.h"

namespace sp::estimation {

/// The frequency range [rad/s] of the model's training sequences (from a learned model's
/// provenance: 2 pi / period of each); none for models that do not record it.
std::optional<std::pair<double, double>> training_frequency_range(const pattern::ObservationModel& model);

/// The middle of that range [rad/s], clamped to [lo, hi]; `fallback` without a range.
double initial_frequency(const pattern::ObservationModel& model, double fallback, double lo, double hi);

}  // namespace sp::estimation
