"""stylephase from Python: load, check, run, step, sweep and analyse scenes in-process.

The module calls the library code the ``stylephase`` command line calls (loading with the
same diagnostics, compiling, the run loop, run directories, the sweep machinery); results
come back as NumPy arrays (views of the run's buffers, no copy) and pandas DataFrames.
docs/python.md is the guide.

    import stylephase as sp
    model = sp.load("scenes/imitation.sps", set={"experiment.duration": "10 s"})
    result = model.run()                       # in memory
    phase = result.signals["pg.phase"]         # a NumPy view
    df = result.to_pandas()                    # indexed by t
    result = model.run(out="runs/imitation")   # the CLI's run directory, the same files
"""
from __future__ import annotations

import json
import os
import sys
import warnings as _warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Callable, Iterator

# Imported with RTLD_GLOBAL: an oscillator plugin (load_plugin) resolves the stylephase symbols
# it calls against this library, as against the program (which exports them with -rdynamic).
_flags = sys.getdlopenflags()
sys.setdlopenflags(_flags | os.RTLD_GLOBAL)
try:
    from . import _core
finally:
    sys.setdlopenflags(_flags)

__version__ = _core.__version__
#: the versions a run's manifest records: stylephase, bullet, sundials, cgal, eigen
versions = dict(_core.versions)

__all__ = [
    "Diagnostic", "SceneError", "RunError", "Model", "Result", "Signals", "Simulation",
    "check", "load", "open_run", "open_sweep", "sweep", "learn", "estimate", "load_pattern_model",
    "PatternModel", "load_plugin", "report", "resume", "sweep_status",
]


@dataclass
class Diagnostic:
    """One error of a scene, as ``stylephase check`` prints it (``text``)."""
    file: str
    line: int
    column: int
    message: str
    notes: list = field(default_factory=list)
    text: str = ""

    def __str__(self) -> str:
        return self.text.rstrip("\n")


class SceneError(Exception):
    """A scene that does not check or compile. ``diagnostics``: every error with its location
    (file, line, column), message and notes; ``str(e)``: the text the CLI prints."""

    def __init__(self, message: str, diagnostics: list = ()):
        super().__init__(message)
        self.diagnostics = list(diagnostics)

    def __reduce__(self):   # pickled with its diagnostics (multiprocessing, concurrent.futures)
        return (type(self), (str(self), self.diagnostics))


class RunError(Exception):
    """A run or sweep that could not write its directory (the CLI's message)."""


_core._set_error_types(SceneError, Diagnostic)


def load_plugin(path: str) -> None:
    """``--plugin LIB``: loads an oscillator plugin (docs/plugins.md); its kinds are then
    checked and run like built-in ones. A path without "/" is a library name for dlopen."""
    try:
        _core.load_plugin(os.fspath(path))
    except RuntimeError as e:
        raise RunError(str(e)) from None


def _sets(set) -> dict:
    return {} if set is None else dict(set)


def check(path: str, set: dict | None = None, sweep: dict | None = None, max_errors: int = 50) -> dict:
    """Checks a scene like ``stylephase check PATH --set N=V ... [--sweep N=V1,V2 ...]``.

    Raises SceneError with the diagnostics; returns counts (bodies, nodes, oscillators,
    couplings, sweep_points) when it checks. ``set``: {name: value}, values as on the command
    line ("30/s") or plain numbers; ``sweep``: {name: [values] or "v1,v2,..."}.
    """
    return _core.check(os.fspath(path), _sets(set), _sets(sweep), max_errors)


class Signals(Mapping):
    """The recorded signals of a run by name, as the columns of signals.csv ("t" first).
    Each value is a read-only NumPy array that shares the run's memory (no copy)."""

    def __init__(self, backend):
        self._backend = backend

    @property
    def _names(self):
        return list(self._backend.names)

    def __getitem__(self, name: str):
        return self._backend.column(name)

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __len__(self) -> int:
        return len(self._names)

    def __repr__(self) -> str:
        return f"Signals({len(self._names)} columns, {self._backend.rows} rows)"


