// Leave-one-group-out evaluation (e.g. one runner at a time): learn from every other group,
// then reconstruct each held-out sequence with its best-fitting style.
#pragma once

#include <regex>

#include "controllers/pattern/learn.h"

namespace sp::pattern {

/// Outcome for one held-out group.
struct HoldoutGroup {
  std::string group;                  ///< e.g. "RBDS001"
  int styles = 0;                     ///< J of the model learned without it
  double energy_kept = 0.0;
  std::vector<std::string> sources;   ///< its sequences
  std::vector<double> rmse;           ///< per sequence, all samples, best-fitting style [rad]
  std::vector<double> rmse_own;       ///< the same, for the model learned with it (reference)
};

/// The group of every sequence: the first match of `pattern` in its file name. False +
/// *error naming a file that does not match.
bool group_sequences(const std::vector<Sequence>& data, const std::regex& pattern,
                     std::vector<std::string>* groups, std::string* error);

/// For each group: learns from the others (options as given) and fits a style to each of
/// its sequences over all samples (phases from events if the options name an event column,
/// else from the period and the model's mean cycle).
bool leave_one_group_out(const std::vector<Sequence>& data, const std::vector<std::string>& groups,
                         const LearnOptions& opt, std::vector<HoldoutGroup>* out, std::string* error);

}  // namespace sp::pattern
