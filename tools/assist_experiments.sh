#!/usr/bin/env bash
# The simulated user and the user-exoskeleton experiments (issues 12 and 13; paper Sec. 4.4,
# Figs. 12-17), every figure from `stylephase run` on a shipped scene, into docs/assist-results.md:
#   the calibration of the two phase offsets (scenes/assist_calibrate.sps, k_r = 0) against
#     scenes/user_model.sps;
#   the user alone: every gait (3 families x 3 speeds) with high and low gains, 10 initial
#     conditions of each with high gains (scenes/user_alone.sps and its 18-point grid);
#   Fig. 12a (scenes/assist_fig12a.sps) from 10 initial conditions, Fig. 12b (k_r = 0), 12c (K_w = 0);
#   Fig. 15: the normal pattern at 4.6 rad/s, high / low gains, alone / assisted;
#   Fig. 17: scenes/assist_fig17.sps, 108 points with -j, the torque ratio against the alone grid.
# Usage: tools/assist_experiments.sh [stylephase binary] [output markdown]
#   runs go to $SP_RUNS (runs/assist), $SP_JOBS points at a time (default 2); SP_SKIP_SINGLE=1
#   and SP_SKIP_GRIDS=1 leave out the single runs or the two grids (their runs must be there).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/stylephase}
doc=${2:-$root/docs/assist-results.md}
runs=${SP_RUNS:-$root/runs/assist}
jobs=${SP_JOBS:-2}
mkdir -p "$runs"
cd "$root"
t0=$(date +%s)

one() {   # one NAME SCENE [--set k=v ...]: one run (no sweep) into $runs/NAME
  local name=$1 scene=$2
  shift 2
  rm -rf "${runs:?}/$name"
  "$bin" run "scenes/$scene" -q --no-sweep -o "$runs/$name" "$@" >"$runs/$name.log" 2>&1 || true
  [[ -f "$runs/$name/manifest.json" ]] || { echo "assist_experiments: $name wrote no manifest:" >&2; cat "$runs/$name.log" >&2; exit 1; }
}
pool() { while (( $(jobs -rp | wc -l) >= jobs )); do wait -n || true; done; }

if [[ -z "${SP_SKIP_SINGLE:-}" ]]; then
one calibrate assist_calibrate.sps --set k_r=0/s --set dt_pred=0ms &
pool
for mm in 0 1 2 3 4 5 6 7 8 9; do
  one "fig12a_drop${mm}mm" assist_fig12a.sps --set "drop=0.00${mm}m" &
  pool
  one "alone_drop${mm}mm" user_alone.sps --set "drop=0.00${mm}m" &
  pool
done
one fig12b assist_fig12a.sps --set k_r=0/s &
pool
one fig12c assist_fig12a.sps --set k_w=0/s &
pool
one fig12a_paper_est assist_fig12a.sps --set est_paper=1 &
pool
one fig12a_shoe assist_fig12a.sps --set user_shoe=1 --set cuff=100 &
pool
for low in 0 1; do
  one "fig15_alone_low$low" user_alone.sps --set family=0 --set speed=2 --set "user_low=$low" &
  pool
  one "fig15_assist_low$low" assist_fig17.sps --set family=0 --set speed=2 --set "user_low=$low" --set dt_pred=50ms &
  pool
done
# What the paper's soft cuffs transmit: the cuffs' stiffness and damping scaled (cuff = 1 the
# paper's), normal 4.2 rad/s, dt_pred = 50 ms; at x100 also the bound of an exoskeleton that
# tracks the user's own target (exo_oracle = 1) and the user's feet in its shoes (user_shoe = 1).
for low in 0 1; do
  for c in 1 3 10 30 100; do
    one "cuff${c}_low$low" assist_fig17.sps --set "cuff=$c" --set "user_low=$low" --set dt_pred=50ms &
    pool
  done
  one "oracle100_low$low" assist_fig17.sps --set cuff=100 --set exo_oracle=1 --set "user_low=$low" --set dt_pred=50ms &
  pool
  one "shoe100_low$low" assist_fig17.sps --set cuff=100 --set user_shoe=1 --set "user_low=$low" --set dt_pred=50ms &
  pool
  one "shoe100_paper_est_low$low" assist_fig17.sps --set cuff=100 --set user_shoe=1 --set est_paper=1 --set "user_low=$low" --set dt_pred=50ms &
  pool
