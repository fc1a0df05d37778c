// stylephase run FILE [-o DIR] [--set NAME=VALUE]... [--plugin LIB]...
// Checks the scene, compiles it, runs it and writes the run directory. With sweeps in the
// experiment, every point runs into DIR/<point>/ and DIR/sweep.json lists them; a point
// whose complete manifest already exists is skipped, so a crashed sweep resumes.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/scene_loading.h"
#include "engine/io/atomic_file.h"
#include "engine/run/run_dir.h"
#include "stylephase_version.h"

namespace sp::cli {
namespace {

struct RunOptions {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  std::vector<std::string> plugins;
  bool no_sweep = false;
  bool quiet = false;
  long point = -1;          ///< --point K: run only sweep point K (0-based), e.g. a Slurm array task
  bool list_points = false; ///< --list-points: print the sweep points and exit
};

run::RunInfo run_info(const RunOptions& o, const std::vector<std::string>& sets) {
  run::RunInfo info;
  info.versions = {{"stylephase", STYLEPHASE_VERSION},
                   {"bullet", STYLEPHASE_BULLET_VERSION},
                   {"sundials", STYLEPHASE_SUNDIALS_VERSION},
                   {"cgal", STYLEPHASE_CGAL_VERSION},
                   {"eigen", STYLEPHASE_EIGEN_VERSION}};
  info.command_line = {"stylephase", "run", o.file};
  for (const auto& s : sets) info.command_line.push_back("--set=" + s);
  return info;
}

// One run of one (scene, overrides) into dir. Returns the exit status.
int run_point(const RunOptions& o, const std::vector<std::string>& sets, const std::string& dir,
              nlohmann::ordered_json* summary) {
  auto loaded = load_and_compile(o.file, sets);
  if (!loaded.model) return loaded.exit_code;
  const run::Model& model = *loaded.model;
  run::State state = run::make_state(model);
  io::Recorder rec = run::make_recorder(model);
  run::RunResult result = run::run(model, state, rec);
  run::RunInfo info = run_info(o, sets);
  std::string err;
  if (!run::write_run_dir(dir, model, rec, result, info, &err)) {
    std::fprintf(stderr, "stylephase run: error: %s\n", err.c_str());
    return 1;
  }
  const double sim = state.t;
  if (!o.quiet && result.outcome.complete())   // a failure is printed once, below, at its scene location
    std::printf("%s: %s; %.3f s simulated in %.3f s (%.1fx real time); wrote %s\n", o.file.c_str(),
                result.outcome.describe().c_str(), sim, result.wall_time,
                result.wall_time > 0 ? sim / result.wall_time : 0.0, dir.c_str());
  if (summary) {
    (*summary)["outcome"] = result.outcome.describe();
    (*summary)["complete"] = result.outcome.complete();
    nlohmann::ordered_json m = nlohmann::ordered_json::object();
    for (const auto& x : result.metrics) m[x.name] = x.defined ? nlohmann::ordered_json(x.value) : nlohmann::ordered_json(nullptr);
    (*summary)["metrics"] = m;
  }
  if (!result.outcome.complete()) {
    print_run_failure(result.outcome);
    if (!o.quiet) std::printf("%s: the incomplete run is in %s\n", o.file.c_str(), dir.c_str());
    return 1;
  }
  return 0;
}

bool point_done(const std::string& dir) {
  std::string content, err;
  if (!io::read_file(dir + "/manifest.json", &content, &err)) return false;
  auto j = nlohmann::json::parse(content, nullptr, false);
  return !j.is_discarded() && j.value("complete", false);
}

int run_command(const RunOptions& o) {
  if (!load_plugins(o.plugins)) return 2;
  // The sweep grid comes from the scene itself (checked like the file).
  auto first = load_scene_only(o.file, o.sets);
  if (!first.scene) return first.exit_code;
  const std::string dir = o.out.empty() ? "runs/" + std::filesystem::path(o.file).stem().string() : o.out;
  const auto& sweeps = first.scene->experiment.sweeps;
  if ((o.point >= 0 || o.list_points) && (sweeps.empty() || o.no_sweep)) {
    std::fprintf(stderr, "stylephase run: error: %s: %s\n", o.list_points ? "--list-points" : "--point",
                 o.no_sweep ? "cannot be used with --no-sweep" : ("the experiment of " + o.file + " has no sweep").c_str());
    return 2;
  }
  if (sweeps.empty() || o.no_sweep) return run_point(o, o.sets, dir, nullptr);

  // Cartesian product of the sweep values, in the order written (the last varies fastest).
  struct Point { std::string name, safe; std::vector<std::string> sets; };
  std::vector<Point> grid;
  std::vector<size_t> idx(sweeps.size(), 0);
  for (;;) {
    Point pt{"", "", o.sets};
    for (size_t i = 0; i < sweeps.size(); ++i) {
      pt.sets.push_back(sweeps[i].param + "=" + sweeps[i].values[idx[i]]);
      pt.name += (i ? "," : "") + sweeps[i].param + "=" + sweeps[i].values[idx[i]];
    }
    pt.safe = pt.name;
    for (char& c : pt.safe)
      if (c == '/' || c == ' ' || c == '*') c = '_';
    grid.push_back(std::move(pt));
    size_t k = sweeps.size();
    while (k > 0 && ++idx[k - 1] == sweeps[k - 1].values.size()) idx[--k] = 0;
    if (k == 0) break;
  }
  if (o.list_points) {
    for (size_t i = 0; i < grid.size(); ++i) std::printf("%zu\t%s\t%s/%s\n", i, grid[i].name.c_str(), dir.c_str(), grid[i].safe.c_str());
    return 0;
  }
  std::string err;
  if (!io::make_dirs(dir, &err)) {
    std::fprintf(stderr, "stylephase run: error: %s\n", err.c_str());
    return 1;
  }
  if (o.point >= 0) {  // one point of the grid (a Slurm array task): no sweep.json, others may run
    if (static_cast<size_t>(o.point) >= grid.size()) {
      std::fprintf(stderr, "stylephase run: error: --point %ld: the sweep of %s has %zu points (0 to %zu)\n", o.point,
                   o.file.c_str(), grid.size(), grid.size() - 1);
      return 2;
    }
    const Point& pt = grid[static_cast<size_t>(o.point)];
    if (point_done(dir + "/" + pt.safe)) {
      if (!o.quiet) std::printf("%s: point %ld (%s) already complete\n", o.file.c_str(), o.point, pt.name.c_str());
      return 0;
    }
    return run_point(o, pt.sets, dir + "/" + pt.safe, nullptr);
  }
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  int status = 0;
  for (const Point& pt : grid) {
    const std::string pdir = dir + "/" + pt.safe;
    nlohmann::ordered_json p{{"point", pt.name}, {"dir", pt.safe}};
    if (point_done(pdir)) {
      p["skipped"] = "already complete";
      // Metrics of a point run earlier (or by another process) are read back from its run directory.
      std::string content, e2;
      if (io::read_file(pdir + "/metrics.json", &content, &e2)) {
        auto m = nlohmann::ordered_json::parse(content, nullptr, false);
        if (!m.is_discarded()) p["metrics"] = m;
      }
    } else {
      int s = run_point(o, pt.sets, pdir, &p);
      status = std::max(status, s);
    }
    points.push_back(p);
  }
  if (!io::write_file_atomic(dir + "/sweep.json", points.dump(2) + "\n", &err)) {
    std::fprintf(stderr, "stylephase run: error: %s\n", err.c_str());
    return 1;
  }
  return status;
}

}  // namespace

void add_run_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("run", "Check, compile and run a scene; write its run directory");
  auto opts = std::make_shared<RunOptions>();
  sub->add_option("file", opts->file, "scene file (.sps)")->required();
  sub->add_option("-o,--out", opts->out, "run directory (default runs/<scene name>)");
  sub->add_option("--set", opts->sets, "override NAME=VALUE, checked like the scene file")->allow_extra_args(false);
  sub->add_option("--plugin", opts->plugins, "load an oscillator plugin (shared library)")->allow_extra_args(false);
  sub->add_flag("--no-sweep", opts->no_sweep, "ignore the experiment's sweeps: one run");
  sub->add_flag("-q,--quiet", opts->quiet, "print errors only");
  sub->add_option("--point", opts->point,
                  "run only sweep point K (0-based, see --list-points), skipped if complete; for job arrays: "
                  "--point $SLURM_ARRAY_TASK_ID, then one run without --point writes sweep.json")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--list-points", opts->list_points, "print the sweep's points (index, name, directory) and exit");
  sub->callback([opts, exit_code] { *exit_code = run_command(*opts); });
}

}  // namespace sp::cli
