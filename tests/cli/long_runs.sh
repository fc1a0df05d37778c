#!/usr/bin/env bash
# Long runs that lose nothing (docs/long-runs.md): rows streamed to signals.csv as the run goes
# (the manifest says "running", complete: false, until the end); SIGTERM, SIGINT and SIGHUP stop
# a single run at the end of a step with its rows, metrics over the windows reached and a manifest
# saying "interrupted at t by signal N" (exit 128+N); kill -9 leaves the rows readable up to the
# last flushed chunk and `status` / `report` say the run is incomplete; memory does not grow with
# the duration; --format hdf5 writes signals.h5 that Debian's h5py reads back with the CSV's values.
# Usage: long_runs.sh <stylephase> <source-dir>
set -u
sp="$1"; src="$2"
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2> /dev/null; done; rm -rf "$tmp"; }
trap cleanup EXIT
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
cd "$tmp"
py=/usr/bin/python3   # Debian's, with python3-h5py (tools/setup.sh)

cat > p.sps <<'SPS'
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
  duration = 3000 s
  record_every = 10 ms
  record = [pendulum.arm.angle, pendulum.arm.velocity]
  metric peak = max(pendulum.arm.angle)
  metric early = mean(pendulum.arm.angle) to 0.5 s
  metric late = mean(pendulum.arm.angle) from 2900 s
}
SPS
# The first 20 s in one uninterrupted run: every row of an interrupted run is one of these.
"$sp" run p.sps -o ref -q --set experiment.duration=20s
check "reference run exits 0" "[ $? -eq 0 ] && grep -q '\"complete\": true' ref/manifest.json"
rows() { [ -f "$1" ] && echo $(( $(wc -l < "$1") - 1 )) || echo 0; }
wait_rows() {  # until $1 has at least $2 rows (or 60 s)
  for _ in $(seq 600); do [ "$(rows "$1")" -ge "$2" ] && return 0; sleep 0.1; done
  return 1
}
prefix_of_ref() {  # the complete lines of $1 are the first lines of ref/signals.csv (or it starts them)
  local n; n=$(grep -c '' "$1")
  [ -n "$(tail -c1 "$1")" ] && n=$((n - 1))   # a line cut off by kill -9 is not compared
  local m; m=$(wc -l < ref/signals.csv); [ "$n" -gt "$m" ] && n=$m
  [ "$n" -gt 1 ] && cmp -s <(head -n "$n" "$1") <(head -n "$n" ref/signals.csv)
}

# ---- the rows reach the disk while the run goes on; the manifest says it is not complete
"$sp" run p.sps -o live -q > live.out 2>&1 &
pid=$!; pids+=($pid)
wait_rows live/signals.csv 200
r1=$(rows live/signals.csv)
check "rows are on disk while the run goes on (streamed)" "[ $r1 -ge 200 ] && kill -0 $pid"
check "... and the manifest says running, complete: false" \
  "grep -q '\"outcome\": \"running\"' live/manifest.json && grep -q '\"complete\": false' live/manifest.json"
check "... with no metrics.json of the run yet" "[ ! -e live/metrics.json ]"
sleep 1.5
check "the manifest's progress moves (rows written, simulated time)" \
  "$py -c 'import json,sys; p=json.load(open(\"live/manifest.json\"))[\"progress\"]; sys.exit(0 if p[\"rows\"] > 0 and p[\"t\"] > 0 else 1)'"
"$sp" status live > st_live.txt 2>&1; rc=$?
check "status: running, exit 1" "[ $rc -eq 1 ] && grep -q '^  running' st_live.txt"
"$sp" run p.sps -o live -q > second.txt 2>&1; rc=$?
check "a second run into the same directory is refused while the first runs" "[ $rc -eq 1 ] && grep -q 'being written by another run' second.txt"

# ---- SIGTERM: stop at the end of a step, write everything, exit 143
kill -TERM $pid
wait $pid; rc=$?
check "SIGTERM: exit 143" "[ $rc -eq 143 ]"
check "SIGTERM: says so on stderr" "grep -q 'interrupted at .* by signal 15' live.out"
check "SIGTERM: manifest complete: false, outcome interrupted, 'interrupted at t by signal 15'" \
  "grep -q '\"complete\": false' live/manifest.json && grep -q '\"outcome\": \"interrupted\"' live/manifest.json && grep -q '\"outcome_text\": \"interrupted at [0-9.]* s by signal 15\"' live/manifest.json"
