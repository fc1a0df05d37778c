#!/usr/bin/env bash
# URDF and MJCF (issue 17, docs/urdf.md) through the real program: scenes/bodies/humanoid22.urdf
# is the export of the scene-language humanoid; the MJCF export has the humanoid's 22 hinges
# and free base; export refuses bad usage and never overwrites an input; the humanoid imported
# from the URDF (contact points from the scene) stands and walks exactly as the scene-language
# one (scenes/walk.sps, 30 s: signals.csv compared value by value, within 1e-9); every
# complete example of docs/urdf.md runs.
# Usage: urdf.sh <path-to-stylephase> <source-dir>
set -u
exe=$1
src=$(cd "$2" && pwd) || exit 2
cd "$src" || exit 2
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad() { echo "FAIL: $*"; fail=1; }

# 1. The checked-in URDF is the export of walk.sps's body.
"$exe" export --urdf scenes/walk.sps -o "$tmp/h.urdf" || bad "export --urdf exit $?"
cmp -s "$tmp/h.urdf" scenes/bodies/humanoid22.urdf ||
  bad "scenes/bodies/humanoid22.urdf is not the export of scenes/walk.sps (re-export it: docs/urdf.md)"

# 2. MJCF: a free base and 22 hinges; the ground plane.
"$exe" export --mjcf scenes/walk.sps >"$tmp/h.xml" || bad "export --mjcf exit $?"
[ "$(grep -c 'type="hinge"' "$tmp/h.xml")" = 22 ] || bad "MJCF: $(grep -c 'type="hinge"' "$tmp/h.xml") hinges, not 22"
grep -q '<freejoint name="robot.base"/>' "$tmp/h.xml" || bad "MJCF: no free joint"
grep -q 'name="ground" type="plane"' "$tmp/h.xml" || bad "MJCF: no ground plane"

# 3. Usage errors (exit 2), scene errors (exit 1), inputs never overwritten.
"$exe" export --urdf --mjcf scenes/walk.sps >/dev/null 2>&1; [ $? = 2 ] || bad "--urdf --mjcf: expected exit 2"
"$exe" export scenes/walk.sps >/dev/null 2>&1; [ $? = 2 ] || bad "neither flag: expected exit 2"
mkdir -p "$tmp/o"
ln -s "$src/scenes/bodies" "$tmp/o/bodies"
cp scenes/walk.sps "$tmp/o/walk.sps"
"$exe" export --urdf "$tmp/o/walk.sps" -o "$tmp/o/walk.sps" >"$tmp/ow.out" 2>&1; [ $? = 1 ] || bad "overwriting the scene: expected exit 1"
grep -q "is an input of the scene; not overwritten" "$tmp/ow.out" || bad "overwrite message: $(cat "$tmp/ow.out")"
cmp -s "$tmp/o/walk.sps" scenes/walk.sps || bad "the scene was overwritten by export"
printf 'body r = urdf("nowhere.urdf")\n' >"$tmp/missing.sps"
"$exe" check "$tmp/missing.sps" >"$tmp/missing.out" 2>&1; [ $? = 1 ] || bad "missing URDF: expected exit 1"
grep -q "missing.sps:1:15: error: cannot open" "$tmp/missing.out" || bad "missing URDF: $(cat "$tmp/missing.out")"

# 4. The humanoid from URDF walks as the scene-language one.
mkdir -p "$tmp/s"
ln -s "$src/scenes/bodies" "$tmp/s/bodies"
inner=$(sed -n 's/^body robot = humanoid22([^)]*) {\(.*\)}.*$/\1/p' scenes/walk.sps)
[ -n "$inner" ] || bad "walk.sps: no 'body robot = humanoid22(...) { ... }' line"
points=$(awk '/^  body robot = urdf/ { f = 1; next } /^  -->/ { f = 0 } f' scenes/bodies/humanoid22.urdf)
[ -n "$points" ] || bad "humanoid22.urdf: no points block"
awk -v inner="$inner" -v points="$points" '
  /^body robot = humanoid22\(/ { print "body robot = urdf(\"bodies/humanoid22.urdf\") {" inner; print points; next }
  { print }' scenes/walk.sps >"$tmp/s/walk_urdf.sps"
cp scenes/walk.sps "$tmp/s/walk.sps"
for n in walk walk_urdf; do
  "$exe" run "$tmp/s/$n.sps" -q --no-sweep --set experiment.duration=30s -o "$tmp/$n" >"$tmp/$n.out" 2>&1 ||
    bad "$n: exit $?: $(tail -3 "$tmp/$n.out")"
done
outcome() { sed -n 's/^ *"outcome": *"\([a-z]*\)".*/\1/p' "$tmp/$1/manifest.json"; }
[ "$(outcome walk_urdf)" = completed ] || bad "walk with the URDF humanoid: $(outcome walk_urdf)"
forward=$(sed -n 's/^ *"forward": *\([^,]*\),\{0,1\}$/\1/p' "$tmp/walk_urdf/metrics.json")
awk -v f="$forward" 'BEGIN { exit !(f > 0.1) }' || bad "URDF humanoid walked $forward m in 30 s (<= 0.1 m)"
if cmp -s "$tmp/walk/signals.csv" "$tmp/walk_urdf/signals.csv"; then
  echo "walk.sps 30 s: signals.csv of the URDF humanoid identical to the scene-language one ($(wc -l <"$tmp/walk/signals.csv") rows); forward $forward m"
else
  diff=$(paste -d, "$tmp/walk/signals.csv" "$tmp/walk_urdf/signals.csv" | awk -F, '
    NR == 1 { n = NF / 2; next }
    { for (i = 1; i <= n; ++i) { d = $i - $(i + n); if (d < 0) d = -d; if (d > m) m = d } }
    END { printf "%.3g", m }')
  echo "walk.sps 30 s: max |difference| in signals.csv $diff"
  awk -v d="$diff" 'BEGIN { exit !(d <= 1e-9) }' || bad "URDF humanoid signals differ by $diff > 1e-9"
fi

# 5. Every complete example of docs/urdf.md runs (from a copy of docs/ next to scenes/).
mkdir -p "$tmp/d/docs"
ln -s "$src/scenes" "$tmp/d/scenes"
awk -v dir="$tmp/d/docs" '/^```sps$/ { n++; f = 1; next } /^```$/ { f = 0 } f { print > (dir "/example" n ".sps") }' docs/urdf.md
count=0
for e in "$tmp"/d/docs/example*.sps; do
  [ -e "$e" ] || continue
  count=$((count + 1))
  "$exe" run "$e" -q --no-sweep -o "$tmp/ex$count" >"$tmp/ex$count.out" 2>&1 || bad "docs/urdf.md example $count: exit $?: $(tail -5 "$tmp/ex$count.out")"
done
[ "$count" -ge 1 ] || bad "docs/urdf.md has no complete example"

[ $fail = 0 ] && echo "urdf.sh: all passed"
exit $fail
