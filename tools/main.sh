#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs the headline experiment — the
# humanoid imitation of Sec. 4.3 with {k_h, k_r, k_w} = (30, 40, 100) — into runs/imitation
# with its HTML report (runs/imitation/report.html). The pattern model is learned first
# from 26 generated walks when scenes/models/walk26.model is absent. Then every shipped
# example scene is checked and run into runs/examples/.
# Usage: tools/main.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
sp=build/stylephase
mkdir -p runs

if [ ! -s scenes/models/walk26.model ]; then
  echo "== learning the pattern model from 26 generated walks (tools/make_training_data.sh)"
  tools/make_training_data.sh "$sp"
fi

echo "== headline: scenes/imitation.sps (k_h, k_r, k_w) = (30, 40, 100)"
status=0
"$sp" run scenes/imitation.sps -o runs/imitation || status=1
"$sp" report runs/imitation || status=1

echo "== examples"
for f in examples/*.sps; do
  name=$(basename "$f" .sps)
  "$sp" check "$f" || status=1
  "$sp" run -q "$f" -o "runs/examples/$name" || status=1
done
echo "== done: runs/imitation/report.html"
exit $status