done
wait
fi
t1=$(date +%s)
if [[ -z "${SP_SKIP_GRIDS:-}" ]]; then
  "$bin" run scenes/user_alone.sps -q -o "$runs/alone_grid" -j "$jobs" --force >"$runs/alone_grid.log" 2>&1 || true
  t2=$(date +%s)
  "$bin" run scenes/assist_fig17.sps -q -o "$runs/fig17" -j "$jobs" --force >"$runs/fig17.log" 2>&1 || true
  t3=$(date +%s)
  # the nearest settings that carry load: every cuff x100 (stable dampers), soles side by side
  # on the ground, and the user's feet in the exoskeleton's shoes
  "$bin" run scenes/assist_fig17.sps -q -o "$runs/fig17_cuff100" -j "$jobs" --force --set cuff=100 >"$runs/fig17_cuff100.log" 2>&1 || true
  "$bin" run scenes/assist_fig17.sps -q -o "$runs/fig17_shoe" -j "$jobs" --force --set cuff=100 --set user_shoe=1 >"$runs/fig17_shoe.log" 2>&1 || true
  echo "$((t2 - t1)) $((t3 - t2))" >"$runs/grid_seconds.txt"
fi
read -r t_alone t_grid <"$runs/grid_seconds.txt"

python3 - "$runs" "$doc" "$root" "$((t1 - t0))" "$t_alone" "$t_grid" "$jobs" <<'PY'
import json, math, os, re, sys
runs, doc, root, t_single, t_alone, t_grid, jobs = sys.argv[1:8]
def load(name):
    d = os.path.join(runs, name)
    return json.load(open(os.path.join(d, "manifest.json"))), json.load(open(os.path.join(d, "metrics.json")))
def cuff_forces(path):
    import csv
    r = csv.reader(open(path)); h = next(r); i = {n: k for k, n in enumerate(h)}
    cuffs = sorted({n.split(".")[0] for n in h if n.startswith("cuff_")})
    acc = {c: 0.0 for c in cuffs}; n = 0
    for row in r:
        if float(row[0]) < 20: continue
        n += 1
        for c in cuffs:
            acc[c] += math.sqrt(sum(float(row[i["%s.force[%d]" % (c, k)]]) ** 2 for k in range(3)))
    return {c: v / max(n, 1) for c, v in acc.items()}
def num(m, k, fmt="%.3f"):
    v = m.get(k)
    return "not reached" if v is None else fmt % v
fam = ["normal", "running", "striding"]; spd = [3.9, 4.2, 4.6]
out = []
w = out.append
w("# The simulated user and the user-exoskeleton experiments (issues 12, 13): measured")
w("")
w("Written by `tools/assist_experiments.sh` (every figure from `stylephase run` on a shipped scene;")
w("runs in `runs/assist/`). `docs/assist.md` describes the set-up and discusses the results.")
w("")
man, m = load("calibrate")
mo = math.atan2(m["model_sin"], m["model_cos"]); co = math.atan2(m["cop_sin"], m["cop_cos"])
um = open(os.path.join(root, "scenes/user_model.sps")).read()
used = lambda k: re.search(r"^param %s = ([-0-9.]+) rad" % k, um, re.M).group(1)
w("## Calibration (scenes/assist_calibrate.sps, k_r = 0, dt_pred = 0)")
w("")
w("| offset | measured [rad] | consistency | scenes/user_model.sps [rad] |")
w("|---|---|---|---|")
w("| model phase origin - user walker phase | %.3f | %.3f | %s |" % (mo, math.hypot(m["model_sin"], m["model_cos"]), used("model_phase_offset")))
w("| exoskeleton CoP phase - pg phase | %.3f | %.3f | %s |" % (co, math.hypot(m["cop_sin"], m["cop_cos"]), used("exo_cop_offset")))
w("")
# the alone grid
grid = json.load(open(os.path.join(runs, "alone_grid", "sweep.json")))
alone = {}
for p in grid["points"]:
    key = tuple(int(round(p["params"][k]["value"])) for k in ("family", "speed", "user_low"))
    alone[key] = p
