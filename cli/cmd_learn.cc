// stylephase learn DATA... -o MODEL [--energy 0.98 | --styles J] [--columns a,b,...]
//                  [--event COLUMN] [--units deg|rad] [--holdout-groups REGEX]
// Learns the style-phase observation model from demonstrations and writes a model file;
// with --holdout-groups, evaluates leave-one-group-out reconstruction instead.
#include <cmath>
#include <cstdio>
#include <regex>
#include <filesystem>
#include <new>
#include <numbers>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "controllers/pattern/holdout.h"
#include "controllers/pattern/learn.h"
#include "controllers/pattern/model_file.h"
#include "engine/io/atomic_file.h"

namespace sp::cli {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct LearnArgs {
  std::vector<std::string> data;
  std::string output;
  std::string holdout;  // regex naming the group in each file name
  pattern::LearnOptions opt;
};

std::string base_name(const std::string& p) { return std::filesystem::path(p).filename().string(); }

void print_report(const pattern::LearnReport& r, const std::vector<pattern::Sequence>& data,
                  const pattern::LearnOptions& opt) {
  std::printf("%zu sequences, %zu channels, C = %d phases per cycle, phase 0 %s\n", data.size(),
              data[0].columns.size(), r.samples,
              opt.event_column.empty() ? "by cross-correlation with the shortest-period sequence"
                                       : ("at the first event of '" + opt.event_column + "'").c_str());
  std::vector<bool> still = pattern::constant_channels(data[0]);  // in every demonstration
  for (const auto& s : data) {
    const std::vector<bool> c = pattern::constant_channels(s);
    for (size_t k = 0; k < still.size(); ++k) still[k] = still[k] && c[k];
  }
  std::vector<std::string> held;
  for (size_t k = 0; k < still.size(); ++k)
    if (still[k]) held.push_back(data[0].columns[k]);
  if (!held.empty()) {
    std::printf("held still in every demonstration (kept, the pattern holds them):");
    for (const auto& h : held) std::printf(" %s", h.c_str());
    std::printf("\n");
  }
  std::printf("\n%-28s %10s %10s %10s %12s\n", "sequence", "period", "period", "offset", "rmse");
  std::printf("%-28s %10s %10s %10s %12s\n", "", "[samples]", "[s]", "[samples]", "[deg]");
  for (size_t s = 0; s < r.sequences.size(); ++s) {
    const auto& q = r.sequences[s];
    std::printf("%-28s %10.3f %10.4f %10.2f %12.4f%s\n", base_name(q.source).c_str(), q.period_samples,
                q.period_s, q.offset_samples, q.rmse * kDeg,
                static_cast<int>(s) == r.reference ? "  (reference b)" : "");
  }
  std::printf("\nJ = %d styles keep %.3f %% of the energy (sum of squared singular values; mean not removed)\n",
              r.styles, 100.0 * r.energy_kept);
  std::printf("%-10s %12s %14s\n", "component", "energy [%]", "cumulative [%]");
  double acc = 0.0;
  for (int k = 0; k < r.energy.size() && k < std::max(r.styles + 3, 8); ++k) {
    acc += r.energy[k];
    std::printf("%-10d %12.5f %14.5f%s\n", k + 1, 100.0 * r.energy[k], 100.0 * acc, k < r.styles ? "  kept" : "");
  }
  std::printf("\n%-6s %14s %12s %14s %14s %8s\n", "basis", "b1", "b2", "b3", "log ML", "evals");
  for (size_t j = 0; j < r.hyper.size(); ++j) {
    const auto& h = r.hyper[j];
    std::printf("%-6zu %14.6g %12.6g %14.6g %14.6g %8d\n", j + 1, h.hyper.b1, h.hyper.b2, h.hyper.b3,
                h.log_ml, h.evaluations);
  }
}

// Leave-one-group-out: per group, J and energy of the model without it and the RMSE [deg]
// of each of its sequences with the best-fitting style.
int run_holdout(const LearnArgs& a, const std::vector<pattern::Sequence>& data) {
  std::string err;
  std::regex re;
  try {
    re = std::regex(a.holdout);
  } catch (const std::regex_error& e) {
    std::fprintf(stderr, "stylephase learn: --holdout-groups '%s' is not a valid regex: %s\n", a.holdout.c_str(), e.what());
    return 2;
  }
  std::vector<std::string> groups;
  std::vector<pattern::HoldoutGroup> out;
  if (!pattern::group_sequences(data, re, &groups, &err) ||
      !pattern::leave_one_group_out(data, groups, a.opt, &out, &err)) {
    std::fprintf(stderr, "stylephase learn: %s\n", err.c_str());
    return 1;
  }
  std::printf("leave-one-group-out over %zu groups; RMSE over all samples of each held-out sequence, "
              "best-fitting style, phase %s\n", out.size(),
              a.opt.event_column.empty() ? "from the period and the model's mean cycle"
                                         : ("linear between events of '" + a.opt.event_column + "'").c_str());
  std::printf("%-12s %4s %10s  %-24s %14s %14s\n", "group", "J", "energy[%]", "sequence", "held out[deg]", "in train[deg]");
  double sq = 0, sq_own = 0;
  int n = 0;
  for (const auto& g : out)
    for (size_t i = 0; i < g.sources.size(); ++i) {
      std::printf("%-12s %4d %10.3f  %-24s %14.3f %14.3f\n", g.group.c_str(), g.styles, 100 * g.energy_kept,
                  base_name(g.sources[i]).c_str(), g.rmse[i] * kDeg, g.rmse_own[i] * kDeg);
      sq += g.rmse[i] * g.rmse[i];
      sq_own += g.rmse_own[i] * g.rmse_own[i];
      ++n;
    }
  std::printf("\nall %d held-out sequences: RMSE %.3f deg (%.3f deg when the group is in the training set)\n", n,
              std::sqrt(sq / n) * kDeg, std::sqrt(sq_own / n) * kDeg);
  return 0;
}

void warn(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::fprintf(stderr, "stylephase learn: warning: %s\n", w.c_str());
}

void run_learn(const LearnArgs& a, int* exit_code) {
  std::string err;
  if (!a.output.empty()) {
    std::string in = io::input_named_by(a.output, a.data);
    if (!in.empty()) {
      std::fprintf(stderr, "stylephase learn: -o %s is the input %s; writing there would destroy it "
                   "(choose another output)\n", a.output.c_str(), in.c_str());
      *exit_code = 2;
      return;
    }
  }
  std::vector<pattern::Sequence> data;
  if (!pattern::load_sequences(a.data, a.opt, &data, &err)) {
    std::fprintf(stderr, "stylephase learn: %s\n", err.c_str());
    *exit_code = 1;
    return;
  }
  for (const auto& s : data) warn(s.warnings);
  if (a.opt.styles > static_cast<int>(data.size())) {
    std::fprintf(stderr, "stylephase learn: --styles %d asks for more styles than the %zu demonstrations "
                 "can give (at most one per demonstration)\n", a.opt.styles, data.size());
    *exit_code = 2;
    return;
  }
  if (!a.holdout.empty()) {
    *exit_code = run_holdout(a, data);
    return;
  }
  if (a.output.empty()) {
    std::fprintf(stderr, "stylephase learn: -o MODEL is required (or --holdout-groups REGEX)\n");
    *exit_code = 2;
    return;
  }
  pattern::LearnReport report;
  auto model = pattern::learn(data, a.opt, &report, &err);
  if (!model) {
    std::fprintf(stderr, "stylephase learn: %s\n", err.c_str());
    *exit_code = 1;
    return;
  }
  warn(report.warnings);
  print_report(report, data, a.opt);
  if (!pattern::save_model(*model, a.output, &err)) {
    std::fprintf(stderr, "stylephase learn: %s\n", err.c_str());
    *exit_code = 1;
    return;
  }
  std::printf("\nwrote %s\n", a.output.c_str());
  *exit_code = 0;
}

}  // namespace

