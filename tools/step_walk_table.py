#!/usr/bin/env python3
"""Writes docs/walking-forward.md from the sweeps of tools/step_walk_experiments.sh.

Usage: step_walk_table.py RUNS DOC VERSION STYLES FAMILY... -- LEVER...
(FAMILY and LEVER as "name:overrides"). Reads RUNS/<family>_high|low/sweep.json,
RUNS/lever_<name>/sweep.json, the training walks RUNS/training/sNN/metrics.json (named by the
STYLES file) and the learning log RUNS/learn.log; every figure comes from those files.
"""
import datetime
import json
import math
import sys

G = 9.81
HIP_HEIGHT = 0.8374  # the straight leg's hip joint above the sole (humanoid22 at 1.58 m) [m]
DEG = 180.0 / math.pi


def load(path):
    with open(path) as f:
        return json.load(f)["points"]


def omega_of(p):
    return float(p["params"]["omega_h"]["text"].replace("rad/s", ""))


def measured(m):
    """Gait figures of one completed run (30-60 s)."""
    w = (m["phase60"] - m["phase30"]) / 30.0          # rad/s of the walker's phase
    v = m["speed"]                                    # m/s
    return {
        "omega": w, "speed": v,
        "step": v * math.pi / w,                       # one step per half cycle
        "cadence": 60.0 * w / math.pi,                 # steps per minute
        "duty": m["duty"], "width": m["width"], "drift": m["drift"],
        "froude": v * v / (G * HIP_HEIGHT),
        "hip": (-m["hip_min"] * DEG, m["hip_max"] * DEG),
        "knee": m["knee_max"] * DEG, "knee_min": m["knee_min"] * DEG,
        "ankle": (m["ankle_min"] * DEG, m["ankle_max"] * DEG),
        "torque": m["torque"], "rmse": m["rmse"],
    }


def stats(vals):
    vals = [x for x in vals if x is not None]
    if not vals:
        return None
    return sum(vals) / len(vals), min(vals), max(vals)


def fmt(s, n=2):
    if s is None:
        return "-"
    mean, lo, hi = s
    if round(lo, n) == round(hi, n):
        return f"{mean:.{n}f}"
    return f"{mean:.{n}f} ({lo:.{n}f}-{hi:.{n}f})"


def outcome_cell(p):
    m = p.get("metrics") or {}
    if p["outcome"] == "completed":
        return f"{m['forward']:.1f} m @ {m['speed']:.2f} m/s"
    t = m.get("t_end")
    return f"{p['outcome']} {t:.1f} s" if t is not None else p["outcome"]


def learned(w, runs):
    """J and the energy shares of the two models, as `stylephase learn` printed them."""
    text = open(f"{runs}/learn.log").read().splitlines()
    tables = []
    for i, line in enumerate(text):
        if line.startswith("J = "):
            rows = []
            for l in text[i + 2:]:
                parts = l.split()
                if len(parts) < 3 or not parts[0].isdigit():
                    break
                rows.append((int(parts[0]), float(parts[1]), float(parts[2])))
            tables.append((line, rows))
    if len(tables) != 2:
        raise SystemExit(f"step_walk_table: expected two 'J = ' tables in {runs}/learn.log, found {len(tables)}")
    w("## Pattern models of the 26 training walks (Sec. 4.2)")
    w("")
    w("`tools/learn_step_model.sh`: `stylephase learn` on the steady part (t >= 30 s) of the 26 walks below; "
      "the mean is not removed before the SVD (as in the paper), so component 1 carries the mean pattern.")
    w("")
    for (head, rows), what in zip(tables, ("targets (walker.pattern), 98 % of the energy: scenes/models/step26.model",
                                           "targets and measured angles stacked, the paper's J = 6: scenes/models/step26_stacked.model")):
        w(f"- {what}: **{head.split(' styles')[0]}** ({head.split('keep ')[1].split(' of')[0]} of the energy kept)")
        w("")
        w("| component | " + " | ".join(str(r[0]) for r in rows) + " |")
        w("|---|" + "---|" * len(rows))
        w("| energy [%] | " + " | ".join(f"{r[1]:.3f}" for r in rows) + " |")
        w("| cumulative [%] | " + " | ".join(f"{r[2]:.3f}" for r in rows) + " |")
        w("")
    t1 = tables[0][1]
    need = next((r[0] for r in t1 if r[2] >= 98.0), None)
    more = next((r[0] for r in t1 if r[2] >= 99.9), None)
    w(f"J at 98 %: {need} (the issue's goal J >= 4 and the paper's 6 are not reached by these styles); "
      f"J at 99.9 %: {more}.")
    w("")