class Result:
    """A finished run: ``signals`` (NumPy views), ``to_pandas()``, ``metrics`` (as
    metrics.json: None for a window not reached or a non-finite value), ``outcome``
    ("completed", "fell", "diverged", "error", "interrupted"), ``outcome_text``,
    ``complete``, ``manifest`` (as manifest.json) and ``dir`` (the run directory, or None
    for a run held in memory)."""

    def __init__(self, backend, manifest: dict, metrics: dict, directory: str | None):
        self._backend = backend
        self.signals = Signals(backend)
        self.manifest = manifest
        self.metrics = metrics
        self.dir = directory

    outcome = property(lambda self: self.manifest["outcome"])
    outcome_text = property(lambda self: self.manifest["outcome_text"])
    complete = property(lambda self: bool(self.manifest["complete"]))
    stopped_at = property(lambda self: self.manifest.get("stopped_at"))
    metric_windows = property(lambda self: self.manifest.get("metric_windows", {}))

    @property
    def array(self):
        """The recorded columns (not t) as one rows x columns view (a run held in memory)."""
        if not hasattr(self._backend, "matrix"):
            raise AttributeError("array: a run read from a directory is held column by column; use signals")
        return self._backend.matrix()

    def to_pandas(self):
        """A DataFrame of the signals, indexed by t (named "t"), columns as in signals.csv.
        For a run held in memory the frame shares its memory with the run."""
        import pandas as pd
        names = self.signals._names
        index = pd.Index(self.signals["t"], name="t", copy=False)
        if hasattr(self._backend, "matrix"):
            return pd.DataFrame(self._backend.matrix(), index=index, columns=names[1:], copy=False)
        return pd.DataFrame({n: self.signals[n] for n in names[1:]}, index=index, copy=False)

    def write(self, directory: str) -> None:
        """Writes the run directory of a run held in memory (signals.csv, metrics.json,
        manifest.json: the files `stylephase run` writes)."""
        if not hasattr(self._backend, "write"):
            raise RunError(f"this run is already in {self.dir}")
        self._backend.write(os.fspath(directory))

    def report(self, out: str | None = None) -> str:
        """``stylephase report DIR [-o OUT]`` of this run's directory; returns the file written."""
        if self.dir is None:
            raise RunError("a run held in memory has no directory: write() it first, or run(out=DIR)")
        return report(self.dir, out=out)

    def __repr__(self) -> str:
        where = f" in {self.dir}" if self.dir else ""
        return f"<stylephase.Result {self.outcome_text}{where}>"


def _memory_result(run) -> Result:
    return Result(run, json.loads(run.manifest_json), json.loads(run.metrics_json), None)


def open_run(directory: str) -> Result:
    """Reads a run directory (signals.csv or signals.h5, metrics.json, manifest.json) as a Result."""
    directory = os.fspath(directory)
    with open(os.path.join(directory, "manifest.json")) as f:
        manifest = json.load(f)
    metrics = {}
    if os.path.exists(os.path.join(directory, "metrics.json")):
        with open(os.path.join(directory, "metrics.json")) as f:
            metrics = json.load(f)
    signals_file = manifest.get("signals_file", "signals.csv")
    if signals_file == "signals.h5":
        return Result(_H5Run(os.path.join(directory, signals_file)), manifest, metrics, directory)
    return Result(_CsvRun(os.path.join(directory, signals_file)), manifest, metrics, directory)


class _CsvRun:
    """signals.csv read with the CLI's CSV reader when a signal is first asked for (a run into a
    directory costs what the CLI's run costs until then)."""

    def __init__(self, path):
        self._path = path
        self._core = None

    def _table(self):
        if self._core is None:
            try:
                self._core = _core._read_signals(self._path)
            except RuntimeError as e:
                raise RunError(str(e)) from None
        return self._core

    names = property(lambda self: self._table().names)
    rows = property(lambda self: self._table().rows)

    def column(self, name):
        return self._table().column(name)


