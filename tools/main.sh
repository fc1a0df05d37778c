#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job: checks and runs the shipped
# example scenes, writing run directories under runs/. Usage: tools/main.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
mkdir -p runs
status=0
for f in examples/*.sps; do
  [ -e "$f" ] || continue
  name=$(basename "$f" .sps)
  echo "== $f"
  build/stylephase check "$f" || status=1
  build/stylephase run "$f" -o "runs/$name" || status=1
done
exit $status
