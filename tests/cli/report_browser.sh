#!/usr/bin/env bash
# The HTML reports in a real browser: a short imitation run (scenes/imitation.sps, 4 s), a short
# sweep over k_h (3 points of 1 s) and two bodies with cuffs (tests/report/two_body.sps, 2 s), each reported and opened
# in headless Chromium (Debian's /usr/bin/chromium, driven by playwright-core from
# engine/io/report/node_modules, both installed by tools/setup.sh). tests/report/check_report.mjs
# checks: no console errors, every declared figure drew, zoom changes the x range, the replay
# advances. Under CI=true a missing browser or driver is a failure, elsewhere a skip (77).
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
  fall when robot.base.height < 0.5 m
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
[ "$fail" -eq 0 ] || { cat "$tmp"/*.txt; exit 1; }
size=$(stat -c %s "$tmp/imitation/report.html")
echo "imitation report (4 s): $size bytes"
node "$src/tests/report/check_report.mjs" "$src" "$tmp/imitation/report.html" "$tmp/sweep/report.html" "$tmp/two/report.html" $shots || fail=1
exit $fail
