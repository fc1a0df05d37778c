#!/usr/bin/env bash
# The plugin SDK from an installed stylephase (docs/plugins.md): `cmake --install` into a
# temporary prefix (then moved: the install is relocatable), every installed header compiles
# alone, examples/custom_oscillator (as installed under share/) is configured and built out
# of tree with find_package(stylephase) against that prefix only, and the installed program
# checks and runs a scene with the plugin (two plugin oscillators lock at asin(1/3)).
# Usage: plugin_sdk.sh <stylephase> <source-dir>
set -u
sp="$1"; src="$2"; build=$(cd "$(dirname "$sp")" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
gen=$(sed -n 's/^CMAKE_GENERATOR:[A-Z]*=//p' "$build/CMakeCache.txt")

check "cmake --install into a temporary prefix" "cmake --install '$build' --prefix '$tmp/prefix' > '$tmp/install.log' 2>&1"
mv "$tmp/prefix" "$tmp/moved"   # nothing may point back at the install prefix
p="$tmp/moved"
check "the program is installed as bin/stylephase" "[ -x '$p/bin/stylephase' ] && PATH='$p/bin':\$PATH stylephase --version | grep -q '^stylephase '"
check "the CMake package is installed" "[ -f '$p/lib/cmake/stylephase/stylephaseConfig.cmake' ]"
n=0
for h in $(cd "$p/include/stylephase" && find . -name '*.h' | sort); do
  n=$((n + 1))
  check "installed header ${h#./} compiles alone" \
    "echo '#include \"${h#./}\"' | '$cxx' -std=c++20 -fsyntax-only -Wall -Wextra -I'$p/include/stylephase' -x c++ - 2> '$tmp/h.err' || { cat '$tmp/h.err'; false; }"
done
check "at least 5 public headers" "[ $n -ge 5 ]"

ex="$p/share/stylephase/examples/custom_oscillator"
check "the example plugin configures against the installed package" \
  "cmake -S '$ex' -B '$tmp/pb' -G '$gen' -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER='$cxx' -DCMAKE_PREFIX_PATH='$p' > '$tmp/cfg.log' 2>&1 || { cat '$tmp/cfg.log'; false; }"
check "... and builds" "cmake --build '$tmp/pb' > '$tmp/b.log' 2>&1 || { cat '$tmp/b.log'; false; }"
check "... with the installed headers, not the source tree" \
  "grep -q '$p/include/stylephase' '$tmp/pb/build.ninja' '$tmp/pb/Makefile' '$tmp/pb/CMakeFiles'/*/flags.make 2>/dev/null && ! grep -rqs '$src' '$tmp/pb/build.ninja'"
lib="$tmp/pb/libsp_custom_oscillator.so"
scene="$ex/plugin_scene.sps"
check "stylephase check --plugin accepts the plugin scene" "'$p/bin/stylephase' check --plugin '$lib' '$scene' > /dev/null"
"$p/bin/stylephase" check "$scene" > /dev/null 2> "$tmp/noplugin.err"; rc=$?
check "without --plugin, check fails and names the missing plugin" "[ $rc -eq 1 ] && grep -q 'needs .--plugin' '$tmp/noplugin.err'"
check "run --plugin completes" "'$p/bin/stylephase' run -q --plugin '$lib' '$scene' -o '$tmp/run' && grep -q '\"complete\": true' '$tmp/run/manifest.json'"
# a.phase - b.phase at the last row: sin(Phi*) = (5 - 4) / (1 + 2) (the scene's comment).
phi=$(tail -1 "$tmp/run/signals.csv" | awk -F, '{ d = $2 - $3; pi = 3.14159265358979; while (d > pi) d -= 2 * pi; while (d < -pi) d += 2 * pi; printf "%.9f", d }')
check "the plugin oscillators lock at asin(1/3) (got $phi)" "awk -v d='$phi' 'BEGIN { e = d - atan2(1 / 3, sqrt(8 / 9)); exit !(e < 1e-6 && e > -1e-6) }'"
(cd "$tmp/pb" && "$p/bin/stylephase" check --plugin libsp_custom_oscillator.so "$scene" > /dev/null 2> "$tmp/noslash.err")
check "--plugin without '/' says dlopen searched the library path" "grep -q 'searched for only on the library path' '$tmp/noslash.err'"
exit $fail
