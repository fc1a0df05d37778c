#!/usr/bin/env bash
# The HTML reports in a real browser: a short imitation run (scenes/imitation.sps, 4 s), a short
# sweep over k_h (3 points of 1 s) and two bodies with cuffs (tests/report/two_body.sps, 2 s), each reported and opened
# in headless Chromium (Debian's /usr/bin/chromium, driven by playwright-core from
# engine/io/report/node_modules, both installed by tools/setup.sh). tests/report/check_report.mjs
# checks: no console errors, every declared figure drew, zoom changes the x range, the replay
# advances; and issue 26's defects on pages made for them (a fall after the last row, crowded
# events, truncated and partial data, cuffs on walking limbs, the 60 s two-body page, an
# overlay of two runs). Under CI=true a missing browser or driver is a failure, elsewhere a skip (77).
# Usage: report_browser.sh <stylephase> <source-dir> [screenshot-dir]
set -u
sp="$1"; src="$2"; shots="${3:-}"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
chromium="${SP_CHROMIUM:-/usr/bin/chromium}"
missing=""
[ -x "$chromium" ] || missing="$missing $chromium"
command -v node > /dev/null || missing="$missing node"
[ -f "$src/engine/io/report/node_modules/playwright-core/package.json" ] || missing="$missing engine/io/report/node_modules/playwright-core"
if [ -n "$missing" ]; then
  echo "missing:$missing (tools/setup.sh installs them)"
  if [ "${CI:-}" = "true" ]; then echo "FAIL the browser test cannot run in CI"; exit 1; fi
  exit 77
fi
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }

cd "$src/scenes"
"$sp" run imitation.sps -q -o "$tmp/imitation" --set experiment.duration=4s > "$tmp/run.txt" 2>&1
check "the short imitation run exits 0" "[ $? -eq 0 ]"
cat > "$tmp/sweep.sps" <<SPS
param k_h = 30 /s
param k_r = 40 /s
param k_w = 100 /s
param omega_fast = 12.5 rad/s
import "$src/scenes/imitation_setup.sps"
experiment short_sweep {
  duration = 1 s
  record_every = 10 ms
  record = [pg.phase, err.error, robot.base.height, robot.r_knee.angle, handover.y]
  # the k_h = 1000 point falls at 0.6 s (its E_mean window cut there)
  fall when robot.base.height < 0.5 m || (t > 0.6 s && k_h > 500 /s)
  metric E_mean = mean(err.error) from 0.2 s
  metric height = min(robot.base.height)
  metric late = mean(err.error) from 5 s
  sweep k_h in [10, 100, 1000] /s
}
SPS
"$sp" run "$tmp/sweep.sps" -q -o "$tmp/sweep" > "$tmp/sweep.txt" 2>&1
check "the short sweep exits 0" "[ $? -eq 0 ]"
"$sp" run "$src/tests/report/two_body.sps" -q -o "$tmp/two" --set experiment.duration=2s > "$tmp/two.txt" 2>&1
check "the short two-body run exits 0" "[ $? -eq 0 ]"
"$sp" report "$tmp/two" > "$tmp/r3.txt" 2>&1
check "report of the two-body run exits 0" "[ $? -eq 0 ] && [ -s '$tmp/two/report.html' ]"
"$sp" report "$tmp/imitation" > "$tmp/r1.txt" 2>&1
check "report of the run exits 0" "[ $? -eq 0 ] && [ -s '$tmp/imitation/report.html' ]"
"$sp" report "$tmp/sweep" > "$tmp/r2.txt" 2>&1
check "report of the sweep exits 0 and writes each point's report" \
  "[ $? -eq 0 ] && [ -s '$tmp/sweep/report.html' ] && [ \$(ls '$tmp'/sweep/*/report.html | wc -l) -eq 3 ]"
