# The install target puts the package into the prefix's site-packages: importable from there
# alone (no build tree on the path), in a moved prefix, and it runs a scene.
import os
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT


def test_installed_package_imports_and_runs(tmp_path):
    cmake = os.environ.get("CMAKE_COMMAND", "cmake")
    build = os.environ.get("SP_BUILD_DIR", os.path.join(ROOT, "build"))
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", build, "--prefix", str(prefix), "--component", "python"], check=True,
                   capture_output=True)
    moved = tmp_path / "moved"
    shutil.move(str(prefix), str(moved))
    site = [p for p in moved.rglob("site-packages")]
    assert len(site) == 1 and (site[0] / "stylephase" / "__init__.py").exists()
    assert site[0].relative_to(moved).parts[0] == "lib"
    code = ("import stylephase as sp, sys; r = sp.load(sys.argv[1]).run(); "
            "assert sp.__file__.startswith(sys.argv[2]), sp.__file__; print(r.outcome, len(r.signals['t']))")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site[0])
    p = subprocess.run([sys.executable, "-c", code, os.path.join(ROOT, "tests/python/scenes/pendulum.sps"), str(moved)],
                       capture_output=True, text=True, env=env, cwd=str(tmp_path))
    assert p.returncode == 0, p.stderr
    assert p.stdout.split() == ["completed", "201"]
