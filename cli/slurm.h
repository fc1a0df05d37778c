// Slurm helpers for `submit` and `status`: the submission record DIR/slurm/submit.json,
// shell quoting for the scripts, sbatch and squeue calls.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sp::cli {

struct SlurmSubmission {
  std::string array_job;        ///< the array job's id
  std::string collect_job;      ///< the collecting job's id
  std::string tasks;            ///< array indices submitted, e.g. "0-4" or "2,5"
  long per_task = 1;
  long points = 0;
  std::string command;          ///< the `stylephase submit` command line (resubmits what is not done)
  /// Earlier array jobs of this directory that still had tasks queued when this one was
  /// submitted (job id, points per task): their queued tasks are not submitted again.
  std::vector<std::pair<std::string, long>> earlier;
};

bool read_submission(const std::string& dir, SlurmSubmission* s);
bool write_submission(const std::string& dir, const SlurmSubmission& s, std::string* error);

/// 'text' quoted for bash.
std::string shell_quote(const std::string& s);
/// Runs a shell command; its stdout in *out; the exit status (or -1).
int run_capture(const std::string& command, std::string* out);
/// Array task ids of `job` that squeue lists (pending or running); empty without squeue
/// (then *available, when given, is false).
std::set<long> queued_tasks(const std::string& job, bool* available = nullptr);
/// The sweep points (of `points`) of the tasks squeue lists as pending or running, over the
/// submission's array job and its earlier ones; *available false when squeue did not answer.
std::set<long> queued_points(const SlurmSubmission& s, long points, bool* available);
/// "0-3,7,9-10" for a sorted set of indices.
std::string index_ranges(const std::vector<long>& sorted);

}  // namespace sp::cli
