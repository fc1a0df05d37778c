// The records of a sweep: one point.json per point directory (written by the process that
// ran the point, after its manifest), and DIR/sweep.json + DIR/sweep.csv made from them.
// sweep.json and sweep.csv hold only what the points' inputs determine (no wall times, no
// host names), so they are byte-identical whether the sweep ran serially, with -j, resumed
// or as a job array. docs/batch.md describes the schema.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sp::batch {

/// One swept parameter's value at a point.
struct SweptValue {
  std::string name;        ///< as `--set` takes it, e.g. "k_h" or "pg.k_h"
  std::string text;        ///< as written, e.g. "30 /s"
  std::optional<double> si;  ///< the value in SI units (absent when it is not a plain number)
  std::string unit;        ///< SI unit of `si`, e.g. "1/s" ("1" when dimensionless)
};

/// Outcomes in a sweep record: a run's outcome, or "failed" (it could not load, run or write),
/// or "missing" (not run, interrupted, or run with other inputs).
inline constexpr const char* kOutcomes[] = {"completed", "fell", "diverged", "failed", "missing"};

struct PointRecord {
  long point = 0;                 ///< 0-based index in the grid
  std::string dir;                ///< point directory, relative to the sweep directory
  std::vector<SweptValue> params;
  std::string outcome = "missing";
  bool complete = false;          ///< the run's data covers the experiment (completed or fell)
  std::optional<std::string> error;   ///< why it failed, diverged or is missing
  std::vector<std::pair<std::string, std::optional<double>>> metrics;
  // Not in sweep.json/csv (they differ between runs of the same inputs):
  std::string inputs_sha256;      ///< the reuse key (see cli/sweep.cc)
  double wall_s = 0.0;            ///< wall time of the point's process
  double max_rss_mb = 0.0;        ///< its peak resident memory
  /// A result that another run of the same inputs would reproduce (so it may be reused).
  bool final() const { return outcome == "completed" || outcome == "fell" || outcome == "diverged"; }
};

/// point.json of a point directory.
std::string point_json(const PointRecord& r);
/// Reads DIR/point.json; false (and *error) when absent or unreadable.
bool read_point_json(const std::string& path, PointRecord* r, std::string* error);

struct SweepHeader {
  std::string scene;                 ///< the scene path as given
  std::string scene_sha256;
  std::vector<std::string> swept;    ///< swept names, in grid order
  std::vector<std::string> units;    ///< SI unit per swept name ("" when not numeric)
  std::vector<std::string> metrics;  ///< metric names, in the scene's order
};

/// DIR/sweep.json: the header and every point (metrics listed in header order, null when absent).
std::string sweep_json(const SweepHeader& h, const std::vector<PointRecord>& points);
/// DIR/sweep.csv: point, one column per swept parameter (SI value; `name [unit]`), outcome,
/// complete, one column per metric (empty when undefined).
std::string sweep_csv(const SweepHeader& h, const std::vector<PointRecord>& points);

}  // namespace sp::batch
