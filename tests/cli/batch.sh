#!/usr/bin/env bash
# Sweeps as a lab runs them (docs/batch.md): the records (sweep.json / sweep.csv) with every
# point's outcome, identical whether serial, -j, resumed, collected or run by two processes at
# once; reuse only with the same inputs; --force; --sweep; every point checked before running;
# an unwritable output found first; kill -9 and SIGTERM in the middle of a parallel sweep, then
# the same command: every point exactly once, completed points untouched.
# Usage: batch.sh <stylephase> <source-dir>
set -u
sp="$1"; src="$2"
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2> /dev/null; done; rm -rf "$tmp"; }
trap cleanup EXIT
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
cp "$src/tests/cli/batch_pendulum.sps" "$tmp/p.sps"
cd "$tmp"
same_points() {  # every point directory of $1 has the same metrics.json and signals.csv as in $2
  local d ok=0
  for d in "$2"/*/; do
    cmp -s "$d/metrics.json" "$1/$(basename "$d")/metrics.json" && cmp -s "$d/signals.csv" "$1/$(basename "$d")/signals.csv" || ok=1
  done
  return $ok
}
same_records() { cmp -s "$1/sweep.json" "$2/sweep.json" && cmp -s "$1/sweep.csv" "$2/sweep.csv" && same_points "$1" "$2"; }
mtimes() { for d in "$@"; do stat -c '%n %Y.%y' "$d"/metrics.json "$d"/signals.csv "$d"/manifest.json "$d"/point.json; done; }

# ---- records of a serial sweep: 2 points complete, the largest amplitude falls
"$sp" run p.sps -o ser > ser.txt 2>&1; rc=$?
check "serial sweep exits 0 (completed and fell are results)" "[ $rc -eq 0 ]"
check "progress lines in the log" "grep -q '^\[1/3 ended, 1 done, 0 failed' ser.txt && grep -q '3 points: 2 completed, 1 fell' ser.txt"
check "progress: a failed point is counted failed, not done" "grep -q '^\[3/3 ended, 3 done, 0 failed' ser.txt"
check "sweep.csv header: point, swept value with its SI unit, outcome, complete, metrics" \
  "[ \"\$(head -1 ser/sweep.csv)\" = 'point,amp [1],outcome,complete,peak,low,late' ]"
check "sweep.csv: the fall is a complete 'fell' row; its undefined metric is empty" \
  "grep -q '^2,0.2617993877991494,fell,true,0.26[0-9]*,-0.2[0-9]*,\$' ser/sweep.csv"
python3 - ser/sweep.json > schema.txt 2>&1 << 'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert list(j) == ["scene", "scene_sha256", "swept", "points"], list(j)
assert j["scene"] == "p.sps" and len(j["scene_sha256"]) == 64 and j["swept"] == ["amp"]
for k, p in enumerate(j["points"]):
    assert list(p) == ["point", "dir", "params", "outcome", "complete", "error", "metrics"], list(p)
    assert p["point"] == k
    assert abs(p["params"]["amp"]["value"] - [5, 10, 15][k] * 3.141592653589793 / 180) < 1e-15
    assert p["params"]["amp"]["text"] == ["5 deg", "10 deg", "15 deg"][k]
    assert list(p["metrics"]) == ["peak", "low", "late"]
assert [p["outcome"] for p in j["points"]] == ["completed", "completed", "fell"]
assert all(p["complete"] and p["error"] is None for p in j["points"])
assert j["points"][2]["metrics"]["late"] is None and j["points"][0]["metrics"]["late"] is not None
print("schema ok")
PY
check "sweep.json schema: every point with params (SI value, text), outcome, complete, error, metrics" "grep -q 'schema ok' schema.txt"

sed -n '/^point,amp \[1\]/,/^```/p' "$src/docs/batch.md" | grep -v '^```' > doc.csv
check "docs/batch.md's sweep.csv example is this run's" "cmp -s doc.csv ser/sweep.csv"

"$sp" run p.sps -o par -j 2 -q; rc=$?
check "-j 2 gives byte-identical sweep.json, sweep.csv and point files" "[ $rc -eq 0 ] && same_records par ser"

m0=$(mtimes ser/*/)
"$sp" run p.sps -o ser > again.txt 2>&1
check "the same command again reuses every point and touches none" "grep -q '3 reused' again.txt && [ \"\$(mtimes ser/*/)\" = \"\$m0\" ]"
"$sp" run p.sps -o ser --sweep amp=5,10,15deg > again.txt 2>&1
check "--sweep equal to the scene's sweep is the same grid (all reused)" "grep -q '3 reused' again.txt"
"$sp" run p.sps -o ser --force -q
check "--force reruns every point (same bytes, new files)" "same_records ser par && [ \"\$(mtimes ser/*/)\" != \"\$m0\" ]"

