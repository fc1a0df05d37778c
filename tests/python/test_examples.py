# examples/python/: the Fig. 9 and Fig. 17 scripts run (shortened) and write PNG files whose
# size is the figure's; the Fig. 17 grid's ratios come from the sweeps' metrics.
import os
import subprocess
import sys

import pytest

from conftest import ROOT


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def run(script, *args):
    p = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "python", script), *args],
                       capture_output=True, text=True, cwd=ROOT, env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_fig9(tmp_path):
    out = str(tmp_path / "fig9.png")
    text = run("fig9_imitation.py", "-o", out)   # the whole 50 s experiment (about 2 s)
    assert png_size(out) == (1000, 600)
    assert os.path.getsize(out) > 20000
    assert "completed" in text and "5001 rows" in text, text


def test_fig17_quick(tmp_path):
    out = str(tmp_path / "fig17.png")
    text = run("fig17_grid.py", "--quick", "-j", "2", "--runs", str(tmp_path / "runs"), "-o", out)
    assert png_size(out) == (1100, 450)
    assert "6 assisted points" in text, text
    assert "lowest ratio" in text, text
    import stylephase as sp
    df = sp.open_sweep(str(tmp_path / "runs" / "fig17"))
    assert len(df) == 6 and sorted(set(df["dt_pred"])) == pytest.approx([0.0, 0.05, 0.1])
