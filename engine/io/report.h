// A self-contained HTML report of a run directory: outcome, manifest, metrics, plots of
// every recorded signal (grouped by entity) and, when link positions were recorded, a 3D
// replay of the bodies. One file, no external resources, viewable offline.
#pragma once

#include <string>

namespace sp::io {

/// Builds the report of `run_dir` (signals.csv, manifest.json, metrics.json).
/// Returns false and *error naming the file on failure.
bool make_html_report(const std::string& run_dir, std::string* html, std::string* error);

}  // namespace sp::io
