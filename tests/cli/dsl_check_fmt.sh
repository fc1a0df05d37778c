#!/usr/bin/env bash
# `stylephase check` and `stylephase fmt` from the command line: golden diagnostics (full
# text, on stderr), exit codes (0 fine, 1 scene errors, 2 usage errors), hostile input.
# Usage: dsl_check_fmt.sh <path-to-stylephase> <source-dir>
set -u
exe=$1
cd "$2" || exit 2
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad() { echo "FAIL: $*"; fail=1; }
expect_rc() {  # expect_rc <rc> <command...>
  local want=$1; shift
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq "$want" ] || bad "$* -> exit $rc, expected $want: $(head -c 300 "$tmp/err")"
}

# Golden diagnostics. reg_* scenes use node kinds whose built-in schemas other areas own,
# so only their exit status is checked here (tests/dsl/golden_test.cc checks their text).
n=0
for f in tests/golden/*.sps; do
  n=$((n + 1))
  "$exe" check "$f" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 1 ] || bad "$f: exit $rc, expected 1"
  case "$(basename "$f")" in reg_*) continue ;; esac
  cmp -s "$tmp/err" "${f%.sps}.expected" || { bad "$f: diagnostics differ"; diff "${f%.sps}.expected" "$tmp/err" | head -20; }
done
[ "$n" -ge 40 ] || bad "only $n golden scenes"

# Exit codes and usage.
expect_rc 0 "$exe" --help
expect_rc 0 "$exe" --version
expect_rc 0 "$exe" check --help
expect_rc 0 "$exe" fmt --help
expect_rc 2 "$exe" check
expect_rc 2 "$exe" check tests/dsl/scenes/features.sps --set nonsense
expect_rc 2 "$exe" frobnicate
expect_rc 0 "$exe" check tests/dsl/scenes/features.sps
expect_rc 0 "$exe" check tests/dsl/scenes/features.sps --set speed=4.0rad/s --set experiment.duration=2s
expect_rc 1 "$exe" check tests/dsl/scenes/features.sps --set speed=4.0m
grep -q "expected 1/s, got m" "$tmp/err" || bad "--set with a wrong unit: $(cat "$tmp/err")"
expect_rc 1 "$exe" check tests/dsl/scenes/features.sps --set sped=4.0rad/s
grep -q "did you mean \`speed\`" "$tmp/err" || bad "--set did-you-mean: $(cat "$tmp/err")"
expect_rc 1 "$exe" check does/not/exist.sps

# Hostile input: never a crash (exit >= 128) or a hang.
: >"$tmp/empty.sps"
expect_rc 0 "$exe" check "$tmp/empty.sps"
head -c 20000 /dev/urandom >"$tmp/garbage.sps"
timeout 20 "$exe" check "$tmp/garbage.sps" >/dev/null 2>&1; rc=$?
[ "$rc" -eq 1 ] || bad "binary garbage: exit $rc"
python3 -c "print('param x = ' + '(' * 200000)" >"$tmp/deep.sps"
timeout 20 "$exe" check "$tmp/deep.sps" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" -eq 1 ] && grep -q "nesting too deep" "$tmp/err" || bad "deep nesting: exit $rc"
python3 -c "
import sys
for i in range(300000): print('param p%d = %d m' % (i, i))" >"$tmp/huge.sps"
timeout 60 "$exe" check "$tmp/huge.sps" >/dev/null 2>&1; rc=$?
[ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || bad "huge file: exit $rc"

# fmt: canonical output is idempotent and keeps the scene's meaning; --check and --write.
expect_rc 0 "$exe" fmt tests/dsl/scenes/features.sps
cp "$tmp/out" "$tmp/once.sps"
expect_rc 0 "$exe" fmt "$tmp/once.sps" --check
expect_rc 0 "$exe" check "$tmp/once.sps"
grep -q "# a top-level parameter" "$tmp/once.sps" || bad "fmt dropped a comment"
printf 'ground {kp_z=1 N/m}\n' >"$tmp/w.sps"
expect_rc 1 "$exe" fmt "$tmp/w.sps" --check
expect_rc 0 "$exe" fmt "$tmp/w.sps" --write
[ "$(cat "$tmp/w.sps")" = "ground { kp_z = 1 N/m }" ] || bad "fmt --write: $(cat "$tmp/w.sps")"
expect_rc 1 "$exe" fmt tests/golden/syn_unclosed_brace.sps
expect_rc 1 "$exe" fmt "$tmp/garbage.sps"

[ "$fail" -eq 0 ] && echo "ok: $n golden scenes and the check/fmt command line"
exit "$fail"
