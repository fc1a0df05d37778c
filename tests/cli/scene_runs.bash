# Shared by the CLI tests that run shipped scenes (walking.sh, human.sh, human_walk.sh): source
# it with the test's arguments <path-to-stylephase> <source-dir>. It enters the source tree,
# makes a temporary folder (removed at exit) and defines:
#   run NAME SCENE [args...]  stylephase run scenes/SCENE -q --no-sweep -o $tmp/NAME (exit 0 expected:
#                             completed or fell; otherwise a failure with the last lines of output)
#   metric NAME KEY           a value of $tmp/NAME/metrics.json ("null" when not reached)
#   outcome NAME              completed / fell / diverged / ... from $tmp/NAME/manifest.json
#   is A OP B                 awk comparison of two numbers
#   bad MESSAGE               prints FAIL: MESSAGE and sets fail=1
#   check_styles SCENE LIST N every walk of LIST ("NAME k=v ...") checks with SCENE; LIST has N walks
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
check_styles() {
  local scene=$1 list=$2 want=$3 n=0 name rest kv
  while read -r name rest; do
    [[ -z "$name" || "$name" == \#* ]] && continue
    rest=${rest%%#*}
    n=$((n + 1))
    local sets=()
    for kv in $rest; do sets+=(--set "$kv"); done
    "$exe" check "scenes/$scene" "${sets[@]}" >"$tmp/check.out" 2>&1 || bad "$(basename "$list") $name: $(head -3 "$tmp/check.out")"
  done < "$list"
  [ "$n" -eq "$want" ] || bad "$(basename "$list") has $n walks, not $want"
}
