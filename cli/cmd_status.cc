// stylephase status DIR: the points of the sweep in DIR (its arguments are in DIR/batch.json):
// done, running, failed, missing and stale ones, time and memory per point, and for a Slurm
// submission the array tasks to resubmit. Exit 0 when every point is done, 1 otherwise.
#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/commands.h"
#include "cli/slurm.h"
#include "cli/sweep.h"
#include "engine/io/atomic_file.h"

namespace sp::cli {
namespace {

struct StatusOptions {
  std::string dir;
  bool all = false;
};

int status_command(const StatusOptions& o) {
  SweepArgs args;
  long per_task = 1;
  std::string err;
  if (!read_batch_json(o.dir, &args, &per_task, &err)) {
    std::fprintf(stderr, "stylephase status: error: %s (not a sweep directory written by `run` or `submit`)\n", err.c_str());
    return 2;
  }
  SlurmSubmission sub;
  const bool slurm = read_submission(o.dir, &sub);
  if (slurm) per_task = sub.per_task;
  int code = 0;
  auto grid = build_grid(args, &code);
  if (!grid) return code ? code : 1;
  std::map<std::string, std::vector<PointState>> by;
  std::vector<double> walls;
  double rss = 0;
  for (const auto& p : grid->points) {
    PointState st = point_state(o.dir, p);
    if (st.state == "done") {
      walls.push_back(st.record.wall_s);
      rss = std::max(rss, st.record.max_rss_mb);
    }
    by[st.state].push_back(std::move(st));
  }
  std::printf("%s: %s, %zu points%s\n", o.dir.c_str(), args.file.c_str(), grid->points.size(),
              slurm ? (", " + std::to_string(per_task) + " per array task, array job " + sub.array_job).c_str() : "");
  size_t n_out[3] = {0, 0, 0};
  for (const auto& st : by["done"])
    n_out[st.record.outcome == "completed" ? 0 : st.record.outcome == "fell" ? 1 : 2]++;
  std::printf("  done     %4zu  (completed %zu, fell %zu, diverged %zu)\n", by["done"].size(), n_out[0], n_out[1], n_out[2]);
  for (const char* s : {"running", "failed", "missing", "stale"}) {
    const auto& v = by[s];
    std::printf("  %-8s %4zu", s, v.size());
    size_t shown = 0;
    for (const auto& st : v) {
      if (!o.all && shown == 8) {
        std::printf("  ... (--all lists every one)");
        break;
      }
      std::printf("%s point %ld%s", shown++ ? "," : " ", st.record.point,
                  st.record.error ? (" (" + *st.record.error + ")").c_str() : "");
    }
    std::printf("\n");
  }
  if (!walls.empty()) {
    std::sort(walls.begin(), walls.end());
    std::printf("  time per point: median %.2f s, max %.2f s; peak memory %.0f MB\n", walls[walls.size() / 2],
                walls.back(), rss);
  }
  std::set<long> tasks;
  for (const char* s : {"failed", "missing", "stale"})
    for (const auto& st : by[s]) tasks.insert(st.record.point / per_task);
  if (slurm) {
    std::set<long> queued = queued_tasks(sub.array_job);
    std::string list, q;
    for (long t : tasks) {
      if (queued.count(t)) continue;
      list += (list.empty() ? "" : ",") + std::to_string(t);
    }
    for (long t : queued) q += (q.empty() ? "" : ",") + std::to_string(t);
    if (!q.empty()) std::printf("  queued or running array tasks: %s\n", q.c_str());
    std::printf("tasks to resubmit: %s\n", list.empty() ? "none" : list.c_str());
    if (!list.empty()) std::printf("  resubmit them with: %s\n", sub.command.c_str());
  } else if (!tasks.empty()) {
    std::string cmd = "stylephase run " + shell_quote(args.file) + " -o " + shell_quote(o.dir);
    for (const auto& a : args.argv()) cmd += " " + shell_quote(a);
    std::printf("to finish: %s\n", cmd.c_str());
  }
  return by["done"].size() == grid->points.size() ? 0 : 1;
}

}  // namespace

void add_status_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("status", "List the done, running, failed and missing points of a sweep directory");
  auto o = std::make_shared<StatusOptions>();
  sub->add_option("dir", o->dir, "sweep directory (run -o DIR or submit -o DIR)")->required();
  sub->add_flag("--all", o->all, "list every point of each kind");
  sub->callback([o, exit_code] { *exit_code = status_command(*o); });
}

}  // namespace sp::cli
