#!/usr/bin/env bash
# `stylephase run` end to end: exit codes, run directory contents, identical output for the
# same scene and seed, sweeps that resume, failures reported with their location.
# Usage: run_basics.sh <stylephase> <source-dir>
set -u
sp="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }

cat > "$tmp/p.sps" <<'SPS'
world { gravity = [0, 0, -9.81] m/s^2 }
ground { model = none }
param amp = 10 deg
body pendulum {
  fixed_base = true
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link arm {
    parent = support
    joint = revolute { axis = [0, 1, 0]; initial = amp }
    shape = capsule(radius = 0.02 m, length = 1 m)
    shape_offset = [0, 0, -0.5] m
    mass = 1 kg
  }
}
experiment e {
  duration = 0.5 s
  record_every = 10 ms
  record = [pendulum.arm.angle]
  metric peak = max(pendulum.arm.angle)
}
SPS

"$sp" run "$tmp/p.sps" -o "$tmp/a" > "$tmp/out.txt" 2>&1; rc=$?
check "run exits 0" "[ $rc -eq 0 ]"
check "run prints the outcome" "grep -q completed '$tmp/out.txt'"
for f in signals.csv manifest.json metrics.json; do check "writes $f" "[ -s '$tmp/a/$f' ]"; done
check "header names the columns" "head -1 '$tmp/a/signals.csv' | grep -qx 't,pendulum.arm.angle'"
check "51 rows + header" "[ \$(wc -l < '$tmp/a/signals.csv') -eq 52 ]"
check "manifest says complete" "grep -q '\"complete\": true' '$tmp/a/manifest.json'"
check "manifest hashes the scene" "grep -q \$(sha256sum '$tmp/p.sps' | cut -c1-64) '$tmp/a/manifest.json'"
check "no temporary files left" "! ls '$tmp/a' | grep -q tmp"

"$sp" run "$tmp/p.sps" -o "$tmp/b" > /dev/null 2>&1
check "same scene -> identical signals.csv" "cmp -s '$tmp/a/signals.csv' '$tmp/b/signals.csv'"
check "same scene -> identical metrics.json" "cmp -s '$tmp/a/metrics.json' '$tmp/b/metrics.json'"

"$sp" run "$tmp/p.sps" -o "$tmp/c" --set amp=20deg > /dev/null 2>&1; rc=$?
check "--set runs" "[ $rc -eq 0 ]"
check "--set changes the result" "! cmp -s '$tmp/a/signals.csv' '$tmp/c/signals.csv'"
check "--set is in the manifest" "grep -q 'amp' '$tmp/c/manifest.json'"

"$sp" run "$tmp/p.sps" -o "$tmp/d" --set amp=20kg > "$tmp/err.txt" 2>&1; rc=$?
check "--set with a wrong unit exits 1" "[ $rc -eq 1 ]"
check "--set with a wrong unit writes nothing" "[ ! -e '$tmp/d/manifest.json' ]"

"$sp" run "$tmp/missing.sps" > "$tmp/err.txt" 2>&1; rc=$?
check "missing file exits 1" "[ $rc -eq 1 ]"
check "missing file is named" "grep -q 'missing.sps' '$tmp/err.txt'"

"$sp" run > /dev/null 2>&1; rc=$?
check "usage error exits 2" "[ $rc -eq 2 ]"

# A sweep runs every point, and a second invocation skips the completed ones.
sed 's/metric peak = max(pendulum.arm.angle)/metric peak = max(pendulum.arm.angle)\n  sweep amp in [5, 10, 15] deg/' "$tmp/p.sps" > "$tmp/s.sps"
"$sp" run "$tmp/s.sps" -o "$tmp/sw" > "$tmp/sw.txt" 2>&1; rc=$?
check "sweep exits 0" "[ $rc -eq 0 ]"
check "sweep writes sweep.json" "[ -s '$tmp/sw/sweep.json' ]"
check "sweep runs 3 points" "[ \$(ls -d '$tmp'/sw/*/ | wc -l) -eq 3 ]"
"$sp" run "$tmp/s.sps" -o "$tmp/sw" > "$tmp/sw2.txt" 2>&1
check "re-running a finished sweep skips every point" "grep -q '3 reused' '$tmp/sw2.txt'"
check "a skipped point keeps its metrics in sweep.json" "grep -q '\"peak\"' '$tmp/sw/sweep.json'"

