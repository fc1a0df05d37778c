# The GIL is released while a run steps: Python threads run one model's points in parallel and
# get the results a single thread gets. No timed assertion: the runs' intervals overlap (with
# the GIL held through a run they could not), and the speed-up is printed (bench/bench_python.py
# measures it).
import os
import threading
import time

import numpy as np

import stylephase as sp
from conftest import SCENES

PENDULUM = os.path.join(SCENES, "pendulum.sps")


def test_threads_run_in_parallel_with_the_same_results():
    # runs of about 0.4 s each: long beside the moments a thread waits to be scheduled
    model = sp.load(PENDULUM, set={"experiment.duration": "120 s", "amp": "5 deg"})
    other = sp.load(PENDULUM, set={"experiment.duration": "120 s", "amp": "8 deg"})
    t0 = time.perf_counter()
    alone = [model.run(), other.run()]
    serial = time.perf_counter() - t0
    results, spans = [None, None], [None, None]
    barrier = threading.Barrier(2)

    def work(i, m):
        barrier.wait()
        start = time.perf_counter()
        results[i] = m.run()
        spans[i] = (start, time.perf_counter())

    threads = [threading.Thread(target=work, args=(i, m)) for i, m in enumerate([model, other])]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    parallel = time.perf_counter() - t0
    for a, b in zip(alone, results):
        np.testing.assert_array_equal(a.array, b.array)
        assert a.metrics == b.metrics
    (s0, e0), (s1, e1) = spans
    assert s1 < e0 and s0 < e1, spans   # the two runs were in C++ at the same time
    print(f"two runs: {serial:.3f} s one after the other, {parallel:.3f} s in two threads "
          f"({serial / parallel:.2f}x on {os.cpu_count()} cores)")


def test_simulations_step_in_threads():
    model = sp.load(os.path.join(SCENES, "pendulum_torque.sps"))
    out = {}

    def control(gain):
        sim = model.simulate()
        while not sim.done:
            sim.set_input("cmd", -gain * sim.signal("pendulum.arm.angle")[0])
            sim.step(20)
        out[gain] = sim.result()

    threads = [threading.Thread(target=control, args=(g,)) for g in (20.0, 60.0)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for g in (20.0, 60.0):   # the same as stepping alone
        sim = model.simulate()
        while not sim.done:
            sim.set_input("cmd", -g * sim.signal("pendulum.arm.angle")[0])
            sim.step(20)
        np.testing.assert_array_equal(sim.result().array, out[g].array)
    assert out[20.0].metrics["final_angle"] != out[60.0].metrics["final_angle"]


def test_runs_into_directories_in_threads(tmp_path):
    # run(out=) passes the CLI's stderr to Python: several at once share the redirection of fd 2,
    # which is the same file again afterwards.
    fd2 = os.fstat(2)
    model = sp.load(PENDULUM, set={"experiment.duration": "5 s", "amp": "5 deg"})
    results = {}

    def work(i):
        results[i] = model.run(out=str(tmp_path / f"run{i}"))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    after = os.fstat(2)
    assert (after.st_dev, after.st_ino) == (fd2.st_dev, fd2.st_ino)
    first = open(tmp_path / "run0" / "signals.csv", "rb").read()
    for i in range(4):
        assert results[i].outcome == "completed"
        assert open(tmp_path / f"run{i}" / "signals.csv", "rb").read() == first


def test_a_sweep_in_a_thread_while_another_loads(tmp_path):
    # A sweep forks a process per point while another thread loads and checks scenes: fork()
    # waits for the front end (a child must not inherit its locks held).
    done = {}

    def sweeping():
        done["df"] = sp.sweep(PENDULUM, {"amp": [f"{a} deg" for a in range(1, 9)]},
                              set={"experiment.duration": "0.2s"}, out=str(tmp_path / "sw"), jobs=2)

    t = threading.Thread(target=sweeping)
    t.start()
    loads = 0
    while t.is_alive():
        sp.load(PENDULUM, set={"amp": f"{1 + loads % 9} deg"})
        sp.check(os.path.join(SCENES, "pendulum_torque.sps"))
        loads += 1
    t.join()
    assert list(done["df"]["outcome"]) == ["completed"] * 8
    print(f"{loads} loads and checks while the sweep ran")