class Simulation:
    """A run stepped from Python (``Model.simulate()``): ``step(n)`` advances n steps of the
    experiment's step, ``signal(name)`` reads any signal at ``t`` (a copy: the state moves on),
    ``set_input(name, value)`` sets an ``external_input`` of the scene for the next steps,
    ``result()`` ends the run (a run stopped before its end is "interrupted")."""

    def __init__(self, core):
        self._core = core
        self._result = None

    t = property(lambda self: self._core.t, doc="time of the state [s]")
    done = property(lambda self: self._core.done, doc="the run ended (duration, a stop rule, divergence)")
    steps_done = property(lambda self: self._core.steps_done)

    def step(self, n: int = 1) -> int:
        """Advances up to n steps (fewer when the run ends); returns the steps taken."""
        return self._core.step(int(n))

    def signal(self, name: str):
        return self._core.signal(name)

    def set_input(self, name: str, value) -> None:
        self._core.set_input(name, value)

    def result(self) -> Result:
        if self._result is None:
            self._result = _memory_result(self._core._finish())
        return self._result


class Model:
    """A compiled scene (immutable: runs and simulations of one model may go on in several
    threads at once). From ``load``."""

    def __init__(self, core):
        self._core = core

    file = property(lambda self: self._core.file)
    sets = property(lambda self: list(self._core.sets))
    duration = property(lambda self: self._core.duration)
    step = property(lambda self: self._core.step)
    steps = property(lambda self: self._core.steps)
    signal_names = property(lambda self: list(self._core.signal_names))
    recorded = property(lambda self: list(self._core.recorded), doc="the columns of signals.csv")
    external_inputs = property(lambda self: dict(self._core.external_inputs), doc="name: size")

    def run(self, out: str | None = None, *, quiet: bool = True, format: str = "csv",
            flush_every: float = 1.0, checkpoint_every: float = 0.0) -> Result:
        """Runs the experiment. Without ``out``: in memory (the GIL released while it steps).
        With ``out``: into the run directory as ``stylephase run FILE --set ... -o OUT`` does
        (the same code: identical files); the result is open_run(OUT) (signals read when first
        used)."""
        if out is None:
            return _memory_result(self._core._run_memory())
        out = os.fspath(out)
        # the usage checks of `stylephase run` (cli/cmd_run.cc) for these options
        if format not in ("csv", "hdf5"):
            raise ValueError("format: csv (signals.csv) or hdf5 (signals.h5)")
        if checkpoint_every < 0:
            raise ValueError("checkpoint_every expects a number of seconds >= 0")
        if checkpoint_every > 0 and format != "csv":
            raise ValueError("checkpoint_every: checkpoints are written for runs that write signals.csv (format csv)")
        if not flush_every > 0:
            raise ValueError("flush_every expects a positive number of seconds")
        before = _manifest_stamp(out)
        rc, err = self._core._run_into(out, quiet, format, float(flush_every), float(checkpoint_every))
        return _run_dir_result(out, rc, err, before, _manifest_stamp(out))

    def simulate(self) -> Simulation:
        """A run to step from Python; its signals are those at t = 0."""
        return Simulation(self._core.simulate())

    def __repr__(self) -> str:
        return f"<stylephase.Model {self.file} {self.sets}>"


def _run_dir_result(out, rc, err, before, after):
    """The Result of a run into `out` that ended with the CLI's exit status `rc` and messages."""
    if err:
        sys.stderr.write(err)
    if rc >= 128:
        raise KeyboardInterrupt(f"the run into {out} was interrupted by signal {rc - 128}; "
                                "its partial results are written (resume(DIR) continues it from its checkpoint)")
    # Exit status 1 with a new final manifest is a run that diverged or failed while running
    # (a result); without one, the directory could not be written (the CLI's message).
    if rc != 0:
        final = False
        if after is not None and after != before:
            with open(os.path.join(out, "manifest.json")) as f:
                final = json.load(f).get("outcome") != "running"
        if not final:
            raise RunError(err.strip() or f"the run into {out} failed (exit status {rc})")
    return open_run(out)