# Job arrays: --list-points names the grid; --point K runs one point (no sweep.json); a last run
# without --point collects them, skipping the points the array tasks completed.
"$sp" run "$tmp/s.sps" -o "$tmp/arr" --list-points > "$tmp/lp.txt" 2>&1; rc=$?
check "--list-points exits 0 and prints 3 points" "[ $rc -eq 0 ] && [ \$(wc -l < '$tmp/lp.txt') -eq 3 ] && grep -q '^1	amp=10 deg' '$tmp/lp.txt'"
"$sp" run "$tmp/s.sps" -o "$tmp/arr" --point 2 -q; rc=$?
check "--point 2 runs one point only" "[ $rc -eq 0 ] && [ \$(ls -d '$tmp'/arr/*/ | wc -l) -eq 1 ] && [ ! -e '$tmp/arr/sweep.json' ]"
check "--point 2 is the third value" "grep -q 'amp=15' '$tmp/arr/'*/manifest.json"
"$sp" run "$tmp/s.sps" -o "$tmp/arr" --point 3 -q 2> "$tmp/p3.txt"; rc=$?
check "--point out of range exits 2 naming the size" "[ $rc -eq 2 ] && grep -q 'has 3 points' '$tmp/p3.txt'"
"$sp" run "$tmp/s.sps" -o "$tmp/arr" > "$tmp/arr.txt"; rc=$?
check "the full run says it reused one point" "grep -q '1 reused' '$tmp/arr.txt'"
check "a last full run reuses the array's point" "[ $rc -eq 0 ] && [ \$(grep -c '\"outcome\": \"completed\"' '$tmp/arr/sweep.json') -eq 3 ] && [ \$(ls -d '$tmp'/arr/*/ | wc -l) -eq 3 ]"
"$sp" run "$tmp/p.sps" -o "$tmp/np" --point 0 -q 2> "$tmp/np.txt"; rc=$?
check "--point without a sweep exits 2" "[ $rc -eq 2 ] && grep -q 'has no sweep' '$tmp/np.txt'"

# A fall is a clean outcome (exit 0) and says when.
sed 's/metric peak = max(pendulum.arm.angle)/fall when pendulum.arm.angle < 0 rad/' "$tmp/p.sps" > "$tmp/f.sps"
"$sp" run "$tmp/f.sps" -o "$tmp/f" > "$tmp/f.txt" 2>&1; rc=$?
check "fall exits 0" "[ $rc -eq 0 ]"
check "fall is reported" "grep -q 'fell at' '$tmp/f.txt'"
check "manifest says fell" "grep -q '\"outcome\": \"fell\"' '$tmp/f/manifest.json'"

"$sp" report "$tmp/a" > /dev/null 2>&1; rc=$?
check "report exits 0" "[ $rc -eq 0 ]"
check "report is self-contained HTML" "grep -q '<canvas\\|getContext' '$tmp/a/report.html' && ! grep -q 'src=\"http' '$tmp/a/report.html'"

# An input is never overwritten: a scene file named signals.csv inside the output directory.
mkdir -p "$tmp/inplace"
cp "$tmp/p.sps" "$tmp/inplace/signals.csv"
"$sp" run "$tmp/inplace/signals.csv" -o "$tmp/inplace" > "$tmp/inplace.txt" 2>&1; rc=$?
check "a run that would overwrite its scene exits 1" "[ $rc -eq 1 ]"
check "it says which input" "grep -q 'refusing to overwrite an input of the run: .*signals.csv' '$tmp/inplace.txt'"
check "the scene is unchanged" "cmp -s '$tmp/p.sps' '$tmp/inplace/signals.csv'"
check "no manifest was written" "[ ! -f '$tmp/inplace/manifest.json' ]"

[ $fail -eq 0 ] && echo "all run checks passed"
exit $fail
