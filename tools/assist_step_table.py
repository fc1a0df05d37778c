#!/usr/bin/env python3
"""Writes docs/assist-step.md (and RUNS/results.json) from the sweeps of
tools/assist_step_experiments.sh: Fig. 17 under the paper's protocol with its controls,
same-task validity and 95 % confidence intervals over initial conditions (issue 23).

Usage: assist_step_table.py RUNS OUT.md VERSION [lever_name:overrides ...]

Every number comes from the runs: metrics.json of each point (through sweep.json) and, for the
cadence, the left foot's height in its signals.csv. Standard library only.
"""
import csv
import json
import math
import os
import sys

FAMILIES = ["normal", "running", "striding"]
SPEEDS = ["3.9", "4.2", "4.6"]
MODES = {0: "method", 1: "blind (own CoP)", 2: "fixed clock", 3: "transparent", 4: "oracle", 5: "limp"}
TOL = 0.05          # same task: distance and cadence within +-5 % of the alone baseline
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}
WINDOW = (30.0, 60.0)   # t_ss to the end: the steady walk


def load_sweep(path):
    with open(os.path.join(path, "sweep.json")) as f:
        d = json.load(f)
    pts = []
    for p in d["points"]:
        params = {k: v["value"] for k, v in p["params"].items()}
        pts.append({"params": params, "outcome": p["outcome"], "metrics": p.get("metrics") or {},
                    "dir": os.path.join(path, p["dir"])})
    return pts


def cadence(point_dir):
    """Steps per minute over WINDOW from the left foot's height: lifts (rising above 70 % of
    its range after being below 30 %: a swing with two humps counts once), (n - 1) cycles
    over the time between the first and the last; two steps a cycle. None if fewer than 3."""
    path = os.path.join(point_dir, "signals.csv")
    if not os.path.exists(path):
        return None
    t, z = [], []
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        it, iz = head.index("t"), head.index("user.l_foot.pos[2]")
        for row in r:
            tt = float(row[it])
            if WINDOW[0] <= tt <= WINDOW[1]:
                t.append(tt)
                z.append(float(row[iz]))
    if len(z) < 10:
        return None
    lo_z, hi_z = min(z), max(z)
    lo, hi = lo_z + 0.3 * (hi_z - lo_z), lo_z + 0.7 * (hi_z - lo_z)
    ups, armed = [], False
    for i in range(len(z)):   # a lift counts when the foot rises above hi after being below lo
        if z[i] < lo:
            armed = True
        elif z[i] > hi and armed:
            ups.append(t[i])
            armed = False
    if len(ups) < 3:
        return None
    return 120.0 * (len(ups) - 1) / (ups[-1] - ups[0])


def stats(xs):
    n = len(xs)
    if n == 0:
        return None
    m = sum(xs) / n
    if n < 2:
        return {"n": n, "mean": m, "sd": None, "ci": None}
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    h = T975.get(n - 1, 1.96) * sd / math.sqrt(n)
    return {"n": n, "mean": m, "sd": sd, "ci": [m - h, m + h]}


def key(p, *names):
    return tuple(int(round(p["params"].get(n, d))) for n, d in names)


