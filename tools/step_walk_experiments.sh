#!/usr/bin/env bash
# Runs the forward-walking experiments of the simulated user (issue 22) and writes
# docs/walking-forward.md: scenes/human_step.sps (the user body, the stepping walker
# lipm_walker, the paper's ground) as sweeps of the stylephase command itself:
#   gaits:  omega_h = 3.9, 4.2, 4.6 rad/s x 10 initial conditions (the scene's `ic`: controller
#           phase 0-5.65 rad and sole height 0-9 mm at t = 0), with the
#           user's "high" (Kp 2000, Kd 10) and "low" (Kp 800, Kd 5) gains, for each gait family
#           below (its --set overrides);
#   levers: outcome against omega_h for each lever (step length, double support, pelvis height,
#           and each feedback taken away), high gains, ic 0;
#   the 26 training walks of scenes/training/step_styles.txt and the pattern models learned
#   from them (tools/learn_step_model.sh: J at 98 % of the energy and the energy shares);
#   the stacked model's calibration (scenes/step_calibrate.sps) on the nine family x speed walks.
# Usage: tools/step_walk_experiments.sh [stylephase binary] [output markdown]
#   (defaults build/stylephase, docs/walking-forward.md); runs go to $SP_RUNS (runs/step_walk),
#   $SP_JOBS points at a time (default 2); SP_TABLE_ONLY=1 rewrites the markdown from the runs
#   already in $SP_RUNS. Every figure of the output comes from these runs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/stylephase}
doc=${2:-$root/docs/walking-forward.md}
runs=${SP_RUNS:-$root/runs/step_walk}
jobs=${SP_JOBS:-2}
scene=$root/scenes/human_step.sps
[[ -x "$bin" ]] || { echo "step_walk_experiments: no stylephase binary at $bin" >&2; exit 1; }
mkdir -p "$runs"

# The families: the overrides of their omega_h = 4.2 rad/s walk in scenes/training/step_styles.txt
# (the same at every speed).
styles=$root/scenes/training/step_styles.txt
families=()
for fam in normal running striding; do
  line=$(grep -E "^${fam}_4\.2( |$)" "$styles") || { echo "step_walk_experiments: no ${fam}_4.2 in $styles" >&2; exit 1; }
  families+=("$fam:$(echo "$line" | cut -s -d' ' -f2- | xargs)")
done
omegas="3.9rad/s,4.2rad/s,4.6rad/s"
ics="0,1,2,3,4,5,6,7,8,9"   # initial conditions: controller phase ic x 0.628 rad, soles ic mm up
low="--set kp=800N*m/rad --set kd=5N*m*s/rad"
# Each lever takes one thing away from (or changes) the normal gait, the scene's defaults.
levers=(
  "gait:"
  "step_0.30:step=0.3m"
  "step_0.45:step=0.45m"
  "step_0.50:step=0.5m"
  "step_0.45_hip_0.75:step=0.45m hip_h=0.75m"
  "step_0.50_hip_0.73:step=0.5m hip_h=0.73m"
  "ds_0.15:ds=0.15"
  "ds_0.30:ds=0.3"
  "no_height_damping:z_damp=0s"
  "no_hip_strategy:hip_r=0 hip_p=0"
  "ankle_both_legs:stance_only=false"
  "no_heading:yaw_k=0"
  "heading_1:yaw_k=1"
  "no_placement:fp_x=0s"
  "swing_to_the_end:swing_end=1"
  "leg_reach_0.98:ext=0.98"
  "toe_off_10:toe_off=10deg"
  "heel_strike_10:heel=10deg"
  "arm_swing_15:arms=15deg"
  "with_cop_coupling:k_r=4/s"
)

sweep() {  # out_dir, args...
  local out=$1; shift
  "$bin" run "$scene" -o "$out" -j "$jobs" "$@" >"$out.log" 2>&1 || true
  [[ -f "$out/sweep.json" ]] || { echo "step_walk_experiments: no sweep.json in $out (see $out.log)" >&2; exit 1; }
}
sets_of() { local s=""; for kv in $1; do s+=" --set $kv"; done; echo "$s"; }

[[ "${SP_TABLE_ONLY:-0}" == 1 ]] || {
for f in "${families[@]}"; do
  name=${f%%:*}; sets=$(sets_of "${f#*:}")
  # shellcheck disable=SC2086
  sweep "$runs/${name}_high" $sets --sweep omega_h=$omegas --sweep ic=$ics
  # shellcheck disable=SC2086
  sweep "$runs/${name}_low" $sets $low --sweep omega_h=$omegas --sweep ic=$ics
done
mkdir -p "$runs/calibrate"
for l in "${levers[@]}"; do
  name=${l%%:*}; sets=$(sets_of "${l#*:}")
  # shellcheck disable=SC2086
  sweep "$runs/lever_$name" $sets --sweep omega_h=$omegas
done

# The 26 training walks and the pattern models learned from them (J, energy shares).
rel=${runs#"$root"/}   # relative under the tree: the models' provenance names no machine path
SP_TRAINING_DIR=$rel/training "$root/tools/learn_step_model.sh" "$bin" >"$runs/learn.log" 2>&1 ||
  { echo "step_walk_experiments: learning failed (see $runs/learn.log)" >&2; exit 1; }

# The stacked model's calibration for an exoskeleton's estimator: the nine family x speed walks
# of step_styles.txt through scenes/step_calibrate.sps (model phase offset, lock, rate).
grep -E '^(normal|running|striding)_[0-9.]+( |$)' "$styles" | while read -r name rest; do
  # shellcheck disable=SC2086
  "$bin" run "$root/scenes/step_calibrate.sps" -q --no-sweep -o "$runs/calibrate/$name" --force $(sets_of "$rest") \
    >"$runs/calibrate/$name.log" 2>&1 || { echo "step_walk_experiments: calibration $name failed (see $runs/calibrate/$name.log)" >&2; exit 1; }
done

}

python3 "$root/tools/step_walk_table.py" "$runs" "$doc" "$("$bin" --version 2>/dev/null | head -1)" "$styles" \
  "${families[@]}" -- "${levers[@]}"
echo "wrote $doc"