# ---- resumed from single points, and --collect
"$sp" run p.sps -o res --point 1 -q
"$sp" run p.sps -o res --collect > col.txt 2>&1; rc=$?
check "--collect with points missing exits 1 and names them" "[ $rc -eq 1 ] && grep -q 'not done: points 0,2' col.txt"
check "--collect lists the missing points as missing, not run" \
  "[ \$(grep -c '\"outcome\": \"missing\"' res/sweep.json) -eq 2 ] && grep -q '\"error\": \"not run\"' res/sweep.json"
"$sp" run p.sps -o res -q; rc=$?
check "a resumed sweep has the serial sweep's records" "[ $rc -eq 0 ] && same_records res ser"
"$sp" status res > st.txt; rc=$?
check "status of a finished sweep: 3 done, exit 0" "[ $rc -eq 0 ] && grep -q 'done        3  (completed 2, fell 1' st.txt"
(cd / && "$sp" status "$tmp/res") > st_abs.txt 2>&1; rc=$?
check "status from another directory (cd / && status /abs/dir): absolute paths in batch.json" \
  "[ $rc -eq 0 ] && grep -q 'done        3  (completed 2, fell 1' st_abs.txt && grep -q '\"scene\": \"$tmp/p.sps\"' res/batch.json"
cp res/batch.json batch.json.new
python3 - res/batch.json << 'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["scene"] = "p.sps"; del j["scene_as_given"]
json.dump(j, open(sys.argv[1], "w"))
PY
"$sp" status res > st_old.txt 2>&1; rc=$?
check "... and an older batch.json with a relative scene is read as before (from its directory)" \
  "[ $rc -eq 0 ] && grep -q 'done        3  (completed 2, fell 1' st_old.txt"
cp batch.json.new res/batch.json

# ---- stale results are not reused
sed -i 's/duration = 2 s/duration = 1.5 s/' p.sps
"$sp" status res > st.txt; rc=$?
check "status after a scene edit: 3 stale, exit 1" "[ $rc -eq 1 ] && grep -q 'stale       3' st.txt"
"$sp" run p.sps -o res > stale.txt 2>&1
check "after a scene edit no point is reused" "grep -q '0 reused (same inputs), 3 to run' stale.txt && ! cmp -s res/sweep.csv ser/sweep.csv"
sed -i 's/duration = 1.5 s/duration = 2 s/' p.sps
"$sp" run p.sps -o res --set experiment.record_every=20ms > stale.txt 2>&1
check "another --set: no point is reused" "grep -q '0 reused' stale.txt"