def _manifest_stamp(out):
    try:
        return os.stat(os.path.join(out, "manifest.json")).st_mtime_ns
    except OSError:
        return None


def resume(directory: str, *, quiet: bool = True) -> Result:
    """``stylephase run --resume DIR``: continues the run in DIR from its last checkpoint
    (DIR/checkpoint.bin: a run with checkpoint_every, or one stopped by a signal) with the same
    scene, overrides and options, bit-identically (docs/long-runs.md)."""
    directory = os.fspath(directory)
    before = _manifest_stamp(directory)
    rc, err = _core._resume(directory, bool(quiet))
    return _run_dir_result(directory, rc, err, before, _manifest_stamp(directory))


class _H5Run:
    """signals.h5 (`--format hdf5`, docs/long-runs.md) read with h5py (Debian's python3-h5py):
    t, and per entity a dataset of columns x rows; each signal a row of it (read into memory)."""

    def __init__(self, path):
        try:
            import h5py
        except ImportError:
            raise RunError(f"{path}: reading signals.h5 needs h5py (Debian: python3-h5py)") from None
        self._cols = {}
        with h5py.File(path, "r") as f:
            self.names = [str(n) for n in f.attrs["columns"]]
            self._cols["t"] = f["t"][()]
            for name, ds in f.items():
                if name == "t":
                    continue
                data = ds[()]
                for j, col in enumerate(ds.attrs["columns"]):
                    self._cols[str(col)] = data[j]
        self.rows = len(self._cols["t"])
        for a in self._cols.values():
            a.setflags(write=False)

    def column(self, name):
        try:
            return self._cols[name]
        except KeyError:
            raise KeyError(f"no column '{name}' in signals.h5") from None


def load(path: str, set: dict | None = None) -> Model:
    """Loads, checks and compiles a scene like ``stylephase run`` (SceneError on errors)."""
    return Model(_core.load(os.fspath(path), _sets(set)))


def open_sweep(directory: str):
    """A sweep directory's points as a DataFrame: point, dir, every swept value (SI, a column
    per name; "<name> text" as written), outcome, complete, error, every metric (None / NaN
    when undefined; "<name> (metric)" for a metric named like a swept value)."""
    import pandas as pd
    with open(os.path.join(os.fspath(directory), "sweep.json")) as f:
        sw = json.load(f)
    rows = []
    for p in sw["points"]:
        row = {"point": p["point"], "dir": p["dir"]}
        for name, v in p["params"].items():
            row[name] = v["value"]
            row[name + " text"] = v["text"]
        row["outcome"] = p["outcome"]
        row["complete"] = p["complete"]
        row["error"] = p.get("error")
        for k, v in (p.get("metrics") or {}).items():
            row[k + " (metric)" if k in p["params"] else k] = v
        rows.append(row)
    df = pd.DataFrame(rows)
    df.attrs["scene"] = sw.get("scene")
    df.attrs["swept"] = sw.get("swept")
    return df


def sweep(path: str, sweep: dict | None = None, *, set: dict | None = None, out: str | None = None,
          jobs: int = 1, force: bool = False, quiet: bool = True,
          progress: Callable[[dict, int, int], None] | None = None, plugins=()):
    """Runs a sweep as ``stylephase run PATH --sweep N=V1,V2 ... -j JOBS -o OUT`` does (the
    scene's own sweep lines and ``sweep``; every point in its own process, points with the
    same inputs reused) and returns open_sweep(OUT). ``progress(record, done, total)`` is
    called after each point ends (record: point, dir, outcome, error, wall_s). ``plugins``: as
    --plugin (loaded, and part of every point's inputs)."""
    path = os.fspath(path)
    if out is None:
        out = os.path.join("runs", os.path.splitext(os.path.basename(path))[0])
    if int(jobs) < 1:
        raise ValueError("jobs: a number of processes >= 1")
    plugins = [os.fspath(p) for p in plugins]
    for p in plugins:
        load_plugin(p)
    ok, code, signal, err = _core._sweep(path, _sets(set), _sets(sweep), os.fspath(out), int(jobs),
                                         bool(force), bool(quiet), progress, plugins)
    if err:
        sys.stderr.write(err)
    if signal:
        raise KeyboardInterrupt(f"the sweep into {out} was interrupted by signal {signal}")
    if not ok:
        raise RunError(err.strip() or f"the sweep into {out} could not write its records")
    return open_sweep(out)