def calibration(w, runs, styles):
    w("## The stacked model's calibration (scenes/step_calibrate.sps)")
    w("")
    w("The style-phase EM estimator (150 Hz, q_phi 0.001 /s, q_omega 1 /s^3, r 5 s, forget 0.2 s) reads the user's "
      "measured angles through the angle view of scenes/models/step26_stacked.model while the user walks alone; over "
      "30-60 s: the model's phase origin against the walker's phase (atan2 of the mean sin and cos of the difference: "
      "the model_phase_offset an exoskeleton scene needs), the lock R = |mean exp(i difference)| (1: a constant offset) "
      "and the estimated phase rate.")
    w("")
    w("| walk | outcome | model phase offset [rad] | lock R | estimated omega [rad/s] |")
    w("|---|---|---|---|---|")
    for line in open(styles):
        name = line.split("#")[0].split()[0] if line.split("#")[0].strip() else ""
        if not name or not any(name.startswith(f + "_") and name[len(f) + 1:].replace(".", "").isdigit()
                               for f in ("normal", "running", "striding")):
            continue
        d = f"{runs}/calibrate/{name}"
        man = json.load(open(d + "/manifest.json"))
        m = json.load(open(d + "/metrics.json"))
        off = math.atan2(m["off_sin"], m["off_cos"])
        r = math.hypot(m["off_sin"], m["off_cos"])
        w(f"| {name} | {man.get('outcome')} | {off:.3f} | {r:.3f} | {m['omega_est']:.3f} |")
    w("")


def training(w, runs, styles):
    names = []
    for line in open(styles):
        line = line.split("#")[0].strip()
        if line:
            parts = line.split(None, 1)
            names.append((parts[0], parts[1] if len(parts) > 1 else ""))
    w("## The 26 training walks, high gains, ic 0")
    w("")
    w("| # | name | overrides | outcome | forward [m] | omega [rad/s] | speed [m/s] | step [m] | abs(u) [N m] |")
    w("|---|---|---|---|---|---|---|---|---|")
    for i, (name, sets) in enumerate(names, 1):
        d = f"{runs}/training/s{i:02d}"
        man = json.load(open(d + "/manifest.json"))
        m = json.load(open(d + "/metrics.json"))
        g = measured(m) if man.get("outcome") == "completed" else None
        cells = [f"{m['forward']:.2f}"] + ([f"{g['omega']:.2f}", f"{g['speed']:.3f}", f"{g['step']:.3f}", f"{g['torque']:.0f}"]
                                           if g else ["-"] * 4)
        w(f"| {i} | {name} | {sets or '(scene defaults)'} | {man.get('outcome')} | " + " | ".join(cells) + " |")
    w("")