# ---- checks before running
"$sp" run p.sps -o one --set amp=3deg > one.txt 2>&1; rc=$?
check "--set of a name the scene sweeps fixes it: one run" "[ $rc -eq 0 ] && [ -s one/manifest.json ] && [ ! -e one/sweep.json ]"
"$sp" run p.sps -o bad --set amp=3deg --sweep amp=1,2deg > bad.txt 2>&1; rc=$?
check "--set and --sweep of one name is a usage error" "[ $rc -eq 2 ] && grep -q \"give 'amp' one way only\" bad.txt"
"$sp" run p.sps -o bad --sweep amp=1,2,1deg > bad.txt 2>&1; rc=$?
check "a value listed twice is an error (two points, one directory)" "[ $rc -eq 2 ] && grep -q 'lists 1 deg twice' bad.txt"
sed 's/sweep amp in \[5, 10, 15\] deg/sweep experiment.step in [0.5 ms, 0 ms]/' p.sps > z.sps
"$sp" check z.sps > bad.txt 2>&1; rc=$?
check "check checks every sweep point and blames the sweep value in the scene" \
  "[ $rc -eq 1 ] && grep -q '^z.sps:25:[0-9]*: error: .step. must be positive' bad.txt && grep -q 'in sweep point 1 (experiment.step=0 ms)' bad.txt"
"$sp" run z.sps -o zz > bad.txt 2>&1; rc=$?
check "run refuses such a sweep before running any point" "[ $rc -eq 1 ] && [ ! -e zz ] && grep -q 'nothing was run' bad.txt"
"$sp" run p.sps -o bad --sweep amp=1,x > bad.txt 2>&1; rc=$?
check "a bad --sweep value is reported as coming from --sweep" "[ $rc -eq 1 ] && grep -q 'the value comes from --sweep amp' bad.txt"
echo > afile
"$sp" run p.sps -o afile/out > bad.txt 2>&1; rc=$?
check "an unwritable output is found before simulating" "[ $rc -eq 1 ] && grep -q 'cannot write the output directory' bad.txt && ! grep -q started bad.txt"
"$sp" run p.sps -o afile/out --no-sweep > bad.txt 2>&1; rc=$?
check "... also for a single run" "[ $rc -eq 1 ] && grep -q 'cannot write the output directory' bad.txt"

# ---- interruptions in the middle of a parallel sweep: longer points (about 0.5-1 s each)
long=(--set "experiment.duration=100 s" --sweep "amp=2,4,6,8deg")
"$sp" run p.sps -o lref "${long[@]}" -q
wait_completed() {  # until $2 points of $1 have a completed record (or 60 s)
  for _ in $(seq 1200); do
    [ "$(grep -l '"outcome": "completed"' "$1"/*/point.json 2> /dev/null | wc -l)" -ge "$2" ] && return 0
    sleep 0.05
  done
  return 1
}
done_points() { grep -ho '\] point [0-9]* ([^)]*): \(completed\|fell\)' "$@" | sed 's/^\] point \([0-9]*\).*/\1/' | sort; }

