#!/usr/bin/env bash
# Runs the walking experiments of issue 7 (paper Sec. 4.2-4.3) and writes their tables:
#   the sinusoidal walker (scenes/walk.sps) for 60 s and from 10 initial conditions;
#   the learned model's J and energy share (scenes/models/walk26.model);
#   the phase origin of the model (scenes/measure_phase_offset.sps) against the scenes' value;
#   the imitation (scenes/imitation.sps) in the paper's three settings {k_h, k_r, k_w};
#   the ablation k_r = 0 (scenes/ablation_no_cop.sps): which k_r keeps the robot up against
#   which speed of the observed second style, the three settings at 17 rad/s with k_r = 80,
#   10 initial conditions with and without the CoP coupling, a k_h sweep at 17 rad/s;
#   the coupling sweep over k_h (scenes/coupling_sweep.sps) and the smallest k_h that falls;
#   the imitation from 10 initial conditions;
#   the extension adapt_omega = 0.2 /s (the natural frequency adapted): lock, sweep, 10 initial
#   conditions, the ablation.
# Usage: tools/walking_experiments.sh [stylephase binary] [output markdown]
#   (defaults build/stylephase, docs/walking-experiments.md); runs go to $SP_RUNS (runs/walking),
#   $SP_JOBS runs at a time (default 2). Every figure in the output comes from these runs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/stylephase}
doc=${2:-$root/docs/walking-experiments.md}
runs=${SP_RUNS:-$root/runs/walking}
jobs=${SP_JOBS:-2}
mkdir -p "$runs"
[[ -x "$bin" ]] || { echo "walking_experiments: no stylephase binary at $bin" >&2; exit 1; }

# --- the runs: one line per run, "NAME SCENE [--set k=v ...]" ---------------------------------
list=$runs/jobs.txt
: >"$list"
job() { echo "$*" >>"$list"; }
job walk_drop0mm walk.sps   # the scene as shipped (drop = 0 m)
for mm in 1 2 3 4 5 6 7 8 9; do job "walk_drop${mm}mm" walk.sps --set "drop=0.00${mm}m"; done
for p in 0.3 0.35 0.4 0.45 0.55 0.7 1.0; do job "walk_open_p$p" walk.sps --set k_r=0/s --set "period=${p}s"; done
job phase_offset measure_phase_offset.sps
job imit_30_40_100 imitation.sps
job imit_0_40_100 imitation.sps --set k_h=0/s
job imit_30_40_0 imitation.sps --set k_w=0/s
# Ablation: outcome over the observed second style's speed and k_r (k_h = 30, k_w = 100).
abl_speeds="12.5 15 15.8 16 17 18 20"
abl_krs="0 40 60 80"
for w in $abl_speeds; do
  for kr in $abl_krs; do job "abl_w${w}_kr$kr" ablation_no_cop.sps --set "omega_fast=${w}rad/s" --set "k_r=$kr/s"; done
done
for k in 10 12.5 30 100 150 200 250 300 500 1000; do
  job "sweep_kh$k" coupling_sweep.sps --set "k_h=$k/s"
done
# At 17 rad/s (the ablation scene as shipped) with k_r = 80: the other two settings, a k_h sweep
# (k_h = 30 is abl_w17_kr80), and 10 initial conditions with k_r = 0 and k_r = 80.
job abl17_0_80_100 ablation_no_cop.sps --set k_r=80/s --set k_h=0/s
job abl17_30_80_0 ablation_no_cop.sps --set k_r=80/s --set k_w=0/s
for k in 10 12.5 100 250; do job "abl17_kh$k" ablation_no_cop.sps --set k_r=80/s --set "k_h=$k/s"; done
for mm in 1 2 3 4 5 6 7 8 9; do
  job "abl17_kr0_drop${mm}mm" ablation_no_cop.sps --set "drop=0.00${mm}m"
  job "abl17_kr80_drop${mm}mm" ablation_no_cop.sps --set k_r=80/s --set "drop=0.00${mm}m"
done
# The extension: the natural frequency adapted by the observation term (adapt_omega = 0.2 /s).
for k in 10 12.5 30 100; do job "adapt_kh$k" imitation.sps --set adapt_omega=0.2/s --set "k_h=$k/s"; done
job adapt_30_40_0 imitation.sps --set adapt_omega=0.2/s --set k_w=0/s
for mm in 1 2 3 4 5 6 7 8 9; do job "adapt_drop${mm}mm" imitation.sps --set adapt_omega=0.2/s --set "drop=0.00${mm}m"; done
job adapt_abl17_kr0 ablation_no_cop.sps --set adapt_omega=0.2/s
job adapt_abl17_kr80 ablation_no_cop.sps --set adapt_omega=0.2/s --set k_r=80/s
# drop = 0 m is imit_30_40_100 itself
for mm in 1 2 3 4 5 6 7 8 9; do job "imit_drop${mm}mm" imitation.sps --set "drop=0.00${mm}m"; done

