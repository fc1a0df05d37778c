#!/usr/bin/env bash
# Installs every Debian 12 package stylephase needs (idempotent), then configures and
# builds into build/. Usage: tools/setup.sh [--no-build] [--build-type Release|Debug]
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libeigen3-dev libbullet-dev libsundials-dev libcgal-dev libgmp-dev libmpfr-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev libnlopt-dev libnlopt-cxx-dev
  libmujoco-dev libqhull-dev clang libclang-rt-14-dev libssl-dev python3
  # zlib: the HTML report's data is deflated (engine/io/report.cc)
  zlib1g-dev
  # mujocoConfig.cmake calls find_dependency(OpenGL): without these GL headers and
  # libraries (not pulled in with --no-install-recommends) mujoco is silently not found
  # and the MuJoCo cross-check test skips.
  libgl-dev libopengl-dev
  # URDF bodies (dsl/urdf/): urdfdom and the TinyXML it parses with
  liburdfdom-dev libtinyxml-dev libconsole-bridge-dev
  # HDF5 results (--format hdf5: signals.h5) and the h5py that tests/cli/long_runs.sh reads them with
  libhdf5-dev python3-h5py
  # The HTML report: node (npm ci of engine/io/report's uPlot, three.js and playwright-core)
  # and the browser its test drives (tests/cli/report_browser.sh).
  nodejs chromium
  # Editors (editors/, docs/editors.md): Neovim, which tests/cli/editor_grammar.sh runs headless
  # with editors/nvim/sps.lua, and zsh, which tests/cli/completion.sh checks the zsh script with.
  neovim zsh
  # A real single-node Slurm for the job-array test (tests/cli/slurm_array.sh starts and stops
  # munged, slurmctld and slurmd itself).
  slurm-wlm munge
  # The Python module (python/, docs/python.md): pybind11 and the headers it builds against, and
  # what its results, tests and examples use (NumPy, pandas, pytest, matplotlib). All for
  # Debian's /usr/bin/python3, the interpreter CMake builds the module for.
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pandas python3-pytest python3-matplotlib
)

need=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if ((${#need[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  # Packages with daemons (slurm-wlm, munge) must not start them while installing: a
  # policy-rc.d that says "no" for the duration of the install (kept if one was there).
  own_policy=""
  if [ ! -e /usr/sbin/policy-rc.d ]; then
    printf '#!/bin/sh\nexit 101\n' | $SUDO tee /usr/sbin/policy-rc.d > /dev/null
    $SUDO chmod +x /usr/sbin/policy-rc.d
    own_policy=1
  fi
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
  [ -z "$own_policy" ] || $SUDO rm -f /usr/sbin/policy-rc.d
fi

# npm: Debian's package, unless a node installation already provides the command.
if ! command -v npm > /dev/null; then
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive ${SUDO:-} apt-get install -y -qq --no-install-recommends npm
fi
# The report's JavaScript libraries, pinned by engine/io/report/package-lock.json (the build
# embeds them; nothing is downloaded at build time). Re-installed when the lock file changes.
lock_sum=$(sha256sum engine/io/report/package-lock.json | cut -d' ' -f1)
if [ "$(cat engine/io/report/node_modules/.sp-lock-sha256 2>/dev/null)" != "$lock_sum" ]; then
  (cd engine/io/report && npm ci --no-audit --no-fund --loglevel=error)
  echo "$lock_sum" > engine/io/report/node_modules/.sp-lock-sha256
fi
# The editor grammar's test libraries (vscode-textmate, vscode-oniguruma), pinned by
# editors/vscode/test/package-lock.json (tests/cli/editor_grammar.sh; docs/editors.md).
lock_sum=$(sha256sum editors/vscode/test/package-lock.json | cut -d' ' -f1)
if [ "$(cat editors/vscode/test/node_modules/.sp-lock-sha256 2>/dev/null)" != "$lock_sum" ]; then
  (cd editors/vscode/test && npm ci --no-audit --no-fund --loglevel=error)
  echo "$lock_sum" > editors/vscode/test/node_modules/.sp-lock-sha256
fi

[ "${1:-}" = "--no-build" ] && exit 0
BUILD_TYPE=Release
[ "${1:-}" = "--build-type" ] && BUILD_TYPE="${2:-Release}"
JOBS=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" >/dev/null
cmake --build build -j "$JOBS"
