#!/usr/bin/env bash
# Fig. 17 under the paper's protocol with controls (issue 23): the forward-walking user
# (scenes/step_user.sps) alone and wearing the exoskeleton (scenes/step_assist.sps), every run a
# point of a `stylephase run` sweep, then tools/assist_step_table.py writes docs/assist-step.md
# (and $SP_RUNS/results.json) from the runs' metrics and signals:
#   alone:  scenes/human_step.sps, family x speed x 5 initial conditions, high and low user gains
#           (the denominator and the task: distance and cadence);
#   grid:   the paper's 11 cuffs: family x speed x user gains x exoskeleton mode (0 method,
#           2 fixed clock, 3 transparent, 4 oracle) x 5 initial conditions;
#   corner: the foot cuffs at the sole's four corners (foot_cuffs = 1), high gains;
#   pred:   the method with prediction dt_pred = 25, 50 ms, high gains;
#   levers: one change each at normal 4.2 rad/s (cuffs, exoskeleton gains, k_h, the blind
#           exoskeleton's own CoP coupling, estimator noise, the user's gains), method, fixed
#           clock and oracle, 5 initial conditions.
# The initial conditions are the scene's ic = 0, 2, 4, 6, 8: the user's walker phase at t = 0
# 0, 1.26, 2.51, 3.77, 5.03 rad and its soles 0-8 mm up.
# Usage: tools/assist_step_experiments.sh [stylephase binary] [output markdown]
#   (defaults build/stylephase, docs/assist-step.md); runs go to $SP_RUNS (runs/assist_step),
#   $SP_JOBS points at a time (default 2); SP_TABLE_ONLY=1 rewrites the markdown from the runs
#   already there. About 30 min on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/stylephase}
doc=${2:-$root/docs/assist-step.md}
runs=${SP_RUNS:-$root/runs/assist_step}
jobs=${SP_JOBS:-2}
[[ -x "$bin" ]] || { echo "assist_step_experiments: no stylephase binary at $bin" >&2; exit 1; }
mkdir -p "$runs"

ics="0,2,4,6,8"
grid=(--sweep family=0,1,2 --sweep speed=0,1,2)
# The nearest working setting (not the paper's): every cuff x10 (1500 N/m and 50 N s/m, feet
# 30000 N/m and 1000 N s/m) and the exoskeleton's PD Kd 30 N m s/rad instead of 100 (at 100 its
# ankle roll diverges at 4.6 rad/s and with stiffer cuffs: docs/assist-step.md).
near=(--set cuff=10 --set exo_kd=30N*m*s/rad)
# name:overrides, each at normal 4.2 rad/s, low user gains unless it says otherwise, in the
# nearest setting (near) unless it overrides cuff or exo_kd; ic 0, 4, 8
levers=(
  "cuff_x3:cuff=3"
  "cuff_x30:cuff=30"
  "exo_kd_100:exo_kd=100N*m*s/rad"
  "paper_cuffs:cuff=1"
  "foot_corners:foot_cuffs=1"
  "shoe_corners:foot_cuffs=1 user_shoe=1"
  "exo_no_feedback:exo_fb=0"
  "k_h_5:k_h=5/s"
  "k_h_50:k_h=50/s"
  "own_cop_k_r_40:exo_k_r=40/s exo_cop_offset=-1.91rad"
  "no_style_adaptation:k_w=0/s"
  "estimator_r_1s:user_est.r=1s"
  "follow_start:start_copy=0"
  "user_kp_1500:kp=1500N*m/rad kd=8N*m*s/rad"
  "high_gains:user_low=0"
)

sweep() {  # scene, out_dir, args...
  local scene=$1 out=$2; shift 2
  "$bin" run "$root/scenes/$scene" -o "$out" -j "$jobs" "$@" >"$out.log" 2>&1 || true
  [[ -f "$out/sweep.json" ]] || { echo "assist_step_experiments: no sweep.json in $out (see $out.log)" >&2; exit 1; }
}
sets_of() { local s=""; for kv in $1; do s+=" --set $kv"; done; echo "$s"; }
# A lever's overrides with the levers' defaults (the nearest setting, low gains) for the names it does not set.
with_defaults() {
  local out="$1" kv
  for kv in cuff=10 "exo_kd=30N*m*s/rad" user_low=1; do
    [[ " $1 " == *" ${kv%%=*}="* ]] || out+=" $kv"
  done
  echo "$out"
}

[[ "${SP_TABLE_ONLY:-0}" == 1 ]] || {
  sweep human_step.sps "$runs/alone_high" "${grid[@]}" --sweep ic=$ics
  sweep human_step.sps "$runs/alone_low" --set user_low=1 "${grid[@]}" --sweep ic=$ics
  sweep step_assist.sps "$runs/grid" "${grid[@]}" --sweep user_low=0,1 --sweep exo_mode=0,2,3,4 --sweep ic=$ics
  sweep step_assist.sps "$runs/near" "${near[@]}" "${grid[@]}" --sweep user_low=0,1 --sweep exo_mode=0,2,3,4 --sweep ic=$ics
  sweep step_assist.sps "$runs/pred" "${near[@]}" --set user_low=1 "${grid[@]}" --sweep dt_pred=25,50ms --sweep ic=$ics
  for l in "${levers[@]}"; do
    name=${l%%:*}
    # shellcheck disable=SC2046
    sweep step_assist.sps "$runs/lever_$name" $(sets_of "$(with_defaults "${l#*:}")") --sweep exo_mode=0,2,4 --sweep ic=0,4,8
  done
}

[[ -f "$root/tools/assist_step_table.py" ]] || exit 0
python3 "$root/tools/assist_step_table.py" "$runs" "$doc" "$("$bin" --version 2>/dev/null | head -1)" "${levers[@]}"
echo "wrote $doc"