run_one() {
  local name=$1 scene=$2
  shift 2
  rm -rf "$runs/$name"
  "$bin" run "$root/scenes/$scene" -q --no-sweep -o "$runs/$name" "$@" >"$runs/$name.log" 2>&1 || true
  [[ -f "$runs/$name/manifest.json" ]] || { echo "walking_experiments: $name wrote no manifest:" >&2; cat "$runs/$name.log" >&2; return 1; }
}
export -f run_one
export bin root runs
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ <"$list"

# --- reading the results ------------------------------------------------------------------------
metric() {  # metric RUN KEY -> value, or "-" (null: not reached before a fall)
  local v
  v=$(sed -n "s/^ *\"$2\": *\([^,]*\),\{0,1\}$/\1/p" "$runs/$1/metrics.json")
  [[ -z "$v" || "$v" == null ]] && echo "-" || echo "$v"
}
# The runs of 10 initial conditions (sole height 0-9 mm): the one at 0 mm ($2, the scene as
# run elsewhere in the list), then $1 followed by 1mm ... 9mm.
drop_runs() { echo "$2"; for mm in 1 2 3 4 5 6 7 8 9; do echo "$1${mm}mm"; done; }
outcome() { sed -n 's/^ *"outcome_text": *"\(.*\)",\{0,1\}$/\1/p' "$runs/$1/manifest.json" | sed 's/ (robot.base.height < 0.5 m)//'; }
fmt() { [[ "$2" == "-" ]] && echo "-" || awk -v x="$2" "BEGIN { printf \"%.${1}f\", x }"; }

