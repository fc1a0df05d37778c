// Markdown report of the leave-subjects-out evaluation; see leave_out_table.h.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "controllers/estimation/leave_out_table.h"

namespace sp::estimation {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double maximum(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

struct Stats {
  std::vector<double> rmse, pred, conv;
};

std::string setting_text(const EmSetting& g) {
  return "r = " + fmt("%g", g.r) + ", error_time = " + fmt("%.3g s", g.error_time) + ", forget_time = " +
         fmt("%g s", g.forget_time);
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// How the EM setting was chosen: per fold, the inner halves, the choice and a few
// reference settings; then the combined choice and the library defaults.
std::string tuning_section(const TableOptions& opt, const std::vector<FoldTuning>& tuning) {
  if (tuning.empty()) return "";
  std::string md = "\n## How the EM setting was chosen (nested validation)\n\n";
  md += "For each held-out fold, only its training runners are used: they are split in two halves "
        "(alternating by sorted name) and a model is learned on each half (J = " +
        (opt.styles > 0 ? std::to_string(opt.styles) : std::string("by energy")) +
        "). (1) The model error is identified on the other half's trials: each trial is fitted with its "
        "best constant style at its true phase, and the 1/e time of the pooled autocorrelation of the "
        "residual is the correlation time of an AR(1) error (`error_time`). (2) Each setting of a " +
        std::to_string(tuning[0].grid.size()) +
        "-point grid (error_time in {0 = white error as in the paper, the identified time}, r in {0.01, 0.03, "
        "0.1, 0.3, 1} rad^2 s, forget_time in {0.1, 0.15, 0.3} s; the other parameters at their defaults) "
        "runs on the other half's single-speed trials. The setting with the lowest mean phase RMSE over "
        "both halves is used on the held-out fold.\n\n";
  md += "| held-out fold | training halves | model error: RMS, correlation time | chosen | inner mean RMSE "
        "[%] | best white setting | its inner mean RMSE [%] |\n|---|---|---|---|---|---|---|\n";
  for (const auto& t : tuning) {
    int white = -1;
    for (size_t g = 0; g < t.grid.size(); ++g)
      if (t.grid[g].error_time == 0.0 && (white < 0 || t.score[g] < t.score[white])) white = static_cast<int>(g);
    md += "| " + std::to_string(t.fold + 1) + " | " + join(t.half[0]) + " / " + join(t.half[1]) + " | " +
          fmt("%.1f deg, ", t.error_sd * 180.0 / std::numbers::pi) + fmt("%.3f s", t.error_time) + " | " +
          setting_text(t.grid[t.chosen]) + " | " + fmt("%.3f", t.score[t.chosen]) + " | " +
          (white >= 0 ? setting_text(t.grid[white]) + " | " + fmt("%.3f", t.score[white]) : std::string("- | -")) +
          " |\n";
  }
  EmSetting c;
  combined_choice(tuning, &c);
  EmConfig def;
  auto near = [](double a, double b) { return std::abs(a - b) <= 0.005 + 1e-9; };
  bool same = near(c.r, def.r) && near(c.error_time, def.error_time) && near(c.forget_time, def.forget_time);
  md += "\nLowest summed inner score over both folds (error_time: the mean identified time): " + setting_text(c) +
        ". The library defaults (`EmConfig`: the scene node and `stylephase estimate`) are " +
        setting_text({def.r, def.error_time, def.forget_time}) +
        (same ? ": that setting (error_time rounded to 0.01 s).\n" : ": **not** that setting.\n");
  return md;
}

}  // namespace

std::string format_table(const TableOptions& opt, const TableResult& result,
                         const std::string& command) {
  const std::vector<TableRow>& rows = result.rows;
  std::string md;
  md += "# Estimation on real running data (leave-subjects-out)\n\n";
  md += "Produced by `" + command + "`; do not edit by hand.\n\n";
  md += "Data: `fukuchi2017_running` (20 runners x 2.5/3.5/4.5 m/s, 150 Hz). Runners are split in two "
        "folds by sorted name (even/odd); the model is learned (`stylephase learn` pipeline, phase 0 at `" +
        opt.event + "`) on one fold and the estimators run on the other, then the folds swap. The four IK-"
        "artefact trials named in the data README are kept out of learning but evaluated. Phase error is "
        "against the phase interpolated between `" + opt.event + "` events, in % of the gait cycle, after "
        "the first two cycles. `em` = style-phase EM estimator from joint angles alone; `afo` = adaptive "
        "frequency oscillator on `" + opt.base.afo_channel + "`, its phase offset taken from the model's "
        "fundamental (no ground truth); `time` = time-based estimator fed with the true heel strikes.\n\n";
  std::map<std::string, std::map<Method, Stats>> by;   // speed label -> method -> stats
  auto label = [](double v) { return v == 0.0 ? std::string("splice") : fmt("%.1f m/s", v); };
  for (const auto& r : rows) {
    for (const std::string& key : {label(r.speed), std::string("all trials")}) {
      if (key == "all trials" && r.speed == 0.0) continue;
      auto& s = by[key][r.method];
      s.rmse.push_back(r.acc.rmse_percent);
      s.pred.push_back(r.acc.pred_rmse_percent);
      s.conv.push_back(r.worst_converge);
    }
  }
  md += "## Summary\n\n| set | method | n | median RMSE [%] | max RMSE [%] | median " +
        fmt("%.0f", opt.predict * 1000) + " ms prediction RMSE [%] | worst time to < 10 % from " +
        std::to_string(opt.start_offsets) + " starting phases [s] |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [key, methods] : by)
    for (const auto& [m, s] : methods)
      md += "| " + key + " | " + method_name(m) + " | " + std::to_string(s.rmse.size()) + " | " +
            fmt("%.2f", median(s.rmse)) + " | " + fmt("%.2f", maximum(s.rmse)) + " | " +
            fmt("%.2f", median(s.pred)) + " | " +
            (m == Method::Time ? std::string("(event-fed)") : fmt("%.2f", maximum(s.conv))) + " |\n";
  // Goals of the issue against the EM estimator on all single-speed trials.
  const Stats& em = by["all trials"][Method::Em];
  const Stats& afo = by["all trials"][Method::Afo];
  int better = 0, n = 0;
  std::map<std::string, double> afo_of;
  for (const auto& r : rows)
    if (r.method == Method::Afo) afo_of[r.trial] = r.acc.rmse_percent;
  for (const auto& r : rows)
    if (r.method == Method::Em && r.speed != 0.0) ++n, better += r.acc.rmse_percent < afo_of[r.trial];
  auto verdict = [](bool ok) { return ok ? std::string("met") : std::string("**not met**"); };
  md += "\n## Goals (EM estimator, single-speed trials)\n\n| goal | measured | |\n|---|---|---|\n";
  md += "| median RMSE <= 1.2 % (aim 0.9 %) | " + fmt("%.2f %%", median(em.rmse)) + " | " +
        verdict(median(em.rmse) <= 1.2) + " |\n";
  md += "| no trial above 3.5 % | max " + fmt("%.2f %%", maximum(em.rmse)) + " | " +
        verdict(maximum(em.rmse) <= 3.5) + " |\n";
  md += "| " + fmt("%.0f", opt.predict * 1000) + " ms prediction <= 1.4 % (median) | " +
        fmt("%.2f %%", median(em.pred)) + " | " + verdict(median(em.pred) <= 1.4) + " |\n";
  md += "| < 10 % error within 1.5 s from any starting phase | worst " + fmt("%.2f s", maximum(em.conv)) +
        " | " + verdict(maximum(em.conv) <= 1.5) + " |\n";
  // "Better than the AFO on the same data": the AFO run on these trials (not the published AFO
  // figures of other data), compared on each statistic of the goals above; per trial as well.
  bool beats = median(em.rmse) < median(afo.rmse) && maximum(em.rmse) < maximum(afo.rmse) &&
               median(em.pred) < median(afo.pred) && maximum(em.conv) < maximum(afo.conv);
  md += "| better than the AFO on the same data (each statistic above) | median " + fmt("%.2f", median(em.rmse)) +
        " vs " + fmt("%.2f %%", median(afo.rmse)) + ", max " + fmt("%.2f", maximum(em.rmse)) + " vs " +
        fmt("%.2f %%", maximum(afo.rmse)) + ", prediction " + fmt("%.2f", median(em.pred)) + " vs " +
        fmt("%.2f %%", median(afo.pred)) + ", convergence " + fmt("%.2f", maximum(em.conv)) + " vs " +
        fmt("%.2f s", maximum(afo.conv)) + " | " + verdict(beats) + " |\n";
  md += "| per trial (stricter than the goal's text) | EM better on " + std::to_string(better) + " of " +
        std::to_string(n) + " trials | " + (better == n ? std::string("met") : std::string("not on every trial")) +
        " |\n";
  std::string losses;
  for (const auto& r : rows)
    if (r.method == Method::Em && r.speed != 0.0 && !(r.acc.rmse_percent < afo_of[r.trial]))
      losses += (losses.empty() ? "" : ", ") + r.trial + " (" + fmt("%.2f", r.acc.rmse_percent) + " vs " +
                fmt("%.2f; ", afo_of[r.trial]) + "EM mean error " + fmt("%+.2f %%)", r.acc.mean_percent);
  if (!losses.empty())
    md += "\nTrials where the AFO is as good or better: " + losses +
          ". The EM error there is an offset of the whole cycle (mean error close to the RMSE): the runner's "
          "joint pattern is shifted against its heel strike relative to the training runners.\n";
  md += tuning_section(opt, result.tuning);
  md += "\nLimits: this data set has runners only; a test on simulated humanoid walks (learn on 13, estimate "
        "the other 13) is described in estimation.md, not in this table. " +
        std::string(result.tuning.empty()
                        ? "The EM parameters were not tuned in this run (the values given on the command line or the "
                          "library defaults were used). "
                        : "The EM noise parameters were chosen by nested validation (above), so the held-out "
                          "runners did not influence that choice; the grid itself, the estimator's structure, J "
                          "and the parameters outside the grid (q, style pull, acquisition) were settled while "
                          "looking at results on this data set. ") +
        "`inf` = some starting phase never got below 10 % error.\n";
  md += "\nPublished figures for comparison: EKF with a data-driven model 4.8 %, adaptive oscillators about "
        "2.5-4.4 %, CNN estimators about 5 %.\n";
  md += "\n## Every trial\n\n`mean` = mean signed error (estimate ahead of the truth: > 0).\n\n"
        "| trial | method | RMSE [%] | mean [%] | max [%] | prediction RMSE [%] | converged (< 10 %) at [s] "
        "| worst from other starts [s] |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    md += "| " + r.trial + " | " + method_name(r.method) + " | " + fmt("%.2f", r.acc.rmse_percent) + " | " +
          fmt("%+.2f", r.acc.mean_percent) + " | " + fmt("%.1f", r.acc.max_percent) + " | " +
          fmt("%.2f", r.acc.pred_rmse_percent) + " | " +
          (r.acc.converge_time ? fmt("%.2f", *r.acc.converge_time) : std::string("never")) + " | " +
          (r.method == Method::Time ? std::string("-") : fmt("%.2f", r.worst_converge)) + " |\n";
  return md;
}

}  // namespace sp::estimation
