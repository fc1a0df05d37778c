#!/usr/bin/env bash
# Runs the forward-walking experiments of the simulated user (issue 22) and writes
# docs/walking-forward.md: scenes/human_step.sps (the user body, the stepping walker
# lipm_walker, the paper's ground) as sweeps of the stylephase command itself:
#   gaits:  omega_h = 3.9, 4.2, 4.6 rad/s x 10 initial conditions (sole height 0-9 mm), with the
#           user's "high" (Kp 2000, Kd 10) and "low" (Kp 800, Kd 5) gains, for each gait family
#           below (its --set overrides);
#   levers: outcome against omega_h for each lever (step length, double support, pelvis height,
#           and each feedback taken away), high gains, drop 0.
# Usage: tools/step_walk_experiments.sh [stylephase binary] [output markdown]
#   (defaults build/stylephase, docs/walking-forward.md); runs go to $SP_RUNS (runs/step_walk),
#   $SP_JOBS points at a time (default 2). Every figure of the output comes from these runs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/stylephase}
doc=${2:-$root/docs/walking-forward.md}
runs=${SP_RUNS:-$root/runs/step_walk}
jobs=${SP_JOBS:-2}
scene=$root/scenes/human_step.sps
[[ -x "$bin" ]] || { echo "step_walk_experiments: no stylephase binary at $bin" >&2; exit 1; }
mkdir -p "$runs"

# family: overrides of the scene's defaults
families=(
  "normal:"
  "short:step=0.25m ds=0.3"
)
omegas="3.9rad/s,4.2rad/s,4.6rad/s"
drops="0m,0.001m,0.002m,0.003m,0.004m,0.005m,0.006m,0.007m,0.008m,0.009m"
low="--set kp=800N*m/rad --set kd=5N*m*s/rad"
levers=(
  "gait:"
  "step_0.25:step=0.25m"
  "step_0.35:step=0.35m"
  "step_0.40:step=0.4m"
  "step_0.50:step=0.5m"
  "ds_0.15:ds=0.15"
  "ds_0.35:ds=0.35"
  "hip_0.73:hip_h=0.73m"
  "step_0.40_hip_0.73:step=0.4m hip_h=0.73m"
  "no_hip_strategy:hip_r=0 hip_p=0"
  "ankle_both_legs:stance_only=false"
  "no_heading:yaw_k=0"
  "no_placement:fp_x=0s"
  "toe_off_10:toe_off=10deg"
  "heel_strike_10:heel=10deg"
  "with_cop_coupling:k_r=4/s"
)

sweep() {  # out_dir, args...
  local out=$1; shift
  "$bin" run "$scene" -o "$out" -j "$jobs" "$@" >"$out.log" 2>&1 || true
  [[ -f "$out/sweep.json" ]] || { echo "step_walk_experiments: no sweep.json in $out (see $out.log)" >&2; exit 1; }
}
sets_of() { local s=""; for kv in $1; do s+=" --set $kv"; done; echo "$s"; }

for f in "${families[@]}"; do
  name=${f%%:*}; sets=$(sets_of "${f#*:}")
  # shellcheck disable=SC2086
  sweep "$runs/${name}_high" $sets --sweep omega_h=$omegas --sweep drop=$drops
  # shellcheck disable=SC2086
  sweep "$runs/${name}_low" $sets $low --sweep omega_h=$omegas --sweep drop=$drops
done
for l in "${levers[@]}"; do
  name=${l%%:*}; sets=$(sets_of "${l#*:}")
  # shellcheck disable=SC2086
  sweep "$runs/lever_$name" $sets --sweep omega_h=$omegas
done

python3 "$root/tools/step_walk_table.py" "$runs" "$doc" "$("$bin" --version 2>/dev/null | head -1)" \
  "${families[@]}" -- "${levers[@]}"
echo "wrote $doc"
