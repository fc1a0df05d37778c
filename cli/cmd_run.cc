// stylephase run FILE [-o DIR] [--set NAME=VALUE]... [--sweep NAME=V1,V2,...]... [-j N]
// Checks the scene, compiles it, runs it and writes the run directory. With sweeps (the
// experiment's `sweep` lines or --sweep), every point runs into DIR/<point>/ and DIR/sweep.json
// and DIR/sweep.csv list them; cli/sweep.cc runs the points (docs/batch.md).
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli/commands.h"
#include "cli/scene_loading.h"
#include "cli/sweep.h"

namespace sp::cli {
namespace {

struct RunOptions {
  SweepArgs sweep;
  std::string out;
  bool no_sweep = false;
  bool quiet = false;
  long point = -1;          ///< --point K: run only sweep point K (0-based)
  bool list_points = false; ///< --list-points: print the sweep points and exit
  int jobs = 1;             ///< -j N: points at once
  bool force = false;       ///< --force: rerun points whose results would be reused
  bool array_task = false;  ///< --array-task: the points of Slurm array task $SLURM_ARRAY_TASK_ID
  long per_task = 1;        ///< --per-task P: points per array task
  bool collect = false;     ///< --collect: run nothing, write sweep.json/csv of what is there
  RunIntoOptions run;       ///< --format, --flush-every, --checkpoint-every
  std::string resume;       ///< --resume DIR
};

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "stylephase run: error: %s\n", msg.c_str());
  return 2;
}

int summarize(const RunOptions& o, const Grid& grid, const ExecResult& r, bool wrote) {
  size_t n[5] = {0, 0, 0, 0, 0};
  std::string missing;
  for (const auto& rec : r.records)
    for (size_t k = 0; k < 5; ++k)
      if (rec.outcome == batch::kOutcomes[k]) {
        ++n[k];
        if (k >= 3) missing += (missing.empty() ? "" : ",") + std::to_string(rec.point);
      }
  if (!o.quiet || !missing.empty()) {
    std::printf("%s: %zu points: %zu completed, %zu fell, %zu diverged, %zu failed, %zu missing%s\n",
                o.out.c_str(), r.records.size(), n[0], n[1], n[2], n[3], n[4],
                wrote ? "; wrote sweep.json and sweep.csv" : "");
    if (!missing.empty())
      std::printf("%s: not done: point%s %s; `stylephase status %s` lists them; the same command runs them again\n",
                  o.out.c_str(), missing.find(',') == std::string::npos ? "" : "s", missing.c_str(), o.out.c_str());
  }
  (void)grid;
  return r.exit_code();
}

int run_command(RunOptions o) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach logs as they happen
  if (!load_plugins(o.sweep.plugins)) return 2;
  if (!o.resume.empty()) {   // continue a single run from its last checkpoint (docs/long-runs.md)
    if (!o.sweep.file.empty() || !o.sweep.sets.empty() || !o.sweep.sweeps.empty() || !o.out.empty())
      return usage_error("--resume DIR takes the scene, --set list and options from DIR/checkpoint.bin: give no FILE, -o, --set or --sweep");
    std::string file, err;
    std::vector<std::string> sets;
    RunIntoOptions ro;
    if (!checkpointed_run(o.resume, &file, &sets, &ro, &err)) {
      std::fprintf(stderr, "stylephase run: error: %s (nothing to resume)\n", err.c_str());
      return 1;
    }
    return run_into(file, sets, o.resume, o.quiet, nullptr, ro);
  }
  if (o.sweep.file.empty()) return usage_error("a scene FILE is required (or --resume DIR)");
  if (o.run.checkpoint_every < 0) return usage_error("--checkpoint-every expects a number of seconds >= 0");
  if (o.run.checkpoint_every > 0 && o.run.format != "csv")
    return usage_error("--checkpoint-every: checkpoints are written for runs that write signals.csv (--format csv)");
  if (o.out.empty()) o.out = "runs/" + std::filesystem::path(o.sweep.file).stem().string();
  if (o.jobs < 1) return usage_error("-j expects a number of processes >= 1");
  if (!(o.run.flush_every > 0)) return usage_error("--flush-every expects a positive number of seconds");
  if (o.no_sweep) {
    if (o.point >= 0 || o.list_points || o.array_task || o.collect || !o.sweep.sweeps.empty())
      return usage_error("--no-sweep cannot be used with --point, --list-points, --array-task, --collect or --sweep");
    auto first = load_scene_only(o.sweep.file, o.sweep.sets);
    if (!first.scene) return first.exit_code;
    if (!check_writable(o.out, "run")) return 1;
    return run_into(o.sweep.file, o.sweep.sets, o.out, o.quiet, nullptr, o.run);
  }
  int code = 0;
  auto grid = build_grid(o.sweep, &code);
  if (!grid) {
    if (code == 1) std::fprintf(stderr, "stylephase run: nothing was run\n");
    return code;
  }
  const long n = long(grid->points.size());
  if (n == 0) {
    if (o.point >= 0 || o.list_points || o.array_task || o.collect)
      return usage_error(std::string(o.list_points ? "--list-points" : o.point >= 0 ? "--point" : o.collect ? "--collect" : "--array-task") +
                         ": the experiment of " + o.sweep.file + " has no sweep");
    if (!check_writable(o.out, "run")) return 1;
    return run_into(o.sweep.file, o.sweep.sets, o.out, o.quiet, nullptr, o.run);
  }
  if (o.list_points) {
    for (const auto& p : grid->points) std::printf("%ld\t%s\t%s/%s\n", p.index, p.name.c_str(), o.out.c_str(), p.dir.c_str());
    return 0;
  }
  if (int(o.point >= 0) + int(o.array_task) + int(o.collect) > 1)
    return usage_error("use one of --point, --array-task and --collect");
  std::vector<long> which;
  if (o.point >= 0) {
    if (o.point >= n)
      return usage_error("--point " + std::to_string(o.point) + ": the sweep of " + o.sweep.file + " has " +
                         std::to_string(n) + " points (0 to " + std::to_string(n - 1) + ")");
    which.push_back(o.point);
  } else if (o.array_task) {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    char* end = nullptr;
    long task = id ? std::strtol(id, &end, 10) : -1;
    if (!id || *end || task < 0) return usage_error("--array-task: SLURM_ARRAY_TASK_ID is not set to a task number");
    if (o.per_task < 1) return usage_error("--per-task expects a number >= 1");
    const long tasks = (n + o.per_task - 1) / o.per_task;
    if (task >= tasks)
      return usage_error("--array-task: task " + std::to_string(task) + " has no points (" + std::to_string(n) +
                         " points, " + std::to_string(o.per_task) + " per task: tasks 0 to " + std::to_string(tasks - 1) + ")");
    for (long k = task * o.per_task; k < std::min(n, (task + 1) * o.per_task); ++k) which.push_back(k);
  } else {
    for (long k = 0; k < n; ++k) which.push_back(k);
  }
  const bool whole = o.point < 0 && !o.array_task;
  ExecOptions eo;
  eo.out = o.out;
  eo.jobs = o.jobs;
  eo.force = o.force;
  eo.quiet = o.quiet;
  eo.collect_only = o.collect;
  eo.run = o.run;
  ExecResult r;
  if (!run_sweep(o.sweep, *grid, which, whole, o.per_task, eo, &r)) return 1;
  return summarize(o, *grid, r, whole);
}

}  // namespace

