#!/usr/bin/env bash
# The simulated user walking alone (issue 12) through `stylephase run`: scenes/human_walk.sps as
# shipped (the normal style at omega_h = 4.2 rad/s, the user's "high" PD gains Kp 2000, Kd 10,
# the walker's oscillator coupled to the CoP phase) walks 60 s forward at the paper's speed,
# locked to its CoP phase; with the "low" gains (Kp 800, Kd 5) it falls or tracks at least
# twice as badly (the paper's Fig. 15b); every walk of scenes/training/human_styles.txt checks.
# Usage: human_walk.sh <path-to-stylephase> <source-dir>
source "$(dirname "${BASH_SOURCE[0]}")/scene_runs.bash" "$@"

run high human_walk.sps
[ "$(outcome high)" = completed ] || bad "human_walk.sps: $(outcome high)"
is "$(metric high forward)" ">" 3.0 || bad "forward $(metric high forward) m <= 3 m"
gait=$(awk -v a="$(metric high phase30)" -v b="$(metric high phase60)" 'BEGIN { print (b - a) / 30 }')
is "$gait" ">" 4.05 && is "$gait" "<" 4.35 || bad "gait $gait rad/s is not the scene's omega_h 4.2 rad/s"
is "$(metric high lock)" "<" 0.2 || bad "CoP phase lock $(metric high lock) rad >= 0.2"

run low human_walk.sps --set "kp=800N*m/rad" --set "kd=5N*m*s/rad"
if [ "$(outcome low)" = completed ]; then
  is "$(metric low rmse)" ">=" "$(awk -v x="$(metric high rmse)" 'BEGIN { print 2 * x }')" ||
    bad "low gains completed with RMSE $(metric low rmse) rad < 2 x $(metric high rmse)"
fi

check_styles human_walk.sps scenes/training/human_styles.txt 26
exit $fail
