#!/usr/bin/env bash
# Makes the report pictures in docs/report/ from full runs: scenes/imitation.sps (50 s),
# scenes/coupling_sweep.sps (10 points) and tests/report/two_body.sps (60 s), and prints the
# pages' sizes and load times. About 2 minutes. Usage: tools/report_screenshots.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD; sp="$src/${1:-build}/stylephase"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
mkdir -p docs/report
(cd scenes && "$sp" run imitation.sps -q -o "$out/imitation" && "$sp" run coupling_sweep.sps -q -o "$out/sweep")
(cd tests/report && "$sp" run two_body.sps -q -o "$out/two")
for d in imitation sweep two; do "$sp" report "$out/$d" > /dev/null; done
ls -l "$out/imitation/report.html" "$out/sweep/report.html" "$out/two/report.html" | awk '{print $5, $9}' | sed "s|$out/||"
node tests/report/check_report.mjs "$src" "$out/imitation/report.html" "$out/sweep/report.html" "$out/two/report.html" "$src/docs/report"