void add_sweep_options(CLI::App* sub, SweepArgs* a) {
  sub->add_option("file", a->file, "scene file (.sps)")->required();
  sub->add_option("--set", a->sets, "override NAME=VALUE, checked like the scene file")->allow_extra_args(false);
  sub->add_option("--sweep", a->sweeps,
                  "sweep NAME=V1,V2,... (a unit after the last value applies to all: k_h=10,30,100/s); "
                  "replaces the scene's sweep of NAME")
      ->allow_extra_args(false);
  sub->add_option("--plugin", a->plugins, "load an oscillator plugin (shared library)")->allow_extra_args(false);
}

void add_run_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("run", "Check, compile and run a scene; write its run directory");
  auto opts = std::make_shared<RunOptions>();
  add_sweep_options(sub, &opts->sweep);
  sub->add_option("-o,--out", opts->out, "run directory (default runs/<scene name>)");
  sub->add_flag("--no-sweep", opts->no_sweep, "ignore the experiment's sweeps: one run");
  sub->add_flag("-q,--quiet", opts->quiet, "print errors only");
  sub->add_option("-j,--jobs", opts->jobs, "run this many sweep points at once (processes)");
  sub->add_flag("--force", opts->force, "rerun sweep points even when a result with the same inputs exists");
  sub->add_option("--point", opts->point,
                  "run only sweep point K (0-based, see --list-points); reused if done with the same inputs")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--array-task", opts->array_task,
                "run the points of Slurm array task $SLURM_ARRAY_TASK_ID (--per-task points each)");
  sub->add_option("--per-task", opts->per_task, "points per array task (with --array-task)")->check(CLI::PositiveNumber);
  sub->add_flag("--collect", opts->collect,
                "run nothing: write sweep.json and sweep.csv from the points done (the rest: missing)");
  sub->add_flag("--list-points", opts->list_points, "print the sweep's points (index, name, directory) and exit");
  sub->add_option("--format", opts->run.format, "signals file: csv (signals.csv, the default) or hdf5 (signals.h5)")
      ->check(CLI::IsMember({"csv", "hdf5"}));
  sub->add_option("--flush-every", opts->run.flush_every,
                  "seconds of simulated time between chunks of rows streamed to disk (default 1)");
  sub->add_option("--checkpoint-every", opts->run.checkpoint_every,
                  "save the whole run state to DIR/checkpoint.bin every this many seconds of simulated time "
                  "(a stopped run saves one anyway); --resume DIR continues from it");
  sub->add_option("--resume", opts->resume, "continue the run in DIR from its last checkpoint (same scene, same build)");
  sub->get_option("file")->required(false);
  sub->callback([opts, exit_code] { *exit_code = run_command(*opts); });
}

}  // namespace sp::cli
