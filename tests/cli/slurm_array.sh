#!/usr/bin/env bash
# `stylephase submit --slurm` on a real single-node Slurm (Debian slurm-wlm and munge, installed
# by tools/setup.sh): this test writes a minimal slurm.conf, starts munged, slurmctld -D and
# slurmd -D (stopped by their PIDs at the end), submits a sweep, waits, and compares every
# point's metrics.json and sweep.json / sweep.csv with a serial run; cancels one task mid-run,
# resubmits what `status` names, checks nothing is lost or run twice; edits the scene and checks
# that no point is reused. Without Slurm it exits 77 (skipped), but under CI=true it fails.
# Usage: slurm_array.sh <stylephase> <source-dir>
set -u
sp="$1"; src="$2"
bindir=$(cd "$(dirname "$sp")" && pwd)
missing=""
for b in munged slurmctld slurmd sbatch squeue scancel sinfo setpriv python3; do
  command -v $b > /dev/null 2>&1 || [ -x /usr/sbin/$b ] || missing+=" $b"
done
if [ -n "$missing" ] || [ "$(id -u)" -ne 0 ]; then
  why="needs root and${missing:- } (tools/setup.sh installs slurm-wlm and munge)"
  [ -n "$missing" ] && why="missing:$missing (tools/setup.sh installs slurm-wlm and munge)"
  if [ "${CI:-}" = true ]; then echo "FAIL slurm: $why"; exit 1; fi
  echo "SKIP slurm: $why"; exit 77
fi
export PATH="$bindir:/usr/sbin:$PATH"   # the build's stylephase, as `status` prints it

