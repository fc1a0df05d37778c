// stylephase submit SCENE -o DIR --slurm [--per-task P] [...] [-- SBATCH_ARGS]
// Checks every point of the sweep, writes DIR/slurm/array.sh (each array task runs P points:
// `stylephase run ... --array-task --per-task P`) and DIR/slurm/collect.sh (`run --collect`),
// submits the array for the tasks whose points are not done and the collecting job with
// `--dependency=afterany:<array>`, and records both in DIR/slurm/submit.json for `status`.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/scene_loading.h"
#include "cli/slurm.h"
#include "cli/sweep.h"
#include "engine/io/atomic_file.h"

namespace sp::cli {
namespace {

struct SubmitOptions {
  SweepArgs sweep;
  std::string out;
  bool slurm = false;
  long per_task = 0;       ///< 0: chosen from the time per point
  double task_seconds = 10;  ///< target work per task: ~10x the scheduler's start-up of a task
  bool force = false;
  bool dry_run = false;
  std::vector<std::string> sbatch_args;
};

int fail(const std::string& msg, int code = 1) {
  std::fprintf(stderr, "stylephase submit: error: %s\n", msg.c_str());
  return code;
}

// Seconds and MB per point: the median of the points already done in DIR, or else a probe:
// point 0 run here for a short simulated time (`experiment.duration` overridden), scaled up.
bool time_per_point(const SubmitOptions& o, const Grid& g, double* seconds, double* mb, std::string* how) {
  std::vector<double> w;
  for (const auto& p : g.points) {
    PointState st = point_state(o.out, p);
    if (st.state == "done" && st.record.wall_s > 0) {
      w.push_back(st.record.wall_s);
      *mb = std::max(*mb, st.record.max_rss_mb);
    }
  }
  if (!w.empty()) {
    std::sort(w.begin(), w.end());
    *seconds = w[w.size() / 2];
    *how = "median of the " + std::to_string(w.size()) + " points done";
    return true;
  }
  auto loaded = load_scene_only(o.sweep.file, g.points[0].sets);
  if (!loaded.scene) return false;
  const double duration = loaded.scene->experiment.duration;
  const double probe = std::min(duration, std::max(1.0, 1000 * loaded.scene->experiment.step));
  char setv[64];
  std::snprintf(setv, sizeof setv, "experiment.duration=%.9g s", probe);
  std::vector<std::string> sets;
  for (const auto& s : g.points[0].sets)
    if (s.rfind("experiment.duration=", 0) != 0) sets.push_back(s);
  sets.push_back(setv);
  const std::string tmp = o.out + "/slurm/probe";
  batch::PointRecord rec;
  std::fflush(stdout);
  pid_t pid = fork();  // in a child: the probe's memory is its own, its output files are dropped
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);
    ::_exit(run_into(o.sweep.file, sets, tmp, true, &rec) > 1 ? 1 : 0);
  }
  int status = 0;
  while (pid > 0 && waitpid(pid, &status, 0) < 0) {
  }
  std::string err, manifest;
  bool ok = pid > 0 && batch::read_point_json(tmp + "/point.json", &rec, &err) &&
            io::read_file(tmp + "/manifest.json", &manifest, &err);
  std::error_code ec;
  std::filesystem::remove_all(tmp, ec);
  if (!ok) return false;
  // Set-up (load, compile, write) once, the run loop's time scaled to the whole duration.
  auto m = nlohmann::json::parse(manifest, nullptr, false);
  const double loop = m.is_object() ? m.value("wall_time_s", rec.wall_s) : rec.wall_s;
  *seconds = std::max(0.0, rec.wall_s - loop) + loop * duration / probe;
  *mb = rec.max_rss_mb;
  char b[128];
  std::snprintf(b, sizeof b, "probe: %.3g s of point 0 took %.3g s", probe, rec.wall_s);
  *how = b;
  return true;
}

std::string self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("stylephase") : p.string();
}

