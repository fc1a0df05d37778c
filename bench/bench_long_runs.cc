// Long runs (issue 27, docs/long-runs.md): peak memory, time spent writing the results and
// the size of the signals file against the duration and the format, for scenes/walk.sps (the
// 22-DOF humanoid walking; 53 recorded columns every 10 ms). Cases: "in memory" (the recorder
// keeps every row and write_run_dir writes signals.csv at the end: the way runs were written
// before streaming), "csv" and "hdf5" (streamed by RunWriter in chunks of 1 s). Each case runs
// in a child process of this bench (fork) so that its peak resident memory is its own
// (wait4's ru_maxrss). Write time: thread CPU time inside the signals file's sink (streamed),
// or of write_run_dir (in memory). Baseline: the first duration's in-memory case, in the same
// run of the bench; every figure is also printed as a ratio to it.
//   build/bench/bench_long_runs     (SP_BENCH_DURATIONS=60,600 simulated seconds;
//                                    SP_BENCH_SCENE=walk.sps under scenes/)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench/timing.h"
#include "cli/scene_loading.h"
#include "engine/io/row_sinks.h"
#include "engine/run/run_dir.h"
#include "engine/run/state.h"

namespace {

using namespace sp;
using bench::thread_cpu_seconds;

// Times every call into the sink it wraps.
class TimedSink final : public io::RowSink {
 public:
  TimedSink(std::unique_ptr<io::RowSink> s, double* cpu) : s_(std::move(s)), cpu_(cpu) {}
  bool write_rows(std::span<const double> t, std::span<const double> d, std::string* e) override {
    return timed([&] { return s_->write_rows(t, d, e); });
  }
  bool flush(std::string* e) override { return timed([&] { return s_->flush(e); }); }
  bool close(std::string* e) override { return timed([&] { return s_->close(e); }); }
  std::string file_name() const override { return s_->file_name(); }
  long bytes() const override { return s_->bytes(); }

 private:
  template <class F>
  bool timed(F f) {
    const double c0 = thread_cpu_seconds();
    const bool ok = f();
    *cpu_ += thread_cpu_seconds() - c0;
    return ok;
  }
  std::unique_ptr<io::RowSink> s_;
  double* cpu_;
};

struct Figures {
  double rss_mb = 0, write_s = 0, bytes = 0, rows = 0;
};

// One case, in this (child) process: writes "write_s bytes rows" to fd.
int run_case(const std::string& scene, double duration, const std::string& mode, const std::string& dir, int fd) {
  cli::CompiledScene c = cli::load_and_compile(scene, {"experiment.duration=" + std::to_string(duration) + "s"});
  if (!c.model) return 1;
  const run::Model& model = *c.model;
  run::State state = run::make_state(model);
  io::Recorder rec = run::make_recorder(model);
  run::RunInfo info{{{"stylephase", "bench"}}, {"bench_long_runs"}};
  double write = 0;
  std::string err, file = dir + "/signals.csv";
  if (mode == "in memory") {
    const run::RunResult r = run::run(model, state, rec);
    const double c0 = thread_cpu_seconds();
    if (!run::write_run_dir(dir, model, rec, r, info, &err)) return std::fprintf(stderr, "%s\n", err.c_str()), 1;
    write = thread_cpu_seconds() - c0;
  } else {
    run::StreamOptions o;
    o.format = mode == "hdf5" ? run::RecordFormat::Hdf5 : run::RecordFormat::Csv;
    if (!run::format_available(o.format)) return 3;
    o.wrap_sink = [&](std::unique_ptr<io::RowSink> s) { return std::make_unique<TimedSink>(std::move(s), &write); };
    run::RunWriter w(model, info);
    if (!w.begin(dir, rec, o, &err)) return std::fprintf(stderr, "%s\n", err.c_str()), 1;
    const run::RunResult r = run::run(model, state, rec);
    if (!w.finish(rec, r, &err)) return std::fprintf(stderr, "%s\n", err.c_str()), 1;
    file = dir + "/" + run::signals_file_name(o.format);
  }
  std::error_code ec;
  const double bytes = double(std::filesystem::file_size(file, ec));
  const std::string line = std::to_string(write) + " " + std::to_string(bytes) + " " + std::to_string(rec.rows()) + "\n";
  return ::write(fd, line.data(), line.size()) == ssize_t(line.size()) ? 0 : 1;
}

bool measure(const std::string& scene, double duration, const std::string& mode, Figures* f) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("sp_bench_long_runs." + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  int p[2];
  if (::pipe(p) != 0) return false;
  std::fflush(stdout);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(p[0]);
    ::_exit(run_case(scene, duration, mode, dir, p[1]));
  }
  ::close(p[1]);
  std::string out;
  char buf[256];
  for (ssize_t n; (n = ::read(p[0], buf, sizeof buf)) > 0;) out.append(buf, size_t(n));
  ::close(p[0]);
  int status = 0;
  struct rusage ru {};
  ::wait4(pid, &status, 0, &ru);
  std::filesystem::remove_all(dir);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  std::istringstream in(out);
  in >> f->write_s >> f->bytes >> f->rows;
  f->rss_mb = double(ru.ru_maxrss) / 1024.0;
  return true;
}

}  // namespace

int main() {
  const std::string root = SP_SOURCE_DIR;
  const std::string scene = root + "/scenes/" + (std::getenv("SP_BENCH_SCENE") ? std::getenv("SP_BENCH_SCENE") : "walk.sps");
  std::vector<double> durations;
  {
    std::istringstream in(std::getenv("SP_BENCH_DURATIONS") ? std::getenv("SP_BENCH_DURATIONS") : "60,600");
    for (std::string d; std::getline(in, d, ',');) durations.push_back(std::atof(d.c_str()));
  }
  std::printf("bench_long_runs: %s; peak RSS of each case's process, write time = thread CPU time in the signals file's writer\n",
              scene.c_str());
  std::printf("  %9s  %-9s  %9s %7s  %9s %7s %11s  %9s %7s\n", "duration", "format", "peak MB", "ratio", "write s",
              "ratio", "per sim s", "file MB", "ratio");
  Figures base;
  bool have_base = false;
  for (double d : durations) {
    Figures csv_same;
    for (const char* mode : {"in memory", "csv", "hdf5"}) {
      Figures f;
      if (!measure(scene, d, mode, &f)) {
        std::printf("  %8.0fs  %-9s  (not run: %s)\n", d, mode,
                    std::string(mode) == "hdf5" ? "built without HDF5, or it failed" : "failed");
        continue;
      }
      if (!have_base) base = f, have_base = true;
      if (std::string(mode) == "csv") csv_same = f;
      // write time per simulated second, as a ratio to the baseline's
      const double per = f.write_s / d, base_per = base.write_s / durations[0];
      std::printf("  %8.0fs  %-9s  %9.1f %7.2f  %9.3f %7.2f %11.2f  %9.2f %7.2f%s\n", d, mode, f.rss_mb, f.rss_mb / base.rss_mb,
                  f.write_s, f.write_s / base.write_s, per / base_per, f.bytes / 1e6, f.bytes / base.bytes,
                  std::string(mode) == "hdf5" && csv_same.bytes > 0
                      ? ("  (csv/hdf5 size " + std::to_string(csv_same.bytes / f.bytes).substr(0, 4) + "x, write time " +
                         std::to_string(f.write_s / csv_same.write_s).substr(0, 4) + " of csv)").c_str()
                      : "");
    }
  }
  std::printf("  ratio columns: to the baseline (the first line); 'per sim s': write time per simulated second, to the baseline's\n");
  return 0;
}
