// "Did you mean" suggestions: the closest candidate by edit distance.
#pragma once

#include <string>
#include <vector>

namespace sp::dsl {

/// The candidate closest to `name` (Damerau-Levenshtein), or empty when none is close enough.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

/// A note "did you mean `x`?" for the closest candidate, or nothing.
std::vector<std::string> did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace sp::dsl
