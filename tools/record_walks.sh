#!/usr/bin/env bash
# Records walks for replay by `recorded_pattern` nodes: runs each line of LIST ("NAME SCENE
# [k=v ...]": a scene under scenes/ and its --set overrides) and keeps, from its signals.csv,
# the columns t, the walker's phase, its joint targets (walker.pattern, the targets without
# balance feedback, when recorded; else walker.y) and the measured joint angles over [FROM, TO] s
# of the steady walk, as scenes/recordings/NAME.csv (9 significant digits: 1e-9 rad). A walk
# that falls is an error: only complete walks are kept.
# Usage: tools/record_walks.sh LIST [FROM TO] [stylephase binary]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
list=$1
from=${2:-30}
to=${3:-36}
bin=${4:-$root/build/stylephase}
out=$root/scenes/recordings
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
grep -v '^\s*#' "$list" | grep -v '^\s*$' | while read -r name scene sets; do
  args=()
  for s in $sets; do args+=(--set "$s"); done
  "$bin" run "$root/scenes/$scene" -q --no-sweep -o "$tmp/$name" "${args[@]}" >"$tmp/$name.log" 2>&1 || true
  if ! grep -q '"outcome": "completed"' "$tmp/$name/manifest.json" 2>/dev/null; then
    echo "record_walks: $name ($scene $sets) did not complete:" >&2
    cat "$tmp/$name.log" >&2
    exit 1
  fi
  python3 - "$tmp/$name/signals.csv" "$out/$name.csv.tmp" "$from" "$to" "$scene $sets" <<'PY'
import csv, sys
src, dst, t0, t1, how = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
with open(src) as f:
    r = csv.reader(f)
    head = next(r)
    # the pattern without feedback when the walker publishes it (then y = pattern + feedback is left out)
    targets = 'walker.pattern[' if any(n.startswith('walker.pattern[') for n in head) else 'walker.y['
    keep = [i for i, n in enumerate(head)
            if n == 't' or n == 'walker.phase' or n.startswith(targets) or '.joints.angle[' in n]
    with open(dst, 'w') as g:
        g.write('# recorded by tools/record_walks.sh: ' + how + '\n')
        g.write(','.join(head[i] for i in keep) + '\n')
        for row in r:
            if t0 <= float(row[0]) <= t1:
                g.write(','.join(row[0] if i == 0 else '%.9g' % float(row[i]) for i in keep) + '\n')
PY
  mv "$out/$name.csv.tmp" "$out/$name.csv"
  echo "record_walks: scenes/recordings/$name.csv ($scene $sets)"
done
