// stylephase learn DATA... -o MODEL [--energy 0.98 | --styles J] [--columns a,b,...]
//                  [--event COLUMN] [--units deg|rad]
// Learns the style-phase observation model from demonstrations and writes a model file.
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "controllers/pattern/learn.h"
#include "controllers/pattern/model_file.h"

namespace sp::cli {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct LearnArgs {
  std::vector<std::string> data;
  std::string output;
  pattern::LearnOptions opt;
};

std::string base_name(const std::string& p) { return std::filesystem::path(p).filename().string(); }

void print_report(const pattern::LearnReport& r, const std::vector<pattern::Sequence>& data,
                  const pattern::LearnOptions& opt) {
  std::printf("%zu sequences, %zu channels, C = %d phases per cycle, phase 0 %s\n", data.size(),
              data[0].columns.size(), r.samples,
              opt.event_column.empty() ? "by cross-correlation with the shortest-period sequence"
                                       : ("at the first event of '" + opt.event_column + "'").c_str());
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

void run_learn(const LearnArgs& a, int* exit_code) {
  std::string err;
  std::vector<pattern::Sequence> data;
  if (!pattern::load_sequences(a.data, a.opt, &data, &err)) {
    std::fprintf(stderr, "stylephase learn: %s\n", err.c_str());
    *exit_code = 1;
    return;
  }
  pattern::LearnReport report;
  auto model = pattern::learn(data, a.opt, &report, &err);
  if (!model) {
    std::fprintf(stderr, "stylephase learn: %s\n", err.c_str());
    *exit_code = 1;
    return;
  }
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
  sub->add_option("-o,--output", args->output, "model file to write")->required();
  auto* energy = sub->add_option("--energy", args->opt.energy, "share of squared singular values to keep (default 0.98)")
                     ->check(CLI::Range(1e-9, 1.0));
  sub->add_option("--styles", args->opt.styles, "number of styles J (instead of --energy)")
      ->check(CLI::PositiveNumber)
      ->excludes(energy);
  sub->add_option("--columns", args->opt.columns, "joint columns to use, comma-separated")->delimiter(',');
  sub->add_option("--event", args->opt.event_column, "event column (e.g. r_hs): phase 0 at its first event");
  sub->add_option("--units", args->opt.units, "units of the joint columns when the file does not say")
      ->check(CLI::IsMember({"deg", "rad"}));
  sub->add_option("--samples", args->opt.samples, "phases per cycle C (default: the shortest period)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--restarts", args->opt.restarts, "GP hyperparameter restarts (default 4)")->check(CLI::NonNegativeNumber);
  sub->add_option("--table-points", args->opt.table_points, "phases of the fast table (default 1024)")
      ->check(CLI::Range(4, 1 << 20));
  sub->callback([args, exit_code] { run_learn(*args, exit_code); });
}

}  // namespace sp::cli
