// Timing helpers shared by the benchmarks: thread CPU time, and rates collected over
// repeated, alternating runs with their medians.
#pragma once

#include <time.h>

#include <algorithm>
#include <vector>

namespace sp::bench {

// CPU time of this thread [s]: on a shared, oversubscribed machine the wall clock also
// counts time spent waiting for a core.
inline double thread_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Steps per second by wall clock and by this thread's CPU time.
struct Rate {
  double wall = 0, cpu = 0;
};

// The runs of one case and their medians (and the spread of the CPU-time rates).
struct Runs {
  std::vector<double> wall, cpu;
  void add(const Rate& r) {
    wall.push_back(r.wall);
    cpu.push_back(r.cpu);
  }
  static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }
  Rate rate() const { return {median(wall), median(cpu)}; }
  double cpu_min() const { return *std::min_element(cpu.begin(), cpu.end()); }
  double cpu_max() const { return *std::max_element(cpu.begin(), cpu.end()); }
};

}  // namespace sp::bench
