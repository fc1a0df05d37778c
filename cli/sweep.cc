#include "cli/sweep.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "cli/scene_loading.h"
#include "dsl/load.h"
#include "dsl/units/units.h"
#include "engine/batch/claim.h"
#include "engine/io/atomic_file.h"
#include "engine/io/sha256.h"
#include "engine/run/checkpoint.h"
#include "engine/run/run_dir.h"
#include "stylephase_version.h"

namespace sp::cli {
namespace {

using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------- the grid

struct Axis {
  std::string name;
  std::vector<std::string> values;
  std::vector<spec::Span> spans;  ///< where each value is written (scene sweeps only)
  bool from_cli = false;
};

// Splits at commas outside brackets and parentheses.
std::vector<std::string> split_top(const std::string& s) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (char c : s) {
    if (c == '[' || c == '(') ++depth;
    if (c == ']' || c == ')') --depth;
    if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  for (auto& x : out) {
    x.erase(0, x.find_first_not_of(" \t"));
    x.erase(x.find_last_not_of(" \t") + 1);
  }
  return out;
}

// --sweep NAME=V1,V2,...: a unit written after the last value only (`k_h=10,30,100/s`)
// applies to every plain number before it, as in the scene's `sweep k_h in [10, 30, 100] /s`.
bool parse_cli_sweep(const std::string& arg, Axis* axis, std::vector<dsl::Diagnostic>* diagnostics) {
  auto usage = [&](const std::string& text) {
    if (diagnostics) diagnostics->push_back({{}, text, {}});
    else std::fprintf(stderr, "stylephase: error: %s\n", text.c_str());
  };
  auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size()) {
    usage("--sweep expects NAME=V1,V2,..., got '" + arg + "'");
    return false;
  }
  axis->name = arg.substr(0, eq);
  axis->from_cli = true;
  axis->values = split_top(arg.substr(eq + 1));
  for (const auto& v : axis->values)
    if (v.empty()) {
      usage("--sweep " + axis->name + ": an empty value in '" + arg + "'");
      return false;
    }
  static const std::regex plain(R"(^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$)");
  static const std::regex with_unit(R"(^([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([A-Za-z/*^].*)$)");
  std::smatch m;
  const std::string last = axis->values.back();
  bool others_plain = std::all_of(axis->values.begin(), axis->values.end() - 1,
                                  [](const std::string& v) { return std::regex_match(v, plain); });
  if (axis->values.size() > 1 && others_plain && std::regex_match(last, m, with_unit)) {
    const std::string unit = m[2].str();
    for (auto& v : axis->values) {
      std::smatch n;
      if (std::regex_match(v, n, with_unit)) v = n[1].str();
      v += " " + unit;
    }
  }
  return true;
}

std::string safe_dir_name(std::string s) {
  for (char& c : s)
    if (c == '/' || c == ' ' || c == '*') c = '_';
  return s;
}

// Renders a point's check errors at the sweep value that caused them.
// The same error at several points is printed once (at its first point).
std::string point_diagnostics(const dsl::LoadResult& r, const std::vector<Axis>& axes, const std::vector<size_t>& idx,
                              const std::string& point_text, std::set<std::string>* seen,
                              std::vector<dsl::Diagnostic>* keep = nullptr) {
  std::string out;
  for (dsl::Diagnostic d : r.diagnostics.list()) {
    const std::string& f = d.span.file;
    const Axis* axis = nullptr;
    size_t ai = 0;
    if (f.rfind("<--set ", 0) == 0 && f.size() > 8)
      for (size_t i = 0; i < axes.size(); ++i)
        if (axes[i].name == f.substr(7, f.size() - 8)) axis = &axes[(ai = i)];
    if (axis && !axis->from_cli) {
      d.span = axis->spans[idx[ai]];
      const std::string from = "--set " + axis->name;
      if (d.message.rfind(from, 0) == 0) d.message = "sweep value for '" + axis->name + "'" + d.message.substr(from.size());
      d.notes.push_back("in sweep point " + point_text);
    } else if (axis) {
      d.notes.push_back("the value comes from --sweep " + axis->name + " (sweep point " + point_text + ")");
    } else {
      d.notes.push_back("while checking sweep point " + point_text);
    }
    dsl::Diagnostic key = d;
    key.notes.pop_back();
    if (!seen->insert(dsl::render_diagnostic(key)).second) continue;
    if (keep) keep->push_back(d);
    else out += dsl::render_diagnostic(d);
  }
  return out;
}

// What a checkpoint must be resumed with: the same build, scene files (by content) and overrides.
std::string checkpoint_key(const spec::Scene& scene, const std::vector<std::string>& sets) {
  json files = json::array();
  for (const auto& f : scene.files) files.push_back(f.sha256.empty() ? io::sha256_file(f.path) : f.sha256);
  json j = {{"format", "stylephase-checkpoint/1"}, {"build", build_id()}, {"scene_files", files}, {"overrides", sets}};
  return io::sha256_hex(j.dump());
}

// Files are named by absolute path, so that the key does not depend on the directory the
// sweep is run, submitted or inspected from (`status` reads absolute paths from batch.json).
std::string absolute_path(const std::string& path) {
  std::error_code ec;
  std::filesystem::path a = std::filesystem::absolute(path, ec);
  return ec ? path : a.lexically_normal().string();
}

std::string inputs_key(const spec::Scene& scene, const std::vector<std::string>& sets,
                       const std::vector<std::string>& plugins) {
  json files = json::array();
  for (const auto& f : scene.files)
    files.push_back({absolute_path(f.path), f.sha256.empty() ? io::sha256_file(f.path) : f.sha256});
  json plug = json::array();
  for (const auto& p : plugins) plug.push_back({absolute_path(p), io::sha256_file(p)});
  json j = {{"format", "stylephase-point/1"}, {"build", build_id()}, {"scene_files", files}, {"overrides", sets},
            {"plugins", plug}};
  return io::sha256_hex(j.dump());
}

// ---------------------------------------------------------------- signals

volatile sig_atomic_t g_signal = 0;
// The executor's self-pipe: SIGCHLD and the stopping signals write a byte, so that its loop
// blocks in poll() until a point ends, a signal comes or a waiting point is due (no polling).
int g_wake[2] = {-1, -1};
void wake() {
  const int e = errno;
  if (g_wake[1] >= 0) (void)!::write(g_wake[1], "x", 1);
  errno = e;
}
void on_parent_signal(int s) {
  g_signal = s;
  wake();
}
void on_sigchld(int) { wake(); }
void on_child_signal(int s) {
  g_signal = s;
  run::request_stop(s);
}

struct SignalScope {
  struct sigaction old[3];
  static constexpr int sigs[3] = {SIGTERM, SIGINT, SIGHUP};
  explicit SignalScope(void (*fn)(int)) {
    struct sigaction sa {};
    sa.sa_handler = fn;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 3; ++i) sigaction(sigs[i], &sa, &old[i]);
  }
  ~SignalScope() {
    for (int i = 0; i < 3; ++i) sigaction(sigs[i], &old[i], nullptr);
  }
};

