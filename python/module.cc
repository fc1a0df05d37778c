// stylephase._core: the Python module's C++ side (pybind11). Every capability calls the library
// code the command line calls (cli/scene_loading.h, cli/sweep.h, engine/run): loading and
// checking with the CLI's diagnostics, compiling, running in memory or into a run directory,
// stepping, sweeps. python/stylephase/__init__.py wraps it; docs/python.md is the guide.
//
// Arrays: a run's signals are NumPy views of the recorder's buffers (no copy), each with a
// base object that keeps the run alive. The GIL is released while a run steps, so Python
// threads run models in parallel (a Model is immutable; each run owns its State).
#include <dlfcn.h>
#include <pthread.h>
#include <unistd.h>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cli/estimate_data.h"
#include "cli/report_files.h"
#include "cli/scene_loading.h"
#include "cli/sweep.h"
#include "controllers/estimation/recorded_estimation.h"
#include "controllers/pattern/csv.h"
#include "controllers/pattern/learn.h"
#include "controllers/pattern/model_file.h"
#include "dsl/load.h"
#include "engine/io/recorder.h"
#include "engine/plugin/plugin_loader.h"
#include "engine/run/run_dir.h"
#include "engine/run/run_loop.h"
#include "engine/run/state.h"
#include "stylephase_version.h"

namespace py = pybind11;

namespace sp::python {
namespace {

// ---------------------------------------------------------------- errors

// Set by __init__.py: the Python classes SceneError(message, diagnostics) and
// Diagnostic(file, line, column, message, notes, text).
py::object& scene_error_type() {
  static py::object* t = new py::object();
  return *t;
}
py::object& diagnostic_type() {
  static py::object* t = new py::object();
  return *t;
}

py::object diagnostic_object(const dsl::Diagnostic& d) {
  // The text as the CLI prints it: a located error rendered with its source line and caret; an
  // error without a location (a malformed --set) as "stylephase: error: ...".
  const std::string text =
      d.span.valid() || !d.span.file.empty() ? dsl::render_diagnostic(d) : "stylephase: error: " + d.message + "\n";
  return diagnostic_type()(d.span.file, d.span.line, d.span.col, d.message, d.notes, text);
}

[[noreturn]] void raise_scene_error(const std::vector<dsl::Diagnostic>& diagnostics, const std::string& text) {
  py::list list;
  for (const auto& d : diagnostics) list.append(diagnostic_object(d));
  std::string message = text;
  if (message.empty()) {
    for (const auto& d : diagnostics) message += py::cast<std::string>(diagnostic_object(d).attr("text"));
  }
  while (!message.empty() && message.back() == '\n') message.pop_back();
  py::object e = scene_error_type()(message, list);
  PyErr_SetObject(scene_error_type().ptr(), e.ptr());
  throw py::error_already_set();
}

std::vector<std::string> set_list(const py::dict& sets) {
  std::vector<std::string> out;
  for (auto [k, v] : sets) {
    std::string value = py::isinstance<py::str>(v) ? py::cast<std::string>(v) : py::cast<std::string>(py::str(v));
    out.push_back(py::cast<std::string>(py::str(k)) + "=" + value);
  }
  return out;
}

// {name: [values] or "v1,v2,..."} as --sweep NAME=V1,V2,... texts.
std::vector<std::string> sweep_list(const py::dict& sweeps) {
  std::vector<std::string> out;
  for (auto [k, v] : sweeps) {
    std::string values;
    if (py::isinstance<py::str>(v)) values = py::cast<std::string>(v);
    else
      for (auto x : v) values += (values.empty() ? "" : ",") + py::cast<std::string>(py::str(x));
    out.push_back(py::cast<std::string>(py::str(k)) + "=" + values);
  }
  return out;
}

// What a run or a sweep (and its child processes) prints on stderr (fd 2) while it goes on, so
// that it can be given to Python (sys.stderr, exceptions): the CLI's messages, word for word.
// Captures in several threads at once share one redirection (the first one made restores fd 2
// when the last one ends); each gets what was written while it lasted (others' lines included).
class StderrCapture {
 public:
  StderrCapture() {
    std::lock_guard<std::mutex> lock(mutex());
    Shared& s = shared();
    if (s.depth == 0) {
      std::fflush(stderr);
      s.file = std::tmpfile();
      s.saved = s.file ? ::dup(2) : -1;
      if (s.saved >= 0) ::dup2(::fileno(s.file), 2);
    }
    ++s.depth;
    if (s.file) start_ = ::lseek(::fileno(s.file), 0, SEEK_END);
  }
  std::string finish() {
    if (done_) return text_;
    done_ = true;
    std::lock_guard<std::mutex> lock(mutex());
    Shared& s = shared();
    std::fflush(stderr);
    if (s.file && start_ >= 0) {
      const int fd = ::fileno(s.file);
      const off_t end = ::lseek(fd, 0, SEEK_END);
      char buf[4096];
      for (off_t at = start_; at < end;) {
        const ssize_t n = ::pread(fd, buf, size_t(std::min<off_t>(sizeof buf, end - at)), at);
        if (n <= 0) break;
        text_.append(buf, size_t(n));
        at += n;
      }
    }
    if (--s.depth == 0) {
      if (s.saved >= 0) {
        ::dup2(s.saved, 2);
        ::close(s.saved);
      }
      if (s.file) std::fclose(s.file);
      s = Shared{};
    }
    return text_;
  }
  ~StderrCapture() { finish(); }