w("## The user alone (scenes/user_alone.sps grid: tracking the recorded walks with its PD servo)")
w("")
w("| pattern | omega_h [rad/s] | gains | outcome | forward [m] | speed [m/s] | tracking RMSE [rad] | mean total abs(u) [N m] |")
w("|---|---|---|---|---|---|---|---|")
for f in range(3):
    for s in range(3):
        for low in range(2):
            p = alone.get((f, s, low))
            if not p: continue
            mm = p["metrics"]
            w("| %s | %.1f | %s | %s | %s | %s | %s | %s |" % (fam[f], spd[s], "low" if low else "high", p["outcome"],
              num(mm, "forward", "%.2f"), num(mm, "speed"), num(mm, "tracking_rmse", "%.4f"), num(mm, "torque_mean", "%.1f")))
w("")
def ic_table(prefix, title):
    w("| initial condition | outcome | " + title + " |")
    w("|---|---|---|")
    falls = 0
    for mm in range(10):
        man, m = load("%s_drop%dmm" % (prefix, mm))
        falls += man["outcome"] != "completed"
        keys = ["user_torque", "est_phase_rmse", "lock_user", "forward"] if prefix == "fig12a" else ["torque_mean", "tracking_rmse", "forward"]
        w("| soles %d mm above the ground | %s | %s |" % (mm, man.get("outcome_text", man["outcome"]), " / ".join(num(m, k) for k in keys)))
    w("")
    w("%d of 10 did not complete." % falls)
    w("")
w("## The user alone, normal 4.2 rad/s, high gains, 10 initial conditions")
w("")
ic_table("alone", "mean abs(u) [N m] / tracking RMSE [rad] / forward [m]")
w("## Fig. 12a: non-stationary user (normal -> running -> striding at 20 s, 40 s; 4.2 rad/s), dt_pred = 100 ms")
w("")
ic_table("fig12a", "user mean abs(u) [N m] / estimator phase RMSE [rad] / pg - user phase [rad] / forward [m]")
w("## Fig. 12b, c: without CoP adaptation (k_r = 0), without style adaptation (K_w = 0); the paper's estimator noise; the user in the exoskeleton's shoes")
w("")
w("| run | outcome | user mean abs(u) [N m] | estimator phase RMSE [rad] | pg - user phase [rad] | forward [m] |")
w("|---|---|---|---|---|---|")
for name, what in (("fig12a_drop0mm", "12a (k_h 20, k_r 40, K_w 0.5)"), ("fig12b", "12b: k_r = 0"), ("fig12c", "12c: K_w = 0"),
                   ("fig12a_paper_est", "12a, the paper's per-step Q, R, lambda (est_paper = 1)"),
                   ("fig12a_shoe", "12a, cuffs x100, the user's feet in the exoskeleton's shoes")):
    man, m = load(name)
    w("| %s | %s | %s | %s | %s | %s |" % (what, man.get("outcome_text", man["outcome"]), num(m, "user_torque", "%.1f"),
      num(m, "est_phase_rmse"), num(m, "lock_user"), num(m, "forward", "%.2f")))
w("")
w("## Fig. 15, 16: normal pattern at 4.6 rad/s (assisted: dt_pred = 50 ms)")
w("")
w("| user gains | assistance | outcome | joint tracking RMSE [rad] | mean total abs(u) [N m] | forward [m] |")
w("|---|---|---|---|---|---|")
for low in (0, 1):
    for kind in ("alone", "assist"):
        man, m = load("fig15_%s_low%d" % (kind, low))
        w("| %s | %s | %s | %s | %s | %s |" % ("low (800, 5)" if low else "high (2000, 10)", "with" if kind == "assist" else "without",
          man.get("outcome_text", man["outcome"]), num(m, "tracking_rmse", "%.4f"),
          num(m, "user_torque" if kind == "assist" else "torque_mean", "%.1f"), num(m, "forward", "%.2f")))