def main():
    runs, doc, version, styles = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    rest = sys.argv[5:]
    cut = rest.index("--")
    families = [f.split(":", 1) for f in rest[:cut]]
    levers = [l.split(":", 1) for l in rest[cut + 1:]]
    out = []
    w = out.append
    w("# The simulated user walking forward (issue 22): measured tables")
    w("")
    w(f"Produced by `tools/step_walk_experiments.sh` on {datetime.date.today().isoformat()} with {version}; "
      "do not edit by hand. Every run is a point of a `stylephase run --sweep` of `scenes/human_step.sps` "
      "(the 22-DOF user body, 1.58 m, 60 kg; the paper's ground; dt 0.5 ms; the stepping walker `lipm_walker`, "
      "docs/walking.md, \"lipm_walker\"); fall = base height < 0.5 m. The walk ramps in from 10 s over 6 s.")
    w("")
    w("Figures over 30-60 s of the completed runs, mean (range over initial conditions): omega = the walker "
      "phase's measured rate; speed = mean forward pelvis velocity; step = speed x pi / omega (one step per "
      "half cycle); cadence = steps per minute; duty = fraction of time the left foot carries > 30 N; width = "
      "mean lateral distance of the ankles; drift = largest |lateral pelvis position| after 10 s; "
      f"Froude = v^2 / (g h), h = {HIP_HEIGHT} m the hip height; joint ranges of the left leg in degrees "
      "(hip: flexion / extension peaks; knee: peak flexion; ankle: dorsiflexion (-) to plantarflexion (+)); "
      "|u| = mean sum of |joint torque| [N m].")
    w("")
    w("Human walking at a 1.37-1.61 s stride (Winter 2009, natural cadence): 0.7-1.0 m/s, steps 0.5-0.65 m, "
      "duty factor about 0.6, hip about 30 deg flexion to 10 deg extension, knee about 60 deg in swing, "
      "ankle about 10 deg dorsiflexion to 20 deg plantarflexion.")
    w("")
    for name, sets in families:
        w(f"## Gait `{name}` ({sets.strip() or 'the scene defaults'}), 10 initial conditions (the scene's `ic` 0-9: controller phase 0-5.65 rad and soles 0-9 mm up at t = 0)")
        w("")
        w("| omega_h | gains | completed | omega [rad/s] | speed [m/s] | step [m] | cadence [1/min] | duty | width [m] | drift [m] | Froude | hip flex/ext [deg] | knee [deg] | ankle [deg] | abs(u) [N m] | RMSE [rad] |")
        w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        high = load(f"{runs}/{name}_high/sweep.json")
        low = load(f"{runs}/{name}_low/sweep.json")
        goals = []
        for wh in sorted({omega_of(p) for p in high}):
            ps = [p for p in high if omega_of(p) == wh]
            done = [measured(p["metrics"]) for p in ps if p["outcome"] == "completed"]
            if len(done) == len(ps) and done:
                v, st, dr = min(d["speed"] for d in done), min(d["step"] for d in done), max(d["drift"] for d in done)
                goals.append(f"{wh} rad/s: speed >= 0.6 m/s {'met' if v >= 0.6 else 'NOT met'} ({v:.3f}), "
                             f"step >= 0.4 m {'met' if st >= 0.4 else 'NOT met'} ({st:.3f}), drift < 0.5 m "
                             f"{'met' if dr < 0.5 else 'NOT met'} ({dr:.2f}), {len(done)}/{len(ps)} without a fall")
            else:
                goals.append(f"{wh} rad/s: {len(done)}/{len(ps)} without a fall: NOT met")
            for label, pts in (("high (2000, 10)", high), ("low (800, 5)", low)):
                ps = [p for p in pts if omega_of(p) == wh]
                done = [measured(p["metrics"]) for p in ps if p["outcome"] == "completed"]
                falls = [p for p in ps if p["outcome"] != "completed"]
                ft = ", ".join(f"{(p.get('metrics') or {}).get('t_end', float('nan')):.1f}" for p in falls[:4])
                comp = f"{len(done)}/{len(ps)}" + (f" (stops at {ft}{' ...' if len(falls) > 4 else ''} s)" if falls else "")
                g = lambda k: stats([d[k] for d in done])
                hip = (stats([d["hip"][0] for d in done]), stats([d["hip"][1] for d in done]))
                ank = (stats([d["ankle"][0] for d in done]), stats([d["ankle"][1] for d in done]))
                w(f"| {wh} | {label} | {comp} | {fmt(g('omega'))} | {fmt(g('speed'), 3)} | {fmt(g('step'), 3)} | "
                  f"{fmt(g('cadence'), 1)} | {fmt(g('duty'))} | {fmt(g('width'), 3)} | {fmt(g('drift'))} | {fmt(g('froude'), 3)} | "
                  f"{fmt(hip[0], 0)} / {fmt(hip[1], 0)} | {fmt(g('knee'), 0)} | {fmt(ank[0], 0)} to {fmt(ank[1], 0)} | "
                  f"{fmt(g('torque'), 0)} | {fmt(g('rmse'), 4)} |")
        w("")
        w("Goal (issue 22; worst of the 10 initial conditions, high gains): " + "; ".join(goals) + ".")
        w("")
    w("## Levers: outcome against omega_h (high gains, ic 0)")
    w("")
    w("Each row changes the `normal` gait (the scene defaults) by its overrides; a cell is \"forward distance @ "
      "speed over 30-60 s\" for a completed 60 s walk, or the outcome and the time it stopped.")
    w("")
    pts0 = load(f"{runs}/lever_{levers[0][0]}/sweep.json")
    oms = sorted({omega_of(p) for p in pts0})
    w("| lever | overrides | " + " | ".join(f"{o} rad/s" for o in oms) + " |")
    w("|---|---|" + "---|" * len(oms))
    for name, sets in levers:
        pts = load(f"{runs}/lever_{name}/sweep.json")
        cells = []
        for o in oms:
            p = [q for q in pts if omega_of(q) == o]
            cells.append(outcome_cell(p[0]) if p else "-")
        w(f"| {name} | {sets.strip() or '(defaults)'} | " + " | ".join(cells) + " |")
    w("")
    learned(w, runs)
    calibration(w, runs, styles)
    training(w, runs, styles)
    with open(doc + ".tmp", "w") as f:
        f.write("\n".join(out))
    import os
    os.replace(doc + ".tmp", doc)


if __name__ == "__main__":
    main()
