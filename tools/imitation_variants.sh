#!/usr/bin/env bash
# The imitation of Sec. 4.3 against four observations (issue 12), each in the paper's three
# settings {k_h, k_r, k_w} = (30, 40, 100), (0, 40, 100), (30, 40, 0):
#   in-model         scenes/imitation.sps: the learned model's own output (observed_motion)
#   recorded         scenes/imitation_recorded.sps: recorded test walks (targets), Fig. 2b
#   recorded angles  the same with the test walks' measured joint angles (the harder case)
#   walking human    scenes/imitation_human.sps: a human body walking beside the robot, its
#                    measured angles observed through the stacked model's angle channels
# Writes the table to stdout (tools/human_experiments.sh puts it into docs/).
# Usage: tools/imitation_variants.sh [stylephase binary]; runs in $SP_RUNS (runs/imitation_variants).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/stylephase}
runs=${SP_RUNS:-$root/runs/imitation_variants}
mkdir -p "$runs"
list=$runs/jobs.txt
: >"$list"
for g in "30_40_100" "0_40_100 k_h=0/s" "30_40_0 k_w=0/s"; do
  set -- $g
  echo "inmodel_$1 imitation.sps ${*:2}" >>"$list"
  echo "recorded_$1 imitation_recorded.sps ${*:2}" >>"$list"
  echo "angles_$1 imitation_recorded.sps recorded_columns=\"robot.joints.angle\" ${*:2}" >>"$list"
  echo "human_$1 imitation_human.sps ${*:2}" >>"$list"
done
run_one() {   # NAME SCENE [k=v ...], words split on spaces only (string values keep their quotes)
  local name=$1 scene=$2
  shift 2
  local args=()
  for a in "$@"; do args+=(--set "$a"); done
  rm -rf "$runs/$name"
  "$bin" run "$root/scenes/$scene" -q --no-sweep -o "$runs/$name" "${args[@]}" >"$runs/$name.log" 2>&1 || true
  [[ -f "$runs/$name/manifest.json" ]] || { echo "imitation_variants: $name wrote no manifest:" >&2; cat "$runs/$name.log" >&2; exit 1; }
}
while read -r line; do
  read -ra words <<<"$line"
  while (( $(jobs -rp | wc -l) >= ${SP_JOBS:-2} )); do wait -n; done
  run_one "${words[@]}" &
done <"$list"
wait

python3 - "$runs" <<'PY'
import json, sys, os
runs = sys.argv[1]
names = {"inmodel": "in-model (the model's own output)", "recorded": "recorded test walks (targets)",
         "angles": "recorded test walks (measured angles)", "human": "human walking beside the robot"}
settings = {"30_40_100": "(30, 40, 100)", "0_40_100": "(0, 40, 100)", "30_40_0": "(30, 40, 0)"}
def f(m, k, fmt="%.3f"):
    v = m.get(k)
    return "not reached" if v is None else fmt % v
print("| observation | {k_h, k_r, k_w} | outcome | E mean [rad] | estimator phase RMSE [rad] | lock 20-25 s | lock 30-37.5 s | lock 42.5-50 s | forward [m] |")
print("|---|---|---|---|---|---|---|---|---|")
for n in names:
    for s in settings:
        d = os.path.join(runs, n + "_" + s)
        man = json.load(open(os.path.join(d, "manifest.json")))
        m = json.load(open(os.path.join(d, "metrics.json")))
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (names[n], settings[s], man.get("outcome_text", man["outcome"]),
              f(m, "E_mean", "%.4f"), f(m, "est_phase_rmse"), f(m, "lock_before"), f(m, "lock_second_style"),
              f(m, "lock_third_style"), f(m, "forward", "%.2f")))
PY