void add_learn_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<LearnArgs>();
  auto* sub = app.add_subcommand("learn", "Learn the style-phase observation model from demonstrations");
  sub->add_option("data", args->data, "demonstration CSV files (time column, then joint columns) or run directories")
      ->required();
  sub->add_option("-o,--output", args->output, "model file to write");
  sub->add_option("--holdout-groups", args->holdout,
                  "evaluate leave-one-group-out instead of writing a model; the group of a file is "
                  "the first match of this regex in its name (e.g. 'RBDS[0-9]+')");
  auto* energy = sub->add_option("--energy", args->opt.energy, "share of squared singular values to keep (default 0.98)")
                     ->check(number_in(0, 1.0, true));
  sub->add_option("--styles", args->opt.styles, "number of styles J (instead of --energy)")
      ->check(CLI::Range(1, 1000))
      ->excludes(energy);
  sub->add_option("--columns", args->opt.columns, "joint columns to use, comma-separated")->delimiter(',');
  sub->add_option("--event", args->opt.event_column, "event column (e.g. r_hs): phase 0 at its first event");
  sub->add_option("--units", args->opt.units, "units of the joint columns when the file does not say")
      ->check(CLI::IsMember({"deg", "rad"}));
  sub->add_option("--samples", args->opt.samples, "phases per cycle C (default: the shortest period)")
      ->check(CLI::Range(8, pattern::LearnOptions::kMaxSamples));
  sub->add_option("--restarts", args->opt.restarts, "GP hyperparameter restarts (default 4)")->check(CLI::Range(0, 100));
  sub->add_flag("--average-cycles", args->opt.average_cycles,
                "average every whole period of a sequence instead of taking one (extension of Eq. 20)");
  sub->add_option("--table-points", args->opt.table_points, "phases of the fast table (default 1024)")
      ->check(CLI::Range(4, 1 << 20));
  sub->callback([args, exit_code] {
    try {
      run_learn(*args, exit_code);
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr,
                   "stylephase learn: out of memory reading or learning the demonstrations (a recording "
                   "of L rows and D channels needs about 8 (D + 2) L bytes while it is read)\n");
      *exit_code = 1;
    }
  });
}

}  // namespace sp::cli
