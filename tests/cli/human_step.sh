#!/usr/bin/env bash
# The simulated user walking forward (issue 22) through `stylephase run`: scenes/human_step.sps
# as shipped (the normal gait at omega_h = 4.2 rad/s, the stepping walker lipm_walker, the
# user's "high" PD gains Kp 2000, Kd 10) walks 20 s at full stride (the walk is ramped in by
# 16 s; metrics over 20-40 s) at the speed and step length that the full 60 s runs of
# tools/step_walk_experiments.sh measured (docs/walking-forward.md: 0.569 m/s and 0.426 m at
# 4.2 rad/s, 10 of 10 initial conditions) within 5 %, without drifting sideways; with the "low"
# gains (Kp 800, Kd 5) it falls (the paper's Fig. 15b); every walk of
# scenes/training/step_styles.txt checks.
# Usage: human_step.sh <path-to-stylephase> <source-dir>
source "$(dirname "${BASH_SOURCE[0]}")/scene_runs.bash" "$@"

run high human_step.sps --set t_ss=20s --set experiment.duration=40s
[ "$(outcome high)" = completed ] || bad "human_step.sps: $(outcome high)"
gait=$(awk -v a="$(metric high phase30)" -v b="$(metric high phase60)" 'BEGIN { print (b - a) / 20 }')
is "$gait" ">" 4.15 && is "$gait" "<" 4.25 || bad "gait $gait rad/s is not the scene's omega_h 4.2 rad/s"
speed=$(metric high speed)
is "$speed" ">=" 0.541 && is "$speed" "<=" 0.597 || bad "speed $speed m/s is not 0.569 m/s +- 5 %"
step=$(awk -v v="$speed" -v w="$gait" 'BEGIN { print v * 3.14159265 / w }')
is "$step" ">=" 0.405 && is "$step" "<=" 0.447 || bad "step length $step m is not 0.426 m +- 5 %"
is "$step" ">=" 0.4 || bad "step length $step m < 0.4 m (the issue's goal)"
is "$(metric high drift)" "<" 0.5 || bad "lateral drift $(metric high drift) m >= 0.5 m"

run low human_step.sps --set t_ss=20s --set experiment.duration=40s --set "kp=800N*m/rad" --set "kd=5N*m*s/rad"
[ "$(outcome low)" = fell ] || bad "low gains: $(outcome low), not a fall"

check_styles human_step.sps scenes/training/step_styles.txt 26

# Out-of-range walker settings are refused by check (and so never reach run), at the scene's line.
for bad_set in ds=0.5 swing_end=0.1 ext=1.2 yaw_k=3; do
  "$exe" check scenes/human_step.sps --set "$bad_set" >"$tmp/bad.out" 2>&1 && bad "check accepted --set $bad_set"
  grep -q "scenes/step_user.sps:[0-9]*:[0-9]*: error: .* is out of range" "$tmp/bad.out" ||
    bad "--set $bad_set: no located out-of-range error: $(head -2 "$tmp/bad.out")"
done
exit $fail