# ---------------------------------------------------------------- learn, estimate

class PatternModel:
    """A style-phase observation model (``stylephase learn``'s .model file): ``styles`` (J),
    ``channels``, ``mean_style``, ``training_styles``, ``save(path)``; ``report`` after learn."""

    def __init__(self, core, report=None, warnings=()):
        self._core = core
        self.report = report
        self.warnings = list(warnings)

    styles = property(lambda self: self._core.styles)
    channels = property(lambda self: list(self._core.channels))
    mean_style = property(lambda self: list(self._core.mean_style))
    training_styles = property(lambda self: self._core.training_styles)

    def save(self, path: str) -> None:
        self._core.save(os.fspath(path))

    def __repr__(self) -> str:
        return f"<stylephase.PatternModel J={self.styles}, {len(self.channels)} channels>"


def load_pattern_model(path: str) -> PatternModel:
    return PatternModel(_core._load_pattern_model(os.fspath(path)))


class _DataFiles:
    """Demonstrations given as arrays or DataFrames, written as the CSV files the CLI reads
    (17 significant digits: exact), so that every check of the CLI's reader applies; messages
    name them "<data K>" instead of the temporary file."""

    def __init__(self, items, columns):
        import tempfile
        self.dir = tempfile.TemporaryDirectory(prefix="stylephase.")
        self.paths, self.names, self.arrays = [], {}, False
        for k, item in enumerate(items):
            if isinstance(item, (str, os.PathLike)):
                self.paths.append(os.fspath(item))
                continue
            self.arrays = True
            path = os.path.join(self.dir.name, f"data_{k}.csv")
            names, table = _table(item, columns)
            import numpy as np
            np.savetxt(path, table, fmt="%.17g", delimiter=",", header=",".join(names), comments="")
            self.paths.append(path)
            self.names[path] = f"<data {k}>"

    def text(self, message: str) -> str:
        for path, name in self.names.items():
            message = message.replace(path, name)
        return message

    def close(self):
        self.dir.cleanup()


def _table(item, columns):
    import numpy as np
    try:
        import pandas as pd
    except ImportError:   # pragma: no cover
        pd = None
    if pd is not None and isinstance(item, pd.DataFrame):
        df = item if "t" in item.columns else item.reset_index().rename(columns={item.index.name or "index": "t"})
        names = ["t"] + [c for c in df.columns if c != "t"]
        return names, df[names].to_numpy(dtype=float)
    a = np.asarray(item, dtype=float)
    if a.ndim != 2 or columns is None or a.shape[1] != len(columns) + 1:
        raise ValueError("an array of demonstration data: 2-D, time first, then one column per name in `columns`")
    return ["t"] + list(columns), a


