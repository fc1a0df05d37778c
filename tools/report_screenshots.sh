#!/usr/bin/env bash
# Makes the report pictures in docs/report/ from full runs: scenes/imitation.sps (50 s),
# scenes/coupling_sweep.sps (10 points) and tests/report/two_body.sps (60 s), and measures the
# pages' sizes and load times (tests/report/measure.mjs), with the 60 s two-body page of
# scenes/assist_fig12a.sps (and, with --long, its 600 s run: `report`'s time and memory too).
# About 3 minutes (--long: 5 more). Usage: tools/report_screenshots.sh [build-dir] [--long]
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD; sp="$src/${1:-build}/stylephase"; long="${2:-}"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
mkdir -p docs/report
(cd scenes && "$sp" run imitation.sps -q -o "$out/imitation" && "$sp" run coupling_sweep.sps -q -o "$out/sweep" &&
 "$sp" run assist_fig12a.sps -q -o "$out/assist")
(cd tests/report && "$sp" run two_body.sps -q -o "$out/two")
for d in imitation sweep two assist; do
  /usr/bin/time -f "report $d: %e s, %M kB" "$sp" report "$out/$d" > /dev/null
done
if [ "$long" = "--long" ]; then
  (cd scenes && "$sp" run assist_fig12a.sps -q -o "$out/assist600" --set experiment.duration=600s)
  /usr/bin/time -f "report assist600: %e s, %M kB" "$sp" report "$out/assist600" > /dev/null
fi
node tests/report/check_report.mjs "$src" "$out/imitation/report.html" "$out/sweep/report.html" "$out/two/report.html" "$src/docs/report"
node tests/report/measure.mjs "$src" "$out/imitation/report.html" "$out/sweep/report.html" "$out/two/report.html" \
  "$out/assist/report.html" $( [ "$long" = "--long" ] && echo "$out/assist600/report.html" )
