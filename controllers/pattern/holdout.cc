#include "controllers/pattern/holdout.h"

#include <filesystem>
#include <set>

#include "controllers/pattern/style_fit.h"

namespace sp::pattern {
namespace {

bool reconstruct(const LearnedModel& m, const Sequence& s, bool events, double* rmse,
                 std::string* error) {
  std::vector<int> rows;
  Eigen::VectorXd phases;
  if (events) {
    if (!event_phases(s, &rows, &phases)) {
      *error = s.source + ": fewer than two events";
      return false;
    }
  } else if (!model_phases(s, m, &rows, &phases, error)) {
    return false;
  }
  fit_style(m, s, rows, phases, rmse);
  return true;
}

}  // namespace

bool group_sequences(const std::vector<Sequence>& data, const std::regex& pattern,
                     std::vector<std::string>* groups, std::string* error) {
  groups->clear();
  for (const auto& s : data) {
    const std::string name = std::filesystem::path(s.source).filename().string();
    std::smatch m;
    if (!std::regex_search(name, m, pattern)) {
      *error = s.source + ": the file name does not match the group pattern";
      return false;
    }
    groups->push_back(m.str(0));
  }
  return true;
}

bool leave_one_group_out(const std::vector<Sequence>& data, const std::vector<std::string>& groups,
                         const LearnOptions& opt, std::vector<HoldoutGroup>* out, std::string* error) {
  out->clear();
  const bool events = !opt.event_column.empty();
  auto full = learn(data, opt, nullptr, error);
  if (!full) return false;
  std::set<std::string> names(groups.begin(), groups.end());
  if (names.size() < 2) {
    *error = "leave-one-group-out needs at least two groups, found " + std::to_string(names.size());
    return false;
  }
  for (const auto& g : names) {
    std::vector<Sequence> train;
    std::vector<const Sequence*> test;
    for (size_t i = 0; i < data.size(); ++i) {
      if (groups[i] == g) test.push_back(&data[i]);
      else train.push_back(data[i]);
    }
    LearnReport rep;
    auto m = learn(train, opt, &rep, error);
    if (!m) {
      *error = "without group " + g + ": " + *error;
      return false;
    }
    HoldoutGroup h;
    h.group = g;
    h.styles = rep.styles;
    h.energy_kept = rep.energy_kept;
    for (const Sequence* s : test) {
      double r = 0, own = 0;
      if (!reconstruct(*m, *s, events, &r, error) || !reconstruct(*full, *s, events, &own, error)) return false;
      h.sources.push_back(s->source);
      h.rmse.push_back(r);
      h.rmse_own.push_back(own);
    }
    out->push_back(std::move(h));
  }
  return true;
}

}  // namespace sp::pattern
