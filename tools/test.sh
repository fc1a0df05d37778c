#!/usr/bin/env bash
# Installs the dependencies, builds, and runs every test (unit, golden, CLI, examples).
# This is what CI runs (.ci/run). Usage: tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 600