 private:
  struct Shared {
    int depth = 0;
    std::FILE* file = nullptr;
    int saved = -1;
  };
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static Shared& shared() {
    static Shared s;
    return s;
  }
  off_t start_ = -1;
  bool done_ = false;
  std::string text_;
};

// ---------------------------------------------------------------- the front end and fork()

// Held while this module loads, checks or compiles a scene (the front end's source registry and
// the pattern-model cache have mutexes of their own). A sweep forks a process per point, which
// loads its scene again: were another thread inside the front end at the fork, the child would
// inherit its locks held, for ever. So fork() waits for this (pthread_atfork, below).
std::mutex& front_end_mutex() {
  static std::mutex* m = new std::mutex;
  return *m;
}

// ---------------------------------------------------------------- arrays

py::array view(const double* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
               py::handle owner) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// ---------------------------------------------------------------- model

struct ModelHandle {
  std::unique_ptr<const run::Model> model;
  std::string file;
  std::vector<std::string> sets;
  const run::Model& m() const { return *model; }
};
using ModelPtr = std::shared_ptr<ModelHandle>;

// The rows of a run held in memory (the recorder), with its result: what write_run_dir would write.
struct MemoryRun {
  ModelPtr model;
  io::Recorder recorder;
  run::RunResult result;
  std::string metrics_json, manifest_json;
  MemoryRun(ModelPtr m, io::Recorder r) : model(std::move(m)), recorder(std::move(r)) {}
  /// `stepped`: a Simulation stepped from Python (its inputs may have been set there), so the
  /// manifest's command line does not claim that `stylephase run` reproduces it.
  void finish(run::RunResult res, bool stepped = false) {
    result = std::move(res);
    metrics_json = run::metrics_json_text(result);
    run::RunInfo info = cli::run_info(model->file, model->sets);
    if (stepped) info.command_line[1] = "simulate (stepped from Python: stylephase.Model.simulate)";
    manifest_json = run::manifest_json_text(model->m(), recorder, result, info);
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n{"t"};
    for (const auto& c : recorder.columns()) n.push_back(c.name);
    return n;
  }
};
using MemoryRunPtr = std::shared_ptr<MemoryRun>;

py::array memory_column(const MemoryRunPtr& r, const std::string& name, py::handle self) {
  const size_t rows = r->recorder.rows(), cols = r->recorder.columns().size();
  if (name == "t") return view(r->recorder.times().data(), {py::ssize_t(rows)}, {py::ssize_t(sizeof(double))}, self);
  const auto& c = r->recorder.columns();
  for (size_t k = 0; k < c.size(); ++k)
    if (c[k].name == name)
      return view(r->recorder.data().data() + k, {py::ssize_t(rows)}, {py::ssize_t(cols * sizeof(double))}, self);
  throw py::key_error("no recorded signal '" + name + "' (recorded: the experiment's `record` list)");
}

// The rows of a run directory's signals.csv, column by column (controllers/pattern/csv.h).
struct FileRun {
  pattern::CsvTable table;
};
using FileRunPtr = std::shared_ptr<FileRun>;

FileRunPtr read_signals(const std::string& path) {
  auto r = std::make_shared<FileRun>();
  std::string err;
  bool ok;
  {
    py::gil_scoped_release nogil;
    ok = pattern::read_csv(path, &r->table, &err);
  }
  if (!ok) throw std::runtime_error(err);
  return r;
}

// The scene FILE with SETS, loaded, checked and compiled like `stylephase run` does.
ModelPtr load(const std::string& file, const py::dict& sets) {
  auto h = std::make_shared<ModelHandle>();
  h->file = file;
  h->sets = set_list(sets);
  cli::QuietCompile q;
  {
    std::lock_guard<std::mutex> lock(front_end_mutex());
    q = cli::load_quietly(file, h->sets, true);
  }
  if (!q.model) raise_scene_error(q.diagnostics, q.text);
  h->model = std::move(q.model);
  return h;
}

// As `stylephase check FILE --set ...` (with `sweep`, --sweep as well): nothing, or SceneError.
py::dict check(const std::string& file, const py::dict& sets, const py::dict& sweeps, int max_errors) {
  const std::vector<std::string> s = set_list(sets);
  std::unique_lock<std::mutex> lock(front_end_mutex());
  cli::QuietCompile q = cli::load_quietly(file, s, false, max_errors);
  if (!q.scene) raise_scene_error(q.diagnostics, q.text);
  const spec::Scene& sc = *q.scene;
  py::dict out;
  out["bodies"] = sc.bodies.size();
  out["nodes"] = sc.nodes.size();
  out["oscillators"] = sc.network.oscillators.size();
  out["couplings"] = sc.couplings.size();
  size_t points = 0;
  if (!sc.experiment.sweeps.empty() || sweeps.size() > 0) {
    cli::SweepArgs a{file, s, sweep_list(sweeps), {}};
    int code = 0;
    std::vector<dsl::Diagnostic> diags;
    auto grid = cli::build_grid(a, &code, &diags);
    lock.unlock();
    if (!grid) raise_scene_error(diags, "");
    points = grid->points.size();
  }
  out["sweep_points"] = points;
  return out;
}

// ---------------------------------------------------------------- stepping

// Steps between two looks at Python's signals (Ctrl-C in a notebook stops a run in memory).
constexpr long kStepsPerSignalCheck = 4096;

// Python's signal handlers, run with the GIL taken for the moment: an exception they raise
// (KeyboardInterrupt) is thrown.
void check_python_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

// run::run's loop (observe, then advance and observe until either ends), with the GIL released
// and Python's signals looked at every kStepsPerSignalCheck steps.
run::RunResult run_in_memory(const run::Model& model, run::State& state, io::Recorder& recorder) {
  run::Stepper s(model, state, recorder);
  bool going = s.observe();
  while (going) {
    for (long k = 0; k < kStepsPerSignalCheck && going; ++k) going = s.advance() && s.observe();
    if (going) check_python_signals();
  }
  return s.finish();
}

struct Simulation {
  ModelPtr model;
  std::shared_ptr<MemoryRun> run;   // the recorder the rows go to
  run::State state;
  std::unique_ptr<run::Stepper> stepper;
  bool finished = false;
  bool busy = false;   // stepping in some thread (set and read with the GIL held)

