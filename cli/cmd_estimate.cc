// stylephase estimate --model MODEL DATA.csv -o OUT.csv [--method em|afo|time] [--predict S]
//                     [--Q q_phi,q_omega] [--R r] [--error-time s] [--lambda l] [--truth COLUMN] ...
// stylephase estimate --table DATA_DIR -o REPORT.md   (the leave-subjects-out real-data table)
// Runs an estimator over recorded joint angles and writes t,phase,omega,phase_pred,style_*.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/estimate_data.h"
#include "controllers/estimation/leave_out_table.h"
#include "controllers/estimation/phase_metrics.h"
#include "controllers/estimation/recorded_estimation.h"
#include "controllers/pattern/model_file.h"
#include "engine/io/atomic_file.h"
#include "engine/io/recorder.h"

namespace sp::cli {
namespace {

struct EstimateArgs {
  std::string model, data, output, method = "em", units, truth, table, afo_channel = "r_hip_flex";
  std::vector<double> Q;
  std::vector<std::string> columns;
  int styles = 0;
  double R = -1, lambda = -1, forget_time = -1, pull = -1, error_time = -1, predict = 0.0, from = -1.0;
  double omega0 = -1, phi0 = 0.0, gate = -1;
  bool no_acquire = false, no_tune = false;
};

bool write_text(const std::string& path, const std::string& text, std::string* err) {
  return io::write_file_atomic(path, text, err);
}

int fail(const std::string& msg, int code = 1) {
  std::fprintf(stderr, "stylephase estimate: %s\n", msg.c_str());
  return code;
}

bool output_is_an_input(const std::string& output, const std::vector<std::string>& inputs, std::string* err) {
  std::string in = io::input_named_by(output, inputs);
  if (in.empty()) return false;
  *err = "-o " + output + " is the input " + in + "; writing there would destroy it (choose another output)";
  return true;
}

bool apply_overrides(const EstimateArgs& a, estimation::RecordedOptions* ro, std::string* err) {
  auto m = estimation::parse_method(a.method);
  if (!m) {
    *err = "--method must be em, afo or time, not '" + a.method + "'";
    return false;
  }
  ro->method = *m;
  ro->predict = a.predict;
  ro->afo_channel = a.afo_channel;
  if (!a.Q.empty()) {
    if (a.Q.size() != 2) {
      *err = "--Q takes two values q_phi,q_omega [rad^2/s, rad^2/s^3]";
      return false;
    }
    ro->em.q_phi = a.Q[0];
    ro->em.q_omega = a.Q[1];
  }
  if (a.R >= 0) ro->em.r = a.R;
  if (a.error_time >= 0) ro->em.error_time = a.error_time;
  if (a.lambda >= 0) ro->em.lambda = a.lambda;
  if (a.forget_time > 0) ro->em.forget_time = a.forget_time;
  if (a.pull >= 0) ro->em.style_pull = a.pull;
  if (a.omega0 > 0) {
    ro->em.omega0 = ro->afo.omega0 = a.omega0;
    ro->em.omega0_from_model = ro->afo_omega0_from_model = false;
  }
  ro->em.phi0 = a.phi0;
  if (a.gate >= 0) ro->em.gate_sigma = a.gate;
  ro->em.acquire = !a.no_acquire;
  return true;
}

int run_table(const EstimateArgs& a, const std::string& command) {
  estimation::TableOptions opt;
  opt.data_dir = a.table;
  opt.predict = a.predict > 0 ? a.predict : 0.1;
  opt.styles = a.styles;
  if (!a.columns.empty()) opt.columns = a.columns;
  std::string err;
  if (!apply_overrides(a, &opt.base, &err)) return fail(err, 2);
  opt.base.predict = opt.predict;
  // Values given on the command line are used as given: no nested choice.
  opt.tune = !a.no_tune && a.R < 0 && a.error_time < 0 && a.forget_time <= 0 && a.lambda < 0;
  if (!a.output.empty() && output_is_an_input(a.output, {a.table}, &err)) return fail(err, 2);
  estimation::TableResult result;
  auto log = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
  if (!estimation::run_leave_out_table(opt, &result, &err, log)) return fail(err);
  std::string md = estimation::format_table(opt, result, command);
  if (a.output.empty()) {
    std::fputs(md.c_str(), stdout);
  } else if (!write_text(a.output, md, &err)) {
    return fail(err);
  }
  return 0;
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::fprintf(stderr, "stylephase estimate: warning: %s\n", w.c_str());
}

// Where row i of the data is, for messages: "DATA.csv:LINE (t = T s)".
std::string row_at(const pattern::Sequence& seq, int i) {
  std::string s = seq.source;
  if (i >= 0 && i < static_cast<int>(seq.lines.size())) s += ":" + std::to_string(seq.lines[i]);
  return s + " (t = " + std::to_string(i * seq.dt) + " s)";
}

void report_rejections(const pattern::Sequence& seq, const estimation::RecordedEstimate& est) {
  const size_t n = est.rejected.size();
  for (size_t k = 0; k < n && k < 5; ++k)
    std::fprintf(stderr,
                 "stylephase estimate: warning: %s: sample rejected as an outlier (its innovation is "
                 "far outside the model's prediction: gate %.1f); the estimate only predicts there\n",
                 row_at(seq, est.rejected[k]).c_str(), est.gate);
  if (n > 5)
    std::fprintf(stderr, "stylephase estimate: warning: %s: %zu samples rejected as outliers in all\n",
                 seq.source.c_str(), n);
  for (int r : est.reacquired)
    std::fprintf(stderr,
                 "stylephase estimate: warning: %s: re-acquired the phase after a run of rejected samples "
                 "(the data changed, not a glitch?)\n",
                 row_at(seq, r).c_str());
}

// Writes t,phase,omega,phase_pred[,style_*] row by row into the temporary file (no copy of
// the whole table in memory); %.10g like the stream it replaces.
bool write_estimate(const std::string& path, const estimation::RecordedEstimate& est, int styles,
                    std::string* err) {
  return io::write_file_atomic(
      path,
      [&](std::FILE* f) {
        std::string line = "t,phase,omega,phase_pred";
        for (int j = 0; j < styles; ++j) line += ",style_" + std::to_string(j + 1);
        line += '\n';
        if (std::fwrite(line.data(), 1, line.size(), f) != line.size()) return false;
        char buf[32];
        auto put = [&](double v, char sep) {
          auto r = std::to_chars(buf, buf + sizeof buf - 1, v, std::chars_format::general, 10);
          *r.ptr++ = sep;
          line.append(buf, r.ptr);
        };
        for (size_t i = 0; i < est.t.size(); ++i) {
          line.clear();
          put(est.t[i], ',');
          put(io::wrap_phase(est.phase[i]), ',');
          put(est.omega[i], ',');
          put(io::wrap_phase(est.phase_pred[i]), styles ? ',' : '\n');
          for (int j = 0; j < styles; ++j) put(est.style(static_cast<long>(i), j), j + 1 < styles ? ',' : '\n');
          if (std::fwrite(line.data(), 1, line.size(), f) != line.size()) return false;
        }
        return true;
      },
      err);
}

int run_estimate(const EstimateArgs& a) {
  if (a.model.empty() || a.data.empty() || a.output.empty())
    return fail("needs --model MODEL, DATA.csv and -o OUT.csv (or --table DIR)", 2);
  std::string err;
  if (output_is_an_input(a.output, {a.data, a.model}, &err)) return fail(err, 2);
  estimation::RecordedOptions ro;
  if (!apply_overrides(a, &ro, &err)) return fail(err, 2);
  auto model = pattern::load_model(a.model, &err);
  if (!model) return fail(err);
  EstimatedData d;
  const bool ok = estimate_data(*model, a.model, a.data, a.units, a.truth, ro, a.from, &d, &err);
  if (d.loaded) print_warnings(d.seq.warnings);
  if (!ok) return fail(err);
  const pattern::Sequence& seq = d.seq;
  const estimation::RecordedEstimate& est = d.est;
  const estimation::RecordedAccuracy& acc = d.acc;
  const bool styles = ro.method == estimation::Method::Em;
  if (!write_estimate(a.output, est, styles ? model->styles() : 0, &err)) return fail(err);
  report_rejections(seq, est);
  if (est.omega_at_guard > static_cast<int>(est.t.size()) / 10)
    std::fprintf(stderr,
                 "stylephase estimate: warning: %s: the estimated frequency sat on the guard band "
                 "for %d of %zu samples: the data's frequency is outside the range the estimator "
                 "accepts (omega in [%.2f, %.2f] rad/s)\n",
                 a.data.c_str(), est.omega_at_guard, est.t.size(), ro.em.omega_min, ro.em.omega_max);
  if (auto range = estimation::training_frequency_range(*model)) {
    double w = estimation::median_omega(est, 2.0);
    if (std::isfinite(w) && (w < 0.7 * range->first || w > 1.4 * range->second))
      std::fprintf(stderr,
                   "stylephase estimate: warning: %s: the estimated frequency (median %.2f rad/s) is "
                   "outside the range the model %s was learned on (%.2f to %.2f rad/s); expect "
                   "larger phase errors\n",
                   a.data.c_str(), w, a.model.c_str(), range->first, range->second);
  }
  if (!a.truth.empty()) {
    if (acc.skipped_cycles > 0)
      std::fprintf(stderr,
                   "stylephase estimate: warning: %s: %d cycles between '%s' events are off the median "
                   "interval by more than 40 %% (a missed or extra event) and are left out of the RMSE\n",
                   a.data.c_str(), acc.skipped_cycles, a.truth.c_str());
    std::printf("%s: %s: phase RMSE %.3f %% of the gait cycle after %.2f s (%d samples), max %.2f %%\n",
                a.data.c_str(), a.method.c_str(), acc.rmse_percent, acc.from, acc.samples, acc.max_percent);
    if (a.predict > 0)
      std::printf("%s: %s: predicted phase (%.0f ms) RMSE %.3f %%\n", a.data.c_str(), a.method.c_str(),
                  a.predict * 1000, acc.pred_rmse_percent);
    if (acc.converge_time)
      std::printf("%s: %s: converged (error < 10 %% from then on) at %.3f s\n", a.data.c_str(),
                  a.method.c_str(), *acc.converge_time);
    else
      std::printf("%s: %s: did not converge (error < 10 %%)\n", a.data.c_str(), a.method.c_str());
  }
  return 0;
}

}  // namespace

void add_estimate_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("estimate", "estimate phase, frequency and style from recorded joint angles");
  auto a = std::make_shared<EstimateArgs>();
  sub->add_option("data", a->data, "CSV: a time column, then the model's channels");
  sub->add_option("--model", a->model, "pattern model file (stylephase learn)");
  sub->add_option("-o,--output", a->output, "output CSV (or the report with --table)");
  sub->add_option("--method", a->method, "em | afo | time (time uses the --truth events)")
      ->check(CLI::IsMember({"em", "afo", "time"}));
  sub->add_option("--predict", a->predict, "prediction horizon [s] for phase_pred")->check(number_in(0, 10));
  sub->add_option("--Q", a->Q, "q_phi,q_omega: process noise densities [rad^2/s, rad^2/s^3]")
      ->delimiter(',')
      ->check(number_in(0, 1e6));
  sub->add_option("--R", a->R, "observation noise density [rad^2 s] (default 0.3)")->check(number_in(1e-9, 1e6));
  sub->add_option("--error-time", a->error_time,
                  "correlation time of the model error [s] (default 0.08; 0: white, the paper's R)")
      ->check(number_in(0, 10));
  sub->add_option("--lambda", a->lambda, "forgetting factor per sample (overrides --forget-time)")
      ->check(number_in(0, 1, true));
  sub->add_option("--forget-time", a->forget_time, "forgetting time constant [s] (default 0.3)")
      ->check(number_in(1e-4, 1e4));
  sub->add_option("--style-pull", a->pull, "pull of the style toward the mean style (default 0.1)")
      ->check(number_in(0, 1e6));
  sub->add_option("--initial-omega", a->omega0,
                  "initial phase velocity [rad/s] (default: the middle of the model's training range)")
      ->check(number_in(estimation::EmConfig{}.omega_min, estimation::EmConfig{}.omega_max));
  sub->add_option("--initial-phase", a->phi0, "initial phase [rad] (used with --no-acquire)")
      ->check(number_in(-1e6, 1e6));
  sub->add_flag("--no-acquire", a->no_acquire, "no global phase search / re-lock");
  sub->add_option("--gate", a->gate,
                  "outlier gate [standard deviations of the innovation statistic] (default 6; 0: off)")
      ->check(number_in(0, 100));
  sub->add_option("--units", a->units, "deg | rad, when the file does not state them")
      ->check(CLI::IsMember({"deg", "rad"}));
  sub->add_option("--truth", a->truth, "event (heel-strike) column: print the phase RMSE");
  sub->add_option("--from", a->from, "start of the RMSE [s] (default: after the first two cycles)")
      ->check(number_in(0, 1e9));
  sub->add_option("--afo-channel", a->afo_channel, "channel the AFO follows (default r_hip_flex)");
  sub->add_option("--table", a->table, "real-data folder: write the leave-subjects-out table");
  sub->add_option("--styles", a->styles, "with --table: J of the learned models (default: 98 % energy)")
      ->check(CLI::Range(1, 100));
  sub->add_flag("--no-tune", a->no_tune,
                "with --table: no nested choice of r, error_time, forget_time (use the defaults)");
  sub->add_option("--columns", a->columns, "with --table: model channels (default: the 13 joint angles)")
      ->delimiter(',');
  sub->callback([a, exit_code, &app] {
    try {
      if (!a->table.empty()) {
        std::string cmd = "stylephase estimate --table " + a->table;
        if (a->styles > 0) cmd += " --styles " + std::to_string(a->styles);
        for (size_t i = 0; i < a->columns.size(); ++i) cmd += (i ? "," : " --columns ") + a->columns[i];
        if (a->no_tune) cmd += " --no-tune";
        auto num = [](double v) {
          std::ostringstream o;
          o << v;
          return o.str();
        };
        if (a->R >= 0) cmd += " --R " + num(a->R);
        if (a->error_time >= 0) cmd += " --error-time " + num(a->error_time);
        if (a->forget_time > 0) cmd += " --forget-time " + num(a->forget_time);
        if (a->lambda >= 0) cmd += " --lambda " + num(a->lambda);
        if (a->gate >= 0) cmd += " --gate " + num(a->gate);
        if (!a->output.empty()) cmd += " -o " + a->output;
        *exit_code = run_table(*a, cmd);
      } else {
        *exit_code = run_estimate(*a);
      }
    } catch (const std::bad_alloc&) {
      *exit_code = fail("out of memory reading or estimating " + (a->table.empty() ? a->data : a->table) +
                        " (a recording of L rows and D channels needs about 8 (2 D + J + 4) L bytes)");
    } catch (const std::exception& e) {
      *exit_code = fail(e.what());
    }
    (void)app;
  });
}

}  // namespace sp::cli
