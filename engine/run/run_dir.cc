#include "engine/run/run_dir.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.h"
#include "engine/io/report_info.h"
#include "engine/io/row_sinks.h"
#include "engine/io/sha256.h"

namespace sp::run {
namespace {

using json = nlohmann::ordered_json;

const char* outcome_name(Outcome::Kind k) {
  switch (k) {
    case Outcome::Kind::Completed: return "completed";
    case Outcome::Kind::Fell: return "fell";
    case Outcome::Kind::Diverged: return "diverged";
    case Outcome::Kind::Error: return "error";
    case Outcome::Kind::Interrupted: return "interrupted";
  }
  return "error";
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

// The inputs: the scene files and every string or list of strings of a node's parameters.
std::string overwritten_input(const std::string& dir, const spec::Scene& sc) {
  std::vector<std::string> inputs;
  for (const auto& f : sc.files) inputs.push_back(f.path);
  for (const auto& n : sc.nodes)
    for (const auto& [key, v] : n.params) {
      if (v.kind == spec::Value::Kind::String) inputs.push_back(v.str);
      for (const auto& s : v.list) inputs.push_back(s);
    }
  for (const char* name : {"signals.csv", "metrics.json", "manifest.json"}) {
    const std::filesystem::path out = std::filesystem::path(dir) / name;
    std::error_code ec;
    if (!std::filesystem::exists(out, ec)) continue;
    for (const auto& in : inputs)
      if (std::filesystem::equivalent(out, in, ec))
        return "refusing to overwrite an input of the run: " + in + " (the run would write its " + name +
               " over it); choose another output directory";
  }
  return {};
}

namespace {

// The manifest. `result` null: the run is still going (or was killed): outcome "running",
// complete false and `progress`.
json manifest_json(const Model& model, const std::vector<io::Recorder::Column>& columns, const RunInfo& info,
                   const RunResult* result, size_t rows, RecordFormat format, const json& progress) {
  const spec::Scene& sc = model.scene;
  json manifest;
  manifest["format"] = "stylephase-run/1";
  if (result) {
    manifest["outcome"] = outcome_name(result->outcome.kind);
    manifest["outcome_text"] = result->outcome.describe();
    if (result->outcome.kind != Outcome::Kind::Completed) manifest["stopped_at"] = result->outcome.t;
    if (result->outcome.kind == Outcome::Kind::Interrupted && result->outcome.signal)
      manifest["stop_signal"] = result->outcome.signal;
    manifest["complete"] = result->outcome.complete();
  } else {
    char b[256];
    std::snprintf(b, sizeof b,
                  "incomplete: the run had reached %.4f s of %.4f s (%zu rows in %s) when this was written; "
                  "`stylephase status` tells whether it is still running",
                  progress.value("t", 0.0), sc.experiment.duration, rows, signals_file_name(format));
    manifest["outcome"] = "running";
    manifest["outcome_text"] = b;
    manifest["complete"] = false;
    manifest["progress"] = progress;
  }
  json files = json::array();
  for (const auto& f : sc.files)
    files.push_back({{"path", f.path}, {"sha256", f.sha256.empty() ? io::sha256_file(f.path) : f.sha256}});
  manifest["scene_files"] = files;
  manifest["experiment"] = {{"name", sc.experiment.name},
                            {"duration", sc.experiment.duration},
                            {"step", sc.experiment.step},
                            {"record_every", sc.experiment.record_every},
                            {"seed", sc.experiment.seed}};
  manifest["parameters"] = sc.parameters;
  manifest["overrides"] = sc.overrides;
  manifest["recorded_rows"] = rows;
  manifest["signals_file"] = signals_file_name(format);
  if (result) {
    // Why a metric may be null in metrics.json: its window (docs/language.md, "The experiment").
    json windows = json::object();
    for (size_t i = 0; i < result->metrics.size() && i < model.metrics.size(); ++i) {
      const MetricValue& v = result->metrics[i];
      const CompiledMetric& m = model.metrics[i];
      windows[v.name] = {{"reducer", m.reducer},
                         {"from", m.from},
                         {"to", number_or_null(m.to)},
                         {"window", MetricValue::window_name(v.window)},
                         {"samples", v.samples}};
    }
    manifest["metric_windows"] = windows;
  }
  // The bodies' link trees, so that reports can draw recorded link positions.
  json bodies = json::array();
  for (const auto& b : sc.bodies) {
    json links = json::array();
    for (const auto& l : b.links)
      links.push_back({{"name", l.name}, {"parent", l.parent >= 0 ? json(b.links[l.parent].name) : json(nullptr)}});
    bodies.push_back({{"name", b.name}, {"links", links}});
  }
  manifest["bodies"] = bodies;
  manifest["report"] = io::report_info(sc, columns);   // figures, events, units (docs/report.md)
  manifest["versions"] = info.versions;
  manifest["command_line"] = info.command_line;
  // The only field that differs between two runs of the same scene, seed and build.
  if (result) manifest["wall_time_s"] = result->wall_time;
  return manifest;
}

// Rows per streamed chunk: one flush interval of recorded rows.
size_t chunk_rows(const Model& model, double flush_every) {
  const double every = model.step * double(std::max(1L, long(model.record_stride)));
  return size_t(std::max(1.0, std::round(flush_every / every)));
}

std::unique_ptr<io::RowSink> open_sink(const std::string& path, RecordFormat format, const Model& model,
                                      const std::vector<io::Recorder::Column>& columns, size_t chunk,
                                      std::string* error) {
#ifdef STYLEPHASE_HAVE_HDF5
  if (format == RecordFormat::Hdf5) {
    const json units = io::report_info(model.scene, columns).value("units", json::object());
    std::vector<std::string> u;
    for (const auto& c : columns) u.push_back(units.value(c.name, ""));
    return io::open_hdf5_sink(path, columns, u, chunk, error);
  }
#else
  (void)model;
  (void)format;
  (void)chunk;
#endif
  return io::open_csv_sink(path, columns, error);
}

std::string metrics_text(const RunResult& result) {
  json metrics = json::object();
  for (const auto& m : result.metrics) metrics[m.name] = m.defined ? number_or_null(m.value) : json(nullptr);
  return metrics.dump(2) + "\n";
}

}  // namespace

bool format_available(RecordFormat f) {
#ifdef STYLEPHASE_HAVE_HDF5
  return true;
#else
  return f == RecordFormat::Csv;
#endif
}

const char* signals_file_name(RecordFormat f) { return f == RecordFormat::Hdf5 ? "signals.h5" : "signals.csv"; }

std::string metrics_json_text(const RunResult& result) { return metrics_text(result); }

std::string manifest_json_text(const Model& model, const io::Recorder& recorder, const RunResult& result,
                               const RunInfo& info) {
  return manifest_json(model, recorder.columns(), info, &result, recorder.rows(), RecordFormat::Csv, {}).dump(2) + "\n";
}

bool write_run_dir(const std::string& dir, const Model& model, const io::Recorder& recorder,
                   const RunResult& result, const RunInfo& info, std::string* error) {
  if (std::string refusal = overwritten_input(dir, model.scene); !refusal.empty()) {
    if (error) *error = std::move(refusal);
    return false;
  }
  if (!io::make_dirs(dir, error)) return false;
  if (!io::write_file_atomic(dir + "/signals.csv", recorder.csv(), error)) return false;
  if (!io::write_file_atomic(dir + "/metrics.json", metrics_text(result), error)) return false;
  return io::write_file_atomic(dir + "/manifest.json", manifest_json_text(model, recorder, result, info), error);
}

bool RunWriter::begin(const std::string& dir, io::Recorder& recorder, const StreamOptions& options, std::string* error) {
  return start(dir, recorder, options, nullptr, error);
}

bool RunWriter::resume(const std::string& dir, io::Recorder& recorder, const StreamOptions& options,
                       const Checkpoint& c, std::string* error) {
  if (options.format != RecordFormat::Csv) {
    *error = "a checkpoint resumes a run that writes signals.csv, not " + std::string(signals_file_name(options.format));
    return false;
  }
  return start(dir, recorder, options, &c, error);
}

bool RunWriter::start(const std::string& dir, io::Recorder& recorder, const StreamOptions& options,
                      const Checkpoint* c, std::string* error) {
  if (std::string refusal = overwritten_input(dir, model_.scene); !refusal.empty()) {
    *error = std::move(refusal);
    return false;
  }
  if (!format_available(options.format)) {
    *error = std::string("this build of stylephase cannot write ") + signals_file_name(options.format) +
             " (it was built without HDF5)";
    return false;
  }
  dir_ = dir;
  options_ = options;
  recorder_ = &recorder;
  started_ = std::chrono::steady_clock::now();
  if (!io::make_dirs(dir, error)) return false;
  const size_t rows = c ? c->header.value("rows", size_t(0)) : 0;
  const double t = c ? c->header.value("last_t", 0.0) : 0.0;
  // First the manifest that says "running": from here on the directory is never taken for a
  // finished run, whatever it held before.
  const json manifest = manifest_json(model_, recorder.columns(), info_, nullptr, rows, options.format,
                                      json{{"t", t}, {"rows", rows}, {"wall_s", 0.0}});
  if (!io::write_file_atomic(dir + "/manifest.json", manifest.dump(2) + "\n", error)) return false;
  last_progress_ = std::chrono::steady_clock::now();
  std::filesystem::remove(dir + "/metrics.json");
  const size_t chunk = chunk_rows(model_, options.flush_every);
  std::unique_ptr<io::RowSink> sink;
  if (c) {
    const long bytes = c->header.value("signals_bytes", 0L);
    std::error_code ec;
    const auto size = std::filesystem::file_size(dir + "/signals.csv", ec);
    if (ec || bytes <= 0 || long(size) < bytes) {
      *error = dir + "/signals.csv is shorter than when the checkpoint was saved (" + std::to_string(bytes) +
               " bytes): it cannot be continued";
      return false;
    }
    sink = io::open_csv_sink(dir + "/signals.csv", recorder.columns(), error, bytes);
    if (!sink) return false;
    recorder.set_written(rows, t);
  } else {
    for (const char* stale : {"signals.csv", "signals.h5", "checkpoint.bin"}) std::filesystem::remove(dir + "/" + stale);
    sink = open_sink(dir + "/" + signals_file_name(options.format), options.format, model_, recorder.columns(), chunk,
                     error);
    if (!sink) return false;
  }
  if (options.wrap_sink) sink = options.wrap_sink(std::move(sink));
  recorder.stream_to(std::move(sink), chunk, [this](size_t rows, double t) { progress(rows, t, false); });
  return true;
}

bool RunWriter::checkpoint(const State& state, const RunProgress& progress, const nlohmann::ordered_json& meta,
                           std::string* error) {
  if (!recorder_ || !recorder_->sink() || options_.format != RecordFormat::Csv) {
    *error = "checkpoints are written for runs that stream signals.csv";
    return false;
  }
  if (!recorder_->flush()) {   // every row before this step on disk first
    *error = recorder_->error();
    return false;
  }
  Checkpoint c;
  c.header = meta;
  c.header["rows"] = recorder_->flushed_rows();
  c.header["last_t"] = recorder_->last_time();
  c.header["signals_bytes"] = recorder_->sink()->bytes();
  c.state = state;
  c.progress = progress;
  return write_checkpoint(dir_ + "/checkpoint.bin", c, error);
}

void RunWriter::progress(size_t rows, double t, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_progress_ < std::chrono::duration<double>(options_.progress_every)) return;
  last_progress_ = now;
  const double wall = std::chrono::duration<double>(now - started_).count();
  const json manifest = manifest_json(model_, recorder_->columns(), info_, nullptr, rows, options_.format,
                                      json{{"t", t}, {"rows", rows}, {"wall_s", wall}});
  std::string err;   // a failure here shows in the next write of the rows, which stops the run
  io::write_file_atomic(dir_ + "/manifest.json", manifest.dump(2) + "\n", &err);
}

bool RunWriter::finish(io::Recorder& recorder, const RunResult& result, std::string* error) {
  if (!recorder.finish()) {
    // The rows could not all be written (a full disk, say): the manifest says so, if it can.
    *error = recorder.error();
    RunResult failed = result;
    if (failed.outcome.kind != Outcome::Kind::Error)
      failed.outcome = {Outcome::Kind::Error, recorder.last_time(), recorder.error(), {}};
    const json manifest = manifest_json(model_, recorder.columns(), info_, &failed, recorder.flushed_rows(),
                                        options_.format, {});
    std::string ignored;
    io::write_file_atomic(dir_ + "/manifest.json", manifest.dump(2) + "\n", &ignored);
    return false;
  }
  if (!io::write_file_atomic(dir_ + "/metrics.json", metrics_text(result), error)) return false;
  const json manifest = manifest_json(model_, recorder.columns(), info_, &result, recorder.rows(), options_.format, {});
  if (!io::write_file_atomic(dir_ + "/manifest.json", manifest.dump(2) + "\n", error)) return false;
  // A checkpoint is kept only for a run that may be continued (interrupted, or an error).
  const auto k = result.outcome.kind;
  if (k != Outcome::Kind::Interrupted && k != Outcome::Kind::Error) std::filesystem::remove(dir_ + "/checkpoint.bin");
  return true;
}

}  // namespace sp::run
