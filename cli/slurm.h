// Slurm helpers for `submit` and `status`: the submission record DIR/slurm/submit.json,
// shell quoting for the scripts, sbatch and squeue calls.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace sp::cli {

struct SlurmSubmission {
  std::string array_job;        ///< the array job's id
  std::string collect_job;      ///< the collecting job's id
  std::string tasks;            ///< array indices submitted, e.g. "0-4" or "2,5"
  long per_task = 1;
  long points = 0;
  std::string command;          ///< the `stylephase submit` command line (resubmits what is not done)
};

bool read_submission(const std::string& dir, SlurmSubmission* s);
bool write_submission(const std::string& dir, const SlurmSubmission& s, std::string* error);

/// 'text' quoted for bash.
std::string shell_quote(const std::string& s);
/// Runs a shell command; its stdout in *out; the exit status (or -1).
int run_capture(const std::string& command, std::string* out);
/// Array task ids of `job` that squeue lists (pending or running); empty without squeue.
std::set<long> queued_tasks(const std::string& job);
/// "0-3,7,9-10" for a sorted set of indices.
std::string index_ranges(const std::vector<long>& sorted);

}  // namespace sp::cli
