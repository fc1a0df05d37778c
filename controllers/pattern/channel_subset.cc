#include "controllers/pattern/channel_subset.h"

#include <vector>

namespace sp::pattern {

bool channel_subset(const LearnedModel& full, const std::string& prefix, LearnedModel* out,
                    std::string* error) {
  const std::vector<std::string>& names = full.channel_names();
  std::vector<int> rows;
  for (int i = 0; i < static_cast<int>(names.size()); ++i) {
    const std::string& n = names[i];
    if (n == prefix || (n.size() > prefix.size() && n.compare(0, prefix.size(), prefix) == 0 && n[prefix.size()] == '['))
      rows.push_back(i);
  }
  if (rows.empty()) {
    std::string list;
    for (size_t i = 0; i < names.size() && i < 4; ++i) list += (i ? ", " : "") + names[i];
    if (names.size() > 4) list += ", ...";
    *error = "no channel of the model is named '" + prefix + "' or '" + prefix + "[i]' (its channels: " + list + ")";
    return false;
  }
  ModelInfo info = full.info();
  info.columns.clear();
  for (int r : rows) info.columns.push_back(names[r]);
  std::vector<GpBasis> bases;
  for (const GpBasis& b : full.gp_bases()) {
    Eigen::MatrixXd values(b.values().rows(), static_cast<int>(rows.size()));
    for (size_t k = 0; k < rows.size(); ++k) values.col(static_cast<int>(k)) = b.values().col(rows[k]);
    GpBasis sub;
    if (!sub.fit(b.phases(), values, b.hyper())) {
      *error = "refitting the model's bases on the channels '" + prefix + "' failed (kernel not positive definite)";
      return false;
    }
    bases.push_back(std::move(sub));
  }
  *out = LearnedModel(std::move(info), std::move(bases), full.training_styles(), full.table_points())
             .with_evaluation(full.evaluation());
  return true;
}

}  // namespace sp::pattern
