# Shared by the CLI tests that run shipped scenes (walking.sh, human.sh, human_walk.sh): source
# it with the test's arguments <path-to-stylephase> <source-dir>. It enters the source tree,
# makes a temporary folder (removed at exit) and defines:
#   run NAME SCENE [args...]  stylephase run scenes/SCENE -q --no-sweep -o $tmp/NAME (exit 0 expected:
#                             completed or fell; otherwise a failure with the last lines of output)
#   metric NAME KEY           a value of $tmp/NAME/metrics.json ("null" when not reached)
#   outcome NAME              completed / fell / diverged / ... from $tmp/NAME/manifest.json
#   is A OP B                 awk comparison of two numbers
#   bad MESSAGE               prints FAIL: MESSAGE and sets fail=1
# (not named *.sh: every tests/cli/*.sh is a test)
set -u
exe=$1
cd "$2" || exit 2
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad() { echo "FAIL: $*"; fail=1; }
metric() { sed -n "s/^ *\"$2\": *\([^,]*\),\{0,1\}$/\1/p" "$tmp/$1/metrics.json"; }
outcome() { sed -n 's/^ *"outcome": *"\([a-z]*\)".*/\1/p' "$tmp/$1/manifest.json"; }
run() {
  local name=$1 scene=$2
  shift 2
  "$exe" run "scenes/$scene" -q --no-sweep -o "$tmp/$name" "$@" >"$tmp/$name.out" 2>&1 || bad "$name: exit $?: $(tail -3 "$tmp/$name.out")"
}
is() { awk -v a="$1" -v b="$3" "BEGIN { exit !(a $2 b) }"; }
