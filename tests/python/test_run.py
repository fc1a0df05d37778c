# A run from Python equals the CLI's: run(out=DIR) writes the same files byte for byte (the
# manifest differs only in wall_time_s), a run in memory holds the same values, metrics and
# outcome, and Result.write() writes the same files as well.
import json
import os

import numpy as np
import pytest

import stylephase as sp
from conftest import SCENES, cli

PENDULUM = os.path.join(SCENES, "pendulum.sps")


def files(d):
    return sorted(f for f in os.listdir(d) if not f.startswith("."))


def same_run_dirs(a, b):
    assert files(a) == files(b) == ["manifest.json", "metrics.json", "signals.csv"]
    for f in ("signals.csv", "metrics.json"):
        with open(os.path.join(a, f), "rb") as x, open(os.path.join(b, f), "rb") as y:
            assert x.read() == y.read(), f
    ma, mb = (json.load(open(os.path.join(d, "manifest.json"))) for d in (a, b))
    assert ma.pop("wall_time_s") >= 0 and mb.pop("wall_time_s") >= 0
    assert ma == mb
    # and textually, up to the wall time line
    ta, tb = ([l for l in open(os.path.join(d, "manifest.json")) if '"wall_time_s"' not in l] for d in (a, b))
    assert ta == tb


@pytest.mark.parametrize("sets", [{}, {"amp": "15 deg"}, {"amp": "12deg", "experiment.duration": "1.5 s"}])
def test_run_out_equals_the_cli(tmp_path, sets):
    cli_dir, py_dir = str(tmp_path / "cli"), str(tmp_path / "py")
    cli("run", PENDULUM, "--no-sweep", "-q", "-o", cli_dir, *[f"--set={k}={v}" for k, v in sets.items()], check=True)
    model = sp.load(PENDULUM, set=sets)
    r = model.run(out=py_dir)
    same_run_dirs(cli_dir, py_dir)
    assert r.dir == py_dir
    assert r.metrics == json.load(open(os.path.join(cli_dir, "metrics.json")))
    assert r.manifest["command_line"] == json.load(open(os.path.join(cli_dir, "manifest.json")))["command_line"]
    assert r.manifest["versions"] == sp.versions and sp.versions["stylephase"] == sp.__version__
    assert cli("--version").stdout.strip() == f"stylephase {sp.__version__}"


def test_run_in_memory_equals_the_cli(tmp_path):
    cli_dir = str(tmp_path / "cli")
    cli("run", PENDULUM, "--no-sweep", "-q", "-o", cli_dir, "--set=amp=15deg", check=True)
    r = sp.load(PENDULUM, set={"amp": "15deg"}).run()
    assert r.dir is None
    assert r.outcome == "fell" and r.complete   # a fall is an experimental outcome
    files_run = sp.open_run(cli_dir)
    assert list(r.signals) == list(files_run.signals)
    assert list(r.signals) == open(os.path.join(cli_dir, "signals.csv")).readline().strip().split(",")
    for name in r.signals:   # signals.csv holds 17 significant digits: exact
        np.testing.assert_array_equal(r.signals[name], files_run.signals[name])
    assert r.metrics == files_run.metrics
    assert r.outcome == files_run.outcome == "fell"
    assert r.outcome_text == files_run.outcome_text
    assert r.stopped_at == files_run.stopped_at
    m1, m2 = dict(r.manifest), dict(files_run.manifest)
    m1.pop("wall_time_s"), m2.pop("wall_time_s")
    assert m1 == m2
    # metrics: a window never reached is None, as null in metrics.json
    assert r.metrics["after_end"] is None
    assert r.metric_windows["after_end"]["window"] == "not_reached"
    # Result.write: the files of the CLI too
    w = str(tmp_path / "written")
    r.write(w)
    same_run_dirs(cli_dir, w)


def test_to_pandas_matches_signals_csv(tmp_path):
    pd = pytest.importorskip("pandas")
    r = sp.load(PENDULUM, set={"amp": "5 deg"}).run()
    df = r.to_pandas()
    assert df.index.name == "t"
    assert list(df.columns) == list(r.signals)[1:]
    d = str(tmp_path / "d")
    r.write(d)
    csv = pd.read_csv(os.path.join(d, "signals.csv"), float_precision="round_trip")
    np.testing.assert_array_equal(csv["t"].to_numpy(), df.index.to_numpy())
    for c in df.columns:
        np.testing.assert_array_equal(csv[c].to_numpy(), df[c].to_numpy())
    assert r.outcome == "completed" and r.complete
    assert len(df) == 201 and df.index[-1] == pytest.approx(2.0)


