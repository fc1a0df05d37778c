#!/usr/bin/env bash
# Learns the forward-walking user's pattern models (issue 22) from the 26 walks of
# scenes/human_step.sps listed in scenes/training/step_styles.txt (three families at the
# paper's speeds and variations inside each): the walker's targets (walker.pattern, 98 % of the
# energy: scenes/models/step26.model, whose J and energy table `learn` prints) and the targets
# and the user's measured joint angles stacked with the paper's J = 6 styles
# (scenes/models/step26_stacked.model; docs/assist.md, "One model, two views").
# Usage: tools/learn_step_model.sh [stylephase binary]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SP_TRAINING_SCENE=human_step.sps SP_TRAINING_STYLES=scenes/training/step_styles.txt \
SP_TRAINING_SIGNAL=walker.pattern SP_TRAINING_ANGLES=user.joints.angle SP_TRAINING_STACKED_ARGS="--styles 6" \
SP_TRAINING_DIR=${SP_TRAINING_DIR:-runs/training_step} \
SP_TRAINING_MODEL=${SP_STEP_MODEL:-$root/scenes/models/step26.model} \
SP_TRAINING_STACKED_MODEL=${SP_STEP_STACKED_MODEL:-$root/scenes/models/step26_stacked.model} \
  "$root/tools/make_training_data.sh" "${1:-$root/build/stylephase}"