tmp=$(mktemp -d)
chmod 755 "$tmp"
daemons=()
cleanup() {
  [ -n "${SLURM_CONF:-}" ] && scancel -u root > /dev/null 2>&1
  for p in "${daemons[@]}"; do kill "$p" 2> /dev/null; done
  for p in "${daemons[@]}"; do for _ in $(seq 100); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done; kill -9 "$p" 2> /dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
die() { echo "FAIL $1"; for f in "$tmp"/log/*; do echo "--- $f"; tail -20 "$f"; done; exit 1; }

# ---- a single-node Slurm in $tmp (ports picked at random, so two test runs do not meet)
mkdir -p "$tmp"/munge "$tmp"/state "$tmp"/spool "$tmp"/log "$tmp"/work
chown munge:munge "$tmp"/munge
chmod 755 "$tmp"/munge
setpriv --reuid=munge --regid=munge --init-groups munged -F --socket="$tmp/munge/sock" --pid-file="$tmp/munge/pid" \
  --seed-file="$tmp/munge/seed" --log-file="$tmp/munge/log" > "$tmp/log/munged.out" 2>&1 &
daemons+=($!)
for _ in $(seq 100); do [ -S "$tmp/munge/sock" ] && break; sleep 0.1; done
[ -S "$tmp/munge/sock" ] || die "munged did not start"
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
cat > "$tmp/slurm.conf" << CONF
ClusterName=sptest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/sock
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ReturnToService=2
KillWait=5
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -c -i > "$tmp/log/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D > "$tmp/log/slurmd.out" 2>&1 &
daemons+=($!)
for _ in $(seq 300); do sinfo -h -o %t 2> /dev/null | grep -q idle && break; sleep 0.1; done
sinfo -h -o %t 2> /dev/null | grep -q idle || die "the Slurm node did not become idle within 30 s"
echo "ok   Slurm started (munged, slurmctld, slurmd: PIDs ${daemons[*]})"

cd "$tmp/work"
cp "$src/tests/cli/batch_pendulum.sps" p.sps
args=(--set "experiment.duration=1200 s" --sweep "amp=2,4,6,8deg")   # 4 points of about 2 s (0.5 s at 300 s: too short to scancel one mid-run)
wait_jobs() {  # until squeue lists none of the jobs $1 (comma-separated), at most 120 s
  for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$1" 2> /dev/null)" ] && return 0
    sleep 0.2
  done
  return 1
}
job_of() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" arr/slurm/submit.json "$1"; }
completions() { cat "${1:-arr}"/slurm/task-*.log | grep -o '\] point [0-9]* ([^)]*): completed' | sed 's/\] point \([0-9]*\).*/\1/' | sort | tr '\n' ' '; }
same_as() {  # sweep records and every metrics.json of arr equal those of $1
  cmp -s arr/sweep.json "$1/sweep.json" && cmp -s arr/sweep.csv "$1/sweep.csv" || return 1
  for d in "$1"/*/; do cmp -s "$d/metrics.json" "arr/$(basename "$d")/metrics.json" || return 1; done
}

"$sp" run p.sps -o ser "${args[@]}" -q
check "serial reference run" "[ -s ser/sweep.json ] && [ \$(ls -d ser/*/ | wc -l) -eq 4 ]"

# ---- the array, with task 1 cancelled while its first point runs
"$sp" submit p.sps -o arr --slurm --per-task 2 "${args[@]}" > sub1.txt 2>&1; rc=$?
cat sub1.txt
check "submit: 2 tasks of 2 points and a collecting job" "[ $rc -eq 0 ] && grep -q 'tasks 0-1, 2 points each' sub1.txt"
A=$(job_of array_job); C=$(job_of collect_job)
check "the array script runs --array-task, the collecting job --collect after afterany" \
  "grep -q -- '--array-task --per-task 2' arr/slurm/array.sh && grep -q -- '--collect' arr/slurm/collect.sh && squeue -h -j $C -o %E | grep -q afterany:${A}"
check "task and collect logs are opened in append mode (a requeued task adds to its log)" \
  "grep -qx '#SBATCH --open-mode=append' arr/slurm/array.sh && grep -qx '#SBATCH --open-mode=append' arr/slurm/collect.sh"
for _ in $(seq 600); do grep -q 'point 2 (amp=6 deg): started' "arr/slurm/task-${A}_1.log" 2> /dev/null && break; sleep 0.05; done
scancel "${A}_1"
wait_jobs "$A,$C" || die "the first array did not end within 120 s"
check "the cancelled task's log shows how far it got" "grep -q 'point 2 (amp=6 deg): started' arr/slurm/task-${A}_1.log"
check "the collecting job wrote sweep.json with the cancelled points missing" \
  "[ \$(grep -c '\"outcome\": \"missing\"' arr/sweep.json) -ge 1 ] && grep -q 'not done: point' arr/slurm/collect-$C.log"
"$sp" status arr > st1.txt; rc=$?
cat st1.txt
check "status names task 1 to resubmit, and exits 1" "[ $rc -eq 1 ] && grep -qx 'tasks to resubmit: 1' st1.txt"

# ---- resubmit with the command status prints: only task 1 runs
cmd=$(sed -n 's/^  resubmit them with: //p' st1.txt)
eval "$cmd" > sub2.txt 2>&1; rc=$?
cat sub2.txt
check "the resubmission submits task 1 only" "[ $rc -eq 0 ] && grep -q '(tasks 1, 2 points each)' sub2.txt"
A2=$(job_of array_job); C2=$(job_of collect_job)
wait_jobs "$A2,$C2" || die "the resubmitted task did not end within 120 s"
check "nothing lost, nothing run twice: each point completed exactly once over all task logs" \
  "[ \"\$(completions)\" = '0 1 2 3 ' ]"
check "the array's sweep.json, sweep.csv and every metrics.json equal the serial run's" "same_as ser"
"$sp" status arr > st2.txt; rc=$?
check "status: 4 done, nothing to resubmit" "[ $rc -eq 0 ] && grep -qx 'tasks to resubmit: none' st2.txt"

# ---- submit again while the tasks are queued or running: nothing is submitted twice
"$sp" submit p.sps -o q --slurm --per-task 1 "${args[@]}" > q1.txt 2>&1; rc=$?
check "a 4-task array submitted" "[ $rc -eq 0 ] && grep -q '(tasks 0-3, 1 point each)' q1.txt"
QA=$(python3 -c "import json; print(json.load(open('q/slurm/submit.json'))['array_job'])")
QC=$(python3 -c "import json; print(json.load(open('q/slurm/submit.json'))['collect_job'])")
"$sp" status q > q.st 2>&1
"$sp" submit p.sps -o q --slurm --per-task 1 "${args[@]}" > q2.txt 2>&1; rc=$?
cat q2.txt
check "status while the tasks are queued: none to resubmit" "grep -qx 'tasks to resubmit: none' q.st"
check "submit while they are queued submits nothing" \
  "[ $rc -eq 0 ] && grep -q 'every point is done or queued; nothing to submit' q2.txt && [ \$(python3 -c \"import json; print(json.load(open('q/slurm/submit.json'))['array_job'])\") = $QA ]"
wait_jobs "$QA,$QC" || die "the queued array did not end within 120 s"
check "each point of it completed exactly once" \
  "[ \"\$(completions q)\" = '0 1 2 3 ' ]"
mkdir -p nosq
printf '#!/bin/sh\necho "squeue: error: Unable to contact slurm controller" >&2\nexit 1\n' > nosq/squeue
chmod +x nosq/squeue
PATH="$PWD/nosq:$PATH" "$sp" status q > q.st2 2>&1
check "without squeue the resubmit line says so" "grep -q '^tasks to resubmit: none (squeue did not answer' q.st2"

# ---- a scene edit: no point may be reused
sed -i 's/metric low = min(pendulum.arm.angle)/metric low = min(pendulum.arm.angle) from 0.5 s/' p.sps
"$sp" run p.sps -o ser2 "${args[@]}" -q
"$sp" submit p.sps -o arr --slurm --per-task 2 "${args[@]}" > sub3.txt 2>&1; rc=$?
check "after the edit every task is submitted again" "[ $rc -eq 0 ] && grep -q '(tasks 0-1, 2 points each)' sub3.txt"
A3=$(job_of array_job); C3=$(job_of collect_job)
wait_jobs "$A3,$C3" || die "the third array did not end within 120 s"
check "no stale point reused: every task ran its points" \
  "[ \$(cat arr/slurm/task-${A3}_*.log | grep -c '0 reused (same inputs), 2 to run') -eq 2 ]"
check "the records equal a serial run of the edited scene" "same_as ser2 && ! cmp -s ser/sweep.json ser2/sweep.json"

[ $fail -eq 0 ] && echo "all slurm checks passed"
exit $fail
