// Leave-subjects-out evaluation on the running data; see leave_out_table.h.
#include "controllers/estimation/leave_out_table.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "controllers/estimation/error_model.h"
#include "controllers/pattern/learn.h"

namespace sp::estimation {
namespace {

struct Trial {
  std::string path, stem, subject;
  double speed = 0.0;
  pattern::Sequence seq;
};

// IK artefacts named in the data set's README; kept out of learning, still evaluated.
const std::set<std::string> kArtefacts = {"RBDS08_run45", "RBDS013_run45", "RBDS019_run45",
                                          "RBDS018_run45"};

std::vector<std::string> default_columns() {
  return {"pelvis_tilt", "pelvis_list", "pelvis_rotation", "r_hip_flex", "r_hip_add", "r_hip_rot",
          "r_knee_flex", "r_ankle_dorsi", "l_hip_flex", "l_hip_add", "l_hip_rot", "l_knee_flex",
          "l_ankle_dorsi"};
}

pattern::Sequence crop(const pattern::Sequence& s, int start) {
  pattern::Sequence c = s;
  c.y = s.y.bottomRows(s.y.rows() - start);
  c.events.clear();
  for (int e : s.events)
    if (e >= start) c.events.push_back(e - start);
  return c;
}

pattern::Sequence splice(const std::vector<const pattern::Sequence*>& parts, const std::string& name) {
  pattern::Sequence out = *parts[0];
  out.source = name;
  int rows = 0;
  for (auto* p : parts) rows += static_cast<int>(p->y.rows());
  out.y.resize(rows, parts[0]->y.cols());
  out.events.clear();
  int at = 0;
  for (auto* p : parts) {
    out.y.middleRows(at, p->y.rows()) = p->y;
    // A trial ends on (or just before) a heel strike and the next starts on one: keep one
    // event where the two meet (closer than half a cycle).
    for (int e : p->events) {
      const auto& ev = out.events;
      int half = ev.size() >= 2 ? (ev[ev.size() - 1] - ev[ev.size() - 2]) / 2 : 1;
      if (ev.empty() || at + e - ev.back() > half) out.events.push_back(at + e);
    }
    at += static_cast<int>(p->y.rows());
  }
  return out;
}

std::optional<pattern::LearnedModel> learn_on(const std::vector<const Trial*>& trials,
                                              const TableOptions& opt, std::string* error) {
  std::vector<pattern::Sequence> train;
  for (const Trial* t : trials)
    if (!kArtefacts.count(t->stem)) train.push_back(t->seq);
  pattern::LearnOptions lo;
  lo.columns = opt.columns;
  lo.units = "deg";
  lo.event_column = opt.event;
  lo.styles = opt.styles;
  return pattern::learn(train, lo, nullptr, error);
}

// Mean EM phase RMSE [%] of every grid setting on `trials` with `model`.
bool score_grid(const pattern::ObservationModel& model, const std::vector<const Trial*>& trials,
                const TableOptions& opt, const std::vector<EmSetting>& grid, std::vector<double>* sum,
                int* count, std::string* error) {
  for (size_t g = 0; g < grid.size(); ++g) {
    RecordedOptions ro = opt.base;
    ro.method = Method::Em;
    ro.predict = opt.predict;
    grid[g].apply(&ro.em);
    for (const Trial* t : trials) {
      RecordedEstimate est;
      RecordedAccuracy acc;
      if (!estimate_recorded(model, t->seq, ro, &est, error)) return false;
      if (!recorded_accuracy(t->seq, est, opt.predict, -1.0, &acc, error)) return false;
      (*sum)[g] += acc.rmse_percent;
    }
  }
  *count += static_cast<int>(trials.size());
  return true;
}

}  // namespace

void EmSetting::apply(EmConfig* cfg) const {
  cfg->r = r;
  cfg->error_time = error_time;
  cfg->forget_time = forget_time;
  cfg->lambda = 0.0;
}

std::vector<EmSetting> tuning_grid(double error_time) {
  std::vector<EmSetting> g;
  for (double tau : {0.0, error_time})
    for (double r : {0.01, 0.03, 0.1, 0.3, 1.0})
      for (double f : {0.1, 0.15, 0.3}) g.push_back({r, tau, f});
  return g;
}

bool combined_choice(const std::vector<FoldTuning>& tuning, EmSetting* out) {
  if (tuning.empty()) return false;
  int best = -1;
  double best_sum = INFINITY, tau = 0.0;
  for (const auto& t : tuning) tau += t.error_time / tuning.size();
  for (size_t g = 0; g < tuning[0].score.size(); ++g) {
    double sum = 0.0;
    for (const auto& t : tuning) sum += t.score[g];
    if (sum < best_sum) best_sum = sum, best = static_cast<int>(g);
  }
  *out = tuning[0].grid[best];
  if (out->error_time > 0) out->error_time = tau;
  return true;
}

bool run_leave_out_table(const TableOptions& opt_in, TableResult* out, std::string* error,
                         void (*log)(const std::string&)) {
  std::vector<TableRow>* rows = &out->rows;
  namespace fs = std::filesystem;
  TableOptions opt = opt_in;
  if (opt.columns.empty()) opt.columns = default_columns();
  std::vector<Trial> trials;
  std::error_code ec;
  const std::regex name_re(R"((RBDS\d+)_run(\d\d)\.csv)");
  for (const auto& entry : fs::directory_iterator(opt.data_dir, ec)) {
    std::smatch m;
    std::string fname = entry.path().filename().string();
    if (!std::regex_match(fname, m, name_re)) continue;
    trials.push_back({entry.path().string(), entry.path().stem().string(), m[1], std::stod(m[2]) / 10.0, {}});
  }
  if (ec || trials.empty()) {
    *error = opt.data_dir + ": no RBDS*_run*.csv files";
    return false;
  }
  std::sort(trials.begin(), trials.end(), [](const Trial& a, const Trial& b) { return a.stem < b.stem; });
  std::vector<std::string> subjects;
  for (const auto& t : trials)
    if (subjects.empty() || subjects.back() != t.subject) subjects.push_back(t.subject);
  if (opt.max_subjects > 0 && static_cast<int>(subjects.size()) > opt.max_subjects)
    subjects.resize(opt.max_subjects);
  std::map<std::string, int> fold;
  for (size_t i = 0; i < subjects.size(); ++i) fold[subjects[i]] = static_cast<int>(i % 2);
  std::erase_if(trials, [&](const Trial& t) { return !fold.count(t.subject); });
  pattern::SequenceOptions so{opt.columns, "deg", opt.event};
  for (auto& t : trials)
    if (!pattern::load_sequence(t.path, so, &t.seq, error)) return false;

  for (int f = 0; f < 2; ++f) {
    RecordedOptions base = opt.base;
    if (opt.tune) {
      // Nested validation on the training runners only: halves alternating by sorted name.
      FoldTuning tu;
      tu.fold = f;
      for (const auto& subj : subjects)
        if (fold[subj] != f) tu.half[tu.half[0].size() > tu.half[1].size() ? 1 : 0].push_back(subj);
      std::vector<pattern::LearnedModel> inner;
      std::vector<std::vector<const Trial*>> check(2);
      double tau_sum = 0.0, var_sum = 0.0;
      int tau_n = 0;
      for (int h = 0; h < 2; ++h) {
        std::set<std::string> held(tu.half[h].begin(), tu.half[h].end());
        std::vector<const Trial*> learn_set;
        for (const auto& t : trials) {
          if (fold[t.subject] == f) continue;
          (held.count(t.subject) ? check[h] : learn_set).push_back(&t);
        }
        auto m = learn_on(learn_set, opt, error);
        if (!m) return false;
        inner.push_back(std::move(*m));
        // The model error of the other half's runners, at their true phase.
        std::vector<const pattern::Sequence*> seqs;
        for (const Trial* t : check[h]) seqs.push_back(&t->seq);
        ErrorModelFit fit;
        if (!fit_error_model(inner.back(), seqs, &fit, error)) return false;
        tau_sum += fit.correlation_time * fit.samples;
        var_sum += fit.variance * fit.samples;
        tau_n += fit.samples;
      }
      tu.error_time = tau_sum / tau_n;
      tu.error_sd = std::sqrt(var_sum / tau_n);
      tu.grid = tuning_grid(tu.error_time);
      tu.score.assign(tu.grid.size(), 0.0);
      int count = 0;
      for (int h = 0; h < 2; ++h)
        if (!score_grid(inner[h], check[h], opt, tu.grid, &tu.score, &count, error)) return false;
      for (double& v : tu.score) v /= std::max(count, 1);
      tu.chosen = static_cast<int>(std::min_element(tu.score.begin(), tu.score.end()) - tu.score.begin());
      const EmSetting& c = tu.grid[tu.chosen];
      c.apply(&base.em);
      if (log)
        log("fold " + std::to_string(f + 1) + ": model-error correlation time " + std::to_string(tu.error_time) +
            " s; nested choice r = " + std::to_string(c.r) + ", error_time = " + std::to_string(c.error_time) +
            " s, forget_time = " + std::to_string(c.forget_time) + " s (inner mean RMSE " +
            std::to_string(tu.score[tu.chosen]) + " %)");
      out->tuning.push_back(std::move(tu));
    }
    // Learn on the other fold.
    std::vector<const Trial*> train;
    for (const auto& t : trials)
      if (fold[t.subject] != f) train.push_back(&t);
    if (log) log("fold " + std::to_string(f + 1) + ": learning on the " + std::to_string(train.size()) +
                 " trials of the other fold (artefact trials left out)");
    auto model = learn_on(train, opt, error);
    if (!model) return false;
    if (log) log("  J = " + std::to_string(model->styles()));
    auto evaluate = [&](const pattern::Sequence& seq, const std::string& stem, const std::string& subj,
                        double speed) -> bool {
      for (Method m : {Method::Em, Method::Afo, Method::Time}) {
        RecordedOptions ro = base;
        ro.method = m;
        ro.predict = opt.predict;
        RecordedEstimate est;
        TableRow row{stem, subj, speed, m, {}, 0.0};
        if (!estimate_recorded(*model, seq, ro, &est, error)) return false;
        if (!recorded_accuracy(seq, est, opt.predict, -1.0, &row.acc, error)) return false;
        // From several starting phases: crop the start by fractions of the first cycle.
        if (m != Method::Time && seq.events.size() > 2) {
          int cycle = seq.events[1] - seq.events[0];
          for (int k = 0; k < opt.start_offsets; ++k) {
            pattern::Sequence c = crop(seq, seq.events[0] + k * cycle / opt.start_offsets + 1);
            RecordedEstimate e2;
            RecordedAccuracy a2;
            if (!estimate_recorded(*model, c, ro, &e2, error)) return false;
            if (c.events.size() < 2 || !recorded_accuracy(c, e2, 0.0, -1.0, &a2, error)) continue;
            double conv = a2.converge_time ? *a2.converge_time : INFINITY;
            row.worst_converge = std::max(row.worst_converge, conv);
          }
        }
        rows->push_back(row);
      }
      return true;
    };
    for (const auto& t : trials)
      if (fold[t.subject] == f && !evaluate(t.seq, t.stem, t.subject, t.speed)) return false;
    // Spliced 2.5 -> 3.5 -> 4.5 m/s sequences of each held-out runner.
    for (const auto& subj : subjects) {
      if (fold[subj] != f) continue;
      std::vector<const pattern::Sequence*> parts;
      for (double v : {2.5, 3.5, 4.5})
        for (const auto& t : trials)
          if (t.subject == subj && std::abs(t.speed - v) < 1e-9) parts.push_back(&t.seq);
      if (parts.size() != 3) continue;
      if (!evaluate(splice(parts, subj + "_splice"), subj + "_splice", subj, 0.0)) return false;
    }
  }
  return true;
}

}  // namespace sp::estimation