def learn(data, *, columns=None, units=None, event=None, styles=0, energy=0.98, samples=0, restarts=4,
          average_cycles=False, table_points=1024, out=None) -> PatternModel:
    """``stylephase learn DATA... [-o OUT]`` on files (CSV, run directories) or arrays: each item
    of ``data`` a path, a DataFrame (a "t" column or the index as time, then the channels) or a
    2-D array (time first, then ``columns``). Arrays are in rad unless ``units="deg"``.
    Returns the model with its ``report`` (periods, energy, styles per demonstration)."""
    items = [data] if isinstance(data, (str, os.PathLike)) else list(data)
    files = _DataFiles(items, columns)
    try:
        u = units if units is not None else ("rad" if files.arrays else "")
        cols = list(columns) if columns is not None else []
        try:
            core, report, warns = _core._learn(files.paths, [files.names.get(p, "") for p in files.paths], cols, u,
                                               event or "", int(styles), float(energy), int(samples), int(restarts),
                                               bool(average_cycles), int(table_points))
        except RuntimeError as e:
            raise ValueError(files.text(str(e))) from None
        for q in report["sequences"]:
            q["source"] = files.text(q["source"])
        model = PatternModel(core, report, [files.text(w) for w in warns])
        for w in model.warnings:   # what `stylephase learn` prints as "warning: ..."
            _warnings.warn(w, stacklevel=2)
    finally:
        files.close()
    if out is not None:
        model.save(out)
    return model


def estimate(model, data, *, method="em", predict=0.0, units=None, truth=None, start=-1.0,
             afo_channel="r_hip_flex"):
    """``stylephase estimate --model M DATA --method em|afo|time --predict S [--truth COLUMN]``
    on a file or an array / DataFrame (as for learn; the model's channels are read from it;
    ``afo_channel``: the channel the AFO follows, as --afo-channel).
    Returns a DataFrame t, phase, omega, phase_pred, style_1..J (EM) as the CLI's output file,
    with ``attrs["accuracy"]`` (phase RMSE against ``truth`` events) when ``truth`` is given."""
    import pandas as pd
    if not isinstance(model, PatternModel):
        model = load_pattern_model(model)
    cols = None
    if not isinstance(data, (str, os.PathLike)) and not isinstance(data, pd.DataFrame):
        cols = model.channels + ([truth] if truth else [])
    files = _DataFiles([data], cols)
    try:
        u = units if units is not None else ("rad" if files.arrays else "")
        try:
            r = _core._estimate(model._core, files.paths[0], method, float(predict), u, truth or "", float(start),
                                afo_channel)
        except RuntimeError as e:
            raise ValueError(files.text(str(e))) from None
    finally:
        files.close()
    frame = {"t": r["t"], "phase": r["phase"], "omega": r["omega"], "phase_pred": r["phase_pred"]}
    if r["style"] is not None:
        for j in range(r["style"].shape[1]):
            frame[f"style_{j + 1}"] = r["style"][:, j]
    df = pd.DataFrame(frame)
    df.attrs["accuracy"] = r["accuracy"]
    df.attrs["warnings"] = [files.text(w) for w in r["warnings"]]
    for w in df.attrs["warnings"]:   # what `stylephase estimate` prints as "warning: ..."
        _warnings.warn(w, stacklevel=2)
    df.attrs["rejected"] = list(r["rejected"])
    return df


def report(*dirs, out: str | None = None) -> str:
    """``stylephase report DIR... [-o OUT]`` (docs/report.md): a run's self-contained HTML report,
    a sweep's index with every point's report, or one page overlaying several runs. Returns the
    file written; RunError with the CLI's message when it cannot."""
    if not dirs:
        raise ValueError("report: one or more run or sweep directories")
    code, message, written = _core._report([os.fspath(d) for d in dirs], "" if out is None else os.fspath(out))
    if code != 0:
        raise RunError(message)
    return written


def sweep_status(directory: str):
    """What ``stylephase status DIR`` counts, as a DataFrame: per point its state ("done",
    "stale", "running", "failed", "missing"), outcome, error, the process holding it, wall
    time and peak memory; ``attrs``: the sweep's scene, sets, sweeps and plugins (DIR/batch.json).
    Running sweep() again with those finishes the points not done."""
    import pandas as pd
    try:
        file, sets, sweeps, plugins, rows = _core._sweep_status(os.fspath(directory))
    except RuntimeError as e:
        raise RunError(str(e)) from None
    df = pd.DataFrame(rows)
    df.attrs.update(scene=file, sets=list(sets), sweeps=list(sweeps), plugins=list(plugins))
    return df