  void not_busy() const {
    if (busy) throw std::runtime_error("the simulation is being stepped in another thread");
  }

  explicit Simulation(ModelPtr m) : model(std::move(m)) {
    run = std::make_shared<MemoryRun>(model, run::make_recorder(model->m()));
    state = run::make_state(model->m());
    stepper = std::make_unique<run::Stepper>(model->m(), state, run->recorder);
    stepper->observe();   // every signal at t = 0
  }
  // n steps (each: advance to t + dt, then observe there); the steps taken.
  long step(long n) {
    if (finished) throw std::runtime_error("the simulation was finished (result() was called)");
    not_busy();
    busy = true;
    struct Unbusy {
      bool& b;
      ~Unbusy() { b = false; }
    } unbusy{busy};
    long done = 0;
    py::gil_scoped_release nogil;
    while (done < n && !stepper->ended()) {
      const long until = std::min(n, done + kStepsPerSignalCheck);
      for (; done < until && !stepper->ended(); ++done) {
        if (!stepper->advance()) break;
        stepper->observe();
      }
      if (done < n && !stepper->ended()) check_python_signals();   // KeyboardInterrupt between steps
    }
    return done;
  }
  engine::SignalSlot slot(const std::string& name) const {
    auto s = model->m().signals.find(name);
    if (!s) {
      std::string near = model->m().signals.closest(name);
      throw py::key_error("no signal '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    return *s;
  }
  py::array signal(const std::string& name) const {
    not_busy();
    const engine::SignalSlot s = slot(name);
    py::array_t<double> a(s.size);
    auto w = a.mutable_unchecked<1>();
    for (int i = 0; i < s.size; ++i) {
      const double v = state.signals[size_t(s.offset + i)];
      w(i) = s.phase ? io::wrap_phase(v) : v;
    }
    return a;
  }
  const run::GraphNode* external(const std::string& name) const {
    for (const auto* stage : {&model->m().estimators, &model->m().controllers})
      for (const auto& g : *stage)
        if (g.name == name && g.kind == "external_input") return &g;
    return nullptr;
  }
  void set_input(const std::string& name, const py::object& value) {
    not_busy();
    const run::GraphNode* g = external(name);
    if (!g) {
      std::string names;
      for (const auto* stage : {&model->m().estimators, &model->m().controllers})
        for (const auto& x : *stage)
          if (x.kind == "external_input") names += (names.empty() ? "" : ", ") + x.name;
      throw py::key_error("'" + name + "' is not an external_input of the scene (" +
                          (names.empty() ? std::string("it declares none") : "it declares " + names) + ")");
    }
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a) throw py::type_error("set_input: a number or a sequence of numbers");
    if (a.size() != g->state_size)
      throw py::value_error("'" + name + "' has " + std::to_string(g->state_size) + " elements; given " +
                            std::to_string(a.size()));
    const double* v = a.data();
    for (int i = 0; i < g->state_size; ++i) {
      if (!std::isfinite(v[i])) throw py::value_error("set_input: '" + name + "' must be finite");
      state.nodes[size_t(g->state_offset + i)] = v[i];
    }
  }
  MemoryRunPtr finish() {
    if (finished) throw std::runtime_error("result() was called already");
    not_busy();
    finished = true;
    run::RunResult r;
    {
      py::gil_scoped_release nogil;
      r = stepper->finish();
    }
    run->finish(std::move(r), true);
    return run;
  }
};

// ---------------------------------------------------------------- learn, estimate

// A pattern model (`stylephase learn`'s output; controllers/pattern/learned_model.h).
struct PatternModel {
  std::shared_ptr<const pattern::LearnedModel> model;
  std::string source;   ///< the file it was read from, or "" (learned here)
};

py::array matrix_copy(const Eigen::MatrixXd& m) {
  py::array_t<double> a({py::ssize_t(m.rows()), py::ssize_t(m.cols())});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}

// `stylephase learn DATA... ` on files (the demonstrations: CSV files or run directories), with
// the CLI's options: the sequences read and checked by pattern::load_sequences, learned by
// pattern::learn.
py::tuple learn(const std::vector<std::string>& paths, const std::vector<std::string>& sources,
                const std::vector<std::string>& columns, const std::string& units,
                const std::string& event, int styles, double energy, int samples, int restarts, bool average_cycles,
                int table_points) {
  pattern::LearnOptions opt;
  opt.columns = columns;
  opt.units = units;
  opt.event_column = event;
  opt.styles = styles;
  opt.energy = energy;
  opt.samples = samples;
  opt.restarts = restarts;
  opt.average_cycles = average_cycles;
  opt.table_points = table_points;
  std::vector<pattern::Sequence> data;
  std::string err;
  std::optional<pattern::LearnedModel> learned;
  pattern::LearnReport report;
  bool loaded;
  {
    py::gil_scoped_release nogil;
    loaded = pattern::load_sequences(paths, opt, &data, &err);
    // arrays: the model's provenance names them as given ("<data K>"), not the temporary file
    for (size_t i = 0; loaded && i < data.size() && i < sources.size(); ++i)
      if (!sources[i].empty()) data[i].source = sources[i];
    if (loaded) learned = pattern::learn(data, opt, &report, &err);
  }
  if (!loaded || !learned) throw std::runtime_error(err);
  std::vector<std::string> warnings;
  for (const auto& seq : data) warnings.insert(warnings.end(), seq.warnings.begin(), seq.warnings.end());
  warnings.insert(warnings.end(), report.warnings.begin(), report.warnings.end());
  py::dict r;
  r["samples"] = report.samples;
  r["styles"] = report.styles;
  r["energy_kept"] = report.energy_kept;
  r["energy"] = std::vector<double>(report.energy.data(), report.energy.data() + report.energy.size());
  r["reference"] = report.reference;
  py::list seqs;
  for (const auto& q : report.sequences) {
    py::dict d;
    d["source"] = q.source;
    d["period_samples"] = q.period_samples;
    d["period_s"] = q.period_s;
    d["offset_samples"] = q.offset_samples;
    d["style"] = std::vector<double>(q.style.data(), q.style.data() + q.style.size());
    d["rmse"] = q.rmse;
    seqs.append(d);
  }
  r["sequences"] = seqs;
  auto pm = std::make_shared<PatternModel>();
  pm->model = std::make_shared<const pattern::LearnedModel>(std::move(*learned));
  return py::make_tuple(pm, r, warnings);
}

// `stylephase estimate --model M DATA.csv --method ... --predict S [--truth COLUMN]`: its steps
// after the options (cli/estimate_data.h).
py::dict estimate(const PatternModel& pm, const std::string& data, const std::string& method, double predict,
                  const std::string& units, const std::string& truth, double from, const std::string& afo_channel) {
  estimation::RecordedOptions ro;
  auto m = estimation::parse_method(method);
  if (!m) throw py::value_error("method must be em, afo or time, not '" + method + "'");
  ro.method = *m;
  ro.predict = predict;
  ro.afo_channel = afo_channel;
  cli::EstimatedData d;
  std::string err;
  bool ok;
  {
    py::gil_scoped_release nogil;
    ok = cli::estimate_data(*pm.model, pm.source.empty() ? "learned in this process" : pm.source, data, units, truth,
                            ro, from, &d, &err);
  }
  if (!ok) throw std::runtime_error(err);
  const pattern::Sequence& seq = d.seq;
  const estimation::RecordedEstimate& est = d.est;
  const estimation::RecordedAccuracy& acc = d.acc;
  auto vec = [](const std::vector<double>& v, bool wrap) {
    py::array_t<double> a(py::ssize_t(v.size()));
    auto w = a.mutable_unchecked<1>();
    for (size_t i = 0; i < v.size(); ++i) w(py::ssize_t(i)) = wrap ? io::wrap_phase(v[i]) : v[i];
    return a;
  };
  py::dict out;
  out["t"] = vec(est.t, false);
  out["phase"] = vec(est.phase, true);   // wrapped, as the CLI's output file
  out["omega"] = vec(est.omega, false);
  out["phase_pred"] = vec(est.phase_pred, true);
  out["style"] = ro.method == estimation::Method::Em ? py::object(matrix_copy(est.style)) : py::object(py::none());
  out["warnings"] = seq.warnings;
  out["rejected"] = est.rejected;
  if (!truth.empty()) {
    py::dict a;
    a["rmse_percent"] = acc.rmse_percent;
    a["max_percent"] = acc.max_percent;
    a["pred_rmse_percent"] = acc.pred_rmse_percent;
    a["from"] = acc.from;
    a["samples"] = acc.samples;
    a["converge_time"] = acc.converge_time ? py::cast(*acc.converge_time) : py::none();
    a["skipped_cycles"] = acc.skipped_cycles;
    out["accuracy"] = a;
  } else {
    out["accuracy"] = py::none();
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "stylephase's C++ core (see the stylephase package)";
  // The build a sweep point's inputs name is this library, not the Python interpreter.
  {
    Dl_info info{};
    if (::dladdr(reinterpret_cast<void*>(&load), &info) && info.dli_fname)
      cli::set_build_binary(std::filesystem::absolute(info.dli_fname).string());
  }
  ::pthread_atfork([] { front_end_mutex().lock(); }, [] { front_end_mutex().unlock(); },
                   [] { front_end_mutex().unlock(); });
  m.attr("__version__") = STYLEPHASE_VERSION;
  m.attr("versions") = cli::run_info("", {}).versions;   // as a manifest records them
  m.def("_set_error_types", [](py::object scene_error, py::object diagnostic) {
    scene_error_type() = std::move(scene_error);
    diagnostic_type() = std::move(diagnostic);
  });
  m.def("check", &check, py::arg("path"), py::arg("set") = py::dict(), py::arg("sweep") = py::dict(),
        py::arg("max_errors") = 50);
  m.def("load", &load, py::arg("path"), py::arg("set") = py::dict());

  py::class_<ModelHandle, ModelPtr>(m, "Model")
      .def_property_readonly("file", [](const ModelHandle& h) { return h.file; })
      .def_property_readonly("sets", [](const ModelHandle& h) { return h.sets; })
      .def_property_readonly("duration", [](const ModelHandle& h) { return h.m().scene.experiment.duration; })
      .def_property_readonly("step", [](const ModelHandle& h) { return h.m().step; })
      .def_property_readonly("steps", [](const ModelHandle& h) { return h.m().steps; })
      .def_property_readonly("signal_names", [](const ModelHandle& h) { return h.m().signals.names(); })
      .def_property_readonly("recorded", [](const ModelHandle& h) {
        std::vector<std::string> n{"t"};
        for (const auto& r : h.m().record) n.push_back(r.name);
        return n;
      })
      .def_property_readonly("external_inputs", [](const ModelHandle& h) {
        py::dict d;
        for (const auto* stage : {&h.m().estimators, &h.m().controllers})
          for (const auto& g : *stage)
            if (g.kind == "external_input") d[py::str(g.name)] = g.state_size;
        return d;
      })
      .def("_run_memory", [](const ModelPtr& h) {
        auto r = std::make_shared<MemoryRun>(h, run::make_recorder(h->m()));
        run::RunResult res;
        {
          py::gil_scoped_release nogil;
          run::State state = run::make_state(h->m());
          res = run_in_memory(h->m(), state, r->recorder);
        }
        r->finish(std::move(res));
        return r;
      })
      .def("_run_into", [](const ModelPtr& h, const std::string& dir, bool quiet, const std::string& format,
                           double flush_every, double checkpoint_every) {
        cli::RunIntoOptions o;
        o.format = format;
        o.flush_every = flush_every;
        o.checkpoint_every = checkpoint_every;
        int rc;
        std::string err;
        {
          py::gil_scoped_release nogil;
          StderrCapture cap;
          // as `stylephase run FILE -o DIR` (cli/cmd_run.cc): the directory checked first
          rc = cli::check_writable(dir, "run") ? cli::run_model_into(h->m(), h->file, h->sets, dir, quiet, nullptr, o)
                                               : 1;
          std::fflush(stdout);
          err = cap.finish();
          run::clear_stop_request();   // a signal ended this run, not the next one
        }
        return py::make_tuple(rc, err);
      })
      .def("simulate", [](const ModelPtr& h) { return std::make_unique<Simulation>(h); });

  py::class_<MemoryRun, MemoryRunPtr>(m, "_MemoryRun")
      .def_property_readonly("names", &MemoryRun::names)
      .def_property_readonly("metrics_json", [](const MemoryRun& r) { return r.metrics_json; })
      .def_property_readonly("manifest_json", [](const MemoryRun& r) { return r.manifest_json; })
      .def_property_readonly("rows", [](const MemoryRun& r) { return r.recorder.rows(); })
      .def("column", [](py::object self, const std::string& name) {
        return memory_column(py::cast<MemoryRunPtr>(self), name, self);
      })
      .def("matrix", [](py::object self) {   // rows x recorded columns (t not included)
        auto r = py::cast<MemoryRunPtr>(self);
        const size_t rows = r->recorder.rows(), cols = r->recorder.columns().size();
        return view(r->recorder.data().data(), {py::ssize_t(rows), py::ssize_t(cols)},
                    {py::ssize_t(cols * sizeof(double)), py::ssize_t(sizeof(double))}, self);
      })
      .def("write", [](const MemoryRun& r, const std::string& dir) {   // write_run_dir: the same files
        std::string err;
        bool ok;
        {
          py::gil_scoped_release nogil;
          ok = run::write_run_dir(dir, r.model->m(), r.recorder, r.result,
                                  cli::run_info(r.model->file, r.model->sets), &err);
        }
        if (!ok) throw std::runtime_error(err);
      });

  py::class_<FileRun, FileRunPtr>(m, "_FileRun")
      .def_property_readonly("names", [](const FileRun& r) { return r.table.names; })
      .def_property_readonly("rows", [](const FileRun& r) { return r.table.rows(); })
      .def("column", [](py::object self, const std::string& name) {
        auto r = py::cast<FileRunPtr>(self);
        const int k = r->table.find(name);
        if (k < 0) throw py::key_error("no column '" + name + "' in " + r->table.path);
        const auto& c = r->table.columns[size_t(k)];
        return view(c.data(), {py::ssize_t(c.size())}, {py::ssize_t(sizeof(double))}, self);
      });
  m.def("_read_signals", &read_signals);

  py::class_<Simulation>(m, "Simulation")
      .def("step", &Simulation::step, py::arg("n") = 1)
      .def_property_readonly("t", [](const Simulation& s) { return s.state.t; })
      .def_property_readonly("steps_done", [](const Simulation& s) { return s.state.step; })
      .def_property_readonly("done", [](const Simulation& s) { return s.stepper->ended(); })
      .def("signal", &Simulation::signal)
      .def("set_input", &Simulation::set_input)
      .def("_finish", &Simulation::finish);

  py::class_<PatternModel, std::shared_ptr<PatternModel>>(m, "PatternModel")
      .def_property_readonly("styles", [](const PatternModel& p) { return p.model->styles(); })
      .def_property_readonly("channels", [](const PatternModel& p) { return p.model->channel_names(); })
      .def_property_readonly("source", [](const PatternModel& p) { return p.source; })
      .def_property_readonly("mean_style", [](const PatternModel& p) {
        Eigen::VectorXd w = p.model->mean_style();
        return std::vector<double>(w.data(), w.data() + w.size());
      })
      .def_property_readonly("training_styles", [](const PatternModel& p) { return matrix_copy(p.model->training_styles()); })
      .def("save", [](const PatternModel& p, const std::string& path) {
        std::string err;
        if (!pattern::save_model(*p.model, path, &err)) throw std::runtime_error(err);
      });
  m.def("_load_pattern_model", [](const std::string& path) {
    std::string err;
    auto pm = std::make_shared<PatternModel>();
    pm->model = pattern::load_model(path, &err);
    if (!pm->model) throw std::runtime_error(err);
    pm->source = path;
    return pm;
  });
  // --plugin LIB: the plugin's kinds registered for checking and running (engine/plugin). The
  // plugin resolves stylephase's symbols against this library (imported with RTLD_GLOBAL).
  m.def("load_plugin", [](const std::string& path) {
    std::string err;
    {
      std::lock_guard<std::mutex> lock(front_end_mutex());   // it registers kinds and schemas
      err = plugin::load_plugin(path);
    }
    if (!err.empty()) throw std::runtime_error(err);
  }, py::arg("path"));
  // `stylephase run --resume DIR` (cli/cmd_run.cc): the scene, --set list and options from
  // DIR/checkpoint.bin, then run_into.
  m.def("_resume", [](const std::string& dir, bool quiet) {
    std::string file, err, text;
    std::vector<std::string> sets;
    cli::RunIntoOptions ro;
    int rc;
    {
      py::gil_scoped_release nogil;
      StderrCapture cap;
      if (!cli::checkpointed_run(dir, &file, &sets, &ro, &err)) {
        std::fprintf(stderr, "stylephase run: error: %s (nothing to resume)\n", err.c_str());
        rc = 1;
      } else {
        rc = cli::run_into(file, sets, dir, quiet, nullptr, ro);
      }
      std::fflush(stdout);
      text = cap.finish();
      run::clear_stop_request();
    }
    return py::make_tuple(rc, text);
  });
  // The point states `stylephase status DIR` counts (cli/cmd_status.cc): the grid rebuilt from
  // DIR/batch.json, each point's state from its directory (done, stale, running, failed, missing).
  m.def("_sweep_status", [](const std::string& dir) {
    cli::SweepArgs args;
    long per_task = 1;
    std::string err;
    if (!cli::read_batch_json(dir, &args, &per_task, &err))
      throw std::runtime_error(err + " (not a sweep directory written by `run` or `submit`)");
    for (const auto& p : args.plugins) {
      std::string e;
      {
        std::lock_guard<std::mutex> lock(front_end_mutex());
        e = plugin::load_plugin(p);
      }
      if (!e.empty()) throw std::runtime_error(e);
    }
    int code = 0;
    std::vector<dsl::Diagnostic> diags;
    std::optional<cli::Grid> grid;
    {
      std::lock_guard<std::mutex> lock(front_end_mutex());
      grid = cli::build_grid(args, &code, &diags);
    }
    if (!grid) raise_scene_error(diags, "");
    py::list rows;
    for (const auto& p : grid->points) {
      cli::PointState st = cli::point_state(dir, p);
      py::dict d;
      d["point"] = p.index;
      d["dir"] = p.dir;
      d["state"] = st.state;
      d["outcome"] = st.record.outcome;
      d["error"] = st.record.error ? py::cast(*st.record.error) : py::none();
      d["holder"] = st.holder.empty() ? py::none() : py::cast(st.holder);
      d["wall_s"] = st.state == "done" ? py::cast(st.record.wall_s) : py::none();
      d["max_rss_mb"] = st.state == "done" ? py::cast(st.record.max_rss_mb) : py::none();
      rows.append(d);
    }
    return py::make_tuple(args.file, args.sets, args.sweeps, args.plugins, rows);
  });
  m.def("_report", [](const std::vector<std::string>& dirs, const std::string& out) {
    std::string message, written;
    int code;
    {
      py::gil_scoped_release nogil;
      code = cli::write_reports(dirs, out, &message, &written);
    }
    return py::make_tuple(code, message, written);
  });
  m.def("_learn", &learn);
  m.def("_estimate", &estimate);

  m.def("_sweep", [](const std::string& file, const py::dict& sets, const py::dict& sweeps, const std::string& out,
                     int jobs, bool force, bool quiet, py::object progress, const std::vector<std::string>& plugins) {
    cli::SweepArgs a{file, set_list(sets), sweep_list(sweeps), plugins};
    int code = 0;
    std::vector<dsl::Diagnostic> diags;
    std::optional<cli::Grid> grid;
    {
      std::lock_guard<std::mutex> lock(front_end_mutex());
      grid = cli::build_grid(a, &code, &diags);
    }
    if (!grid) raise_scene_error(diags, "");
    if (grid->points.empty()) throw py::value_error(file + ": nothing is swept (give sweep={name: values})");
    std::vector<long> which;
    for (long k = 0; k < long(grid->points.size()); ++k) which.push_back(k);
    cli::ExecOptions eo;
    eo.out = out;
    eo.jobs = jobs;
    eo.force = force;
    eo.quiet = quiet;
    if (!progress.is_none())
      eo.on_point = [&progress](const batch::PointRecord& r, size_t done, size_t total) {
        py::gil_scoped_acquire gil;
        py::dict d;
        d["point"] = r.point;
        d["dir"] = r.dir;
        d["outcome"] = r.outcome;
        d["error"] = r.error ? py::cast(*r.error) : py::none();
        d["wall_s"] = r.wall_s;
        try {
          progress(d, done, total);
        } catch (py::error_already_set& e) {
          e.discard_as_unraisable("stylephase.sweep progress callback");
        }
      };
    cli::ExecResult r;
    bool ok;
    std::string err;
    {
      py::gil_scoped_release nogil;
      StderrCapture cap;
      ok = cli::run_sweep(a, *grid, which, true, 1, eo, &r);
      std::fflush(stdout);
      err = cap.finish();
    }
    return py::make_tuple(ok, r.exit_code(), r.signal, err);
  });
}

}  // namespace sp::python
