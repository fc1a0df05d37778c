#!/usr/bin/env bash
# The simulated user and the user-exoskeleton system through `stylephase run` (issues 12, 13):
# the user replaying its recorded walk walks with high gains and does worse with low ones; the
# imitation against recorded test walks locks to the human's true phase and the estimator
# follows a walking human's measured angles; the exoskeleton scene's calibrated offsets are the
# ones scenes/user_model.sps uses; the assisted walk completes with the pattern generator at the
# predicted user phase, byte-identical when run twice; a missing recording is a scene error.
# Usage: human.sh <path-to-stylephase> <source-dir>
source "$(dirname "${BASH_SOURCE[0]}")/scene_runs.bash" "$@"

# The user alone: high gains walk 60 s; low gains fall or track at least twice as badly.
run alone_high user_alone.sps &
run alone_low user_alone.sps --set user_low=1 &
wait
[ "$(outcome alone_high)" = completed ] || bad "user alone, high gains: $(outcome alone_high)"
is "$(metric alone_high forward)" ">" 2.0 || bad "user alone forward $(metric alone_high forward) m <= 2 m"
if [ "$(outcome alone_low)" = completed ]; then
  is "$(metric alone_low tracking_rmse)" ">=" "$(awk -v a="$(metric alone_high tracking_rmse)" 'BEGIN{print 2 * a}')" ||
    bad "low gains completed with tracking RMSE $(metric alone_low tracking_rmse) < 2 x high $(metric alone_high tracking_rmse)"
fi

# The imitation against recorded test walks and against a walking human.
run imit_rec imitation_recorded.sps &
run imit_human imitation_human.sps &
wait
[ "$(outcome imit_rec)" = completed ] || bad "imitation_recorded: $(outcome imit_rec)"
for k in lock_before lock_second_style lock_third_style; do
  is "$(metric imit_rec $k)" "<" 0.1 || bad "imitation_recorded $k $(metric imit_rec $k) rad >= 0.1"
done
is "$(metric imit_rec est_phase_rmse)" "<" 0.25 || bad "imitation_recorded estimator RMSE $(metric imit_rec est_phase_rmse) rad"
[ "$(outcome imit_human)" = completed ] || bad "imitation_human: $(outcome imit_human)"
is "$(metric imit_human est_phase_rmse)" "<" 0.3 || bad "imitation_human estimator RMSE $(metric imit_human est_phase_rmse) rad (measured angles through the stacked model)"

# The calibration: the offsets scenes/user_model.sps uses are the measured ones.
run cal assist_calibrate.sps --set k_r=0/s --set dt_pred=0ms
for pair in "model_phase_offset model_sin model_cos" "exo_cop_offset cop_sin cop_cos"; do
  set -- $pair
  used=$(sed -n "s/^param $1 = \([-0-9.]*\) rad.*/\1/p" scenes/user_model.sps)
  got=$(awk -v s="$(metric cal "$2")" -v c="$(metric cal "$3")" 'BEGIN { printf "%.4f", atan2(s, c) }')
  d=$(awk -v a="$got" -v b="$used" 'BEGIN { d = a - b; print (d < 0 ? -d : d) }')
  is "$d" "<" 0.05 || bad "$1: measured $got rad, scenes/user_model.sps uses $used rad"
done

# The assisted walk (Fig. 12a, 30 s): completes, pg leads the user by about omega dt_pred
# (0.42 rad at 4.2 rad/s and 100 ms), byte-identical twice.
run assist1 assist_fig12a.sps --set experiment.duration=30s &
run assist2 assist_fig12a.sps --set experiment.duration=30s &
wait
[ "$(outcome assist1)" = completed ] || bad "assist_fig12a (30 s): $(outcome assist1)"
is "$(metric assist1 lock_user)" "<" 0.8 || bad "assist_fig12a pg - user phase $(metric assist1 lock_user) rad (expected about 0.42)"
for f in signals.csv metrics.json; do
  cmp -s "$tmp/assist1/$f" "$tmp/assist2/$f" || bad "assist_fig12a: $f differs between two runs"
done

# The nearest setting that carries the user's load (docs/assist.md): every cuff x100 with stable
# dampers and the user's feet in the exoskeleton's shoes; the low-gain user walking normally at
# 4.2 rad/s with 50 ms prediction needs well under the torque it needs alone with high gains
# (measured ratio 0.57; the paper's goal 0.6).
run shoe assist_fig17.sps --set cuff=100 --set user_shoe=1 --set user_low=1 --set dt_pred=50ms
[ "$(outcome shoe)" = completed ] || bad "assisted in the shoes: $(outcome shoe)"
ratio=$(awk -v a="$(metric shoe user_torque)" -v b="$(metric alone_high torque_mean)" 'BEGIN { printf "%.4f", a / b }')
is "$ratio" "<" 0.65 || bad "low-gain user in the shoes, cuffs x100: torque ratio $ratio to alone (high gains), expected < 0.65"

# A recording that does not exist is a scene error at the node, before anything runs.
"$exe" run scenes/user_alone.sps --no-sweep -o "$tmp/missing" --set speed=0 --set 'user_recordings="recordings/no_such_walk.csv"' >"$tmp/missing.out" 2>&1
rc=$?
[ $rc -eq 1 ] || bad "missing recording: exit $rc, expected 1"
grep -q "user_setup.sps:[0-9]*:[0-9]*: error: .*no_such_walk.csv" "$tmp/missing.out" || bad "missing recording: no file:line:col message: $(head -3 "$tmp/missing.out")"
[ ! -f "$tmp/missing/signals.csv" ] || bad "missing recording: a signals.csv was written"

[ $fail -eq 0 ] && echo "human: all checks passed"
exit $fail
