// A learned model restricted to some of its channels: the same phases, styles and GP
// hyperparameters, each basis refitted on the chosen channels' values (so the subset is the
// full model's rows exactly, up to rounding). A model learned on stacked channels, e.g. the
// walker's joint targets and the measured joint angles of the same walks, has ONE style space
// and phase origin; the estimator observes the measured channels and the pattern generator
// outputs the target channels (docs/learning.md, "Channel subsets").
#pragma once

#include <string>

#include "controllers/pattern/learned_model.h"

namespace sp::pattern {

/// The channels whose names start with `prefix` followed by '[' (or equal `prefix`), in the
/// model's order. False + *error naming the prefix and the model's channels when none match.
bool channel_subset(const LearnedModel& full, const std::string& prefix, LearnedModel* out,
                    std::string* error);

}  // namespace sp::pattern
