#include "cli/slurm.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/io/atomic_file.h"

namespace sp::cli {

using json = nlohmann::ordered_json;

bool read_submission(const std::string& dir, SlurmSubmission* s) {
  std::string text, err;
  if (!io::read_file(dir + "/slurm/submit.json", &text, &err)) return false;
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  s->array_job = j.value("array_job", "");
  s->collect_job = j.value("collect_job", "");
  s->tasks = j.value("tasks", "");
  s->per_task = j.value("per_task", 1L);
  s->points = j.value("points", 0L);
  s->command = j.value("command", "");
  s->earlier.clear();
  if (j.contains("earlier") && j["earlier"].is_array())
    for (const auto& e : j["earlier"])
      if (e.is_object()) s->earlier.emplace_back(e.value("array_job", ""), e.value("per_task", 1L));
  return true;
}

bool write_submission(const std::string& dir, const SlurmSubmission& s, std::string* error) {
  json j = {{"array_job", s.array_job}, {"collect_job", s.collect_job}, {"tasks", s.tasks},
            {"per_task", s.per_task},   {"points", s.points},           {"command", s.command}};
  if (!s.earlier.empty()) {
    json e = json::array();
    for (const auto& [job, per_task] : s.earlier) e.push_back({{"array_job", job}, {"per_task", per_task}});
    j["earlier"] = e;
  }
  return io::write_file_atomic(dir + "/slurm/submit.json", j.dump(2) + "\n", error);
}

std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s)
    if (!(isalnum(static_cast<unsigned char>(c)) || std::string("-_./=:,+@%").find(c) != std::string::npos)) plain = false;
  if (plain) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_capture(const std::string& command, std::string* out) {
  out->clear();
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out->append(buf, n);
  int st = ::pclose(p);
  return st < 0 ? -1 : WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

std::set<long> queued_tasks(const std::string& job, bool* available) {
  std::set<long> out;
  if (available) *available = true;
  if (job.empty()) return out;
  std::string text;
  // squeue exits 1 for a job id it no longer knows (an array long ended): nothing queued.
  const int rc = run_capture("squeue -h -r -j " + shell_quote(job) + " -o %K 2>&1", &text);
  if (rc != 0) {
    if (available && text.find("Invalid job id") == std::string::npos) *available = false;
    return out;
  }
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    char* end = nullptr;
    long t = std::strtol(line.c_str(), &end, 10);
    if (end != line.c_str()) out.insert(t);
  }
  return out;
}

std::set<long> queued_points(const SlurmSubmission& s, long points, bool* available) {
  std::set<long> out;
  *available = true;
  std::vector<std::pair<std::string, long>> jobs = s.earlier;
  jobs.emplace_back(s.array_job, s.per_task);
  for (const auto& [job, per_task] : jobs) {
    bool ok = true;
    for (long t : queued_tasks(job, &ok))
      for (long k = t * per_task; k < std::min(points, (t + 1) * per_task); ++k) out.insert(k);
    if (!ok) *available = false;
  }
  return out;
}

std::string index_ranges(const std::vector<long>& v) {
  std::string s;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    s += (s.empty() ? "" : ",") + std::to_string(v[i]);
    if (j > i) s += "-" + std::to_string(v[j]);
    i = j + 1;
  }
  return s;
}

}  // namespace sp::cli
