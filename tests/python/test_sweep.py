# Sweeps on the sweep machinery: sweep() writes what `stylephase run --sweep ... -j 2` writes
# (sweep.json, sweep.csv, every point's files), reports progress, reuses done points, and
# open_sweep() gives the points as a DataFrame.
import json
import os

import pytest

import stylephase as sp
from conftest import SCENES, cli

PENDULUM = os.path.join(SCENES, "pendulum.sps")


def test_sweep_equals_the_cli(tmp_path):
    cli_dir, py_dir = str(tmp_path / "cli"), str(tmp_path / "py")
    cli("run", PENDULUM, "-q", "-j", "2", "-o", cli_dir, "--sweep=amp=4,8,16deg", "--set=experiment.duration=1s")
    seen = []
    df = sp.sweep(PENDULUM, {"amp": ["4 deg", "8 deg", "16 deg"]}, set={"experiment.duration": "1s"},
                  out=py_dir, jobs=2, progress=lambda rec, done, total: seen.append((rec["point"], done, total)))
    for f in ("sweep.json", "sweep.csv"):
        assert open(os.path.join(cli_dir, f)).read() == open(os.path.join(py_dir, f)).read(), f
    sw = json.load(open(os.path.join(py_dir, "sweep.json")))
    for p in sw["points"]:
        for f in ("signals.csv", "metrics.json"):
            assert open(os.path.join(cli_dir, p["dir"], f), "rb").read() == open(os.path.join(py_dir, p["dir"], f), "rb").read()
    assert sorted(s[0] for s in seen) == [0, 1, 2]
    assert sorted(s[1] for s in seen) == [1, 2, 3] and {s[2] for s in seen} == {3}
    assert list(df["point"]) == [0, 1, 2]
    assert list(df["outcome"]) == ["completed", "completed", "fell"]
    assert df["amp"].tolist() == pytest.approx([0.06981317007977318, 0.13962634015954636, 0.2792526803190927])
    assert list(df["amp text"]) == ["4 deg", "8 deg", "16 deg"]
    assert df.loc[1, "peak"] == pytest.approx(0.13962634015954636, rel=1e-3)
    # the same again: every point reused, none run
    seen.clear()
    df2 = sp.sweep(PENDULUM, {"amp": "4,8,16deg"}, set={"experiment.duration": "1s"}, out=py_dir, jobs=2,
                   progress=lambda rec, done, total: seen.append(rec))
    assert seen == []
    assert df2.equals(df)
    assert sp.open_sweep(cli_dir).drop(columns=["dir"]).equals(df.drop(columns=["dir"]))


def test_sweep_errors_are_scene_errors(tmp_path):
    with pytest.raises(sp.SceneError) as e:
        sp.sweep(PENDULUM, {"amp": ["4 deg", "3 m"]}, out=str(tmp_path / "x"))
    assert any("sweep point" in n for d in e.value.diagnostics for n in d.notes)
    with pytest.raises(sp.SceneError, match="given twice|one way only"):
        sp.sweep(PENDULUM, {"amp": ["4 deg"]}, set={"amp": "3 deg"}, out=str(tmp_path / "y"))


def test_reports_as_the_cli_writes_them(tmp_path):
    d = str(tmp_path / "sw")
    sp.sweep(PENDULUM, {"amp": ["4 deg", "8 deg"]}, set={"experiment.duration": "0.5s"}, out=d, jobs=2)
    path = sp.report(d)
    assert path == os.path.join(d, "report.html")
    for p in ("amp=4_deg", "amp=8_deg"):
        assert os.path.getsize(os.path.join(d, p, "report.html")) > 1000
    assert os.path.exists(os.path.join(d, "compare.html"))
    r = sp.open_run(os.path.join(d, "amp=4_deg"))
    out = str(tmp_path / "one.html")
    assert r.report(out=out) == out
    c = cli("report", os.path.join(d, "amp=4_deg"), "-o", str(tmp_path / "cli.html"))
    assert c.returncode == 0 and c.stdout == f"wrote {tmp_path / 'cli.html'}\n"
    assert open(out, "rb").read() == open(tmp_path / "cli.html", "rb").read()
    with pytest.raises(sp.RunError) as e:
        sp.report(d, os.path.join(d, "amp=4_deg"))
    c = cli("report", d, os.path.join(d, "amp=4_deg"))
    assert c.returncode == 2 and str(e.value) + "\n" == c.stderr


def test_sweep_status_counts_as_the_cli(tmp_path):
    d = str(tmp_path / "sw")
    sp.sweep(PENDULUM, {"amp": ["4 deg", "8 deg", "16 deg"]}, set={"experiment.duration": "0.5s"}, out=d, jobs=2)
    import shutil
    shutil.rmtree(os.path.join(d, "amp=8_deg"))   # a point lost
    st = sp.sweep_status(d)
    assert list(st["state"]) == ["done", "missing", "done"]
    assert st.attrs["sweeps"] == ["amp=4 deg,8 deg,16 deg"] and st.attrs["sets"] == ["experiment.duration=0.5s"]
    c = cli("status", d)
    assert c.returncode == 1
    # The CLI counts the same missing point; the points the module ran are stale to it (a point's
    # inputs name the build that ran it: the module's library, not the program; docs/python.md).
    words = " ".join(c.stdout.split())
    assert "missing 1 point 1 " in words and "stale 2 point 0" in words, c.stdout
    df = sp.sweep(PENDULUM, {"amp": ["4 deg", "8 deg", "16 deg"]}, set={"experiment.duration": "0.5s"}, out=d)
    assert list(sp.sweep_status(d)["state"]) == ["done"] * 3 and len(df) == 3
    with pytest.raises(sp.RunError, match="not a sweep directory"):
        sp.sweep_status(str(tmp_path))