int submit_command(SubmitOptions o) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (!o.slurm) return fail("say which scheduler: --slurm (the only one so far)", 2);
  if (!load_plugins(o.sweep.plugins)) return 2;
  if (o.out.empty()) o.out = "runs/" + std::filesystem::path(o.sweep.file).stem().string();
  int code = 0;
  auto grid = build_grid(o.sweep, &code);
  if (!grid) return code;
  const long n = long(grid->points.size());
  if (n == 0) return fail("the experiment of " + o.sweep.file + " has no sweep (nothing for an array)", 2);
  if (!check_writable(o.out + "/slurm", "submit")) return 1;

  double sec = 0, mb = 0;
  std::string how;
  const bool timed = time_per_point(o, *grid, &sec, &mb, &how);
  long per_task = o.per_task;
  if (per_task <= 0)
    per_task = timed ? std::clamp(long(std::ceil(o.task_seconds / std::max(sec, 1e-3))), 1L, n) : 1;
  const long tasks = (n + per_task - 1) / per_task;
  if (timed) {
    const double task_s = sec * double(per_task);
    std::printf("%s: %ld points; about %.2f s and %.0f MB per point (%s); %ld per task -> %ld array task%s\n",
                o.out.c_str(), n, sec, mb, how.c_str(), per_task, tasks, tasks == 1 ? "" : "s");
    // Short tasks keep their figures (a 0.25 s task is not "about 0 s").
    std::printf("  sizing: each task about %.*f s; e.g. --time=%ld --mem=%.0fM (3x the time, 2x the memory)\n",
                task_s < 10 ? 2 : 0, task_s,
                std::max(1L, long(std::ceil(3 * task_s / 60))), std::max(100.0, std::ceil(2 * mb)));
  } else {
    std::printf("%s: %ld points, %ld per task -> %ld array tasks (time per point unknown)\n", o.out.c_str(), n,
                per_task, tasks);
  }

  // The tasks with a point that is not done (all of them with --force).
  // Points of tasks still pending or running in squeue (of this directory's earlier
  // submissions) count as running: submitting them again would put duplicates in the queue.
  SlurmSubmission before;
  const bool resubmission = read_submission(o.out, &before);
  bool squeue_ok = true;
  std::set<long> queued;
  if (resubmission) queued = queued_points(before, n, &squeue_ok);
  if (!squeue_ok)
    std::printf("%s: squeue did not answer: tasks of array job %s still queued, if any, are submitted again\n",
                o.out.c_str(), before.array_job.c_str());
  std::vector<long> todo;
  long skipped_queued = 0;
  for (long t = 0; t < tasks; ++t) {
    bool need = false, in_queue = false;
    for (long k = t * per_task; k < std::min(n, (t + 1) * per_task) && !need; ++k) {
      if (queued.count(k)) {
        in_queue = true;
        continue;
      }
      const std::string s = point_state(o.out, grid->points[size_t(k)]).state;
      need = o.force || (s != "done" && s != "running");
    }
    if (need) todo.push_back(t);
    else if (in_queue) ++skipped_queued;
  }
  if (skipped_queued)
    std::printf("%s: %ld task%s with points still queued or running in Slurm not submitted again\n", o.out.c_str(),
                skipped_queued, skipped_queued == 1 ? "" : "s");
  if (!write_batch_json(o.out, o.sweep, per_task)) return 1;
  std::string cwd = std::filesystem::current_path().string();
  std::string args;
  for (const auto& a : o.sweep.argv()) args += " " + shell_quote(a);
  const std::string exe = shell_quote(self_exe());
  const std::string name = std::filesystem::path(o.sweep.file).stem().string();
  const std::string log_dir = std::filesystem::absolute(o.out + "/slurm").lexically_normal().string();
  const std::string array_sh = o.out + "/slurm/array.sh", collect_sh = o.out + "/slurm/collect.sh";
  const std::string head = "#!/bin/bash\n# Written by `stylephase submit`; submitted with sbatch --array=<tasks> (see submit.json).\n";
  std::string a = head + "# Task T runs sweep points T*" + std::to_string(per_task) + " to T*" + std::to_string(per_task) +
                  "+" + std::to_string(per_task - 1) + " of " + std::to_string(n) + ".\n" +
                  "#SBATCH --job-name=" + shell_quote("sp-" + name) + "\n#SBATCH --cpus-per-task=1\n" +
                  "#SBATCH --output=" + shell_quote(log_dir + "/task-%A_%a.log") + "\n" +
                  "#SBATCH --open-mode=append\n" +   // a requeued task adds to its log
                  "cd " + shell_quote(cwd) + " || exit 1\n" + "exec " + exe + " run " + shell_quote(o.sweep.file) +
                  " -o " + shell_quote(o.out) + " --array-task --per-task " + std::to_string(per_task) +
                  (o.force ? " --force" : "") + args + "\n";
  std::string c = head + "# The collecting job: sweep.json and sweep.csv once the array has ended (afterany).\n" +
                  "#SBATCH --job-name=" + shell_quote("sp-" + name + "-collect") + "\n" +
                  "#SBATCH --output=" + shell_quote(log_dir + "/collect-%j.log") + "\n#SBATCH --open-mode=append\n" + "cd " + shell_quote(cwd) +
                  " || exit 1\n" + "exec " + exe + " run " + shell_quote(o.sweep.file) + " -o " + shell_quote(o.out) +
                  " --collect" + args + "\n";
  std::string err;
  if (!io::write_file_atomic(array_sh, a, &err) || !io::write_file_atomic(collect_sh, c, &err)) return fail(err);
  ::chmod(array_sh.c_str(), 0755);
  ::chmod(collect_sh.c_str(), 0755);

  SlurmSubmission sub;
  if (resubmission && !queued.empty()) {   // kept while they have tasks in the queue
    sub.earlier = before.earlier;
    sub.earlier.emplace_back(before.array_job, before.per_task);
  }
  sub.per_task = per_task;
  sub.points = n;
  sub.command = "stylephase submit " + shell_quote(o.sweep.file) + " -o " + shell_quote(o.out) + " --slurm --per-task " +
                std::to_string(per_task) + args;
  std::string extra;
  for (const auto& x : o.sbatch_args) extra += " " + shell_quote(x);
  if (!o.sbatch_args.empty()) sub.command += " --" + extra;
  if (todo.empty()) {
    if (skipped_queued)
      std::printf("%s: every point is done or queued; nothing to submit\n", o.out.c_str());
    else
      std::printf("%s: every point is done; nothing to submit (run --collect writes sweep.json)\n", o.out.c_str());
    return 0;
  }
  sub.tasks = index_ranges(todo);
  const std::string array_cmd = "sbatch --parsable --array=" + sub.tasks + extra + " " + shell_quote(array_sh);
  if (o.dry_run) {
    std::printf("%s\nsbatch --parsable --dependency=afterany:<array job>%s %s\n", array_cmd.c_str(), extra.c_str(),
                shell_quote(collect_sh).c_str());
    return 0;
  }
  std::string out;
  if (run_capture(array_cmd, &out) != 0) return fail("sbatch failed: " + array_cmd);
  sub.array_job = out.substr(0, out.find_first_of(";\n"));
  const std::string collect_cmd = "sbatch --parsable --dependency=afterany:" + sub.array_job + extra + " " +
                                  shell_quote(collect_sh);
  if (run_capture(collect_cmd, &out) != 0) return fail("sbatch failed: " + collect_cmd + " (the array job " + sub.array_job + " is submitted)");
  sub.collect_job = out.substr(0, out.find_first_of(";\n"));
  if (!write_submission(o.out, sub, &err)) return fail(err);
  std::printf("%s: submitted array job %s (tasks %s, %ld point%s each) and collecting job %s (afterany:%s)\n",
              o.out.c_str(), sub.array_job.c_str(), sub.tasks.c_str(), per_task, per_task == 1 ? "" : "s",
              sub.collect_job.c_str(), sub.array_job.c_str());
  std::printf("  logs in %s/; follow with: stylephase status %s\n", log_dir.c_str(), o.out.c_str());
  return 0;
}

}  // namespace

void add_submit_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("submit", "Submit a sweep as a Slurm job array plus a collecting job");
  auto o = std::make_shared<SubmitOptions>();
  add_sweep_options(sub, &o->sweep);
  sub->add_option("-o,--out", o->out, "sweep directory (default runs/<scene name>)");
  sub->add_flag("--slurm", o->slurm, "submit to Slurm with sbatch (required)");
  sub->add_option("--per-task", o->per_task, "sweep points per array task (default: about --task-seconds of work)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--task-seconds", o->task_seconds, "work per array task when choosing --per-task (default 10: about 10x a task's start-up)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--force", o->force, "rerun every point, even those done with the same inputs");
  sub->add_flag("--dry-run", o->dry_run, "write the scripts and print the sbatch commands; submit nothing");
  sub->add_option("sbatch_args", o->sbatch_args, "after --: arguments for sbatch (e.g. --partition=p --time=10)");
  sub->callback([o, exit_code] { *exit_code = submit_command(*o); });
}

}  // namespace sp::cli
