#!/usr/bin/env python3
"""Fig. 9 of Matsubara et al. (2015) from Python: the humanoid imitation of Sec. 4.3
(scenes/imitation.sps, {k_h, k_r, k_w} = (30, 40, 100)), run in-process; the phases of the
observed walker, its online estimate, the pattern generator and the CoP, and the phase
differences to the observed walker, as the scene's figures fig9_phases and fig9_differences
declare them (what `stylephase report` draws), into a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig9_imitation.py -o fig9.png
    ... --duration 10      # a shorter run (the test runs this)
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import stylephase as sp


def wrap(x):
    return (np.asarray(x) + np.pi) % (2 * np.pi) - np.pi


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default="scenes/imitation.sps")
    ap.add_argument("--duration", type=float, default=None, help="seconds (default: the scene's 50 s)")
    ap.add_argument("-o", "--output", default="fig9.png")
    a = ap.parse_args(argv)
    sets = {} if a.duration is None else {"experiment.duration": f"{a.duration} s"}
    model = sp.load(a.scene, set=sets)
    result = model.run()
    s = result.signals
    t = s["t"]
    # What the report draws: the scene's own figure declarations (manifest "report"), here
    # fig9_phases and fig9_differences (each signal minus the first, wrapped to [-pi, pi)).
    figures = {f["name"]: f for f in result.manifest["report"]["figures"]}
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for ax, name in zip(axes, ["fig9_phases", "fig9_differences"]):
        f = figures[name]
        names = f["signals"]
        if f["differences"]:
            for n in names[1:]:
                ax.plot(t, wrap(s[n] - s[names[0]]), lw=0.8, label=f"{n} - {names[0]}")
            ax.set_ylim(-np.pi, np.pi)
            ax.set_ylabel("phase difference [rad]")
        else:
            for n in names:
                ax.plot(t, s[n], lw=0.8, label=n)
            ax.set_ylabel("phase [rad]")
        ax.set_title(f["title"], fontsize=9)
        ax.legend(loc="upper right", fontsize=7, ncol=2)
    axes[-1].set_xlabel("t [s]")
    for switch in (25.0, 37.5):   # the observed walker's style switches
        if switch <= t[-1]:
            for ax in axes:
                ax.axvline(switch, color="k", lw=0.5, ls=":")
    fig.tight_layout()
    fig.savefig(a.output, dpi=100)
    lock = result.metrics.get("lock_before")
    print(f"{a.scene}: {result.outcome_text}; {len(t)} rows; E_mean = {result.metrics.get('E_mean')}; "
          f"lock_before = {lock}; wrote {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
