// Speed-up of `stylephase run -j N` over `-j 1` on the same sweep, measured in this process:
// the two are run alternately (fresh output directory, --force) and the medians compared.
//   bench_sweep [--jobs N] [--reps R] [SCENE [RUN ARGS...]]
// Default: tests/cli/batch_pendulum.sps with 8 points of 100 s simulated each (about 0.5 s of wall time). For the Fig. 17
// grid: bench_sweep --jobs 2 scenes/<grid>.sps
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

// Wall time of one run; *cpu: user + system time of it and its point processes.
double run_once(const std::vector<std::string>& args, double* cpu) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    execv(argv[0], argv.data());
    std::perror("execv");
    _exit(127);
  }
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  *cpu = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!WIFEXITED(status) || (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 1)) {
    std::fprintf(stderr, "bench_sweep: the run failed (status %d)\n", status);
    std::exit(1);
  }
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int jobs = 2, reps = 3;
  std::vector<std::string> rest;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--jobs" && i + 1 < argc) jobs = std::atoi(argv[++i]);
    else if (a == "--reps" && i + 1 < argc) reps = std::atoi(argv[++i]);
    else rest.push_back(a);
  }
  if (rest.empty())
    rest = {std::string(SP_SOURCE_DIR) + "/tests/cli/batch_pendulum.sps", "--set=experiment.duration=100 s",
            "--sweep=amp=2,4,6,8,10,11,9,7deg"};
  const std::string out = (std::filesystem::temp_directory_path() / ("bench_sweep." + std::to_string(getpid()))).string();
  auto args_for = [&](int j) {
    std::vector<std::string> a = {SP_STYLEPHASE_EXE, "run", rest[0], "-o", out, "-q", "--force", "-j", std::to_string(j)};
    a.insert(a.end(), rest.begin() + 1, rest.end());
    return a;
  };
  std::vector<double> t1, tn, c1, cn;
  for (int r = 0; r < reps; ++r) {
    double c = 0;
    std::filesystem::remove_all(out);
    t1.push_back(run_once(args_for(1), &c));
    c1.push_back(c);
    std::filesystem::remove_all(out);
    tn.push_back(run_once(args_for(jobs), &c));
    cn.push_back(c);
  }
  std::filesystem::remove_all(out);
  const double a = median(t1), b = median(tn);
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf("sweep %s: -j 1 %.2f s, -j %d %.2f s wall (medians of %d); speed-up %.2fx on %ld cores (load average "
              "%.1f)\n", rest[0].c_str(), a, jobs, b, reps, a / b, sysconf(_SC_NPROCESSORS_ONLN), load[0]);
  std::printf("  CPU time (user + system, all processes): -j 1 %.2f s, -j %d %.2f s: ratio %.2f\n", median(c1), jobs,
              median(cn), median(cn) / median(c1));
  // How busy the point processes keep the cores: CPU time / (wall time x processes at once).
  // -j 1 is the baseline (one process, no scheduling gaps but the loop's own); an executor that
  // idles between points shows as a -j N fraction well below -j 1's.
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  const double par = double(std::min<long>(jobs, cores));
  std::printf("  busy fraction (CPU / (wall x min(jobs, cores))): -j 1 %.3f, -j %d %.3f: ratio %.3f\n", median(c1) / a,
              jobs, median(cn) / (b * par), (median(cn) / (b * par)) / (median(c1) / a));
  return 0;
}
