// The front end's "did you mean" suggestions are the shared ones of dsl/spec/suggest.h.
#pragma once

#include "dsl/spec/suggest.h"

namespace sp::dsl {
using spec::closest_name;
using spec::did_you_mean;
}  // namespace sp::dsl