def main():
    runs, out_md, version = sys.argv[1], sys.argv[2], sys.argv[3]
    levers = [a.split(":", 1) for a in sys.argv[4:]]

    # --- the alone baselines: the task (distance, cadence) and the denominator (torque)
    alone = {}
    for gains, sub in ((0, "alone_high"), (1, "alone_low")):
        for p in load_sweep(os.path.join(runs, sub)):
            m = p["metrics"]
            k = (int(p["params"].get("family", 0)), int(p["params"].get("speed", 1)), int(p["params"]["ic"]))
            ok = p["outcome"] == "completed"
            alone[(gains,) + k] = {
                "outcome": p["outcome"], "t_end": m.get("t_end"),
                "torque": m.get("torque") if ok else None,
                "distance": (m["forward"] - m["x30"]) if ok else None,
                "cadence": cadence(p["dir"]) if ok else None,
            }

    def judge(p, fam, spd, ic):
        """One assisted point against the same user's high-gain walk alone at its initial condition."""
        m = p["metrics"]
        base = alone.get((0, fam, spd, ic))
        rec = {"outcome": p["outcome"], "t_end": m.get("t_end"), "valid": False, "why": ""}
        if p["outcome"] != "completed":
            rec["why"] = "%s at %.1f s" % (p["outcome"], m.get("t_end") or float("nan")) if m.get("t_end") else p["outcome"]
            return rec
        dist = m["forward"] - m["x30"]
        cad = cadence(p["dir"])
        rec.update(distance=dist, cadence=cad, user_torque=m["user_torque"], exo_torque=m.get("exo_torque"),
                   phase_err=m.get("phase_err"))
        if not base or base["torque"] is None or base["cadence"] is None or cad is None:
            rec["why"] = "no alone baseline"
            return rec
        rec["ratio"] = m["user_torque"] / base["torque"]
        rec["d_distance"] = dist / base["distance"] - 1
        rec["d_cadence"] = cad / base["cadence"] - 1
        bad = []
        if abs(rec["d_distance"]) > TOL:
            bad.append("distance %+.0f %%" % (100 * rec["d_distance"]))
        if abs(rec["d_cadence"]) > TOL:
            bad.append("cadence %+.0f %%" % (100 * rec["d_cadence"]))
        rec["valid"] = not bad
        rec["why"] = ", ".join(bad)
        return rec

    def cells(sub, extra=(), gains_default=0):
        """{(fam, spd, gains, mode): {ic: record}} of one sweep directory (values set with --set
        rather than swept are not in sweep.json: gains_default is the user_low it ran with)."""
        out = {}
        path = os.path.join(runs, sub)
        if not os.path.exists(os.path.join(path, "sweep.json")):
            return out
        for p in load_sweep(path):
            fam, spd, gains, mode, ic = key(p, ("family", 0), ("speed", 1), ("user_low", gains_default), ("exo_mode", 0), ("ic", 0))
            tag = tuple(round(p["params"][e], 6) for e in extra)
            out.setdefault((fam, spd, gains, mode) + tag, {})[ic] = judge(p, fam, spd, ic)
        return out

    grid = cells("grid")
    near = cells("near")
    pred = cells("pred", ("dt_pred",), gains_default=1)
    lever_gains = {name: 0 if "user_low=0" in sets.split() else 1 for name, sets in levers}
    lever_cells = {name: cells("lever_" + name, gains_default=lever_gains[name]) for name, _ in levers}

    def summary(cell):
        valid = {ic: r for ic, r in cell.items() if r["valid"]}
        s = stats([r["ratio"] for r in valid.values()])
        return {"n": len(cell), "valid": len(valid), "ratio": s,
                "invalid": {ic: r["why"] for ic, r in cell.items() if not r["valid"]}}

    def diff(a, b):
        """Paired difference of the torque ratio a - b over the initial conditions where both are valid."""
        pairs = [a[ic]["ratio"] - b[ic]["ratio"] for ic in a if ic in b and a[ic]["valid"] and b[ic]["valid"]]
        return stats(pairs)

    def fmt_ratio(s):
        if s["valid"] == 0:
            return "invalid (0/%d)" % s["n"]
        r = s["ratio"]
        txt = "%.3f" % r["mean"]
        if r["ci"]:
            txt += " [%.3f, %.3f]" % tuple(r["ci"])
        return txt + " (%d/%d)" % (s["valid"], s["n"])

    def fmt_diff(d):
        if d is None:
            return "not measurable (no valid pair)"
        if d["ci"] is None:
            return "%+.1f pp (1 pair, no CI)" % (100 * d["mean"])
        return "%+.1f pp [%+.1f, %+.1f] (n %d)" % (100 * d["mean"], 100 * d["ci"][0], 100 * d["ci"][1], d["n"])

    results = {"version": version, "tolerance": TOL, "alone": {}, "grid": {}, "near": {}, "pred": {}, "levers": {}}
    L = []
    w = L.append
    w("# Fig. 17 under the paper's protocol, with controls (issue 23)")
    w("")
    w("GENERATED by `tools/assist_step_experiments.sh` (tools/assist_step_table.py) from the runs in")
    w("`runs/assist_step`; %s. Every number below is recomputed from the runs' `metrics.json` and" % version)
    w("`signals.csv`. What the settings are and which of them is the paper's: `docs/assist.md`, section")
    w("\"Fig. 17 under the paper's protocol, with controls\".")
    w("")
    w("- **User**: the forward-walking user (`scenes/step_user.sps`), families normal, running,")
    w("  striding at 3.9 / 4.2 / 4.6 rad/s; its intention is its stepping walker running free at")
    w("  omega_h (not coupled to any CoP: the paper's assisted protocol; alone it is not coupled either,")
    w("  because this gait's CoP phase does not lock, `docs/walking-forward.md`).")
    w("- **Ratio**: the user's mean total |u| over 30-60 s assisted, divided by the same user (family,")
    w("  speed, initial condition) walking alone with high gains (Fig. 17's denominator).")
    w("- **Valid point**: no fall (user or exoskeleton) and distance (30-60 s) and cadence (left-foot")
    w("  lifts, 30-60 s) within +-5 % of that alone walk. Invalid points are listed as such and never")
    w("  averaged: a ratio is the mean over the valid initial conditions (n valid / 5) with its 95 %")
    w("  confidence interval (t distribution); a difference is paired by initial condition over the")
    w("  points where both are valid.")
    w("- **Initial conditions**: ic = 0, 2, 4, 6, 8: the user's phase at t = 0 is 0, 1.26, 2.51, 3.77,")
    w("  5.03 rad, its soles 0-8 mm up; the exoskeleton's own phase starts at 0.")
    w("- **Modes** (`exo_mode`): method (EM estimate of the user's phase and style, k_h = 20 /s from")
    w("  17 s, K_w = 0.5 /s, dt_pred = 0), fixed clock (the same pattern and feedback on a time-based")
    w("  phase at 4.2 rad/s, style at the training mean; with the exoskeleton's CoP coupling off, which")
    w("  is the default because this gait's CoP phase does not lock, the blind control is this one),")
    w("  transparent (the exoskeleton keeps following the user's measured angles: the cost of wearing")
    w("  it), oracle (the exoskeleton tracks the user's own PD target: the upper bound).")
    w("")

    intro_end = len(L)
    # alone
    w("## Walking alone (the denominator and the task)")
    w("")
    w("| family | omega_h | high: completed | torque [N m] | distance 30-60 s [m] | cadence [steps/min] | low gains: completed (falls at) |")
    w("|---|---|---|---|---|---|---|")
    for fam in range(3):
        for spd in range(3):
            hi = [alone.get((0, fam, spd, ic)) for ic in (0, 2, 4, 6, 8)]
            lo = [alone.get((1, fam, spd, ic)) for ic in (0, 2, 4, 6, 8)]
            hi = [h for h in hi if h]
            lo = [x for x in lo if x]
            tq = stats([h["torque"] for h in hi if h["torque"] is not None])
            ds = stats([h["distance"] for h in hi if h["distance"] is not None])
            cd = stats([h["cadence"] for h in hi if h["cadence"] is not None])
            falls = ", ".join("%.1f s" % x["t_end"] for x in lo if x["outcome"] != "completed" and x["t_end"])
            w("| %s | %s | %d/%d | %s | %s | %s | %d/%d (%s) |" % (
                FAMILIES[fam], SPEEDS[spd], sum(h["outcome"] == "completed" for h in hi), len(hi),
                "%.1f +- %.1f" % (tq["mean"], tq["sd"] or 0) if tq else "-",
                "%.2f +- %.2f" % (ds["mean"], ds["sd"] or 0) if ds else "-",
                "%.1f +- %.1f" % (cd["mean"], cd["sd"] or 0) if cd else "-",
                sum(x["outcome"] == "completed" for x in lo), len(lo), falls or "-"))
            results["alone"]["%s_%s" % (FAMILIES[fam], SPEEDS[spd])] = {"torque": tq, "distance": ds, "cadence": cd,
                                                                       "low_completed": sum(x["outcome"] == "completed" for x in lo)}
    w("")

    def grid_table(title, cellmap, modes, note):
        w("## " + title)
        w("")
        if note:
            w(note)
            w("")
        if not cellmap:
            w("(not run)")
            w("")
            return {}
        res = {}
        gains_present = sorted({k[2] for k in cellmap})
        w("| family | omega_h | user gains | " + " | ".join(MODES[m] for m in modes) + " |")
        w("|---|---|---|" + "---|" * len(modes))
        for fam in range(3):
            for spd in range(3):
                for g in gains_present:
                    row = []
                    for m in modes:
                        c = cellmap.get((fam, spd, g, m))
                        if not c:
                            row.append("-")
                            continue
                        s = summary(c)
                        res["%s_%s_%s_%s" % (FAMILIES[fam], SPEEDS[spd], "low" if g else "high", MODES[m])] = s
                        row.append(fmt_ratio(s))
                    w("| %s | %s | %s | %s |" % (FAMILIES[fam], SPEEDS[spd], "low" if g else "high", " | ".join(row)))
        w("")
        # differences
        w("Differences of the ratio, method minus control (percentage points; negative: the method")
        w("leaves the user less torque), paired by initial condition:")
        w("")
        ctrl = [m for m in modes if m != 0]
        w("| family | omega_h | user gains | " + " | ".join("method - " + MODES[m] for m in ctrl) + " |")
        w("|---|---|---|" + "---|" * len(ctrl))
        for fam in range(3):
            for spd in range(3):
                for g in gains_present:
                    mth = cellmap.get((fam, spd, g, 0))
                    if not mth:
                        continue
                    row = []
                    for m in ctrl:
                        c = cellmap.get((fam, spd, g, m))
                        d = diff(mth, c) if c else None
                        res["%s_%s_%s_method-%s" % (FAMILIES[fam], SPEEDS[spd], "low" if g else "high", MODES[m])] = d
                        row.append(fmt_diff(d))
                    w("| %s | %s | %s | %s |" % (FAMILIES[fam], SPEEDS[spd], "low" if g else "high", " | ".join(row)))
        w("")
        # invalid points
        inv = []
        for k in sorted(cellmap):
            for ic, r in sorted(cellmap[k].items()):
                if not r["valid"]:
                    inv.append("%s %s %s %s ic %d: %s" % (FAMILIES[k[0]], SPEEDS[k[1]], "low" if k[2] else "high",
                                                         MODES[k[3]], ic, r["why"]))
        w("<details><summary>Invalid points (%d)</summary>" % len(inv))
        w("")
        for x in inv:
            w("- " + x)
        w("")
        w("</details>")
        w("")
        return res

    results["grid"] = grid_table("Fig. 17, the paper's 11 cuffs (the reference setting)", grid, [0, 2, 3, 4],
                                 "Both bodies on their own soles; cuffs Kp_cs 150 N/m, Kd_cs 5 N s/m, feet 3000 N/m and "
                                 "100 N s/m at one point (`scenes/step_assist.sps` as shipped). Ratio mean [95 % CI] (valid/5).")
    results["near"] = grid_table("Fig. 17, the nearest working setting (NOT the paper's): cuffs x10, exoskeleton Kd 30", near, [0, 2, 3, 4],
                                 "Every cuff x10 (`--set cuff=10`: 1500 N/m and 50 N s/m, feet 30000 N/m and 1000 N s/m) and the "
                                 "exoskeleton's PD Kd 30 N m s/rad instead of the paper's 100 (`--set exo_kd=30N*m*s/rad`); "
                                 "everything else as in the reference setting.")

    # prediction
    w("## Prediction (dt_pred), the method, low gains, the nearest setting")
    w("")
    w("| family | omega_h | 0 ms | 25 ms | 50 ms | 50 ms - 0 ms |")
    w("|---|---|---|---|---|---|")
    for fam in range(3):
        for spd in range(3):
            c0 = near.get((fam, spd, 1, 0))
            c25 = pred.get((fam, spd, 1, 0, 0.025))
            c50 = pred.get((fam, spd, 1, 0, 0.05))
            if not c0:
                continue
            d = diff(c50, c0) if c50 else None
            results["pred"]["%s_%s" % (FAMILIES[fam], SPEEDS[spd])] = {
                "0": summary(c0), "25": summary(c25) if c25 else None, "50": summary(c50) if c50 else None, "50-0": d}
            w("| %s | %s | %s | %s | %s | %s |" % (FAMILIES[fam], SPEEDS[spd], fmt_ratio(summary(c0)),
                                                 fmt_ratio(summary(c25)) if c25 else "-",
                                                 fmt_ratio(summary(c50)) if c50 else "-", fmt_diff(d)))
    w("")

    # levers
    if levers:
        w("## Levers at normal 4.2 rad/s, low gains (one change each from the nearest setting)")
        w("")
        w("Initial conditions 0, 4, 8 (the grids above use five). The first row is the nearest setting's")
        w("cell from its grid at those three initial conditions.")
        w("")
        w("| lever | overrides | method | fixed clock | oracle | method - fixed clock | method - oracle |")
        w("|---|---|---|---|---|---|---|")
        ref = {m: {ic: r for ic, r in near.get((0, 1, 1, m), {}).items() if ic in (0, 4, 8)} for m in (0, 2, 4)}
        if all(ref.values()):
            w("| nearest setting | `cuff=10 exo_kd=30N*m*s/rad user_low=1` | %s | %s | %s | %s | %s |" % (
                fmt_ratio(summary(ref[0])), fmt_ratio(summary(ref[2])), fmt_ratio(summary(ref[4])),
                fmt_diff(diff(ref[0], ref[2])), fmt_diff(diff(ref[0], ref[4]))))
        for name, sets in levers:
            cm = lever_cells[name]
            g = lever_gains[name]
            get = lambda m: cm.get((0, 1, g, m))
            row = [fmt_ratio(summary(get(m))) if get(m) else "-" for m in (0, 2, 4)]
            d1 = diff(get(0), get(2)) if get(0) and get(2) else None
            d2 = diff(get(0), get(4)) if get(0) and get(4) else None
            results["levers"][name] = {"overrides": sets, "method": summary(get(0)) if get(0) else None,
                                       "fixed": summary(get(2)) if get(2) else None,
                                       "oracle": summary(get(4)) if get(4) else None,
                                       "method-fixed": d1, "method-oracle": d2}
            w("| %s | `%s` | %s | %s | %s | %s | %s |" % (name, sets, row[0], row[1], row[2], fmt_diff(d1), fmt_diff(d2)))
        w("")

    # --- the goals, each against the measurements above
    C = []
    c = C.append
    c("## The goals, measured")
    c("")
    c("Each line is computed from the tables below (`met` needs every condition it names).")
    c("")

    def low_cells(cellmap):
        return [(fam, spd) for fam in range(3) for spd in range(3) if cellmap.get((fam, spd, 1, 0))]

    for label, cm in (("the paper's setting", grid), ("the nearest setting", near)):
        if not cm:
            continue
        # A: ratio <= 0.6 at valid low-gain points
        rows = []
        n_met = 0
        for fam, spd in low_cells(cm):
            sm = summary(cm[(fam, spd, 1, 0)])
            if sm["valid"]:
                rows.append("%s %s: %.3f (%d/5 valid)" % (FAMILIES[fam], SPEEDS[spd], sm["ratio"]["mean"], sm["valid"]))
                n_met += sm["valid"] == sm["n"] and sm["ratio"]["ci"] is not None and sm["ratio"]["ci"][1] <= 0.6
        c("- **Low-gain ratio <= 0.6 at valid points, %s**: %s. %s" % (
            label, "met in %d of 9 cells" % n_met if n_met else "not met",
            ("Method, low gains: " + "; ".join(rows)) if rows else "No low-gain method point is valid (every one fell or diverged)."))
        # B: method better than the fixed clock (the blind control here) by >= 10 pp, CI excluding 0
        rows, n_met = [], 0
        for fam, spd in low_cells(cm):
            m, f = cm[(fam, spd, 1, 0)], cm.get((fam, spd, 1, 2))
            if not f:
                continue
            d = diff(m, f)
            both = sum(1 for ic in m if m[ic]["valid"] and ic in f and f[ic]["valid"])
            m_only = sum(1 for ic in m if m[ic]["valid"] and not (ic in f and f[ic]["valid"]))
            if d is None and m_only == 0:
                continue
            ok = d is not None and d["ci"] is not None and d["mean"] <= -0.10 and d["ci"][1] < 0
            n_met += ok
            rows.append("%s %s: %s; the method valid where the clock is not at %d of 5" % (
                FAMILIES[fam], SPEEDS[spd], fmt_diff(d), m_only))
        c("- **Method better than the blind / fixed-clock control by >= 10 pp with the CI excluding 0, low gains, %s**: %s. %s" % (
            label, "met in %d cells" % n_met if n_met else "not met", "; ".join(rows) if rows else "No valid pair."))
        # D: high-gain users gain less than low-gain ones
        rows = []
        for fam in range(3):
            for spd in range(3):
                hi, lo = cm.get((fam, spd, 0, 0)), cm.get((fam, spd, 1, 0))
                if hi and lo:
                    d = diff(hi, lo)
                    if d:
                        rows.append("%s %s: high - low %s" % (FAMILIES[fam], SPEEDS[spd], fmt_diff(d)))
        c("- **High-gain users gain less than low-gain ones (ratio high - low > 0), %s**: %s" % (
            label, "; ".join(rows) if rows else "not measurable: no initial condition where both are valid."))
    # C: prediction
    rows, n_met = [], 0
    for fam in range(3):
        r = results["pred"].get("%s_%s" % (FAMILIES[fam], SPEEDS[2]))
        if r:
            d = r["50-0"]
            n_met += d is not None and d["ci"] is not None and d["ci"][1] < 0
            rows.append("%s: %s" % (FAMILIES[fam], fmt_diff(d)))
    c("- **Prediction 50 ms better than 0 ms at 4.6 rad/s with its CI (low gains, the nearest setting)**: %s. %s" % (
        "met for %d of 3 families" % n_met if n_met else "not met", "; ".join(rows) if rows else "not run"))
    # E: Figs. 12b and 12c
    for name, what in (("own_cop_k_r_40", "Fig. 12b (k_r = 0 fails in the paper): here the method runs with k_r = 0; with the paper's k_r = 40 /s on its own CoP phase"),
                       ("no_style_adaptation", "Fig. 12c (K_w = 0 fails in the paper): without style adaptation")):
        r = results["levers"].get(name)
        if r and r["method"]:
            c("- **%s**: method %s, against the nearest setting's method at the same initial conditions %s." % (
                what, fmt_ratio(r["method"]),
                fmt_ratio(summary({ic: x for ic, x in near.get((0, 1, 1, 0), {}).items() if ic in (0, 4, 8)})) if near.get((0, 1, 1, 0)) else "-"))
    c("")
    L[intro_end:intro_end] = C

    with open(out_md, "w") as f:
        f.write("\n".join(L))
    with open(os.path.join(runs, "results.json"), "w") as f:
        json.dump(results, f, indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
