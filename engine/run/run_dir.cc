#include "engine/run/run_dir.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.h"
#include "engine/io/report_info.h"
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

bool write_run_dir(const std::string& dir, const Model& model, const io::Recorder& recorder,
                   const RunResult& result, const RunInfo& info, std::string* error) {
  if (std::string refusal = overwritten_input(dir, model.scene); !refusal.empty()) {
    if (error) *error = std::move(refusal);
    return false;
  }
  if (!io::make_dirs(dir, error)) return false;
  if (!io::write_file_atomic(dir + "/signals.csv", recorder.csv(), error)) return false;

  json metrics = json::object();
  for (const auto& m : result.metrics) metrics[m.name] = m.defined ? number_or_null(m.value) : json(nullptr);
  if (!io::write_file_atomic(dir + "/metrics.json", metrics.dump(2) + "\n", error)) return false;

  const spec::Scene& sc = model.scene;
  json manifest;
  manifest["format"] = "stylephase-run/1";
  manifest["outcome"] = outcome_name(result.outcome.kind);
  manifest["outcome_text"] = result.outcome.describe();
  if (result.outcome.kind != Outcome::Kind::Completed) manifest["stopped_at"] = result.outcome.t;
  manifest["complete"] = result.outcome.complete();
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
  manifest["recorded_rows"] = recorder.rows();
  // Why a metric may be null in metrics.json: its window (docs/language.md, "The experiment").
  json windows = json::object();
  for (size_t i = 0; i < result.metrics.size() && i < model.metrics.size(); ++i) {
    const MetricValue& v = result.metrics[i];
    const CompiledMetric& m = model.metrics[i];
    windows[v.name] = {{"reducer", m.reducer},
                       {"from", m.from},
                       {"to", number_or_null(m.to)},
                       {"window", MetricValue::window_name(v.window)},
                       {"samples", v.samples}};
  }
  manifest["metric_windows"] = windows;
  // The bodies' link trees, so that reports can draw recorded link positions.
  json bodies = json::array();
  for (const auto& b : sc.bodies) {
    json links = json::array();
    for (const auto& l : b.links)
      links.push_back({{"name", l.name}, {"parent", l.parent >= 0 ? json(b.links[l.parent].name) : json(nullptr)}});
    bodies.push_back({{"name", b.name}, {"links", links}});
  }
  manifest["bodies"] = bodies;
  manifest["report"] = io::report_info(sc, recorder.columns());   // figures, events, units (docs/report.md)
  manifest["versions"] = info.versions;
  manifest["command_line"] = info.command_line;
  // The only field that differs between two runs of the same scene, seed and build.
  manifest["wall_time_s"] = result.wall_time;
  return io::write_file_atomic(dir + "/manifest.json", manifest.dump(2) + "\n", error);
}

}  // namespace sp::run
