// The run directory: signals.csv (or signals.h5), metrics.json and manifest.json.
//
// A streamed run (RunWriter) writes manifest.json first, saying "outcome": "running" and
// "complete": false with how far the run got (rows written, simulated time; rewritten at
// most once a second of wall time as chunks of rows are flushed), streams the rows into
// signals.csv as it goes, and at the end writes metrics.json and the final manifest, each
// under a temporary name and renamed. So the manifest alone says what the directory holds:
// "complete": true only once the data covers the whole experiment; a run stopped by a signal
// says "interrupted at t by signal N"; a run killed outright still says "running", and its
// rows are readable up to the last flushed chunk (`stylephase status DIR` tells the two apart).
// write_run_dir writes a run held in memory the same way, all at the end.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <map>
#include <string>

#include "engine/io/recorder.h"
#include "engine/run/checkpoint.h"
#include "engine/run/run_loop.h"

namespace sp::run {

struct RunInfo {
  std::map<std::string, std::string> versions;   ///< stylephase, bullet, sundials, cgal, eigen
  std::vector<std::string> command_line;
};

/// Empty, or the error message naming the input of the run (a scene file, or a file named by a
/// node's parameters) that writing the run directory `dir` would replace, and with which file.
std::string overwritten_input(const std::string& dir, const spec::Scene& scene);

/// Writes the run directory of a run recorded in memory. Returns false and *error naming the
/// file on failure; refuses (before writing anything) when it would replace an input.
bool write_run_dir(const std::string& dir, const Model& model, const io::Recorder& recorder,
                   const RunResult& result, const RunInfo& info, std::string* error);

/// What write_run_dir writes as metrics.json and manifest.json for a run recorded in memory.
std::string metrics_json_text(const RunResult& result);
std::string manifest_json_text(const Model& model, const io::Recorder& recorder, const RunResult& result,
                               const RunInfo& info);

/// The result files of a run directory, by format.
enum class RecordFormat { Csv, Hdf5 };
const char* signals_file_name(RecordFormat f);   ///< "signals.csv", "signals.h5"
/// Whether this build writes `f` (HDF5 needs the build to have found libhdf5).
bool format_available(RecordFormat f);

struct StreamOptions {
  RecordFormat format = RecordFormat::Csv;
  double flush_every = 1.0;         ///< [s] of simulated time per chunk of rows
  double progress_every = 1.0;      ///< [s] of wall time between rewrites of the running manifest
  /// Optional: wraps the signals file's sink (bench/bench_long_runs.cc times the writes).
  std::function<std::unique_ptr<io::RowSink>(std::unique_ptr<io::RowSink>)> wrap_sink;
};

/// A run directory written as the run goes.
class RunWriter {
 public:
  RunWriter(const Model& model, RunInfo info) : model_(model), info_(std::move(info)) {}
  /// Refuses to replace an input, creates `dir`, writes the running manifest, removes the
  /// result files of an earlier run there, and makes `recorder` stream into the signals file.
  bool begin(const std::string& dir, io::Recorder& recorder, const StreamOptions& options, std::string* error);
  /// As begin, but continuing the run of `dir` from checkpoint `c`: signals.csv is cut back to
  /// the rows written when it was saved and `recorder` counts them as written (CSV only).
  bool resume(const std::string& dir, io::Recorder& recorder, const StreamOptions& options, const Checkpoint& c,
              std::string* error);
  /// Saves DIR/checkpoint.bin: `state` and `progress` at the start of a step, the rows recorded
  /// before it flushed first (their count and the file's size in the header, with `meta`).
  bool checkpoint(const State& state, const RunProgress& progress, const nlohmann::ordered_json& meta,
                  std::string* error);
  /// After run(): flushes and closes the signals file, writes metrics.json and the final
  /// manifest. False and *error on failure (the manifest then still says "running").
  bool finish(io::Recorder& recorder, const RunResult& result, std::string* error);
  const std::string& dir() const { return dir_; }

 private:
  void progress(size_t rows, double t, bool force);
  bool start(const std::string& dir, io::Recorder& recorder, const StreamOptions& options, const Checkpoint* c,
             std::string* error);
  const Model& model_;
  RunInfo info_;
  std::string dir_;
  StreamOptions options_;
  io::Recorder* recorder_ = nullptr;
  std::chrono::steady_clock::time_point last_progress_{};
  std::chrono::steady_clock::time_point started_{};
};

}  // namespace sp::run
