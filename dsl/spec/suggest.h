// "Did you mean" suggestions: the closest candidate by edit distance. Shared by the front
// end (names in the scene text) and the engine (signal names resolved while compiling).
#pragma once

#include <string>
#include <vector>

namespace sp::spec {

/// The candidate closest to `name` (Damerau-Levenshtein), or empty when none is close enough.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

/// A note "did you mean `x`?" for the closest candidate, or nothing.
std::vector<std::string> did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace sp::spec
