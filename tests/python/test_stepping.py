# Stepping from Python: a Simulation stepped to its end equals model.run() bit for bit; a
# Python controller closing the loop every 10 ms through an external_input holds the pendulum
# up where the open-loop run swings; signals read between steps are those of the state at t.
import os

import numpy as np
import pytest

import stylephase as sp
from conftest import SCENES, cli

TORQUE = os.path.join(SCENES, "pendulum_torque.sps")
PENDULUM = os.path.join(SCENES, "pendulum.sps")


@pytest.mark.parametrize("chunk", [1, 7, 1000, 10**9])
def test_stepped_to_the_end_equals_run(chunk):
    model = sp.load(PENDULUM, set={"amp": "15 deg"})   # falls at about 1 s: a stop rule while stepping
    whole = model.run()
    sim = model.simulate()
    assert sim.t == 0.0
    while not sim.done:
        sim.step(chunk)
    r = sim.result()
    assert r.outcome == whole.outcome == "fell"
    assert r.outcome_text == whole.outcome_text
    np.testing.assert_array_equal(r.array, whole.array)
    np.testing.assert_array_equal(r.signals["t"], whole.signals["t"])
    assert r.metrics == whole.metrics
    # the manifest does not claim that `stylephase run` reproduces a stepped run
    assert r.manifest["command_line"][1].startswith("simulate") and whole.manifest["command_line"][1] == "run"


def test_signal_between_steps_is_the_recorded_value():
    model = sp.load(PENDULUM)
    whole = model.run()
    sim = model.simulate()
    taken = sim.step(200)   # record_every 10 ms = 20 steps: row 10 is at t = 0.1 s
    assert taken == 200 and sim.t == pytest.approx(0.1)
    assert sim.signal("pendulum.arm.angle")[0] == whole.signals["pendulum.arm.angle"][10]
    assert sim.signal("pendulum.arm.velocity")[0] == whole.signals["pendulum.arm.velocity"][10]
    assert sim.signal("pendulum.arm.pos").shape == (3,)


def test_a_python_controller_closes_the_loop(tmp_path):
    model = sp.load(TORQUE)
    assert model.external_inputs == {"cmd": 1}
    open_loop = model.run()
    # Without Python, cmd holds its initial 0: the same as the CLI's run.
    d = str(tmp_path / "cli")
    cli("run", TORQUE, "-q", "-o", d, check=True)
    from_cli = sp.open_run(d)
    for n in open_loop.signals:
        np.testing.assert_array_equal(open_loop.signals[n], from_cli.signals[n])
    sim = model.simulate()
    kp, kd, every = 60.0, 8.0, 20   # a PD at 100 Hz (every 20 steps of 0.5 ms)
    while not sim.done:
        q = sim.signal("pendulum.arm.angle")[0]
        v = sim.signal("pendulum.arm.velocity")[0]
        sim.set_input("cmd", -kp * q - kd * v)
        sim.step(every)
    r = sim.result()
    assert r.outcome == "completed"
    u = r.signals["cmd.value"]
    assert np.count_nonzero(np.diff(u)) > 100      # the command changed as Python set it
    assert r.metrics["peak_late"] < 0.2 * open_loop.metrics["peak_late"]
    assert abs(r.metrics["final_angle"]) < np.radians(1.0)
    assert open_loop.metrics["peak_late"] > np.radians(15)


def test_result_before_the_end_is_interrupted():
    sim = sp.load(TORQUE).simulate()
    sim.step(100)
    r = sim.result()
    assert r.outcome == "interrupted" and not r.complete
    assert r.signals["t"][-1] == pytest.approx(0.05)
    with pytest.raises(RuntimeError):
        sim.step(1)


def _interrupt_soon():
    import signal
    import threading
    t = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    t.start()
    return t


def test_ctrl_c_stops_a_run_in_memory_and_a_step():
    # An hour of simulated time would take minutes: SIGINT (Ctrl-C) stops it between steps.
    model = sp.load(PENDULUM, set={"experiment.duration": "3600 s", "amp": "5 deg"})
    t = _interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        model.run()
    t.join()
    sim = model.simulate()
    t = _interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        sim.step(10**9)
    t.join()
    # the simulation is usable after it: at a step boundary, and steps on
    t0 = sim.t
    assert 0 < t0 < 3600 and sim.steps_done == round(t0 / 0.0005)
    assert sim.step(10) == 10 and sim.t == pytest.approx(t0 + 0.005)
