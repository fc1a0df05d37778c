// Sweeps: the grid of a scene's `sweep` lines and `--sweep` options, every point checked
// before anything runs, and the executor that runs points in forked processes (-j N),
// claims them so that processes sharing a directory never run one twice, reuses a point
// only when its inputs match, reports progress and ends cleanly on SIGTERM.
// The records it writes are in engine/batch/point_record.h; docs/batch.md is the guide.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <functional>

#include "dsl/source/diagnostics.h"
#include "engine/batch/point_record.h"
#include "engine/run/model.h"
#include "engine/run/run_dir.h"

namespace CLI {
class App;
}

namespace sp::cli {

/// What defines a sweep (shared by run, check, submit and status).
struct SweepArgs {
  std::string file;
  std::vector<std::string> sets;     ///< --set NAME=VALUE (not swept)
  std::vector<std::string> sweeps;   ///< --sweep NAME=V1,V2,... (replaces the scene's sweep of NAME)
  std::vector<std::string> plugins;  ///< --plugin LIB (part of the inputs of every point)
  /// The same as command-line arguments (after the scene file), for scripts and messages.
  std::vector<std::string> argv() const;
};
/// FILE, --set, --sweep and --plugin options of a subcommand (cmd_run.cc).
void add_sweep_options(CLI::App* sub, SweepArgs* a);

struct GridPoint {
  long index = 0;
  std::string name;                  ///< "k_h=30 /s,k_r=40 /s"
  std::string dir;                   ///< directory name under the sweep directory
  std::vector<std::string> sets;     ///< the --set list this point runs with
  std::vector<batch::SweptValue> params;
  std::string key;                   ///< inputs_sha256: scene and import hashes, overrides, plugins, build
};

struct Grid {
  batch::SweepHeader header;
  std::vector<GridPoint> points;     ///< empty when nothing is swept
};

/// Loads the scene, builds the grid and loads + checks every point like the scene itself
/// (errors point at the sweep value and name the point). nullopt after errors (printed;
/// *exit_code 1 for scene errors, 2 for usage errors). With `diagnostics`, the errors are
/// appended there instead of printed (usage errors without a span, their message as printed
/// after "stylephase: error: ").
std::optional<Grid> build_grid(const SweepArgs& args, int* exit_code,
                               std::vector<dsl::Diagnostic>* diagnostics = nullptr);

/// The inputs of a build: version and a hash of this executable (or of the file given to
/// set_build_binary before the first call: the Python module names its own library).
const std::string& build_id();
void set_build_binary(const std::string& path);

/// Creates `dir` and checks that a file can be written there; prints the error otherwise.
bool check_writable(const std::string& dir, const char* command);

/// How a run writes its directory (docs/long-runs.md).
struct RunIntoOptions {
  std::string format = "csv";   ///< "csv" or "hdf5"
  double flush_every = 1.0;     ///< [s] simulated time per streamed chunk of rows
  double checkpoint_every = 0;  ///< [s] simulated time between checkpoints (0: only when interrupted)
  bool resume = false;          ///< continue the run of DIR from DIR/checkpoint.bin
};

/// The run a checkpoint in DIR was saved by (for `run --resume DIR`): its scene file, --set
/// list and options. False and *error when DIR has no readable checkpoint.
bool checkpointed_run(const std::string& dir, std::string* file, std::vector<std::string>* sets,
                      RunIntoOptions* options, std::string* error);

struct ExecOptions {
  std::string out;           ///< the sweep directory
  int jobs = 1;              ///< points run at once
  bool force = false;        ///< rerun points even when a matching result exists
  bool quiet = false;        ///< no progress, errors only
  bool collect_only = false; ///< run nothing: records of what is there (running / absent: missing)
  RunIntoOptions run;        ///< how each point writes its directory
  /// Called in this process after each point it ran ended (record, points ended, points asked for).
  std::function<void(const batch::PointRecord&, size_t done, size_t total)> on_point;
};

struct ExecResult {
  std::vector<batch::PointRecord> records;  ///< one per requested point, in the order requested
  int signal = 0;                           ///< the signal that interrupted the sweep, or 0
  int exit_code() const;                    ///< 0 all final and none diverged/failed; 1; 128+signal
};

/// Runs (or reuses) the points `which` of `grid` into opts.out.
ExecResult execute(const SweepArgs& args, const Grid& grid, const std::vector<long>& which, const ExecOptions& opts);

/// Runs the points `which` of `grid` into opts.out as `stylephase run` does: checks that the
/// directory is writable; for the whole grid (`whole`) writes DIR/batch.json before and
/// DIR/sweep.json and sweep.csv after. False when a file cannot be written (printed).
bool run_sweep(const SweepArgs& args, const Grid& grid, const std::vector<long>& which, bool whole, long per_task,
               const ExecOptions& opts, ExecResult* result);

/// The record of a point as found in its directory: done (final, same inputs), stale (other
/// inputs), running (claimed by a live process), failed, or missing.
struct PointState {
  batch::PointRecord record;   ///< outcome "missing" unless a matching record exists
  std::string state;           ///< "done", "stale", "running", "failed", "missing"
  std::string holder;          ///< who runs it (state "running")
};
PointState point_state(const std::string& out, const GridPoint& p);

/// Writes DIR/sweep.json and DIR/sweep.csv; prints an error and returns false on failure.
bool write_sweep_records(const std::string& out, const Grid& grid, const std::vector<batch::PointRecord>& records);

/// DIR/batch.json: the arguments of the sweep, so that `status DIR` can rebuild its grid.
bool write_batch_json(const std::string& out, const SweepArgs& args, long per_task);
bool read_batch_json(const std::string& out, SweepArgs* args, long* per_task, std::string* error);

/// The versions and the command line a run directory's manifest records for a run of FILE with SETS.
run::RunInfo run_info(const std::string& file, const std::vector<std::string>& sets, const RunIntoOptions& options = {});

/// One run of FILE with SETS into DIR (the run directory files, streamed as the run goes, then,
/// when `record` is given, DIR/point.json). Without `record` (a single `stylephase run`) it
/// claims DIR and stops cleanly on SIGTERM, SIGINT and SIGHUP. Returns the exit status (0
/// completed or fell, 1 failed or diverged, 128+N interrupted by signal N).
int run_into(const std::string& file, const std::vector<std::string>& sets, const std::string& dir, bool quiet,
             batch::PointRecord* record, const RunIntoOptions& options = {});
/// As run_into, with the scene FILE with SETS already compiled into `model` (the Python module).
int run_model_into(const run::Model& model, const std::string& file, const std::vector<std::string>& sets,
                   const std::string& dir, bool quiet, batch::PointRecord* record, const RunIntoOptions& options = {});

}  // namespace sp::cli