$py - live > term.txt 2>&1 << 'PY'
import json, sys
d = sys.argv[1]
m = json.load(open(d + "/manifest.json"))
met = json.load(open(d + "/metrics.json"))
lines = open(d + "/signals.csv").read().splitlines()
assert lines[0] == "t,pendulum.arm.angle,pendulum.arm.velocity[0]" or lines[0].startswith("t,pendulum.arm.angle"), lines[0]
rows = len(lines) - 1
assert m["recorded_rows"] == rows, (m["recorded_rows"], rows)
last_t = float(lines[-1].split(",")[0])
# at most one record interval between the last row and the stop
assert 0 <= m["stopped_at"] - last_t <= 0.01 + 1e-9, (m["stopped_at"], last_t)
assert m["stop_signal"] == 15
w = m["metric_windows"]
assert w["peak"]["window"] == "partial" and w["early"]["window"] == "complete" and w["late"]["window"] == "not_reached", w
assert met["peak"] is not None and met["early"] is not None and met["late"] is None, met
print("term ok", rows, last_t)
PY
check "SIGTERM: every row written (manifest rows = file rows, last row <= 10 ms before the stop); metrics over the windows reached, marked partial / not_reached" "grep -q 'term ok' term.txt"
check "SIGTERM: the rows are those of an uninterrupted run" "prefix_of_ref live/signals.csv"
check "SIGTERM: no temporary files left" "! ls -a live | grep -q tmp"
"$sp" status live > st_term.txt 2>&1; rc=$?
check "status: interrupted by signal 15, exit 1" "[ $rc -eq 1 ] && grep -q 'interrupted at .* by signal 15' st_term.txt"

for s in INT:130:2 HUP:129:1; do
  IFS=: read -r name code num <<< "$s"
  "$sp" run p.sps -o sig$name -q > sig$name.out 2>&1 &
  pid=$!; pids+=($pid)
  wait_rows sig$name/signals.csv 100
  kill -$name $pid
  wait $pid; rc=$?
  check "SIG$name: exit $code, manifest 'interrupted ... by signal $num', rows kept" \
    "[ $rc -eq $code ] && grep -q 'by signal $num\"' sig$name/manifest.json && [ \$(rows sig$name/signals.csv) -ge 100 ] && [ -s sig$name/metrics.json ]"
done

# ---- kill -9: the rows up to the last flushed chunk stay readable; status and report say so
"$sp" run p.sps -o killed -q > killed.out 2>&1 &
pid=$!; pids+=($pid)
wait_rows killed/signals.csv 500
kill -KILL $pid
wait $pid 2> /dev/null; rc=$?
check "kill -9: the process died by SIGKILL" "[ $rc -eq 137 ]"
check "kill -9: the manifest still says running, complete: false" \
  "grep -q '\"outcome\": \"running\"' killed/manifest.json && grep -q '\"complete\": false' killed/manifest.json"
check "kill -9: the streamed rows are readable and are an uninterrupted run's" "[ \$(rows killed/signals.csv) -ge 500 ] && prefix_of_ref killed/signals.csv"
"$sp" status killed > st_kill.txt 2>&1; rc=$?
n_ok=$(grep -c '' killed/signals.csv)
check "status: killed, exit 1, rows readable counted" \
  "[ $rc -eq 1 ] && grep -q '^  killed' st_kill.txt && grep -q 'rows readable' st_kill.txt"
if "$sp" report killed > rep.txt 2>&1; then
  check "report: the page says the run is incomplete" "grep -q 'incomplete: the run had reached' killed/report.html"
else
  # the report refuses only when its JavaScript libraries are not installed (tools/setup.sh)
  check "report: refuses only for want of its libraries" "grep -q 'node_modules\|libraries' rep.txt"
fi