w("")
# Fig. 17
def grid_ratios(name):
    g = json.load(open(os.path.join(runs, name, "sweep.json")))
    dts = sorted({round(p["params"]["dt_pred"]["value"] * 1000) for p in g["points"]})
    ratio = {}
    for p in g["points"]:
        f, s, low = (int(round(p["params"][k]["value"])) for k in ("family", "speed", "user_low"))
        dt = round(p["params"]["dt_pred"]["value"] * 1000)
        base = alone.get((f, s, 0))
        num_ = p["metrics"].get("user_torque") if p["outcome"] == "completed" else None
        den = base["metrics"].get("torque_mean") if base and base["outcome"] == "completed" else None
        ratio[(f, s, low, dt)] = (num_ / den if num_ is not None and den else None, p["outcome"])
    return dts, ratio
# cuff scan
w("## What the cuffs transmit (normal 4.2 rad/s)")
w("")
man, m = load("fig12a_drop0mm")
w("Fig. 12a (drop 0 mm), mean |force| per cuff over 20-60 s [N]: " + ", ".join(
    "%s %.1f" % (c[5:], v) for c, v in sorted(cuff_forces(os.path.join(runs, "fig12a_drop0mm", "signals.csv")).items())) + ".")
w("")
w("dt_pred = 50 ms. Every cuff's stiffness and damping scaled (x1 the paper's 150 N/m, 5 N s/m; feet 3000, 100), stable dampers.")
w("")
w("| cuffs | user gains | outcome | user mean abs(u) [N m] | ratio to alone (high) | exoskeleton mean abs(u) [N m] | estimator phase RMSE [rad] |")
w("|---|---|---|---|---|---|---|")
base = alone.get((0, 1, 0))
rows = [("cuff%d" % c, "x%d (%d N/m, %d N s/m; feet %d, %d)" % (c, 150 * c, 5 * c, 3000 * c, 100 * c)) for c in (1, 3, 10, 30, 100)]
rows += [("oracle100", "x100, the exoskeleton tracking the user's own target (a bound)"),
         ("shoe100", "x100, the user's feet in the exoskeleton's shoes"),
         ("shoe100_paper_est", "x100, shoes, the paper's estimator noise")]
for low in (1, 0):
    for name, what in rows:
        man, m = load("%s_low%d" % (name, low))
        u = m.get("user_torque") if man["outcome"] == "completed" else None
        rr = "%.3f" % (u / base["metrics"]["torque_mean"]) if u is not None and base else "-"
        w("| %s | %s | %s | %s | %s | %s | %s |" % (what, "low" if low else "high", man.get("outcome_text", man["outcome"]),
          num(m, "user_torque", "%.1f"), rr, num(m, "exo_torque", "%.1f"), num(m, "est_phase_rmse")))
