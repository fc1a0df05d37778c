#!/usr/bin/env bash
# Regenerates the training data of Sec. 4.2 and the learned pattern model:
#   26 walks of scenes/walk.sps, one per line of scenes/training/styles.txt (--set overrides of
#   amplitudes and biases), each 60 s; the steady part (t >= 30 s) of every walk's joint
#   angles goes to runs/training/sNN.csv; `stylephase learn` keeps 98 % of the energy and
#   writes scenes/models/walk26.model (printing J and the energy table); a second model,
#   scenes/models/walk26_stacked.model, is learned from the same walks on the targets AND the
#   measured joint angles stacked (44 channels, one style space and phase origin): estimators
#   that observe measured angles use its `channels = "robot.joints.angle"` view, the pattern
#   generator its `channels = "walker.y"` view (docs/learning.md, "Channel subsets").
# Usage: tools/make_training_data.sh [stylephase binary]   (default build/stylephase)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/stylephase}
cd "$root"   # relative paths: the model's provenance names runs/training/sNN.csv, not this machine's path
out=${SP_TRAINING_DIR:-runs/training}
# The robot's walks by default; the simulated user's (issue 12) with
#   SP_TRAINING_SCENE=human_walk.sps SP_TRAINING_STYLES=scenes/training/human_styles.txt
#   SP_TRAINING_SIGNAL=walker.pattern SP_TRAINING_ANGLES=user.joints.angle
#   SP_TRAINING_MODEL=... SP_TRAINING_STACKED_MODEL=...
scene=${SP_TRAINING_SCENE:-walk.sps}
styles=$root/${SP_TRAINING_STYLES:-scenes/training/styles.txt}
model=${SP_TRAINING_MODEL:-$root/scenes/models/walk26.model}
stacked=${SP_TRAINING_STACKED_MODEL:-$root/scenes/models/walk26_stacked.model}
angles=${SP_TRAINING_ANGLES:-robot.joints.angle}
steady_from=30
mkdir -p "$out" "$(dirname "$model")"

# The pattern generator produces joint targets, so it learns from the walker's targets (walker.y);
# SP_TRAINING_SIGNAL=robot.joints.angle learns from the measured angles instead.
signal=${SP_TRAINING_SIGNAL:-walker.y}
columns=$(seq -s, -f "$signal[%g]" 0 21)
n=0
while read -r line; do
  line=${line%%#*}
  [[ -z "${line// }" ]] && continue
  n=$((n + 1))
  name=$(printf 's%02d' "$n")
  sets=()
  for kv in $line; do [[ $kv == *=* ]] && sets+=(--set "$kv"); done   # a leading NAME (no '=') names the walk
  "$bin" run "$root/scenes/$scene" -q --no-sweep -o "$out/$name" "${sets[@]}"
  if ! grep -q '"outcome": *"completed"' "$out/$name/manifest.json"; then
    echo "make_training_data: walk $name ($line) did not complete:" >&2
    grep '"outcome_text"' "$out/$name/manifest.json" >&2
    exit 1
  fi
  awk -F, -v from="$steady_from" 'NR == 1 || $1 >= from' "$out/$name/signals.csv" > "$out/$name.csv"
  echo "$name: $line"
done < "$styles"
if [[ $n -ne ${SP_TRAINING_COUNT:-26} ]]; then
  echo "make_training_data: expected ${SP_TRAINING_COUNT:-26} styles in $styles, found $n" >&2
  exit 1
fi
"$bin" learn "$out"/s[0-9][0-9].csv -o "$model" --energy 0.98 --units rad --columns "$columns"
# SP_TRAINING_STACKED_ARGS: how many styles the stacked model keeps (default 98 % of the energy)
# shellcheck disable=SC2086
"$bin" learn "$out"/s[0-9][0-9].csv -o "$stacked" ${SP_TRAINING_STACKED_ARGS:---energy 0.98} --units rad \
  --columns "$columns,$(seq -s, -f "$angles[%g]" 0 21)"
