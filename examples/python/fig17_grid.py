#!/usr/bin/env python3
"""The Fig. 17 grid plot of Matsubara et al. (2015) from Python: the user's joint torque with
the exoskeleton's assistance, as a ratio to the same gait walked alone with high gains,
against the prediction time of the user's phase, one line per user pattern x speed x gain.
Both sweeps run on the sweep machinery (scenes/assist_fig17.sps, scenes/user_alone.sps; every
point in its own process, -j JOBS), read with open_sweep, plotted into a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig17_grid.py -o fig17.png -j 2
        # the whole grid: 108 + 18 points of 60 s (about 4 minutes on 2 cores)
    ... --quick   # 1 pattern, 1 speed, both gains, 3 prediction times, 21 s: 8 points (the test)
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import stylephase as sp

FAMILIES = ["normal", "running", "striding"]
SPEEDS = ["3.9", "4.2", "4.6"]   # rad/s, the grid's speed 0, 1, 2


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--output", default="fig17.png")
    ap.add_argument("--runs", default="runs/python_fig17", help="sweep directories go under it")
    ap.add_argument("-j", "--jobs", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="a small grid of short runs")
    a = ap.parse_args(argv)
    sweep, sets = {}, {}
    if a.quick:
        # user_torque averages from 20 s: 21 s runs give it one second
        sweep = {"family": [0], "speed": [2], "user_low": [0, 1], "dt_pred": ["0 ms", "50 ms", "100 ms"]}
        sets = {"experiment.duration": "21 s"}
    # the baselines: every pattern and speed walked alone with the high gains
    alone_sweep = {k: v for k, v in sweep.items() if k != "dt_pred"}
    alone_sweep["user_low"] = [0]

    def progress(rec, done, total):
        print(f"  [{done}/{total}] {rec['dir']}: {rec['outcome']}", flush=True)

    print("assisted (scenes/assist_fig17.sps):")
    assisted = sp.sweep("scenes/assist_fig17.sps", sweep, set=sets, out=os.path.join(a.runs, "fig17"),
                        jobs=a.jobs, progress=progress)
    print("alone (scenes/user_alone.sps):")
    alone = sp.sweep("scenes/user_alone.sps", alone_sweep, set=sets, out=os.path.join(a.runs, "alone"),
                     jobs=a.jobs, progress=progress)
    # The baseline of a pattern and speed: walked alone with the high gains (user_low = 0).
    base = alone.set_index(["family", "speed"])["torque_mean"]
    df = assisted.copy()
    df["ratio"] = df["user_torque"].astype(float).to_numpy() / base.loc[list(zip(df["family"], df["speed"]))].to_numpy()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for low, ax in zip((0, 1), axes):
        part = df[df["user_low"] == low]
        for (fam, spd), g in part.groupby(["family", "speed"]):
            g = g.sort_values("dt_pred")
            ax.plot(1000 * g["dt_pred"], g["ratio"], marker="o", lw=1,
                    label=f"{FAMILIES[int(fam)]}, {SPEEDS[int(spd)]} rad/s")
        ax.axhline(1.0, color="k", lw=0.5, ls=":")
        ax.set_title(f"{'low' if low else 'high'} user gains")
        ax.set_xlabel("prediction time of the user's phase [ms]")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("user torque: assisted / alone (high gains)")
    fig.suptitle("Fig. 17: the user's joint torque with assistance")
    fig.tight_layout()
    fig.savefig(a.output, dpi=100)
    best = df.dropna(subset=["ratio"]).sort_values("ratio").head(1)
    for row in best.itertuples():
        print(f"lowest ratio {row.ratio:.3f} at {row.dir}")
    print(f"{len(df)} assisted points ({(df['outcome'] != 'completed').sum()} not completed); wrote {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