# ---- checkpoints: kill -9 or SIGTERM, then `run --resume DIR`: files identical to an uninterrupted run
"$sp" run p.sps -o ck_full -q --set experiment.duration=120s --checkpoint-every 5
for how in KILL TERM; do
  "$sp" run p.sps -o ck_$how -q --set experiment.duration=120s --checkpoint-every 5 > ck_$how.out 2>&1 &
  pid=$!; pids+=($pid)
  wait_rows ck_$how/signals.csv 1000
  kill -$how $pid; wait $pid 2> /dev/null
  check "$how with checkpoints: stopped before the end, a checkpoint left" "[ -s ck_$how/checkpoint.bin ] && ! grep -q '\"complete\": true' ck_$how/manifest.json"
  "$sp" run --resume ck_$how > ck_$how.resume 2>&1; rc=$?
  check "$how: --resume exits 0 and says where it resumed" "[ $rc -eq 0 ] && grep -q 'resuming ck_$how at' ck_$how.resume"
  check "$how: resumed signals.csv and metrics.json identical to the uninterrupted run's" \
    "cmp -s ck_full/signals.csv ck_$how/signals.csv && cmp -s ck_full/metrics.json ck_$how/metrics.json && grep -q '\"complete\": true' ck_$how/manifest.json"
  check "$how: the finished run keeps no checkpoint" "[ ! -e ck_$how/checkpoint.bin ]"
done
"$sp" run --resume ck_full > nock.txt 2>&1; rc=$?
check "--resume without a checkpoint exits 1 saying so" "[ $rc -eq 1 ] && grep -q 'nothing to resume' nock.txt"
"$sp" run p.sps -o ck_changed -q --checkpoint-every 5 > /dev/null 2>&1 &
pid=$!; pids+=($pid)
wait_rows ck_changed/signals.csv 1000; kill -KILL $pid; wait $pid 2> /dev/null
cp p.sps p.orig; sed -i 's/amp = 10 deg/amp = 11 deg/' p.sps
"$sp" run --resume ck_changed > changed.txt 2>&1; rc=$?
mv p.orig p.sps
check "--resume refuses a scene changed since the checkpoint" "[ $rc -eq 1 ] && grep -q 'changed since it was saved' changed.txt"
# the walking humanoid (contacts, PD servos, the oscillator network), killed and resumed
if [ -f "$src/scenes/walk.sps" ]; then
  (cd "$src/scenes" && "$sp" run walk.sps -o "$tmp/w_full" -q --set experiment.duration=40s --checkpoint-every 1)
  (cd "$src/scenes" && exec "$sp" run walk.sps -o "$tmp/w_kill" -q --set experiment.duration=40s --checkpoint-every 1) &
  pid=$!; pids+=($pid)
  wait_rows w_kill/signals.csv 300
  kill -KILL $pid; wait $pid 2> /dev/null
  (cd "$src/scenes" && "$sp" run --resume "$tmp/w_kill" -q); rc=$?
  check "walk.sps: kill -9, --resume: signals.csv and metrics.json identical to the uninterrupted run's" \
    "[ $rc -eq 0 ] && cmp -s w_full/signals.csv w_kill/signals.csv && cmp -s w_full/metrics.json w_kill/metrics.json"
fi

# ---- memory does not grow with the duration (every step recorded: 10 k vs 200 k rows; a recorder
# holding its rows, as before streaming, took 21.3 MB for 10 s and 30.0 MB for 200 s)
peak_kb() { $py -c 'import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, check=True)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' "$@"; }
if ldd "$sp" 2> /dev/null | grep -q 'libasan'; then
  echo "skip the memory check: an ASan build (its quarantine keeps freed chunks resident)"
else
  short=$(peak_kb "$sp" run p.sps -o m1 -q --set experiment.duration=10s --set experiment.record_every=1ms)
  long=$(peak_kb "$sp" run p.sps -o m2 -q --set experiment.duration=200s --set experiment.record_every=1ms)
  echo "peak RSS: 10 s (10 k rows) $short kB, 200 s (200 k rows) $long kB"
  check "peak memory of 200 s within 10 % (+1 MB) of 10 s" "[ $long -le \$(( short * 11 / 10 + 1024 )) ]"
  check "... and the long run wrote all its rows" "[ \$(rows m2/signals.csv) -eq 200001 ]"
  if "$sp" run p.sps -o hm0 -q --set experiment.duration=1s --format hdf5 > /dev/null 2>&1; then
    # 2 k against 20 k chunks of each dataset (the 1.8 format's chunk B-trees grew by 8 MB here)
    short=$(peak_kb "$sp" run p.sps -o hm1 -q --set experiment.duration=100s --format hdf5 --flush-every 0.05)
    long=$(peak_kb "$sp" run p.sps -o hm2 -q --set experiment.duration=1000s --format hdf5 --flush-every 0.05)
    echo "peak RSS, hdf5: 100 s (2 k chunks) $short kB, 1000 s (20 k chunks) $long kB"
    check "hdf5: peak memory of 1000 s within 10 % (+1 MB) of 100 s" "[ $long -le \$(( short * 11 / 10 + 1024 )) ]"
  fi
