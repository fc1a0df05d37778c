// stylephase status DIR: the points of the sweep in DIR (its arguments are in DIR/batch.json):
// done, running, failed, missing and stale ones, time and memory per point, and for a Slurm
// submission the array tasks to resubmit. Exit 0 when every point is done, 1 otherwise.
// DIR a single run's directory: whether it is complete, running, interrupted (by a signal) or
// killed (its manifest still says running and no process holds it), and how many rows of
// signals.csv are readable. Exit 0 when complete, 1 otherwise.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/commands.h"
#include "cli/slurm.h"
#include "cli/sweep.h"
#include "engine/batch/claim.h"
#include "engine/io/atomic_file.h"
#include "engine/io/row_sinks.h"

namespace sp::cli {
namespace {

struct StatusOptions {
  std::string dir;
  bool all = false;
};

// The readable rows of a streamed signals.csv: complete lines after the header, and the time
// of the last one (a line cut off by a kill -9 in the middle of a write is not counted).
struct CsvExtent {
  long rows = 0;
  double last_t = 0;
  bool cut_line = false;
};
bool csv_extent(const std::string& path, CsvExtent* e) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  std::vector<char> buf(1 << 20);
  long lines = 0;
  char last = '\n';
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    lines += long(std::count(buf.data(), buf.data() + n, '\n'));
    last = buf[n - 1];
  }
  e->cut_line = last != '\n';
  e->rows = std::max(0L, lines - 1);
  // The last complete line: read the file's tail.
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  const long from = std::max(0L, size - 65536);
  std::fseek(f, from, SEEK_SET);
  std::string tail(size_t(size - from), '\0');
  tail.resize(std::fread(tail.data(), 1, tail.size(), f));
  std::fclose(f);
  const size_t end = tail.rfind('\n');
  if (e->rows > 0 && end != std::string::npos) {
    const size_t start = end == 0 ? 0 : tail.rfind('\n', end - 1);
    e->last_t = std::strtod(tail.c_str() + (start == std::string::npos ? 0 : start + 1), nullptr);
  }
  return true;
}

int run_status(const StatusOptions& o) {
  using json = nlohmann::json;
  std::string text, err;
  json m;
  if (!io::read_file(o.dir + "/manifest.json", &text, &err)) return -1;
  try {
    m = json::parse(text);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "stylephase status: error: %s/manifest.json: %s\n", o.dir.c_str(), ex.what());
    return 2;
  }
  const std::string outcome = m.value("outcome", "");
  const std::string file = m.value("signals_file", "signals.csv");
  const double duration = m.contains("experiment") ? m["experiment"].value("duration", 0.0) : 0.0;
  std::string scene;
  if (m.contains("scene_files") && !m["scene_files"].empty()) scene = m["scene_files"][0].value("path", "");
  std::printf("%s: a run of %s (%s)\n", o.dir.c_str(), scene.c_str(), file.c_str());
  std::string holder;
  const bool held = batch::claimed_by_other(o.dir + "/.claim", &holder);
  const bool complete = m.value("complete", false);
  std::string state;
  if (outcome == "running") state = held ? "running" : "killed";
  else if (outcome == "interrupted") state = "interrupted";
  else state = complete ? "complete" : outcome;
  if (state == "running") {
    std::printf("  running   in %s\n", holder.c_str());
  } else if (state == "killed") {
    std::printf("  killed    the manifest still says running and no process holds the directory: the run was "
                "killed (kill -9, a crash, the machine stopped) before it finished, or could not write its last files "
                "(a full disk: its log says)\n");
  } else {
    std::printf("  %-9s %s\n", state.c_str(), m.value("outcome_text", outcome).c_str());
  }
  CsvExtent e;
  if (file == "signals.csv" && csv_extent(o.dir + "/" + file, &e)) {
    std::printf("  %s: %ld rows readable, t = 0 to %.4f s of %.4f s%s\n", file.c_str(), e.rows, e.last_t, duration,
                e.cut_line ? " (a last line cut off in the middle is not counted)" : "");
  } else if (file == "signals.h5" && io::hdf5_extent(o.dir + "/" + file, &e.rows, &e.last_t)) {
    std::printf("  %s: %ld rows readable, t = 0 to %.4f s of %.4f s\n", file.c_str(), e.rows, e.last_t, duration);
  } else if (m.contains("progress")) {
    std::printf("  %s: %ld rows flushed, t = 0 to %.4f s of %.4f s (as of the manifest)\n", file.c_str(),
                m["progress"].value("rows", 0L), m["progress"].value("t", 0.0), duration);
  } else {
    std::printf("  %s: %ld rows\n", file.c_str(), m.value("recorded_rows", 0L));
  }
  if (state == "killed" || state == "running")
    std::printf("  metrics.json: not written yet (it is written when the run ends)\n");
  else if (!complete)
    std::printf("  metrics.json: over the windows reached (manifest.json \"metric_windows\" says which are partial)\n");
  return complete ? 0 : 1;
}

int status_command(const StatusOptions& o) {
  SweepArgs args;
  long per_task = 1;
  std::string err;
  if (!std::filesystem::exists(o.dir + "/batch.json") && std::filesystem::exists(o.dir + "/manifest.json")) {
    const int rc = run_status(o);
    if (rc >= 0) return rc;
  }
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
  // With Slurm: points of tasks squeue lists as pending or running (this submission's and the
  // earlier ones it names) are not to be resubmitted.
  bool squeue_ok = true;
  std::set<long> queued_pts;
  if (slurm) queued_pts = queued_points(sub, long(grid->points.size()), &squeue_ok);
  std::set<long> tasks;
  for (const char* s : {"failed", "missing", "stale"})
    for (const auto& st : by[s])
      if (!queued_pts.count(st.record.point)) tasks.insert(st.record.point / per_task);
  if (slurm) {
    bool ok = true;
    std::set<long> queued = queued_tasks(sub.array_job, &ok);
    std::string list, q;
    for (long t : tasks) list += (list.empty() ? "" : ",") + std::to_string(t);
    for (long t : queued) q += (q.empty() ? "" : ",") + std::to_string(t);
    if (!q.empty()) std::printf("  queued or running array tasks: %s\n", q.c_str());
    std::printf("tasks to resubmit: %s%s\n", list.empty() ? "none" : list.c_str(),
                squeue_ok ? "" : " (squeue did not answer: tasks still queued are not excluded)");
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
  auto* sub = app.add_subcommand("status", "A sweep's done, running, failed and missing points; a run's progress");
  auto o = std::make_shared<StatusOptions>();
  sub->add_option("dir", o->dir, "sweep or run directory (run -o DIR or submit -o DIR)")->required();
  sub->add_flag("--all", o->all, "list every point of each kind");
  sub->callback([o, exit_code] { *exit_code = status_command(*o); });
}

}  // namespace sp::cli