// ---------------------------------------------------------------- progress

std::string duration_text(double s) {
  char b[32];
  if (s < 60) std::snprintf(b, sizeof b, "%.1f s", s);
  else if (s < 3600) std::snprintf(b, sizeof b, "%dm%02ds", int(s) / 60, int(s) % 60);
  else std::snprintf(b, sizeof b, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return b;
}

// Per-point lines on stdout (line-buffered, so logs of killed tasks keep them) and, on a
// terminal, a progress bar on stderr redrawn in place.
class Progress {
 public:
  Progress(size_t total, int jobs, bool quiet) : total_(total), jobs_(jobs), quiet_(quiet), tty_(!quiet && isatty(2)) {}
  void line(const std::string& s) {
    if (quiet_) return;
    clear_bar();
    std::fprintf(stdout, "%s\n", s.c_str());
    std::fflush(stdout);
    draw(true);
  }
  /// A point ended: `outcome` as in its record; wall < 0 for a point not run here.
  void finished(const std::string& outcome, double wall) {
    ++ended_;
    if (outcome == "failed" || outcome == "diverged") ++failed_;
    if (wall >= 0) walls_.push_back(wall);
  }
  void set_running(size_t n) { running_ = n; }
  bool has_bar() const { return tty_; }
  std::string counts() const {
    // Ended points: done (completed or fell) and failed (failed or diverged) counted apart.
    std::string s = std::to_string(ended_) + "/" + std::to_string(total_) + " ended, " +
                    std::to_string(ended_ - failed_) + " done, " + std::to_string(failed_) + " failed";
    if (double e = eta(); e >= 0) s += ", ETA " + duration_text(e);
    return s;
  }
  void draw(bool force = false) {
    if (!tty_) return;
    auto now = Clock::now();
    if (!force && now - last_draw_ < std::chrono::milliseconds(250)) return;
    last_draw_ = now;
    const int width = 30;
    int filled = total_ ? int(width * ended_ / total_) : width;
    std::string bar(size_t(filled), '#');
    bar += std::string(size_t(width - filled), '.');
    std::fprintf(stderr, "\r\033[K[%s] %s, %zu running", bar.c_str(), counts().c_str(), running_);
    std::fflush(stderr);
    drawn_ = true;
  }
  void clear_bar() {
    if (tty_ && drawn_) std::fputs("\r\033[K", stderr);
    drawn_ = false;
  }
  ~Progress() { clear_bar(); }

 private:
  double eta() const {
    if (walls_.empty()) return -1;
    double mean = 0;
    for (double w : walls_) mean += w;
    mean /= double(walls_.size());
    return mean * double(total_ - ended_) / double(std::max(1, jobs_));
  }
  size_t total_, ended_ = 0, failed_ = 0, running_ = 0;
  int jobs_;
  bool quiet_, tty_, drawn_ = false;
  std::vector<double> walls_;
  Clock::time_point last_draw_{};
};

// ---------------------------------------------------------------- point records

batch::PointRecord blank_record(const GridPoint& p) {
  batch::PointRecord r;
  r.point = p.index;
  r.dir = p.dir;
  r.params = p.params;
  r.inputs_sha256 = p.key;
  return r;
}

// The record found in the point's directory (without looking at claims).
PointState state_from_files(const std::string& out, const GridPoint& p) {
  PointState st{blank_record(p), "missing", ""};
  st.record.error = "not run";
  const std::string pdir = out + "/" + p.dir;
  batch::PointRecord rec;
  std::string err;
  if (batch::read_point_json(pdir + "/point.json", &rec, &err)) {
    if (rec.inputs_sha256 != p.key) {
      st.state = "stale";
      st.record.error = "run earlier with other inputs (scene, imports, overrides, plugins or build changed)";
      return st;
    }
    rec.params = p.params;  // as the grid spells them
    rec.point = p.index;
    rec.dir = p.dir;
    st.record = rec;
    st.state = rec.final() ? "done" : rec.outcome == "failed" ? "failed" : "missing";
    return st;
  }
  if (std::filesystem::exists(pdir + "/manifest.json")) st.record.error = "an earlier run left no point record";
  return st;
}

std::string describe_record(const batch::PointRecord& r) {
  std::string s = r.outcome;
  if (r.error && r.outcome != "completed" && r.outcome != "fell") s += " (" + *r.error + ")";
  return s;
}

void trim_error(batch::PointRecord& r) {
  if (!r.error) return;
  std::string& e = *r.error;
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
}

// A point's process: the run, its record, a clean end on SIGTERM (and when the parent dies).
[[noreturn]] void child_main(const SweepArgs& args, const GridPoint& p, const std::string& pdir, pid_t parent,
                             const std::vector<int>& other_fds, const RunIntoOptions& run_options) {
  SignalScope sig(on_child_signal);
  if (g_signal) run::request_stop();  // a signal that came between fork() and here
  ::signal(SIGCHLD, SIG_DFL);
  for (int& fd : g_wake) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(128 + SIGTERM);
  for (int fd : other_fds) ::close(fd);
  batch::PointRecord rec = blank_record(p);
  int rc = run_into(args.file, p.sets, pdir, true, &rec, run_options);
  std::fflush(stdout);
  std::fflush(stderr);
  ::_exit(rc);
}

std::string exit_text(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                                  strsignal(WTERMSIG(status)) + ")";
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

// ---------------------------------------------------------------- public

std::vector<std::string> SweepArgs::argv() const {
  std::vector<std::string> v;
  for (const auto& x : sets) v.push_back("--set=" + x);
  for (const auto& x : sweeps) v.push_back("--sweep=" + x);
  for (const auto& x : plugins) v.push_back("--plugin=" + x);
  return v;
}

namespace {
std::string& build_binary() {
  static std::string path = "/proc/self/exe";
  return path;
}
}  // namespace

void set_build_binary(const std::string& path) { build_binary() = path; }

const std::string& build_id() {
  static const std::string id = std::string("stylephase ") + STYLEPHASE_VERSION + " exe " +
                                io::sha256_file(build_binary());
  return id;
}

bool check_writable(const std::string& dir, const char* command) {
  std::string err;
  const std::string probe = dir + "/.stylephase-write-test";
  if (!io::make_dirs(dir, &err) || !io::write_file_atomic(probe, "", &err)) {
    std::fprintf(stderr, "stylephase %s: error: cannot write the output directory: %s\n", command, err.c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::remove(probe, ec);
  return true;
}

std::optional<Grid> build_grid(const SweepArgs& a, int* exit_code, std::vector<dsl::Diagnostic>* diagnostics) {
  // An error: printed, or (diagnostics) kept; `text` is what follows "stylephase: error: ".
  auto usage = [&](const std::string& text) {
    if (diagnostics) diagnostics->push_back({{}, text, {}});
    else std::fprintf(stderr, "stylephase: error: %s\n", text.c_str());
  };
  LoadedScene base;
  if (diagnostics) {
    QuietCompile q = load_quietly(a.file, a.sets, false);
    diagnostics->insert(diagnostics->end(), q.diagnostics.begin(), q.diagnostics.end());
    base.scene = std::move(q.scene);
    base.exit_code = q.exit_code;
  } else {
    base = load_scene_only(a.file, a.sets);
  }
  if (!base.scene) {
    *exit_code = base.exit_code;
    return std::nullopt;
  }
  const spec::Scene& scene = *base.scene;
  std::vector<Axis> axes;
  for (const auto& sw : scene.experiment.sweeps) axes.push_back({sw.param, sw.values, sw.value_spans, false});
  for (const auto& s : a.sweeps) {
    Axis ax;
    if (!parse_cli_sweep(s, &ax, diagnostics)) {
      *exit_code = 2;
      return std::nullopt;
    }
    auto it = std::find_if(axes.begin(), axes.end(), [&](const Axis& x) { return x.name == ax.name; });
    if (it == axes.end()) axes.push_back(std::move(ax));
    else if (it->from_cli) {
      usage("--sweep " + ax.name + " is given twice");
      *exit_code = 2;
      return std::nullopt;
    } else *it = std::move(ax);
  }
  // --set of a name the scene sweeps fixes it: that sweep is dropped (with --sweep as well: an error).
  for (const auto& s : a.sets) {
    const std::string name = s.substr(0, s.find('='));
    auto it = std::find_if(axes.begin(), axes.end(), [&](const Axis& x) { return x.name == name; });
    if (it == axes.end()) continue;
    if (it->from_cli) {
      usage("--set " + s + " and --sweep " + name + ": give '" + name + "' one way only");
      *exit_code = 2;
      return std::nullopt;
    }
    axes.erase(it);
  }
  for (const auto& ax : axes)
    for (size_t i = 0; i < ax.values.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (ax.values[i] == ax.values[j]) {
          const std::string text = "the sweep of '" + ax.name + "' lists " + ax.values[i] + " twice";
          if (ax.from_cli) usage("--sweep: " + text);
          else if (diagnostics) diagnostics->push_back({ax.spans[i], text, {}});
          else std::fputs(dsl::render_error(ax.spans[i], text).c_str(), stderr);
          *exit_code = ax.from_cli ? 2 : 1;
          return std::nullopt;
        }
  Grid g;
  g.header.scene = a.file;
  g.header.scene_sha256 = scene.files.empty() ? io::sha256_file(a.file) : scene.files[0].sha256;
  if (g.header.scene_sha256.empty()) g.header.scene_sha256 = io::sha256_file(a.file);
  for (const auto& ax : axes) g.header.swept.push_back(ax.name);
  for (const auto& m : scene.experiment.metrics) g.header.metrics.push_back(m.name);
  g.header.units.assign(axes.size(), "");
  if (axes.empty()) return g;

  // Cartesian product, in the order written (the last varies fastest); each point checked.
  std::vector<size_t> idx(axes.size(), 0);
  long failing = 0, count = 0;
  std::set<std::string> seen;
  for (;;) {
    GridPoint pt;
    pt.index = count++;
    pt.sets = a.sets;
    for (size_t i = 0; i < axes.size(); ++i) {
      const std::string& v = axes[i].values[idx[i]];
      pt.sets.push_back(axes[i].name + "=" + v);
      pt.name += (i ? "," : "") + axes[i].name + "=" + v;
    }
    pt.dir = safe_dir_name(pt.name);
    bool ok = true;
    dsl::LoadOptions lo;
    lo.overrides = parse_sets(pt.sets, &ok);   // the base scene loaded with a.sets: well-formed
    if (!ok) {
      *exit_code = 2;
      return std::nullopt;
    }
    dsl::LoadResult r = dsl::load_scene(a.file, lo);
    if (!r.ok()) {
      ++failing;
      std::fputs(point_diagnostics(r, axes, idx, std::to_string(pt.index) + " (" + pt.name + ")", &seen, diagnostics).c_str(),
                 stderr);
    } else {
      for (size_t i = 0; i < axes.size(); ++i) {
        batch::SweptValue v{axes[i].name, axes[i].values[idx[i]], std::nullopt, ""};
        auto it = r.scene->override_numbers.find(axes[i].name);
        if (it != r.scene->override_numbers.end()) {
          v.si = it->second.first;
          v.unit = it->second.second == spec::Dim{} ? "1" : dsl::dim_text(it->second.second);
          if (g.header.units[i].empty()) g.header.units[i] = v.unit;
        }
        pt.params.push_back(std::move(v));
      }
      pt.key = inputs_key(*r.scene, pt.sets, a.plugins);
    }
    g.points.push_back(std::move(pt));
    size_t k = axes.size();
    while (k > 0 && ++idx[k - 1] == axes[k - 1].values.size()) idx[--k] = 0;
    if (k == 0) break;
  }
  if (failing) {
    usage(std::to_string(failing) + " of " + std::to_string(g.points.size()) + " sweep points of " + a.file +
          " do not check");
    *exit_code = 1;
    return std::nullopt;
  }
  return g;
}

run::RunInfo run_info(const std::string& file, const std::vector<std::string>& sets, const RunIntoOptions& options) {
  run::RunInfo info;
  info.versions = {{"stylephase", STYLEPHASE_VERSION},
                   {"bullet", STYLEPHASE_BULLET_VERSION},
                   {"sundials", STYLEPHASE_SUNDIALS_VERSION},
                   {"cgal", STYLEPHASE_CGAL_VERSION},
                   {"eigen", STYLEPHASE_EIGEN_VERSION}};
  info.command_line = {"stylephase", "run", file};
  for (const auto& s : sets) info.command_line.push_back("--set=" + s);
  if (options.format != "csv") info.command_line.push_back("--format=" + options.format);
  return info;
}

namespace {
// run_into and run_model_into: `given` the compiled scene, or null to load and compile FILE.
int run_into_impl(const run::Model* given, const std::string& file, const std::vector<std::string>& sets,
                  const std::string& dir, bool quiet, batch::PointRecord* record, const RunIntoOptions& options) {
  const auto t0 = Clock::now();
  // A single run stops at the end of a step on SIGTERM, SIGINT or SIGHUP and writes what it has
  // (a sweep point's process has its own handler: child_main).
  std::optional<SignalScope> single_signals;
  if (!record) single_signals.emplace(on_child_signal);
  std::string errors;
  auto finish = [&](int rc) {
    if (!record) return rc;
    trim_error(*record);
    record->wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    struct rusage ru {};
    ::getrusage(RUSAGE_SELF, &ru);
    record->max_rss_mb = double(ru.ru_maxrss) / 1024.0;
    std::string err;
    if (!io::write_file_atomic(dir + "/point.json", batch::point_json(*record), &err)) {
      std::fprintf(stderr, "stylephase run: error: %s\n", err.c_str());
      return std::max(rc, 1);
    }
    return rc;
  };
  auto failed = [&](const std::string& why, int rc) {
    std::fprintf(stderr, "stylephase run: error: %s\n", why.c_str());
    if (record) {
      record->outcome = "failed";
      record->error = why;
    }
    return finish(rc);
  };
  CompiledScene loaded;
  if (!given) {
    loaded = load_and_compile(file, sets, &errors);
    if (!loaded.model) {
      if (record) {
        record->outcome = "failed";
        record->error = errors;
      }
      return finish(loaded.exit_code ? loaded.exit_code : 1);
    }
  }
  const run::Model& model = given ? *given : *loaded.model;
  if (const std::string refusal = run::overwritten_input(dir, model.scene); !refusal.empty())   // before the run
    return failed(refusal, 1);
  // One process writes a run directory at a time (a sweep's point directories are claimed by
  // the sweep); the claim also tells `status` whether a run that says "running" still is.
  batch::Claim claim;
  if (!record) {
    std::string holder, err;
    if (!io::make_dirs(dir, &err)) return failed(err, 1);
    if (!claim.take(dir + "/.claim", batch::claimant_text(), &holder, &err))
      return failed(holder.empty() ? err : dir + " is being written by another run (" + holder + ")", 1);
  }
  run::StreamOptions so;
  so.format = options.format == "hdf5" ? run::RecordFormat::Hdf5 : run::RecordFormat::Csv;
  so.flush_every = options.flush_every;
  const run::RunInfo info = run_info(file, sets, options);
  run::State state = run::make_state(model);
  io::Recorder rec = run::make_recorder(model);
  run::RunWriter writer(model, info);
  std::string err;
  // Checkpoints (CSV runs): every --checkpoint-every of simulated time, and where a signal stops
  // the run; the header says what run they are of, for --resume.
  std::string key;   // computed when needed (it hashes the program)
  run::Checkpoint ck;
  if (options.resume) {
    key = checkpoint_key(model.scene, sets);
    if (!run::read_checkpoint(dir + "/checkpoint.bin", &ck, &err)) return failed(err, 1);
    if (ck.header.value("key", "") != key)
      return failed(dir + "/checkpoint.bin: the scene, its imports, the --set list or the build changed since it was "
                    "saved; run the scene again without --resume", 1);
    if (ck.state.world.size() != state.world.size() || ck.state.network.size() != state.network.size() ||
        ck.state.nodes.size() != state.nodes.size() || ck.state.signals.size() != state.signals.size())
      return failed(dir + "/checkpoint.bin does not fit the compiled scene", 1);
    state = ck.state;
    if (!writer.resume(dir, rec, so, ck, &err)) return failed(err, 1);
    if (!quiet)
      std::printf("%s: resuming %s at %.4f s (%zu rows kept)\n", file.c_str(), dir.c_str(), state.t, rec.rows());
  } else if (!writer.begin(dir, rec, so, &err)) {
    return failed(err, 1);
  }
  nlohmann::ordered_json meta = {{"scene", std::filesystem::absolute(file).string()},
                                 {"sets", sets},
                                 {"format", options.format},
                                 {"flush_every", options.flush_every},
                                 {"checkpoint_every", options.checkpoint_every}};
  run::RunHooks hooks;
  if (so.format == run::RecordFormat::Csv) {
    hooks.checkpoint = [&](const run::State& st, const run::RunProgress& pr, std::string* e) {
      if (key.empty()) key = checkpoint_key(model.scene, sets);
      meta["key"] = key;
      return writer.checkpoint(st, pr, meta, e);
    };
    if (options.checkpoint_every > 0)
      hooks.checkpoint_every = std::max(1L, std::lround(options.checkpoint_every / model.step));
  }
  if (options.resume) hooks.resume = &ck.progress;
  run::RunResult result = run::run(model, state, rec, &hooks);
  if (!writer.finish(rec, result, &err)) return failed(err, 1);
  const bool interrupted = result.outcome.kind == run::Outcome::Kind::Interrupted;
  const int sig = result.outcome.signal ? result.outcome.signal : int(g_signal ? g_signal : SIGTERM);
  if (interrupted && !record) {   // also with -q: the run did not finish
    std::fprintf(stderr, "%s: %s; wrote the %zu rows up to then, the metrics over the windows reached and a manifest "
                 "saying complete: false to %s\n", file.c_str(), result.outcome.describe().c_str(), rec.rows(), dir.c_str());
  } else if (!quiet && !result.outcome.complete() && !interrupted) {   // the failure is printed once, below
    std::printf("%s: the incomplete run is in %s\n", file.c_str(), dir.c_str());
  } else if (!quiet) {
    const double sim = state.t;
    std::printf("%s: %s; %.3f s simulated in %.3f s (%.1fx real time); wrote %s\n", file.c_str(),
                result.outcome.describe().c_str(), sim, result.wall_time,
                result.wall_time > 0 ? sim / result.wall_time : 0.0, dir.c_str());
  }
  if (record) {
    using K = run::Outcome::Kind;
    const K k = result.outcome.kind;
    record->outcome = interrupted ? "missing"
                      : k == K::Completed ? "completed"
                      : k == K::Fell      ? "fell"
                      : k == K::Diverged  ? "diverged"
                                          : "failed";
    record->complete = result.outcome.complete();
    if (interrupted) {
      char b[96];
      std::snprintf(b, sizeof b, "interrupted at %.3f s by signal %d", state.t, sig);
      record->error = b;
    } else if (!result.outcome.complete()) {
      record->error = result.outcome.describe();
    }
    for (const auto& m : result.metrics)
      record->metrics.emplace_back(m.name, m.defined && std::isfinite(m.value) ? std::optional<double>(m.value)
                                                                               : std::nullopt);
  }
  if (interrupted) return finish(128 + sig);
  if (!result.outcome.complete()) print_run_failure(result.outcome);
  return finish(result.outcome.complete() ? 0 : 1);
}
}  // namespace

int run_into(const std::string& file, const std::vector<std::string>& sets, const std::string& dir, bool quiet,
             batch::PointRecord* record, const RunIntoOptions& options) {
  return run_into_impl(nullptr, file, sets, dir, quiet, record, options);
}

int run_model_into(const run::Model& model, const std::string& file, const std::vector<std::string>& sets,
                   const std::string& dir, bool quiet, batch::PointRecord* record, const RunIntoOptions& options) {
  return run_into_impl(&model, file, sets, dir, quiet, record, options);
}

bool checkpointed_run(const std::string& dir, std::string* file, std::vector<std::string>* sets,
                      RunIntoOptions* options, std::string* error) {
  run::Checkpoint ck;
  if (!run::read_checkpoint(dir + "/checkpoint.bin", &ck, error)) return false;
  try {
    *file = ck.header.at("scene").get<std::string>();
    *sets = ck.header.at("sets").get<std::vector<std::string>>();
    options->format = ck.header.at("format").get<std::string>();
    options->flush_every = ck.header.at("flush_every").get<double>();
    options->checkpoint_every = ck.header.at("checkpoint_every").get<double>();
  } catch (const std::exception& e) {
    *error = dir + "/checkpoint.bin: " + e.what();
    return false;
  }
  options->resume = true;
  return true;
}

PointState point_state(const std::string& out, const GridPoint& p) {
  PointState st = state_from_files(out, p);
  std::string holder;
  if (batch::claimed_by_other(out + "/" + p.dir + "/.claim", &holder)) {
    st.state = "running";
    st.holder = holder;
    st.record = blank_record(p);
    st.record.error = "running in " + holder;
  }
  return st;
}

int ExecResult::exit_code() const {
  if (signal) return 128 + signal;
  for (const auto& r : records)
    if (r.outcome != "completed" && r.outcome != "fell") return 1;
  return 0;
}

ExecResult execute(const SweepArgs& args, const Grid& grid, const std::vector<long>& which, const ExecOptions& o) {
  ExecResult res;
  res.records.resize(which.size());
  std::deque<size_t> pending;
  size_t reused = 0;
  for (size_t i = 0; i < which.size(); ++i) {
    const GridPoint& p = grid.points[size_t(which[i])];
    PointState st = o.collect_only ? point_state(o.out, p) : state_from_files(o.out, p);
    res.records[i] = st.record;
    if (o.collect_only) continue;
    if (!o.force && st.state == "done") {
      ++reused;
      continue;
    }
    pending.push_back(i);
  }
  if (o.collect_only) return res;

  Progress progress(which.size(), o.jobs, o.quiet);
  for (size_t i = 0; i < reused; ++i) progress.finished("completed", -1);
  progress.line(args.file + ": " + std::to_string(which.size()) + (which.size() == 1 ? " point" : " points") + " in " +
                o.out + ": " + std::to_string(reused) + " reused (same inputs), " + std::to_string(pending.size()) +
                " to run" + (pending.empty() ? "" : " with -j " + std::to_string(o.jobs)));

  struct Active {
    pid_t pid;
    size_t i;
    batch::Claim claim;
    Clock::time_point start;
  };
  std::vector<Active> active;
  struct Waiting {
    size_t i;
    Clock::time_point next_try;
  };
  std::vector<Waiting> waiting;
  size_t ended = reused;   // points ended, for on_point
  // The self-pipe and SIGCHLD handler, for this call (restored at its end).
  struct WakeScope {
    struct sigaction old {};
    WakeScope() {
      if (::pipe2(g_wake, O_CLOEXEC | O_NONBLOCK) != 0) g_wake[0] = g_wake[1] = -1;
      struct sigaction sa {};
      sa.sa_handler = on_sigchld;
      sa.sa_flags = SA_RESTART | SA_NOCLDSTOP;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGCHLD, &sa, &old);
    }
    ~WakeScope() {
      sigaction(SIGCHLD, &old, nullptr);
      for (int& fd : g_wake) {
        if (fd >= 0) ::close(fd);
        fd = -1;
      }
    }
  } wake_scope;
  if (g_wake[0] < 0) {
    std::fprintf(stderr, "stylephase run: error: cannot create a pipe: %s\n", std::strerror(errno));
    for (size_t i : pending) {
      res.records[i].outcome = "failed";
      res.records[i].error = "not run (cannot create a pipe)";
    }
    return res;
  }
  const SignalScope sig(on_parent_signal);
  g_signal = 0;
  const pid_t self = ::getpid();
  const auto t0 = Clock::now();

  auto point_label = [&](size_t i) {
    const GridPoint& p = grid.points[size_t(which[i])];
    return "point " + std::to_string(p.index) + " (" + p.name + ")";
  };
  // Claims point i and starts its process; false when it is not started (done elsewhere,
  // claimed by another process, or an error).
  auto start = [&](size_t i, bool was_waiting) -> bool {
    const GridPoint& p = grid.points[size_t(which[i])];
    const std::string pdir = o.out + "/" + p.dir;
    std::string err, holder;
    batch::Claim claim;
    if (!io::make_dirs(pdir, &err) || !claim.take(pdir + "/.claim", batch::claimant_text(), &holder, &err)) {
      if (!holder.empty()) {
        if (!was_waiting) progress.line(point_label(i) + " is being run by " + holder + "; waiting for it");
        waiting.push_back({i, Clock::now() + std::chrono::milliseconds(300)});
        return false;
      }
      res.records[i].outcome = "failed";
      res.records[i].error = err;
      std::fprintf(stderr, "stylephase run: error: %s\n", err.c_str());
      progress.finished("failed", -1);
      return false;
    }
    // Another process may have finished it meanwhile (then it is not run again, even with --force).
    PointState st = state_from_files(o.out, p);
    if (st.state == "done" && (!o.force || was_waiting)) {
      res.records[i] = st.record;
      progress.finished(st.record.outcome, -1);
      progress.line(point_label(i) + ": " + describe_record(st.record) + " (run by another process)");
      return false;
    }
    std::error_code ec;
    std::filesystem::remove(pdir + "/point.json", ec);
    std::filesystem::remove(pdir + "/manifest.json", ec);
    std::vector<int> other_fds;
    for (const auto& a : active) other_fds.push_back(a.claim.fd());
    std::fflush(stdout);
    std::fflush(stderr);
    pid_t pid = ::fork();
    if (pid < 0) {
      res.records[i].outcome = "failed";
      res.records[i].error = std::string("cannot start a process: ") + std::strerror(errno);
      progress.finished("failed", -1);
      return false;
    }
    if (pid == 0) child_main(args, p, pdir, self, other_fds, o.run);
    active.push_back({pid, i, std::move(claim), Clock::now()});
    if (o.jobs == 1 || which.size() == 1) progress.line(point_label(i) + ": started");
    return true;
  };
  auto finish = [&](Active& a, int status, const struct rusage& ru) {
    const GridPoint& p = grid.points[size_t(which[a.i])];
    PointState st = state_from_files(o.out, p);
    batch::PointRecord r = st.record;
    const double wall = std::chrono::duration<double>(Clock::now() - a.start).count();
    // No record (the process may have written its manifest and rows, but not point.json).
    if (st.state == "missing" && !std::filesystem::exists(o.out + "/" + p.dir + "/point.json")) {
      r.outcome = "failed";
      r.error = "the point's process " + exit_text(status) + " without a record";
      r.wall_s = wall;
      r.max_rss_mb = double(ru.ru_maxrss) / 1024.0;
      // The point's record, written here (the claim still held) since its process could not
      // (kill -9, the OOM killer, a crash): status and collect then say how it ended. It is
      // not final, so the next run runs the point again.
      r.inputs_sha256 = p.key;
      std::string err;
      if (!io::write_file_atomic(o.out + "/" + p.dir + "/point.json", batch::point_json(r), &err))
        std::fprintf(stderr, "stylephase run: error: %s\n", err.c_str());
    }
    res.records[a.i] = r;
    a.claim.release();
    progress.finished(r.outcome, wall);
    if (o.on_point) o.on_point(r, ++ended, which.size());
    char b[64];
    std::snprintf(b, sizeof b, " in %.2f s, %.0f MB", r.wall_s, r.max_rss_mb);
    progress.line("[" + progress.counts() + "] " + point_label(a.i) + ": " + describe_record(r) + b);
  };

  while (!g_signal) {
    while (int(active.size()) < o.jobs && !g_signal) {
      bool started = false;
      auto now = Clock::now();
      auto w = std::find_if(waiting.begin(), waiting.end(), [&](const Waiting& x) { return x.next_try <= now; });
      if (w != waiting.end()) {
        size_t i = w->i;
        waiting.erase(w);
        started = start(i, true);
      } else if (!pending.empty()) {
        size_t i = pending.front();
        pending.pop_front();
        started = start(i, false);
      } else {
        break;
      }
      (void)started;
    }
    if (active.empty() && pending.empty() && waiting.empty()) break;
    // Drained before reaping: a child that ends after the reap below leaves a byte in the pipe.
    char buf[64];
    while (::read(g_wake[0], buf, sizeof buf) > 0) {
    }
    int status = 0;
    struct rusage ru {};
    pid_t pid;
    bool reaped = false;
    while ((pid = ::wait4(-1, &status, WNOHANG, &ru)) > 0) {
      auto it = std::find_if(active.begin(), active.end(), [&](const Active& a) { return a.pid == pid; });
      if (it == active.end()) continue;
      finish(*it, status, ru);
      active.erase(it);
      reaped = true;
    }
    progress.set_running(active.size());
    progress.draw();
    if (reaped || g_signal) continue;   // start the next points at once
    // Block until a point ends or a signal comes; wake up for a waiting point that is due,
    // and (progress bar on a terminal) every 250 ms to redraw it.
    int timeout_ms = -1;
    const auto now = Clock::now();
    for (const auto& w : waiting) {
      const long ms = std::max(0L, long(std::chrono::duration_cast<std::chrono::milliseconds>(w.next_try - now).count()) + 1);
      if (timeout_ms < 0 || ms < timeout_ms) timeout_ms = int(ms);
    }
    if (progress.has_bar() && (timeout_ms < 0 || timeout_ms > 250)) timeout_ms = 250;
    struct pollfd pfd {g_wake[0], POLLIN, 0};
    ::poll(&pfd, 1, timeout_ms);   // EINTR (a signal) ends it as well
  }
  if (g_signal) {
    res.signal = g_signal;
    progress.line(std::string("stylephase: ") + strsignal(g_signal) + ": stopping " + std::to_string(active.size()) +
                  " running point(s); they are marked incomplete and run again next time");
    for (auto& a : active) ::kill(a.pid, SIGTERM);
    for (auto& a : active) {
      int status = 0;
      struct rusage ru {};
      while (::wait4(a.pid, &status, 0, &ru) < 0 && errno == EINTR) {
      }
      finish(a, status, ru);
    }
    active.clear();
    for (size_t i : pending) res.records[i].error = "not run (the sweep was interrupted)";
    for (const auto& w : waiting) res.records[w.i].error = "not run (the sweep was interrupted)";
  }
  (void)t0;
  return res;
}

bool run_sweep(const SweepArgs& args, const Grid& grid, const std::vector<long>& which, bool whole, long per_task,
               const ExecOptions& o, ExecResult* r) {
  if (!check_writable(o.out, "run")) return false;
  if (whole && !write_batch_json(o.out, args, per_task)) return false;
  *r = execute(args, grid, which, o);
  return !whole || write_sweep_records(o.out, grid, r->records);
}

bool write_sweep_records(const std::string& out, const Grid& grid, const std::vector<batch::PointRecord>& records) {
  std::string err;
  if (!io::write_file_atomic(out + "/sweep.csv", batch::sweep_csv(grid.header, records), &err) ||
      !io::write_file_atomic(out + "/sweep.json", batch::sweep_json(grid.header, records), &err)) {
    std::fprintf(stderr, "stylephase: error: %s\n", err.c_str());
    return false;
  }
  return true;
}

bool write_batch_json(const std::string& out, const SweepArgs& a, long per_task) {
  // Absolute paths, so that `status DIR` works from any directory (batch.json files written
  // before kept them as given: read_batch_json takes those relative to the current directory).
  std::vector<std::string> plugins;
  for (const auto& p : a.plugins) plugins.push_back(absolute_path(p));
  json j = {{"format", "stylephase-batch/1"}, {"scene", absolute_path(a.file)}, {"scene_as_given", a.file},
            {"sets", a.sets}, {"sweeps", a.sweeps}, {"plugins", plugins}, {"per_task", per_task}};
  std::string err;
  if (!io::write_file_atomic(out + "/batch.json", j.dump(2) + "\n", &err)) {
    std::fprintf(stderr, "stylephase: error: %s\n", err.c_str());
    return false;
  }
  return true;
}

bool read_batch_json(const std::string& out, SweepArgs* a, long* per_task, std::string* error) {
  std::string text;
  if (!io::read_file(out + "/batch.json", &text, error)) return false;
  json j = json::parse(text, nullptr, false);
  try {
    if (j.is_discarded()) throw std::runtime_error("not JSON");
    a->file = j.at("scene").get<std::string>();
    a->sets = j.at("sets").get<std::vector<std::string>>();
    a->sweeps = j.at("sweeps").get<std::vector<std::string>>();
    a->plugins = j.at("plugins").get<std::vector<std::string>>();
    *per_task = j.value("per_task", 1L);
  } catch (const std::exception& e) {
    *error = out + "/batch.json: not a batch record (" + e.what() + ")";
    return false;
  }
  return true;
}

}  // namespace sp::cli
