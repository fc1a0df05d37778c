#!/usr/bin/env bash
# Fig. 17 under the paper's protocol (issue 23), one cell at reduced duration: the forward-walking
# user (normal gait, 4.2 rad/s, high gains) wearing the exoskeleton with the paper's 11 cuffs,
# 40 s instead of 60 (the metrics over 30-40 s instead of 30-60 s), beside its fixed-clock
# control and the user walking alone. The full runs (tools/assist_step_experiments.sh,
# docs/assist-step.md) measured at ic 0: the method's user torque below the fixed clock's,
# the same task as alone (distance within 5 %), a ratio below 1; at ic 4 (the user's phase
# 2.5 rad away from the exoskeleton's clock at t = 0) the fixed clock does not finish the walk
# and the method does; in the nearest working setting a low-gain user walks with the method at a
# ratio below 0.9 where the fixed clock fails. This test asserts that ordering at 40 s.
# Usage: assist_step.sh <path-to-stylephase> <source-dir>
source "$(dirname "${BASH_SOURCE[0]}")/scene_runs.bash" "$@"

short=(--set experiment.duration=40s)
run alone human_step.sps "${short[@]}"
run method step_assist.sps "${short[@]}"
run fixed step_assist.sps "${short[@]}" --set exo_mode=2
run method4 step_assist.sps "${short[@]}" --set ic=4
# a diverged run exits 1: this one is expected not to finish (fell or diverged)
"$exe" run scenes/step_assist.sps -q --no-sweep -o "$tmp/fixed4" "${short[@]}" --set exo_mode=2 --set ic=4 >"$tmp/fixed4.out" 2>&1

for r in alone method fixed method4; do
  [ "$(outcome $r)" = completed ] || bad "$r: $(outcome $r), not completed"
done
[ "$(outcome fixed4)" != completed ] || bad "fixed clock at ic 4 completed: its phase is 2.5 rad off the user's"

m=$(metric method user_torque) f=$(metric fixed user_torque) a=$(metric alone torque)
is "$m" "<" "$f" || bad "method's user torque $m N m is not below the fixed clock's $f N m"
is "$m" "<" "$a" || bad "method's user torque $m N m is not below walking alone's $a N m (ratio < 1)"
dm=$(awk -v f="$(metric method forward)" -v x="$(metric method x30)" 'BEGIN { print f - x }')
da=$(awk -v f="$(metric alone forward)" -v x="$(metric alone x30)" 'BEGIN { print f - x }')
is "$dm" ">=" "$(awk -v d="$da" 'BEGIN { print 0.95 * d }')" && is "$dm" "<=" "$(awk -v d="$da" 'BEGIN { print 1.05 * d }')" ||
  bad "assisted distance $dm m over 30-40 s is not alone's $da m +- 5 % (not the same task)"
is "$(metric method phase_err)" "<" 0.1 || bad "the method's phase is $(metric method phase_err) rad RMS off the user's"

# The nearest working setting (cuffs x10, exoskeleton Kd 30), low gains, ic 4: the full runs
# measured the method at 0.849 [0.845, 0.852] of the user's torque alone with high gains (5/5
# valid) and the fixed clock valid at 0 of 5 (at ic 4 it diverges at 22.3 s).
near=(--set cuff=10 --set "exo_kd=30N*m*s/rad" --set user_low=1 --set ic=4)
run nearm step_assist.sps "${short[@]}" "${near[@]}"
"$exe" run scenes/step_assist.sps -q --no-sweep -o "$tmp/nearf" "${short[@]}" "${near[@]}" --set exo_mode=2 >"$tmp/nearf.out" 2>&1
run alone4 human_step.sps "${short[@]}" --set ic=4
[ "$(outcome nearm)" = completed ] || bad "nearest setting, low gains, method: $(outcome nearm), not completed"
[ "$(outcome nearf)" != completed ] || bad "nearest setting, low gains, fixed clock at ic 4 completed"
ratio=$(awk -v m="$(metric nearm user_torque)" -v a="$(metric alone4 torque)" 'BEGIN { print m / a }')
is "$ratio" "<" 0.9 || bad "nearest setting, low gains: the method's torque ratio $ratio is not below 0.9"
exit $fail