def test_open_run_of_a_cli_directory(tmp_path):
    d = str(tmp_path / "d")
    cli("run", PENDULUM, "--no-sweep", "-q", "-o", d, check=True)
    r = sp.open_run(d)
    assert r.outcome == "completed"
    assert r.metrics == json.load(open(os.path.join(d, "metrics.json")))
    df = r.to_pandas()
    assert df.shape == (201, len(r.signals) - 1)


def test_run_out_refuses_what_the_cli_refuses(tmp_path):
    # An output directory that is a file: the CLI's message, as an exception.
    f = tmp_path / "file"
    f.write_text("x")
    p = cli("run", PENDULUM, "--no-sweep", "-q", "-o", str(f))
    assert p.returncode == 1
    with pytest.raises(sp.RunError) as e:
        sp.load(PENDULUM).run(out=str(f))
    assert str(e.value) == p.stderr.strip()


def test_a_plugin_scene_runs_as_with_the_cli(tmp_path):
    build = os.environ.get("SP_BUILD_DIR", "build")
    lib = os.path.join(build, "examples", "custom_oscillator", "libsp_custom_oscillator.so")
    scene = "examples/custom_oscillator/plugin_scene.sps"
    cli_dir, py_dir = str(tmp_path / "cli"), str(tmp_path / "py")
    cli("run", "--plugin", lib, scene, "-q", "-o", cli_dir, check=True)
    with pytest.raises(sp.RunError, match="cannot load plugin"):
        sp.load_plugin("no_such_plugin.so")
    sp.load_plugin(lib)
    sp.load(scene).run(out=py_dir)
    same_run_dirs(cli_dir, py_dir)


def test_hdf5_run_reads_back_equal_to_csv(tmp_path):
    pytest.importorskip("h5py")
    model = sp.load(PENDULUM)
    h5 = model.run(out=str(tmp_path / "h5"), format="hdf5")
    assert os.path.exists(tmp_path / "h5" / "signals.h5") and not os.path.exists(tmp_path / "h5" / "signals.csv")
    mem = model.run()
    assert list(h5.signals) == list(mem.signals)
    for n in mem.signals:
        np.testing.assert_array_equal(h5.signals[n], mem.signals[n])
    assert h5.metrics == mem.metrics and h5.outcome == "completed"
    d = str(tmp_path / "cli")
    cli("run", PENDULUM, "--no-sweep", "-q", "--format", "hdf5", "-o", d, check=True)
    assert open(os.path.join(d, "signals.h5"), "rb").read() == open(tmp_path / "h5" / "signals.h5", "rb").read()
    with pytest.raises(ValueError, match="checkpoints are written for runs that write signals.csv"):
        model.run(out=str(tmp_path / "x"), format="hdf5", checkpoint_every=1.0)


def test_interrupted_run_resumes_bit_identically(tmp_path):
    # SIGINT stops a run into a directory as it stops the CLI's (rows, metrics, a checkpoint);
    # resume() continues it to the signals of an uninterrupted run.
    import signal
    import threading
    import time
    sets = {"experiment.duration": "600 s", "amp": "5 deg"}
    model = sp.load(PENDULUM, set=sets)
    d = str(tmp_path / "run")
    def interrupt_once_running():   # the running manifest is written when the run starts
        path = os.path.join(d, "manifest.json")
        while not (os.path.exists(path) and '"running"' in open(path).read()):
            time.sleep(0.001)
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Thread(target=interrupt_once_running)
    timer.start()
    with pytest.raises(KeyboardInterrupt, match="signal 2"):
        model.run(out=d, checkpoint_every=10.0)
    timer.join()
    m = json.load(open(os.path.join(d, "manifest.json")))
    assert m["outcome"] == "interrupted" and not m["complete"]
    assert os.path.exists(os.path.join(d, "checkpoint.bin"))
    r = sp.resume(d)
    assert r.outcome == "completed"
    whole = model.run()
    for n in whole.signals:
        np.testing.assert_array_equal(r.signals[n], whole.signals[n])
    assert r.metrics == whole.metrics
    with pytest.raises(sp.RunError, match="nothing to resume"):
        sp.resume(d)   # the finished run's checkpoint is removed