for how in KILL TERM; do
  d=int_$how
  "$sp" run p.sps -o $d "${long[@]}" -j 2 > $d.log1 2>&1 &
  pid=$!; pids+=($pid)
  wait_completed $d 1
  # a point's process running at the moment of the stop (between two points there may be none
  # for an instant: under load the check below failed on an empty list)
  kids=""
  for _ in $(seq 100); do kids=$(pgrep -P $pid | tr '\n' ' '); [ -n "$kids" ] && break; sleep 0.05; done
  kill -$how $pid
  wait $pid; rc=$?
  for k in $kids; do while kill -0 $k 2> /dev/null; do sleep 0.05; done; done
  n_before=$(grep -l '"outcome": "completed"' $d/*/point.json | wc -l)
  check "$how: stopped in the middle (1 to 3 of 4 points done)" "[ $n_before -ge 1 ] && [ $n_before -le 3 ] && [ -n \"$kids\" ]"
  if [ $how = TERM ]; then
    check "TERM: the sweep exits 143 and says so" "[ $rc -eq 143 ] && grep -q 'stopping' $d.log1"
    check "TERM: interrupted points are marked incomplete" \
      "grep -q '\"complete\": false' \$(grep -l 'interrupted at' $d/*/point.json | head -1 | xargs dirname)/manifest.json"
    check "TERM: sweep.json lists them as missing" "grep -q '\"outcome\": \"missing\"' $d/sweep.json"
  else
    check "KILL: the points' processes ended with their parent" "[ -n \"$kids\" ]"
  fi
  check "$how: no half-written file under a final name" "! ls -a $d/*/ | grep -q tmp"
  completed_dirs=$(grep -l '"outcome": "completed"' $d/*/point.json | xargs -n1 dirname | tr '\n' ' ')
  # the points finished before the stop, from their records: a SIGKILLed parent may not have
  # logged a point whose child had already written its record
  before=$(for f in $(grep -l '"outcome": "completed"' $d/*/point.json); do sed -n 's/^ *"point": \([0-9]*\),$/\1/p' "$f"; done | sort | tr '\n' ' ')
  m1=$(mtimes $completed_dirs)
  "$sp" run p.sps -o $d "${long[@]}" -j 2 > $d.log2 2>&1; rc=$?
  check "$how: the same command finishes the sweep" "[ $rc -eq 0 ] && grep -q \"$n_before reused\" $d.log2"
  check "$how: completed points untouched (same mtimes)" "[ \"\$(mtimes $completed_dirs)\" = \"\$m1\" ]"
  check "$how: every point run to the end exactly once" \
    "[ \"\$( (for p in $before; do echo \$p; done; done_points $d.log2) | sort | tr '\n' ' ')\" = '0 1 2 3 ' ]"
  check "$how: records identical to an uninterrupted serial run" "same_records $d lref"
done

# ---- a point's process killed by signal 9 (as by the OOM killer): its parent writes the record
k9=(--set "experiment.duration=1000 s" --sweep "amp=2,4,6,8deg")   # points of about 2 s
"$sp" run p.sps -o k9 "${k9[@]}" -j 2 > k9.log 2>&1 &
pid=$!; pids+=($pid)
kid=""
for _ in $(seq 600); do kid=$(pgrep -P $pid | head -1); [ -n "$kid" ] && break; sleep 0.05; done
sleep 0.3
kill -9 $kid
wait $pid; rc=$?
check "kill -9 of a point: the sweep runs the others, exits 1, counts it failed, not done" \
  "[ -n \"$kid\" ] && [ $rc -eq 1 ] && grep -q '^\[4/4 ended, 3 done, 1 failed' k9.log"
check "... its point.json, written by the parent, says how the process ended" \
  "[ \$(grep -l 'killed by signal 9' k9/*/point.json | wc -l) -eq 1 ]"
"$sp" status k9 > k9.st 2>&1; rc=$?
check "... status names it failed, killed by signal 9 (not 'not run')" \
  "[ $rc -eq 1 ] && grep -q '^  failed      1  point [0-9] (.*killed by signal 9' k9.st && ! grep -q 'not run' k9.st"
"$sp" run p.sps -o k9 "${k9[@]}" --collect > k9.col 2>&1
check "... collect lists it failed with that error" \
  "grep -q '\"outcome\": \"failed\"' k9/sweep.json && grep -q 'killed by signal 9' k9/sweep.json"
"$sp" run p.sps -o k9 "${k9[@]}" -j 2 > k9.log2 2>&1; rc=$?
check "... and the same command runs that point again" "[ $rc -eq 0 ] && grep -q '3 reused (same inputs), 1 to run' k9.log2"

# ---- two processes on one directory never run the same point
"$sp" run p.sps -o two "${long[@]}" > two.a 2>&1 &
pa=$!; pids+=($pa)
"$sp" run p.sps -o two "${long[@]}" > two.b 2>&1; rb=$?
wait $pa; ra=$?
check "two processes sharing a directory: each point run once" \
  "[ $ra -eq 0 ] && [ $rb -eq 0 ] && [ \"\$(done_points two.a two.b | tr '\n' ' ')\" = '0 1 2 3 ' ]"
check "... and both write the serial records" "same_records two lref"

[ $fail -eq 0 ] && echo "all batch checks passed"
exit $fail
