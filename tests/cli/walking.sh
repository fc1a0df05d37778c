#!/usr/bin/env bash
# The walking experiments through `stylephase run` (the real run loop), issue 7: the
# sinusoidal walker walks 60 s; the model's phase origin in imitation_robot.sps is the one the
# shipped model measures; the imitation (30, 40, 100) completes 50 s locked to the observation
# before the first and after the last switch (with adapt_omega = 0.2 /s also in the faster
# second style), and gives byte-identical output when run twice; E falls from k_h = 10 to 100; without the CoP coupling (k_r = 0) the
# ablation (observed second style at 17 rad/s, beyond what the robot walks) falls, and the same
# run with the CoP coupling (k_r = 80) completes.
# Usage: walking.sh <path-to-stylephase> <source-dir>
source "$(dirname "${BASH_SOURCE[0]}")/scene_runs.bash" "$@"

run walk walk.sps
[ "$(outcome walk)" = completed ] || bad "walk.sps: $(outcome walk)"
is "$(metric walk forward)" ">" 3.0 || bad "walk.sps forward $(metric walk forward) m <= 3 m"
lat=$(metric walk lateral); is "${lat#-}" "<" 1.0 || bad "walk.sps lateral drift $lat m"

run offset measure_phase_offset.sps
used=$(sed -n 's/^param model_phase_offset = \([-0-9.]*\) rad.*/\1/p' scenes/imitation_robot.sps)
got=$(awk -v s="$(metric offset off_sin)" -v c="$(metric offset off_cos)" 'BEGIN { printf "%.4f", atan2(s, c) }')
d=$(awk -v a="$got" -v b="$used" 'BEGIN { d = a - b; print (d < 0 ? -d : d) }')
is "$d" "<" 0.05 || bad "model phase offset measured $got rad, imitation_robot.sps uses $used rad"

run imit imitation.sps
[ "$(outcome imit)" = completed ] || bad "imitation (30, 40, 100): $(outcome imit)"
is "$(metric imit lock_third_style)" "<" 0.1 || bad "phase lock after the last switch $(metric imit lock_third_style) rad >= 0.1"
is "$(metric imit lock_before)" "<" 0.1 || bad "phase lock 20-25 s $(metric imit lock_before) rad >= 0.1"
# scenes/style_phase_pg.sps (the imitation's pg): with adapt = 0 it is the built-in Eq. 6
# oscillator; Eq. 6's locked offset is asin(delta omega / k_h); adapt > 0 removes it.
run spg ../tests/cli/style_phase_pg_check.sps
is "$(metric spg same)" "<" 1e-9 || bad "style_phase_pg (adapt = 0) differs from the built-in phase oscillator by $(metric spg same) rad"
is "$(metric spg offset_eq6)" ">" 0.0396760 && is "$(metric spg offset_eq6)" "<" 0.0396780 ||
  bad "Eq. 6 locked offset $(metric spg offset_eq6) rad, expected asin(1.19 / 30) = 0.039677"
is "$(metric spg offset_adapt)" "<" 1e-5 || bad "adapted offset $(metric spg offset_adapt) rad"
is "$(metric spg omega_adapt)" ">" 12.4999 && is "$(metric spg omega_adapt)" "<" 12.5001 || bad "adapted omega $(metric spg omega_adapt)"
# The extension (natural frequency adapted by the observation term): locked below 0.1 rad from
# 5 s after the coupling starts and after each switch, the faster second style included.
run adapt imitation.sps --set adapt_omega=0.2/s
[ "$(outcome adapt)" = completed ] || bad "imitation with adapt_omega: $(outcome adapt)"
for key in lock_before lock_second_style lock_third_style; do
  is "$(metric adapt $key)" "<" 0.1 || bad "adapt_omega = 0.2: $key $(metric adapt $key) rad >= 0.1"
done

run imit2 imitation.sps
cmp -s "$tmp/imit/signals.csv" "$tmp/imit2/signals.csv" && cmp -s "$tmp/imit/metrics.json" "$tmp/imit2/metrics.json" ||
  bad "two runs of imitation.sps differ (signals.csv or metrics.json)"

run k10 coupling_sweep.sps --set k_h=10/s
run k100 coupling_sweep.sps --set k_h=100/s
is "$(metric k10 E_mean)" ">" "$(metric k100 E_mean)" || bad "E_mean k_h=10: $(metric k10 E_mean), k_h=100: $(metric k100 E_mean)"

run abl ablation_no_cop.sps
[ "$(outcome abl)" = fell ] || bad "ablation k_r = 0: $(outcome abl), expected fell"
run abl80 ablation_no_cop.sps --set k_r=80/s
[ "$(outcome abl80)" = completed ] || bad "ablation with k_r = 80: $(outcome abl80), expected completed"

[ $fail -eq 0 ] && echo "walking: all checks passed (walk forward $(metric walk forward) m, imitation E_mean $(metric imit E_mean), ablation fell with k_r = 0, completed with k_r = 80)"
exit $fail