{
echo "# Walking experiments (issue 7): measured tables"
echo
echo "Produced by \`tools/walking_experiments.sh\` on $(date -u +%Y-%m-%d) with $("$bin" --version | head -1); do not edit by hand."
echo "Every run is a \`stylephase run\` of a shipped scene (runs in \`$(realpath --relative-to="$root" "$runs" 2>/dev/null || echo "$runs")/\`); fall = base height < 0.5 m."
echo "docs/results-walking.md explains the set-up and what the figures mean."
echo
echo "## Learned pattern model (scenes/models/walk26.model, 26 walks)"
echo
model=$root/scenes/models/walk26.model
J=$(sed -n 's/^ *"styles": *\([0-9]*\),$/\1/p' "$model" | head -1)
kept=$(sed -n 's/^ *"energy_kept": *\([0-9.e-]*\),$/\1/p' "$model" | head -1)
energy=$(sed -n 's/^ *"energy": *\[\(.*\)\],$/\1/p' "$model" | head -1)
echo "| J (98 % of the energy) | energy kept | first components [%] |"
echo "|---|---|---|"
echo "| $J | $(awk -v x="$kept" 'BEGIN{printf "%.3f %%", 100*x}') | $(echo "$energy" | tr ',' '\n' | head -4 | awk '{printf "%s%.3f", (NR>1?" / ":""), 100*$1}') |"
echo
echo "## Sinusoidal walker, scenes/walk.sps (60 s)"
echo
echo "| run | outcome | forward [m] | lateral [m] | CoP lock [rad] |"
echo "|---|---|---|---|---|"
falls=0; fmin=; fmax=
for r in walk_drop{0..9}mm; do
  o=$(outcome "$r"); [[ "$o" == completed ]] || falls=$((falls + 1))
  f=$(metric "$r" forward)
  fmin=$(awk -v a="${fmin:-1e9}" -v b="$f" 'BEGIN{print (b<a)?b:a}'); fmax=$(awk -v a="${fmax:--1e9}" -v b="$f" 'BEGIN{print (b>a)?b:a}')
  echo "| $r | $o | $(fmt 2 "$f") | $(fmt 2 "$(metric "$r" lateral)") | $(fmt 3 "$(metric "$r" lock)") |"
done
echo
echo "10 initial conditions (initial sole height 0-9 mm; 0 mm is the scene as shipped): **$falls falls**, forward $(fmt 2 "$fmin")-$(fmt 2 "$fmax") m."
echo
echo "## Open loop: scenes/walk.sps with k_r = 0 at other periods (what the robot can walk without the CoP coupling)"
echo
echo "| period [s] | omega [rad/s] | outcome | forward [m] |"
echo "|---|---|---|---|"
for p in 0.3 0.35 0.4 0.45 0.55 0.7 1.0; do
  r=walk_open_p$p
  echo "| $p | $(awk -v p="$p" 'BEGIN{printf "%.2f", 6.28318/p}') | $(outcome "$r") | $(fmt 2 "$(metric "$r" forward)") |"
done
echo
echo "## Phase origin of the model"
echo
c=$(metric phase_offset off_cos); s=$(metric phase_offset off_sin)
used=$(sed -n 's/^param model_phase_offset = \([-0-9.]*\) rad.*/\1/p' "$root/scenes/imitation_robot.sps")
echo "measured atan2(off_sin, off_cos) = $(awk -v s="$s" -v c="$c" 'BEGIN{printf "%.3f rad (consistency %.3f)", atan2(s, c), sqrt(s*s + c*c)}'); imitation_robot.sps uses $used rad."
echo
echo "## Imitation (scenes/imitation.sps, 50 s; observed speeds 11.31 / 12.5 / 11.0 rad/s)"
echo
echo "Phase lock = mean |wrap(pg + offset - observed)| against the true observed phase (in brackets: against the online estimate pg is coupled to), 20-25 s (coupling on at 15 s), 30-37.5 s and 42.5-50 s (5 s after each switch)."
echo
echo "| {k_h, k_r, k_w} | outcome | E mean [rad] | E 25-37.5 s | lock 20-25 s | lock 30-37.5 s | lock 42.5-50 s | CoP lock | forward [m] | speed [m/s] |"
echo "|---|---|---|---|---|---|---|---|---|---|"
row() {
  local r=$1 label=$2
  echo "| $label | $(outcome "$r") | $(fmt 4 "$(metric "$r" E_mean)") | $(fmt 4 "$(metric "$r" E_second_style)") | $(fmt 3 "$(metric "$r" lock_before)") ($(fmt 3 "$(metric "$r" lock_est_before)")) | $(fmt 3 "$(metric "$r" lock_second_style)") ($(fmt 3 "$(metric "$r" lock_est_second_style)")) | $(fmt 3 "$(metric "$r" lock_third_style)") ($(fmt 3 "$(metric "$r" lock_est_third_style)")) | $(fmt 3 "$(metric "$r" cop_lock)") | $(fmt 2 "$(metric "$r" forward)") | $(fmt 3 "$(metric "$r" speed)") |"
}
row imit_30_40_100 "(30, 40, 100)"
row imit_0_40_100 "(0, 40, 100)"
row imit_30_40_0 "(30, 40, 0)"
echo
echo "## Ablation k_r = 0 (scenes/ablation_no_cop.sps, k_h = 30, k_w = 100)"
echo
echo "Outcome against the speed of the observed second style (25-37.5 s; the robot's gait is 11.31 rad/s, open loop it walks up to 15.7 rad/s) and the CoP coupling k_r:"
echo
hdr="| second style [rad/s] |"; sep="|---|"
for kr in $abl_krs; do hdr+=" k_r = $kr |"; sep+="---|"; done
echo "$hdr"; echo "$sep"
for w in $abl_speeds; do
  line="| $w |"
  for kr in $abl_krs; do line+=" $(outcome "abl_w${w}_kr$kr") |"; done
  echo "$line"
done
echo
echo "The scene as shipped (second style 17 rad/s): the paper's three settings with the nearest working CoP gain, k_r = 80, against k_r = 0 and the paper's 40:"
echo
echo "| {k_h, k_r, k_w} | outcome | E mean [rad] | E 25-37.5 s | lock 42.5-50 s | forward [m] |"
echo "|---|---|---|---|---|---|"
for r in abl_w17_kr0:"(30, 0, 100)" abl_w17_kr40:"(30, 40, 100)" abl_w17_kr80:"(30, 80, 100)" abl17_0_80_100:"(0, 80, 100)" abl17_30_80_0:"(30, 80, 0)"; do
  IFS=: read -r name label <<<"$r"
  echo "| $label | $(outcome "$name") | $(fmt 4 "$(metric "$name" E_mean)") | $(fmt 4 "$(metric "$name" E_second_style)") | $(fmt 3 "$(metric "$name" lock_third_style)") | $(fmt 2 "$(metric "$name" forward)") |"
done
echo
for kr in 0 80; do
  falls=0
  for r in $(drop_runs "abl17_kr${kr}_drop" "abl_w17_kr$kr"); do
    [[ "$(outcome "$r")" == completed ]] || falls=$((falls + 1))
  done
  echo "10 initial conditions (sole height 0-9 mm), k_r = $kr: **$falls falls**, $((10 - falls)) completed."
  echo
done
echo "k_h sweep at 17 rad/s with k_r = 80, k_w = 100:"
echo
echo "| k_h [1/s] | outcome | E mean [rad] |"
echo "|---|---|---|"
for k in 10 12.5 30 100 250; do
  r=abl17_kh$k; [[ $k == 30 ]] && r=abl_w17_kr80
  echo "| $k | $(outcome "$r") | $(fmt 4 "$(metric "$r" E_mean)") |"
done
echo
echo "## Coupling sweep over k_h (scenes/coupling_sweep.sps, k_r = 40, k_w = 100)"
echo
echo "| k_h [1/s] | outcome | E mean [rad] | E 25-37.5 s | lock 30-37.5 s | lock 42.5-50 s |"
echo "|---|---|---|---|---|---|"
first_fall=
for k in 10 12.5 30 100 150 200 250 300 500 1000; do
  r=sweep_kh$k; o=$(outcome "$r")
  [[ "$o" != completed && -z "$first_fall" ]] && first_fall=$k
  echo "| $k | $o | $(fmt 4 "$(metric "$r" E_mean)") | $(fmt 4 "$(metric "$r" E_second_style)") | $(fmt 3 "$(metric "$r" lock_second_style)") | $(fmt 3 "$(metric "$r" lock_third_style)") |"
done
echo
echo "Smallest k_h of the sweep that falls: **${first_fall:-none} /s** (paper: 250)."
echo
echo "## Imitation (30, 40, 100) from 10 initial conditions"
echo
falls=0; line=""; mm=0
for r in $(drop_runs imit_drop imit_30_40_100); do
  o=$(outcome "$r"); [[ "$o" == completed ]] || falls=$((falls + 1))
  line+="| $((mm++)) mm | $o | $(fmt 4 "$(metric "$r" E_mean)") | $(fmt 2 "$(metric "$r" forward)") | $(fmt 3 "$(metric "$r" speed)") |"$'\n'
done
echo "| initial sole height | outcome | E mean [rad] | forward [m] | speed [m/s] |"
echo "|---|---|---|---|---|"
printf "%s" "$line"
echo
echo "**$falls falls in 10.**"
echo
echo "## Extension: the natural frequency adapted by the observation term (\`--set adapt_omega=0.2/s\`)"
echo
echo "Not in the paper: d omega / dt = adapt_omega * k_h sin(phi_h - phi - offset) (imitation_robot.sps). (k_h = 0 leaves omega fixed, so (0, 40, 100) is the row above.) Phase lock as above, against the true observed phase (in brackets: against the estimate)."
echo
echo "| {k_h, k_r, k_w} | outcome | E mean [rad] | E 25-37.5 s | lock 20-25 s | lock 30-37.5 s | lock 42.5-50 s | CoP lock | forward [m] | speed [m/s] |"
echo "|---|---|---|---|---|---|---|---|---|---|"
row adapt_kh30 "(30, 40, 100)"
row adapt_30_40_0 "(30, 40, 0)"
echo
echo "| k_h [1/s] | outcome | E mean [rad] | lock 20-25 s | lock 30-37.5 s | lock 42.5-50 s |"
echo "|---|---|---|---|---|---|"
for k in 10 12.5 30 100; do
  r=adapt_kh$k
  echo "| $k | $(outcome "$r") | $(fmt 4 "$(metric "$r" E_mean)") | $(fmt 3 "$(metric "$r" lock_before)") | $(fmt 3 "$(metric "$r" lock_second_style)") | $(fmt 3 "$(metric "$r" lock_third_style)") |"
done
echo
falls=0; worst=0
for r in $(drop_runs adapt_drop adapt_kh30); do
  [[ "$(outcome "$r")" == completed ]] || falls=$((falls + 1))
  for key in lock_before lock_second_style lock_third_style; do
    v=$(metric "$r" $key); [[ "$v" == "-" ]] && continue
    worst=$(awk -v a="$worst" -v b="$v" 'BEGIN { print (b > a) ? b : a }')
  done
done
echo "10 initial conditions (sole height 0-9 mm) of (30, 40, 100): **$falls falls**; the largest of the three lock figures over the 10 runs: $(fmt 3 "$worst") rad."
echo
echo "The ablation at 17 rad/s with the extension: k_r = 0 $(outcome adapt_abl17_kr0); k_r = 80 $(outcome adapt_abl17_kr80)."
} >"$doc.tmp"
mv "$doc.tmp" "$doc"
echo "wrote $doc"
