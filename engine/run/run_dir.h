// The run directory: signals.csv, metrics.json and manifest.json, each written under a
// temporary name and renamed when complete; the manifest is written last, so a directory
// with a manifest is a finished run (its "complete" field says whether the data covers the
// whole experiment).
#pragma once

#include <map>
#include <string>

#include "engine/io/recorder.h"
#include "engine/run/run_loop.h"

namespace sp::run {

struct RunInfo {
  std::map<std::string, std::string> versions;   ///< stylephase, bullet, sundials, cgal, eigen
  std::vector<std::string> command_line;
};

/// Empty, or the error message naming the input of the run (a scene file, or a file named by a
/// node's parameters) that writing the run directory `dir` would replace, and with which file.
std::string overwritten_input(const std::string& dir, const spec::Scene& scene);

/// Writes the run directory. Returns false and *error naming the file on failure; refuses
/// (before writing anything) when it would replace an input (overwritten_input).
bool write_run_dir(const std::string& dir, const Model& model, const io::Recorder& recorder,
                   const RunResult& result, const RunInfo& info, std::string* error);

}  // namespace sp::run
