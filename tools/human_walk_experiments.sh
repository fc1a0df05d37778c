#!/usr/bin/env bash
# Runs the walking experiments of the simulated user (issue 12, "Walking styles and speeds") and
# writes docs/walking-human.md:
#   every gait of scenes/training/human_styles.txt (--set overrides of scenes/human_walk.sps):
#     the nine family x speed gaits (normal, running, striding at omega_h = 3.9, 4.2, 4.6 rad/s)
#     from 10 initial conditions (sole height 0-9 mm), with the user's "high" gains
#     (Kp 2000 N m/rad, Kd 10 N m s/rad) and "low" gains (Kp 800, Kd 5);
#     the other training walks (variations inside each family) once, high gains;
#   the lever scans: outcome against cycle time for the levers that made the slow gait walk;
#   the pattern model of the 26 walks (Sec. 4.2): `stylephase learn` on the steady part
#   (t >= 30 s) of each walk's joint targets walker.y, 98 % of the energy: J and energy shares.
# Usage: tools/human_walk_experiments.sh [stylephase binary] [output markdown]
#   (defaults build/stylephase, docs/walking-human.md); runs go to $SP_RUNS (runs/human_walk),
#   $SP_JOBS runs at a time (default 2), SP_REUSE=1 keeps runs already done. Every figure in
#   the output comes from these runs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/stylephase}
doc=${2:-$root/docs/walking-human.md}
runs=${SP_RUNS:-$root/runs/human_walk}
jobs=${SP_JOBS:-2}
styles=$root/scenes/training/human_styles.txt
scene=$root/scenes/human_walk.sps
mkdir -p "$runs"
[[ -x "$bin" ]] || { echo "human_walk_experiments: no stylephase binary at $bin" >&2; exit 1; }

low="kp=800N*m/rad kd=5N*m*s/rad"
# The lever scans: cycle times (omega_h = 2 pi / T) and, per lever, the overrides that take it
# away from the normal gait (the scene's defaults).
scan_omegas="3.5 3.9 4.2 4.6 5.0 5.5 6.3 7.0"
levers=(
  "gait:"                                                      # the normal gait as shipped
  "no_cop:k_r=0/s"                                             # no CoP coupling
  "no_balance:b_roll=0 b_roll_rate=0s b_pitch=0 b_pitch_rate=0s"  # no ankle-strategy feedback
  "no_lift_threshold:lift_th=0"                                # lift over the whole half-wave
  "narrow:spread=4deg"                                         # walk.sps's stance width
  "small_sway:roll=3deg"                                       # walk.sps's sway
  "small_lift:lift=4deg"                                       # walk.sps's foot lift
  "no_lean:lean=1.5deg"                                        # walk.sps's lean
  "walk_sps:roll=3deg lift=4deg stride=2deg spread=4deg lean=1.5deg lift_offset=3.14159rad stride_offset=0rad lift_th=0 b_roll=0 b_roll_rate=0s b_pitch=0 b_pitch_rate=0s k_r=40/s cop_offset=0rad"
)

