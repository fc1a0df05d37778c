# Errors as Python exceptions with the CLI's locations and text: a scene error, a bad override,
# a wrong unit, an unknown name, a missing file, a bad input from Python.
import os

import pytest

import stylephase as sp
from conftest import SCENES, cli

PENDULUM = os.path.join(SCENES, "pendulum.sps")


def cli_check_stderr(path, *sets):
    p = cli("check", path, *[f"--set={s}" for s in sets])
    assert p.returncode == 1, p
    return p.stderr


def test_scene_error_has_locations_and_the_cli_text(tmp_path):
    bad = tmp_path / "bad.sps"
    text = open(PENDULUM).read().replace("duration = 2 s", "duration = 2 m").replace(
        "record = [pendulum.arm.angle,", "record = [pendulum.arm.angel,")
    bad.write_text(text)
    with pytest.raises(sp.SceneError) as e:
        sp.check(str(bad))
    diags = e.value.diagnostics
    assert len(diags) >= 2
    expected = cli_check_stderr(str(bad))
    assert "".join(d.text for d in diags) == expected
    assert str(e.value) + "\n" == expected
    lines = text.splitlines()
    for d in diags:
        assert d.file == str(bad)
        assert d.line >= 1 and d.column >= 1
        assert d.text.startswith(f"{bad}:{d.line}:{d.column}: error: {d.message}")
    angel = [d for d in diags if "angel" in d.message]
    assert angel, [d.message for d in diags]
    d = angel[0]
    assert lines[d.line - 1][d.column - 1:].startswith("pendulum.arm.angel")
    assert any("angle" in n for n in d.notes), d.notes   # did you mean
    # load() raises the same
    with pytest.raises(sp.SceneError) as e2:
        sp.load(str(bad))
    assert [x.text for x in e2.value.diagnostics] == [x.text for x in diags]


def test_wrong_unit_in_an_override():
    with pytest.raises(sp.SceneError) as e:
        sp.load(PENDULUM, set={"amp": "3 m"})
    import pickle
    again = pickle.loads(pickle.dumps(e.value))
    assert str(again) == str(e.value) and again.diagnostics == e.value.diagnostics
    d = e.value.diagnostics[0]
    assert d.file == "<--set amp>" and d.line == 1 and d.column >= 1
    assert str(e.value) + "\n" == cli_check_stderr(PENDULUM, "amp=3 m")


def test_unknown_override_says_did_you_mean():
    with pytest.raises(sp.SceneError) as e:
        sp.check(PENDULUM, set={"ampp": "3 deg"})
    assert str(e.value) + "\n" == cli_check_stderr(PENDULUM, "ampp=3 deg")
    assert any("amp" in n for d in e.value.diagnostics for n in d.notes + [d.message])


def test_missing_file():
    with pytest.raises(sp.SceneError) as e:
        sp.load("tests/python/scenes/no_such_scene.sps")
    assert str(e.value) + "\n" == cli_check_stderr("tests/python/scenes/no_such_scene.sps")
    assert "no_such_scene.sps" in e.value.diagnostics[0].text


def test_sweep_point_errors_point_at_the_value(tmp_path):
    # A sweep value that checks as a number but not for its parameter: the step.
    with pytest.raises(sp.SceneError) as e:
        sp.check(PENDULUM, sweep={"experiment.step": ["0.5ms", "0ms"]})
    p = cli("check", PENDULUM, "--sweep=experiment.step=0.5ms,0ms")
    assert p.returncode == 1
    # The CLI prints the same point diagnostics, then the count line.
    assert "".join(d.text for d in e.value.diagnostics) == p.stderr
    assert e.value.diagnostics[-1].message == f"3 of 6 sweep points of {PENDULUM} do not check"
    d = e.value.diagnostics[0]
    assert d.file == "<--set experiment.step>" and "must be positive" in d.message
    assert any("sweep point" in n for n in d.notes)


def test_check_counts_like_the_cli():
    info = sp.check(PENDULUM)
    out = cli("check", PENDULUM).stdout
    assert f"({info['bodies']} bodies, {info['nodes']} nodes" in out
    assert info["sweep_points"] == 3 and "3 sweep points checked" in out


def test_errors_from_python_values_are_exceptions():
    model = sp.load(os.path.join(SCENES, "pendulum_torque.sps"))
    sim = model.simulate()
    with pytest.raises(KeyError, match="not an external_input"):
        sim.set_input("drive", 1.0)
    with pytest.raises(ValueError, match="1 elements; given 2"):
        sim.set_input("cmd", [1.0, 2.0])
    with pytest.raises(ValueError, match="finite"):
        sim.set_input("cmd", float("nan"))
    with pytest.raises(KeyError, match="did you mean"):
        sim.signal("pendulum.arm.angel")
    result = model.run()
    with pytest.raises(KeyError):
        result.signals["nope"]


def test_compile_errors_from_load_have_locations(tmp_path):
    # `initial = []` checks (a vector) but does not compile (no element): an error at the value.
    bad = tmp_path / "empty_input.sps"
    bad.write_text(open(os.path.join(SCENES, "pendulum_torque.sps")).read().replace("initial = [0]", "initial = []"))
    sp.check(str(bad))
    with pytest.raises(sp.SceneError) as e:
        sp.load(str(bad))
    p = cli("run", str(bad), "-q", "-o", str(tmp_path / "out"))
    assert p.returncode == 1
    assert str(e.value) + "\n" == p.stderr
    d = e.value.diagnostics[0]
    assert (d.file, d.line) == (str(bad), 16) and "at least one number" in d.message
    assert open(bad).read().splitlines()[d.line - 1][d.column - 1:].startswith("[]")


def test_a_diverged_run_is_a_result_with_the_cli_message(tmp_path, capsys):
    scene = tmp_path / "diverges.sps"
    scene.write_text(open(os.path.join(SCENES, "pendulum_torque.sps")).read().replace("initial = [0]", "initial = [1e12]"))
    model = sp.load(str(scene))
    r = model.run()
    assert r.outcome == "diverged" and not r.complete and "pinned" in r.outcome_text
    p = cli("run", str(scene), "-q", "-o", str(tmp_path / "cli"))
    assert p.returncode == 1
    r2 = model.run(out=str(tmp_path / "py"))
    assert r2.outcome == "diverged" and r2.outcome_text == r.outcome_text
    assert capsys.readouterr().err == p.stderr
