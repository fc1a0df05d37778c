#!/usr/bin/env bash
# The command line as an editor's neighbour: an unknown subcommand is named with the nearest
# one suggested (exit 2), and `stylephase completion bash|zsh` prints completion scripts that
# complete subcommands, a subcommand's options and *.sps files (bash: the function called with
# COMP_WORDS set; zsh: syntax-checked with `zsh -n` when Debian's zsh is installed).
# Usage: completion.sh <path-to-stylephase> <source-dir>
set -u
exe=$1
cd "$2" || exit 2
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad() { echo "FAIL: $*"; fail=1; }

# Unknown subcommands: named, a suggestion, exit 2, also with --help after them.
expect_unknown() {  # expect_unknown <suggestion or -> <args...>
  local want=$1; shift
  "$exe" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq 2 ] || bad "$* -> exit $rc, expected 2"
  grep -q "unknown subcommand '$1'" "$tmp/err" || bad "$*: the word is not named: $(cat "$tmp/err")"
  if [ "$want" = - ]; then
    grep -q "did you mean" "$tmp/err" && bad "$*: suggested something: $(cat "$tmp/err")"
  else
    grep -q "did you mean '$want'?" "$tmp/err" || bad "$*: no suggestion '$want': $(cat "$tmp/err")"
  fi
  [ -s "$tmp/out" ] && bad "$*: wrote to stdout"
}
expect_unknown - study x.sps
expect_unknown - study --help
expect_unknown check chekc x.sps
expect_unknown run rnu
expect_unknown export exp
expect_unknown status stauts --help
expect_unknown - zzzzzzzzzz
"$exe" check --help >/dev/null 2>&1 || bad "check --help no longer exits 0"
"$exe" --help >/dev/null 2>&1 || bad "--help no longer exits 0"

# bash completion.
"$exe" completion bash >"$tmp/sp.bash" || bad "completion bash: exit $?"
"$exe" completion fish >/dev/null 2>&1 && bad "completion fish accepted"
mkdir -p "$tmp/files/sub"
touch "$tmp/files/a.sps" "$tmp/files/ab.sps" "$tmp/files/a.txt"
complete_words() {  # complete_words <words...>: COMPREPLY, sorted, one a line (last word is the one completed)
  (cd "$tmp/files" && bash --norc --noprofile -c '
    source "$1"; shift
    COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMP_LINE="$*"; COMP_POINT=${#COMP_LINE}
    _stylephase stylephase "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD-1]}"
    printf "%s\n" "${COMPREPLY[@]}" | sort' _ "$tmp/sp.bash" "$@")
}
expect_completion() {  # expect_completion "<expected, space separated>" <words...>
  local want=$1; shift
  local got
  got=$(complete_words "$@" | tr '\n' ' ' | sed 's/ $//')
  [ "$got" = "$want" ] || bad "complete [$*]: got '$got', expected '$want'"
}
expect_completion "check completion" stylephase c
expect_completion "estimate export" stylephase e
expect_completion "--help --version" stylephase --
expect_completion "a.sps ab.sps sub" stylephase check ""
expect_completion "a.sps ab.sps" stylephase run a
expect_completion "bash zsh" stylephase completion ""
# Every subcommand's own options: the script is written from the program, so `check --`
# offers exactly the options `check --help` lists.
want=$("$exe" check --help | grep -o -- '--[a-z][a-z-]*' | sort -u | tr '\n' ' ' | sed 's/ $//')
got=$(complete_words stylephase check -- | sort -u | tr '\n' ' ' | sed 's/ $//')
[ -n "$want" ] && [ "$got" = "$want" ] || bad "check --: got '$got', expected '$want'"
got=$(complete_words stylephase run --se)
[ "$got" = "--set" ] || bad "run --se: got '$got', expected --set"
# Every subcommand of --help is offered.
for s in $("$exe" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF { print $1 }'); do
  complete_words stylephase "" | grep -qx "$s" || bad "subcommand $s is not completed"
done

# zsh: syntax, and the subcommand table, when zsh is installed.
"$exe" completion zsh >"$tmp/_stylephase" || bad "completion zsh: exit $?"
head -1 "$tmp/_stylephase" | grep -qx '#compdef stylephase' || bad "zsh script lacks #compdef"
if command -v zsh >/dev/null; then
  zsh -n "$tmp/_stylephase" || bad "zsh -n: syntax error"
  # The function's logic, with zsh's completion builtins replaced by stubs that print what
  # they were given (zsh's completion system itself is not driven).
  zsh_complete() {  # zsh_complete <words...> (the last is the one completed)
    (cd "$tmp/files" && zsh -f -c '
      compdef() { print -r -- "compdef $*" }
      _describe() { local n=${@[-1]}; local -a a; a=("${(@P)n}"); print -rl -- "${(@)a%%:*}" }
      compadd() { [[ $1 == -a ]] && print -rl -- "${(@P)2}" }
      _files() { print -r -- "_files $*" }
      source "$1"; shift
      words=("$@"); CURRENT=$#
      _stylephase' _ "$tmp/_stylephase" "$@")
  }
  got=$(zsh_complete stylephase "" | grep -v '^compdef' | sort | tr '\n' ' ')
  want=$("$exe" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF { print $1 }' | sort | tr '\n' ' ')
  [ -n "$want" ] && [ "$got" = "$want" ] || bad "zsh: subcommands '$got', expected '$want'"
  got=$(zsh_complete stylephase run --s | grep -x -- --set)
  [ "$got" = "--set" ] || bad "zsh: run --s does not offer --set"
  got=$(zsh_complete stylephase completion "" | grep -v '^compdef' | tr '\n' ' ')
  [ "$got" = "bash zsh " ] || bad "zsh: completion -> '$got', expected 'bash zsh'"
  got=$(zsh_complete stylephase check x | grep '^_files')
  [ "$got" = "_files -g *.sps" ] || bad "zsh: check x -> '$got', expected '_files -g *.sps'"
else
  echo "note: zsh is not installed; only the bash script was exercised"
fi

# The install target puts both scripts where bash-completion and zsh look.
build=$(dirname "$exe")
if [ -f "$build/cmake_install.cmake" ]; then
  cmake --install "$build" --prefix "$tmp/prefix" --component runtime >"$tmp/install.log" 2>&1 || { bad "cmake --install failed"; cat "$tmp/install.log"; }
  cmp -s "$tmp/prefix/share/bash-completion/completions/stylephase" "$tmp/sp.bash" || bad "installed bash completion differs"
  cmp -s "$tmp/prefix/share/zsh/vendor-completions/_stylephase" "$tmp/_stylephase" || bad "installed zsh completion differs"
else
  bad "no cmake_install.cmake next to $exe"
fi

[ "$fail" -eq 0 ] && echo "completion: all passed"
exit "$fail"
