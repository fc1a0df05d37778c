// Self-contained HTML reports (docs/report.md). A run directory's page: outcome banner,
// metrics with their windows ("not reached" for a window past the run's end), the
// experiment's figures (uPlot: overlaid signals with SI units, events, zoom, linked time
// cursor) and a 3D replay of the bodies (three.js, world frame) from recorded link
// positions. A sweep directory's page: one row per point with outcome, metrics and a link
// to the point's report, and each metric plotted against the swept values. One file each,
// no external resources, viewable offline; the data is stored as float32 / int16 in the page.
#pragma once

#include <string>
#include <vector>

namespace sp::io {

/// Builds the report of `run_dir` (signals.csv, manifest.json, metrics.json). A missing
/// manifest or signals.csv (not both) gives a partial page that says so; a signals.csv with
/// fewer rows than the manifest's `recorded_rows`, or a cut last row, is reported truncated.
/// Returns false and *error naming the file on failure.
bool make_html_report(const std::string& run_dir, std::string* html, std::string* error);

/// One page comparing several run directories: every figure of the first run with the same
/// signals of the others overlaid (docs/report.md, "Comparing runs").
bool make_overlay_report(const std::vector<std::string>& run_dirs, std::string* html, std::string* error);

/// True if `dir` holds a sweep (DIR/sweep.json).
bool is_sweep_dir(const std::string& dir);

/// A sweep with 2 to this many points that have pages also gets DIR/compare.html, all of them
/// overlaid (make_overlay_report); its index page picks which to show.
constexpr size_t kMaxOverlaidPoints = 16;

/// Builds the index page of a sweep directory; *point_dirs receives the run directories of
/// the points that have a manifest (their reports are linked as DIR/<point>/report.html).
bool make_sweep_report(const std::string& dir, std::string* html, std::vector<std::string>* point_dirs,
                       std::string* error);

}  // namespace sp::io