fi

# ---- HDF5: signals.h5 with the CSV's values, names and units; byte-identical for the same run
if "$sp" run p.sps -o h5a -q --set experiment.duration=30s --format hdf5 > h5.txt 2>&1; then
  "$sp" run p.sps -o h5b -q --set experiment.duration=30s --format hdf5
  "$sp" run p.sps -o c30 -q --set experiment.duration=30s
  check "hdf5: writes signals.h5 (no signals.csv), manifest names it" \
    "[ -s h5a/signals.h5 ] && [ ! -e h5a/signals.csv ] && grep -q '\"signals_file\": \"signals.h5\"' h5a/manifest.json"
  check "hdf5: same run -> byte-identical signals.h5 and metrics.json" "cmp -s h5a/signals.h5 h5b/signals.h5 && cmp -s h5a/metrics.json c30/metrics.json"
  $py - h5a/signals.h5 c30/signals.csv > h5check.txt 2>&1 << 'PY'
import csv, sys
import h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
rows = list(csv.reader(open(sys.argv[2])))
head, data = rows[0], np.array(rows[1:], dtype=float)
assert list(f.attrs["columns"]) == head, (list(f.attrs["columns"]), head)
assert f["t"].attrs["units"] == "s"
assert np.array_equal(f["t"][:], data[:, 0])
n = 0
for name, ds in f.items():
    if name == "t":
        continue
    for j, col in enumerate(ds.attrs["columns"]):   # a group's dataset: columns x rows
        assert np.array_equal(ds[j, :], data[:, head.index(col)]), col
        n += 1
    assert len(ds.attrs["units"]) == ds.shape[0]
assert n == len(head) - 1, n
assert dict(zip(f["pendulum"].attrs["columns"], f["pendulum"].attrs["units"]))["pendulum.arm.angle"] == "rad"
print("h5 ok", len(data), "rows")
PY
  check "hdf5: h5py reads every column bit-equal to the CSV, with names and units" "grep -q 'h5 ok' h5check.txt"
  echo "sizes: signals.csv $(stat -c %s c30/signals.csv) B, signals.h5 $(stat -c %s h5a/signals.h5) B"
  "$sp" run p.sps -o h5term -q --format hdf5 > /dev/null 2>&1 &
  pid=$!; pids+=($pid)
  sleep 2
  kill -TERM $pid; wait $pid; rc=$?
  check "hdf5 + SIGTERM: exit 143, h5py reads the rows up to the stop" \
    "[ $rc -eq 143 ] && $py -c 'import h5py,json; f=h5py.File(\"h5term/signals.h5\"); m=json.load(open(\"h5term/manifest.json\")); assert f[\"t\"].shape[0] == m[\"recorded_rows\"] > 0'"
  "$sp" run p.sps -o h5kill -q --format hdf5 > /dev/null 2>&1 &
  pid=$!; pids+=($pid)
  for _ in $(seq 100); do grep -q '"rows": [1-9]' h5kill/manifest.json 2> /dev/null && break; sleep 0.1; done
  "$sp" status h5kill > st_h5live.txt 2>&1
  check "hdf5: status of a running run counts the rows of signals.h5 (SWMR)" "grep -q 'signals.h5: [1-9][0-9]* rows readable' st_h5live.txt"
  kill -KILL $pid; wait $pid 2> /dev/null
  check "hdf5 + kill -9: h5py reads the flushed rows (swmr=True), every group as long as t" \
    "$py -c 'import h5py; f=h5py.File(\"h5kill/signals.h5\", \"r\", swmr=True); n=f[\"t\"].shape[0]; assert n > 0 and f[\"pendulum\"].shape[1] == n, n'"
  n_h5=$($py -c 'import h5py; print(h5py.File("h5term/signals.h5")["t"].shape[0])')
  "$sp" status h5term > st_h5.txt 2>&1
  check "hdf5: status counts the rows of signals.h5" "grep -q \"signals.h5: $n_h5 rows readable\" st_h5.txt"
else
  cat h5.txt
  if grep -q 'built without HDF5' h5.txt && [ "${CI:-}" != "true" ]; then echo "skip hdf5 checks: this build has no HDF5"
  else check "--format hdf5 runs" "false"; fi
fi

[ $fail -eq 0 ] && echo "all long-run checks passed"
exit $fail