w("")
def fig17_section(name, title, svg_name):
    dts, ratio = grid_ratios(name)
    w("## " + title)
    w("")
    w("Ratio = mean total abs(u) of the assisted user (20-60 s) / the same pattern walked alone with high gains.")
    w("A point whose assisted run (or whose baseline) did not complete is marked with its outcome.")
    w("")
    w("| pattern | omega_h [rad/s] | gains | " + " | ".join("%d ms" % d for d in dts) + " | best |")
    w("|---|---|---|" + "---|" * len(dts) + "---|")
    best_low = None
    for f in range(3):
        for s in range(3):
            for low in range(2):
                cells, best = [], None
                for d in dts:
                    r, oc = ratio.get((f, s, low, d), (None, "missing"))
                    cells.append("%.3f" % r if r is not None else oc)
                    if r is not None and (best is None or r < best[0]): best = (r, d)
                if low and best and (best_low is None or best[0] < best_low[0]): best_low = (best[0], best[1], f, s)
                w("| %s | %.1f | %s | %s | %s |" % (fam[f], spd[s], "low" if low else "high", " | ".join(cells),
                  "%.3f at %d ms" % best if best else "-"))
    w("")
    def mean_ratio(low):
        v = [r for (f, s, l, d), (r, oc) in ratio.items() if l == low and r is not None]
        return (sum(v) / len(v), len(v)) if v else (float("nan"), 0)
    ml, nl = mean_ratio(1); mh, nh = mean_ratio(0)
    w("- Best low-gain ratio: %s." % ("%.3f (%s, %.1f rad/s, dt_pred %d ms)" % (best_low[0], fam[best_low[2]], spd[best_low[3]], best_low[1]) if best_low else "none completed"))
    w("- Mean ratio over completed points: low gains %.3f (%d points), high gains %.3f (%d points)." % (ml, nl, mh, nh))
    for s in range(3):
        bests = []
        for low in range(2):
            for f in range(3):
                v = [(ratio[(f, s, low, d)][0], d) for d in dts if ratio.get((f, s, low, d), (None,))[0] is not None]
                if v: bests.append(min(v)[1])
        w("- omega_h %.1f rad/s: best dt_pred per pattern and gain: %s ms." % (spd[s], ", ".join(str(b) for b in bests) or "-"))
    w("")
    if name == "fig17":
        w("Wall time on %s cores: the 18-point alone grid %s s and the 108-point Fig. 17 grid %s s with `-j %s`." % (os.cpu_count(), t_alone, t_grid, jobs))
    # plot: ratio vs dt_pred, one line per (pattern, speed, gains), as SVG
    W, H, L, B = 640, 360, 60, 40
    rs = [r for (r, oc) in ratio.values() if r is not None] or [1.0]
    lo, hi = min(0.5, min(rs)), max(1.1, max(rs))
    X = lambda d: L + (W - L - 20) * d / max(dts)
    Y = lambda r: H - B - (H - B - 20) * (r - lo) / (hi - lo)
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (W, H),
           '<rect width="100%" height="100%" fill="white"/>']
    for i in range(6):
        r = lo + (hi - lo) * i / 5
        svg.append('<line x1="%d" x2="%d" y1="%.1f" y2="%.1f" stroke="#ddd"/><text x="%d" y="%.1f" text-anchor="end">%.2f</text>' % (L, W - 20, Y(r), Y(r), L - 4, Y(r) + 4, r))
    for d in dts:
        svg.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (X(d), H - B + 14, d))
    svg.append('<text x="%d" y="%d" text-anchor="middle">prediction time dt_pred [ms]</text>' % ((W + L) / 2, H - 6))
    svg.append('<text x="14" y="%d" transform="rotate(-90 14 %d)" text-anchor="middle">torque ratio (assisted / alone, high gains)</text>' % (H / 2, H / 2))
    colors = ["#1f77b4", "#d62728", "#2ca02c"]
    for f in range(3):
        for s in range(3):
            for low in range(2):
                pts = [(X(d), Y(ratio[(f, s, low, d)][0])) for d in dts if ratio.get((f, s, low, d), (None,))[0] is not None]
                if len(pts) > 1:
                    svg.append('<polyline fill="none" stroke="%s" stroke-width="%s" stroke-dasharray="%s" points="%s"/>' % (
                        colors[f], 2 if low else 1, "" if low else "4 3", " ".join("%.1f,%.1f" % p for p in pts)))
    svg.append('<text x="%d" y="14">solid: low-gain user, dashed: high-gain; blue normal, red running, green striding</text>' % L)
    svg.append("</svg>")
    open(os.path.join(os.path.dirname(doc), svg_name), "w").write("\n".join(svg) + "\n")
    w("")
    w("![%s](%s)" % (title, svg_name))
    w("")
fig17_section("fig17", "Fig. 17: torque ratio against the prediction time, the paper's cuffs (scenes/assist_fig17.sps, 108 points)", "assist-fig17.svg")
fig17_section("fig17_cuff100", "Fig. 17 with every cuff x100 (--set cuff=100), soles side by side on the ground", "assist-fig17-cuff100.svg")
fig17_section("fig17_shoe", "Fig. 17 with every cuff x100 and the user's feet in the exoskeleton's shoes (--set cuff=100 --set user_shoe=1)", "assist-fig17-shoe.svg")
open(doc, "w").write("\n".join(out) + "\n")
print("assist_experiments: wrote", doc)
PY
