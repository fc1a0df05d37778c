# Shared by the Python tests (CTest runs them as python.<file> with PYTHONPATH=build/python and
# STYLEPHASE_EXE=build/stylephase, from the source root).
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = os.path.join("tests", "python", "scenes")   # relative to ROOT, as the CLI is given them
EXE = os.environ.get("STYLEPHASE_EXE", os.path.join(ROOT, "build", "stylephase"))


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    monkeypatch.chdir(ROOT)


def cli(*args, check=False):
    """Runs the stylephase program; returns the CompletedProcess (text)."""
    p = subprocess.run([EXE, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"{args}: exit {p.returncode}\n{p.stderr}")
    return p


def rss_bytes() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS")
