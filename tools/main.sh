#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs the headline experiment — one cell
# of Fig. 17 under the paper's protocol with its controls (issue 23; docs/assist-step.md): the
# forward-walking user with low gains (normal gait, 4.2 rad/s, initial condition 4) wearing the
# exoskeleton in the nearest working setting (cuffs x10, exoskeleton Kd 30: not the paper's),
# with the method, the fixed-clock control and the oracle, beside the same user walking alone
# with high gains, into runs/headline with the sweep's report (runs/headline/assist/report.html)
# and the torque ratios printed; then the
# user-exoskeleton walking assistance of Sec. 4.4 with the issue-12 user (Fig. 12a: a non-stationary simulated user,
# normal -> running -> striding at 20 s and 40 s, walks 60 s wearing the exoskeleton whose
# adaptive pattern generator follows the user's phase predicted 100 ms ahead, its own CoP phase
# and the user's style) — into runs/assist_fig12a with its HTML report
# (runs/assist_fig12a/report.html); then the humanoid imitation of Sec. 4.3 with
# {k_h, k_r, k_w} = (30, 40, 100) into runs/imitation with its report. The pattern models are
# learned first when absent (scenes/models/walk26*.model from 26 generated robot walks,
# scenes/models/human26_stacked.model from 26 walks of the simulated user). Then every shipped
# example scene is checked and run into runs/examples/.
# Usage: tools/main.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
sp=build/stylephase
mkdir -p runs

if [ ! -s scenes/models/walk26.model ] || [ ! -s scenes/models/walk26_stacked.model ]; then
  echo "== learning the robot's pattern models from 26 generated walks (tools/make_training_data.sh)"
  tools/make_training_data.sh "$sp"
fi
if [ ! -s scenes/models/human26_stacked.model ]; then
  echo "== learning the simulated user's pattern model from 26 generated walks"
  tools/learn_human_model.sh "$sp"
fi

status=0
echo "== headline: Fig. 17's normal 4.2 rad/s low-gain cell, the method and its controls (scenes/step_assist.sps)"
"$sp" run scenes/human_step.sps -q -o runs/headline/alone --set ic=4 || status=1
# exit 1 is expected: the fixed clock diverges (it takes over out of phase); the summary below
# fails the job unless the sweep ran and the method's point completed
"$sp" run scenes/step_assist.sps -o runs/headline/assist -j 2 --set cuff=10 --set "exo_kd=30N*m*s/rad" --set user_low=1 \
  --set ic=4 --sweep exo_mode=0,2,4 || true
"$sp" report runs/headline/assist || status=1
python3 - <<'PY' || status=1
import json, sys
alone = json.load(open("runs/headline/alone/metrics.json"))
method_ok = False
names = {0: "method", 2: "fixed clock", 4: "oracle"}
for p in json.load(open("runs/headline/assist/sweep.json"))["points"]:
    m, mode = p["metrics"] or {}, int(p["params"]["exo_mode"]["value"])
    method_ok |= mode == 0 and p["outcome"] == "completed"
    if p["outcome"] == "completed":
        print("  %-11s user torque %.1f N m, ratio to alone (high gains) %.3f, 30-60 s distance %.2f m (alone %.2f m)" % (
            names[mode], m["user_torque"], m["user_torque"] / alone["torque"], m["forward"] - m["x30"], alone["forward"] - alone["x30"]))
    else:
        print("  %-11s %s at %.1f s (invalid)" % (names[mode], p["outcome"], m.get("t_end") or float("nan")))
sys.exit(0 if method_ok else 1)
PY

echo "== scenes/assist_fig12a.sps (the user-exoskeleton assistance with the issue-12 user, Fig. 12a)"
"$sp" run scenes/assist_fig12a.sps -o runs/assist_fig12a || status=1
"$sp" report runs/assist_fig12a || status=1

echo "== scenes/imitation.sps (k_h, k_r, k_w) = (30, 40, 100)"
"$sp" run scenes/imitation.sps -o runs/imitation || status=1
"$sp" report runs/imitation || status=1

echo "== examples"
for f in examples/*.sps; do
  name=$(basename "$f" .sps)
  "$sp" check "$f" || status=1
  "$sp" run -q "$f" -o "runs/examples/$name" || status=1
done
echo "== done: runs/headline/assist/report.html, runs/assist_fig12a/report.html, runs/imitation/report.html"
exit $status
