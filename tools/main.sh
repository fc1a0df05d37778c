#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs the headline experiment — the
# user-exoskeleton walking assistance of Sec. 4.4 (Fig. 12a: a non-stationary simulated user,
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
echo "== headline: scenes/assist_fig12a.sps (the user-exoskeleton assistance, Fig. 12a)"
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
echo "== done: runs/assist_fig12a/report.html, runs/imitation/report.html"
exit $status