# The pages of issue 26's defects, in $tmp/extra:
x="$tmp/extra"; mkdir -p "$x"
# a run that falls at 1.2345 s, after its last recorded row (1.23 s), with 13 events crowded
# into its manifest (as many as scenes/assist_fig12a.sps has), three of them after the fall
cat > "$tmp/fall.sps" <<SPS
param k_h = 30 /s
param k_r = 40 /s
param k_w = 100 /s
param omega_fast = 12.5 rad/s
import "$src/scenes/imitation_setup.sps"
experiment short_fall {
  duration = 2 s
  record_every = 10 ms
  record = [pg.phase, observed.phase, observed.style, err.error, robot.base.height, robot.pelvis.pos, robot.l_foot.pos,
            robot.r_foot.pos, robot.l_knee.pos, robot.r_knee.pos, robot.l_hip_pitch.pos, robot.r_hip_pitch.pos, robot.head.pos]
  fall when robot.base.height < 0.5 m || (t > 1.234 s && k_h > 20 /s)
  metric E_cut = mean(err.error) from 0.2 s to 1.8 s
  metric E_late = mean(err.error) from 1.5 s
}
SPS
"$sp" run "$tmp/fall.sps" -q -o "$x/fall" > "$tmp/fall.txt" 2>&1
check "the falling run exits 0" "[ $? -eq 0 ] && grep -q '\"outcome\": \"fell\"' '$x/fall/manifest.json'"
node -e '
  const fs = require("fs"), f = process.argv[1], m = JSON.parse(fs.readFileSync(f));
  m.report.events = [0.3, 0.31, 0.32, 0.5, 0.52, 0.55, 0.8, 0.81, 1.0, 1.2, 1.3, 1.5, 1.9].map((t, i) => ({t, label: `node_${i}.switch_at[${i}]`}));
  fs.writeFileSync(f, JSON.stringify(m));' "$x/fall/manifest.json"
# the 4 s imitation's data cut at a row boundary (the manifest says 401 rows), cut inside a row,
# without its manifest, marked interrupted (complete: false with a stop reason) and unfinished
for d in trunc cut nomanifest interrupted unfinished; do cp -r "$tmp/imitation" "$x/$d"; rm -f "$x/$d/report.html"; done
head -n 201 "$tmp/imitation/signals.csv" > "$x/trunc/signals.csv"
head -c 300000 "$tmp/imitation/signals.csv" > "$x/cut/signals.csv"
rm "$x/nomanifest/manifest.json"
node -e '
  const fs = require("fs"), f = process.argv[1], m = JSON.parse(fs.readFileSync(f));
  Object.assign(m, {outcome: "error", complete: false, stopped_at: 2.5, outcome_text: "interrupted at 2.5 s", stop_reason: "interrupted (stop requested, e.g. SIGTERM)"});
  fs.writeFileSync(f, JSON.stringify(m));' "$x/interrupted/manifest.json"
# a manifest written while the run goes on (streaming recorder): complete false, no outcome yet
node -e '
  const fs = require("fs"), f = process.argv[1], m = JSON.parse(fs.readFileSync(f));
  for (const k of ["outcome", "outcome_text", "stopped_at"]) delete m[k];
  m.complete = false;
  fs.writeFileSync(f, JSON.stringify(m));' "$x/unfinished/manifest.json"
# the walking user and exoskeleton with the cuffed links' orientations recorded
(cd "$src/tests/report" && "$sp" run cuff_walk.sps -q -o "$x/cuff" > "$tmp/cuff.txt" 2>&1)
check "the cuff walk exits 0" "[ $? -eq 0 ]"
# the 60 s two-body page of scenes/assist_fig12a.sps (its size, decimated charts)
(cd "$src/scenes" && "$sp" run assist_fig12a.sps -q -o "$x/assist" > "$tmp/assist.txt" 2>&1)
check "the 60 s assist_fig12a run exits 0" "[ $? -eq 0 ]"
for d in fall trunc cut nomanifest interrupted unfinished cuff assist; do
  "$sp" report "$x/$d" > "$tmp/report_$d.txt" 2>&1
  check "report of $d exits 0" "[ $? -eq 0 ] && [ -s '$x/$d/report.html' ]"
done
"$sp" report "$tmp/imitation" "$x/fall" -o "$x/compare.html" > "$tmp/compare.txt" 2>&1
check "report A B writes one page overlaying both" "[ $? -eq 0 ] && [ -s '$x/compare.html' ]"
"$sp" report "$tmp/imitation" "$tmp/sweep" > "$tmp/compare_sweep.txt" 2>&1
check "report A SWEEP is refused (exit 2)" "[ $? -eq 2 ]"
[ "$fail" -eq 0 ] || { cat "$tmp"/*.txt; exit 1; }
size=$(stat -c %s "$tmp/imitation/report.html")
echo "imitation report (4 s): $size bytes"
SP_EXTRA="$x" node "$src/tests/report/check_report.mjs" "$src" "$tmp/imitation/report.html" "$tmp/sweep/report.html" "$tmp/two/report.html" $shots || fail=1
exit $fail
