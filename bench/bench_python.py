#!/usr/bin/env python3
"""The Python module against the CLI and against itself, in one process (docs/python.md):

1. overhead: CPU time of `stylephase run SCENE -q -o DIR` (a child process, its rusage) against
   the same run from Python, load + run(out=DIR) and load + run() in memory, each the best of
   --reps; the ratio in-process / CLI (the issue's goal: overhead <= 3 %);
2. threads: the wall time of 2 * N runs of one model in one thread against the same runs in two
   threads (the GIL is released while a run steps; the goal: >= 1.8x on two cores), and as a
   control the same against two CLI processes at once (what the machine allows at the time).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--scene scenes/imitation.sps]
        [--duration S] [--reps 3] [--runs 2] [--exe build/stylephase]
Nothing is asserted: the ratios are printed (on a shared machine they are only as good as it
is quiet).
"""
import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import stylephase as sp


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def self_cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", default="scenes/imitation.sps")
    ap.add_argument("--duration", type=float, default=None, help="seconds (default: the scene's)")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--runs", type=int, default=2, help="runs per thread in the threads bench")
    ap.add_argument("--exe", default=os.environ.get("STYLEPHASE_EXE", "build/stylephase"))
    a = ap.parse_args()
    sets = {} if a.duration is None else {"experiment.duration": f"{a.duration} s"}
    set_args = [f"--set={k}={v}" for k, v in sets.items()]
    tmp = tempfile.mkdtemp(prefix="bench_python.")
    try:
        cli, out_dir, memory, read = [], [], [], []
        for _ in range(a.reps):
            c0 = child_cpu()
            subprocess.run([a.exe, "run", a.scene, "--no-sweep", "-q", "-o", os.path.join(tmp, "cli"), *set_args],
                           check=True)
            cli.append(child_cpu() - c0)
            c0 = self_cpu()
            r = sp.load(a.scene, set=sets).run(out=os.path.join(tmp, "py"))
            out_dir.append(self_cpu() - c0)
            c0 = self_cpu()
            r.signals["t"]   # signals.csv read now
            read.append(self_cpu() - c0)
            c0 = self_cpu()
            sp.load(a.scene, set=sets).run()
            memory.append(self_cpu() - c0)
        b = min(cli)
        print(f"{a.scene}{' ' + str(sets) if sets else ''}: CPU time, best of {a.reps}")
        print(f"  CLI run -o DIR (child process)     {b:8.3f} s   1.000")
        print(f"  Python load + run(out=DIR)         {min(out_dir):8.3f} s   {min(out_dir) / b:.3f}"
              f"   (overhead {100 * (min(out_dir) / b - 1):+.1f} %)")
        print(f"  Python load + run() in memory      {min(memory):8.3f} s   {min(memory) / b:.3f}")
        print(f"  then reading signals.csv back (first use of result.signals): {min(read):.3f} s")

        # Threads: one thread and two threads alternately, --reps times each; the best of each
        # (the least disturbed by other processes on a shared machine). CPU/wall: the cores the
        # process kept busy (about 1 in one thread; about 2 in two if nothing serializes them).
        model = sp.load(a.scene, set=sets)
        n = a.runs

        def timed(threads_n):
            cpu = []

            def work():
                c = time.thread_time()
                for _ in range(n * 2 // threads_n):
                    model.run()
                cpu.append(time.thread_time() - c)

            threads = [threading.Thread(target=work) for _ in range(threads_n)]
            c0, t0 = self_cpu(), time.perf_counter()
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            wall = time.perf_counter() - t0
            return wall, (self_cpu() - c0) / wall, sum(cpu) / (2 * n)

        # The control: the CLI's processes, two one after the other against two at once (what the
        # machine gives two runs at the moment; on an idle 2-core machine about 2x).
        def cli_runs(parallel):
            cmd = [a.exe, "run", a.scene, "--no-sweep", "-q", *set_args]
            t0 = time.perf_counter()
            if parallel:
                ps = [subprocess.Popen(cmd + ["-o", os.path.join(tmp, f"p{k}")]) for k in range(2)]
                for p in ps:
                    p.wait()
            else:
                for k in range(2):
                    subprocess.run(cmd + ["-o", os.path.join(tmp, f"p{k}")], check=True)
            return time.perf_counter() - t0

        # Each repetition measures the four back to back (one thread, two threads, two processes
        # one after the other, at once), so that its two ratios saw the same machine.
        ones, twos, pairs = [], [], []
        for _ in range(a.reps):
            ones.append(timed(1))
            twos.append(timed(2))
            seq, par = cli_runs(False), cli_runs(True)
            pairs.append((ones[-1][0] / twos[-1][0], seq / par))
        one, two = min(ones), min(twos)
        print(f"threads: {2 * n} runs of one model, best of {a.reps}: {one[0]:.3f} s in one thread "
              f"(CPU/wall {one[1]:.2f}), {two[0]:.3f} s in two (CPU/wall {two[1]:.2f}): {one[0] / two[0]:.2f}x "
              f"({os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f})")
        print("  per repetition, two threads / one thread and (control) two CLI processes at once / one after "
              "the other: " + ", ".join(f"{t:.2f}x and {p:.2f}x" for t, p in pairs))
        ratios = sorted(t / p for t, p in pairs)
        print(f"  the threads' speed-up over the processes': median {ratios[len(ratios) // 2]:.2f}")
        c1, c2 = min(x[2] for x in ones), min(x[2] for x in twos)
        print(f"  CPU time per run (thread_time): {c1:.3f} s in one thread, {c2:.3f} s in two "
              f"({c2 / c1:.2f}x); with two idle cores two threads would give about {2 * c1 / c2:.2f}x "
              "(a projection from CPU time, not a measurement of wall time)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
