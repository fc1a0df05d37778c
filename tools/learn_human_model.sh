#!/usr/bin/env bash
# Learns the simulated user's pattern model (scenes/models/human26_stacked.model): the 26 walks
# of scenes/human_walk.sps listed in scenes/training/human_styles.txt (the three families at the
# paper's speeds and variations inside each), the walker's targets (walker.pattern) and the
# user's measured joint angles stacked (docs/assist.md, "One model, two views"), with the
# paper's J = 6 styles (98 % of the energy keeps J = 2, whose reconstruction of the knee is
# 0.03 rad off in the assisted walk: docs/assist.md).
# Usage: tools/learn_human_model.sh [stylephase binary]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SP_TRAINING_SCENE=human_walk.sps SP_TRAINING_STYLES=scenes/training/human_styles.txt \
SP_TRAINING_SIGNAL=walker.pattern SP_TRAINING_ANGLES=user.joints.angle SP_TRAINING_STACKED_ARGS="--styles 6" \
SP_TRAINING_DIR=${SP_TRAINING_DIR:-runs/training_human} \
SP_TRAINING_MODEL=${SP_HUMAN_MODEL:-$root/runs/training_human/human26_targets.model} \
SP_TRAINING_STACKED_MODEL=${SP_HUMAN_STACKED_MODEL:-$root/scenes/models/human26_stacked.model} \
  "$root/tools/make_training_data.sh" "${1:-$root/build/stylephase}"