# --- the runs: one line per run, "NAME --set k=v ..." -------------------------------------------
list=$runs/jobs.txt
: >"$list"
names=()
while read -r name rest; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  rest=${rest%%#*}
  names+=("$name")
  sets=""
  for kv in $rest; do sets+=" --set $kv"; done
  if [[ "$name" =~ ^(normal|running|striding)_[0-9.]+$ ]]; then
    for mm in 0 1 2 3 4 5 6 7 8 9; do
      echo "${name}_high_d$mm$sets --set drop=0.00${mm}m" >>"$list"
      lowsets=""; for kv in $low; do lowsets+=" --set $kv"; done
      echo "${name}_low_d$mm$sets$lowsets --set drop=0.00${mm}m" >>"$list"
    done
  else
    echo "${name}_high_d0$sets" >>"$list"
  fi
done <"$styles"
for lv in "${levers[@]}"; do
  lname=${lv%%:*}; lsets=${lv#*:}
  for w in $scan_omegas; do
    line="scan_${lname}_w$w --set omega_h=${w}rad/s"
    for kv in $lsets; do line+=" --set $kv"; done
    echo "$line" >>"$list"
  done
done

run_one() {
  local name=$1
  shift 1
  # SP_REUSE=1: keep a run that already completed its manifest (re-make the tables only)
  [[ "${SP_REUSE:-0}" == 1 && -f "$runs/$name/manifest.json" ]] && return 0
  rm -rf "$runs/$name"
  "$bin" run "$scene" -q --no-sweep -o "$runs/$name" "$@" >"$runs/$name.log" 2>&1 || true
  [[ -f "$runs/$name/manifest.json" ]] || { echo "human_walk_experiments: $name wrote no manifest:" >&2; cat "$runs/$name.log" >&2; return 1; }
}
export -f run_one
export bin scene runs
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ <"$list"

# --- the pattern model of the 26 training walks ---------------------------------------------------
columns=$(seq -s, -f "walker.y[%g]" 0 21)
train=()
while read -r name rest; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  d=$runs/${name}_high_d0
  grep -q '"outcome": *"completed"' "$d/manifest.json" || continue
  awk -F, 'NR == 1 || $1 >= 30' "$d/signals.csv" >"$runs/train_$name.csv"
  train+=("$runs/train_$name.csv")
done <"$styles"
"$bin" learn "${train[@]}" -o "$runs/human26.model" --energy 0.98 --units rad --columns "$columns" >"$runs/learn.log" 2>&1 ||
  { echo "human_walk_experiments: learn failed:" >&2; cat "$runs/learn.log" >&2; exit 1; }

# --- the tables ---------------------------------------------------------------------------------
python3 - "$runs" "$styles" "$doc" "$("$bin" --version | head -1)" "$scan_omegas" "${levers[@]}" <<'PY'
import json, math, os, re, sys, datetime
runs, styles, doc, version, omegas = sys.argv[1:6]
levers = [l.split(':', 1) for l in sys.argv[6:]]
omegas = omegas.split()

def load(name):
    d = os.path.join(runs, name)
    man = json.load(open(os.path.join(d, 'manifest.json')))
    try:
        m = json.load(open(os.path.join(d, 'metrics.json')))
    except (OSError, ValueError):
        m = {}
    r = {'done': man.get('outcome') == 'completed', 'stopped': man.get('stopped_at')}
    for k, v in m.items():
        r[k] = v
    if r['done']:
        r['omega'] = (m['phase60'] - m['phase30']) / 30.0
        r['speed'] = (m['forward'] - m['x30']) / 30.0
    return r

def stat(rs, key, f='%.3f'):
    v = [r[key] for r in rs if r['done'] and r.get(key) is not None]
    if not v:
        return '-'
    lo, hi, mean = min(v), max(v), sum(v) / len(v)
    return (f % mean) if hi - lo < 0.5 * 10 ** -int(f[-2]) else (f % mean) + ' (' + (f % lo) + '-' + (f % hi) + ')'

def outcome(rs):
    falls = [r for r in rs if not r['done']]
    s = '%d/%d' % (len(rs) - len(falls), len(rs))
    if falls:
        s += ' (falls at ' + ', '.join('%.1f' % (r['stopped'] or 0) for r in falls[:4]) + (' ...' if len(falls) > 4 else '') + ' s)'
    return s

entries = []
for line in open(styles):
    line = line.split('#', 1)[0].split()
    if line:
        entries.append((line[0], line[1:]))
model_text = open(os.path.join(runs, 'human26.model')).read()  # two header lines, then the JSON payload
model = json.loads(model_text[model_text.index('{'):])
main = [n for n, _ in entries if re.fullmatch(r'(normal|running|striding)_[0-9.]+', n)]  # as the run list above
out = []
p = out.append
p('# The simulated user walking alone (issue 12): measured tables')
p('')
p('Produced by `tools/human_walk_experiments.sh` on %s with %s; do not edit by hand.' % (datetime.date.today().isoformat(), version))
p('Every run is a `stylephase run` of `scenes/human_walk.sps` (the 22-DOF user body, paper\'s ground, dt 0.5 ms) with the overrides of '
  '`scenes/training/human_styles.txt`; fall = base height < 0.5 m. docs/walking.md ("The simulated user") explains the scene and the levers.')
p('')
p('Figures: forward = final base x [m]; speed = base x advance over 30-60 s / 30 s; gait = measured walker phase rate over 30-60 s '
  '[rad/s] (with the CoP coupling the gait is entrained near the natural omega_h); RMSE = rms over 30-60 s and the 22 joints of joint angle - '
  'target [rad]; |u| = mean over 30-60 s of the sum of |joint torque| [N m]; lock = mean |wrap(CoP phase - walker phase - cop_offset)| '
  'over 30-60 s [rad]. Ranges over the completed runs in brackets.')
p('')
p('## Pattern model of the 26 training walks (Sec. 4.2)')
p('')
energy = model.get('energy', [])
p('`stylephase learn` on the steady part (t >= 30 s) of the joint targets `walker.y` of the %d completed training walks, 98 %% of the energy: '
  '**J = %s** (goal >= 4, the paper 6), energy kept %.3f %%.' % (len(entries), model.get('styles'), 100 * model.get('energy_kept', 0)))
p('')
p('| component | ' + ' | '.join(str(i + 1) for i in range(min(8, len(energy)))) + ' |')
p('|---|' + '---|' * min(8, len(energy)))
p('| energy share [%] | ' + ' | '.join('%.3f' % (100 * e) for e in energy[:8]) + ' |')
p('')
p('## Family x speed, 10 initial conditions (sole height 0-9 mm)')
p('')
p('| gait | gains | completed | forward [m] | speed [m/s] | gait [rad/s] | RMSE [rad] | mean total abs(u) [N m] | lock [rad] |')
p('|---|---|---|---|---|---|---|---|---|')
ratio = []
for n in main:
    for g, label in (('high', 'high (2000, 10)'), ('low', 'low (800, 5)')):
        rs = [load('%s_%s_d%d' % (n, g, mm)) for mm in range(10)]
        p('| %s | %s | %s | %s | %s | %s | %s | %s | %s |' % (n, label, outcome(rs), stat(rs, 'forward', '%.2f'), stat(rs, 'speed', '%.3f'),
          stat(rs, 'omega', '%.2f'), stat(rs, 'rmse', '%.4f'), stat(rs, 'torque', '%.0f'), stat(rs, 'lock', '%.3f')))
    hi = [load('%s_high_d%d' % (n, mm)) for mm in range(10)]
    lo = [load('%s_low_d%d' % (n, mm)) for mm in range(10)]
    ratio.append((n, hi, lo))
p('')
p('Low against high gains (the paper: the low-gain user "cannot walk properly"): falls, and the tracking RMSE ratio low / high (completed runs; '
  'for a run that fell, the RMSE is not reached and the fall is the outcome):')
p('')
p('| gait | high: falls | low: falls | RMSE low / high |')
p('|---|---|---|---|')
for n, hi, lo in ratio:
    def mean(rs):
        v = [r['rmse'] for r in rs if r['done'] and r.get('rmse') is not None]
        return sum(v) / len(v) if v else None
    a, b = mean(hi), mean(lo)
    p('| %s | %d | %d | %s |' % (n, sum(not r['done'] for r in hi), sum(not r['done'] for r in lo), '%.2f' % (b / a) if a and b else '-'))
p('')
p('## The training walks (26 sequences, Sec. 4.2), high gains, drop 0 mm')
p('')
p('| # | name | overrides | outcome | forward [m] | gait [rad/s] | RMSE [rad] | abs(u) [N m] |')
p('|---|---|---|---|---|---|---|---|')
ok = 0
for i, (n, sets) in enumerate(entries, 1):
    r = load('%s_high_d0' % n)
    ok += r['done']
    p('| %d | %s | %s | %s | %s | %s | %s | %s |' % (i, n, ' '.join(sets) if sets else '(scene defaults)',
      'completed' if r['done'] else 'fell at %.1f s' % r['stopped'], '%.2f' % r['forward'] if r['done'] else '-',
      '%.2f' % r['omega'] if r['done'] else '-', '%.4f' % r['rmse'] if r['done'] else '-', '%.0f' % r['torque'] if r['done'] else '-'))
p('')
p('%d walks, %d completed 60 s.' % (len(entries), ok))
p('')
p('## Lever scans: outcome against cycle time (high gains, drop 0 mm)')
p('')
p('Each row takes one lever away from the normal gait (the scene\'s defaults) and runs it at natural frequencies omega_h; '
  'a cell is "forward [m] @ measured gait [rad/s]" for a completed 60 s walk (with k_r > 0 the gait is entrained away from omega_h) or "fell t" (time of the fall [s]). `walk_sps` is the robot\'s gait of '
  '`scenes/walk.sps` (roll 3, lift 4, stride 2, spread 4, lean 1.5 deg, lift_offset pi, k_r 40 /s, no balance feedback) on the user\'s servo.')
p('')
p('| lever | overrides | ' + ' | '.join('%s (%.2f s)' % (w, 2 * math.pi / float(w)) for w in omegas) + ' |')
p('|---|---|' + '---|' * len(omegas))
for name, sets in levers:
    cells = []
    for w in omegas:
        r = load('scan_%s_w%s' % (name, w))
        cells.append('%.2f @ %.2f' % (r['forward'], r['omega']) if r['done'] else 'fell %.1f' % r['stopped'])
    p('| %s | %s | %s |' % (name, sets.strip() or '(defaults)', ' | '.join(cells)))
p('')
open(doc, 'w').write('\n'.join(out))
print('human_walk_experiments: wrote', doc)
PY
