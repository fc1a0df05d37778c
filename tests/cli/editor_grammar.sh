#!/usr/bin/env bash
# The VS Code extension's TextMate grammar (editors/vscode/syntaxes/sps.tmLanguage.json),
# tokenised with the libraries VS Code uses (vscode-textmate + vscode-oniguruma, pinned by
# editors/vscode/test/package-lock.json, installed by tools/setup.sh). The check is
# editors/vscode/test/check_grammar.js: no non-blank character at the default scope and every
# token of the language (comment, string, number, identifier/keyword/unit, operator) inside a
# scope of its class. Also the extension's and the Neovim snippet's files.
# Usage: editor_grammar.sh <path-to-stylephase> <source-dir>
set -u
cd "$2" || exit 2
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad() { echo "FAIL: $*"; fail=1; }
check=editors/vscode/test/check_grammar.js
if [ ! -d editors/vscode/test/node_modules/vscode-textmate ]; then
  echo "FAIL: editors/vscode/test/node_modules is missing: run tools/setup.sh --no-build (npm ci)"
  exit 1
fi

# 1. Every shipped scene, example and test scene, and every ```sps block of docs/, except the
# two golden scenes whose point is a byte the language has no token for (checked in 3).
lexbad=$(grep -l "error: unexpected character" tests/golden/*.expected | sed 's/\.expected$/.sps/')
lexbad=$(echo $lexbad)
files=()
while IFS= read -r f; do
  case " $lexbad " in *" $f "*) continue ;; esac
  files+=("$f")
done < <(find scenes examples tests -name '*.sps' -not -path 'tests/fuzz/*' | sort)
[ "${#files[@]}" -ge 60 ] || bad "only ${#files[@]} scenes found"
node "$check" "${files[@]}" docs/*.md >"$tmp/out" 2>&1 || { bad "shipped scenes have findings:"; head -40 "$tmp/out"; }
tail -1 "$tmp/out"
grep -q ": 0 findings$" "$tmp/out" || bad "no clean summary line"
n_scenes=$(find scenes -name '*.sps' | wc -l)
[ "$n_scenes" -ge 20 ] || bad "only $n_scenes files under scenes/"

# 2. The scopes of each kind of token, against a reviewed listing.
node "$check" --dump tests/editors/highlight.sps >"$tmp/dump" 2>&1
cmp -s "$tmp/dump" tests/editors/highlight.expected || { bad "tests/editors/highlight.sps scopes differ"; diff tests/editors/highlight.expected "$tmp/dump" | head -20; }

# 3. Negative: a sequence the language has no token for is reported, exactly where it is.
printf 'param x = 1 m ?? 2 ~\n# fine ?? in a comment\nparam y = "fine ~ in a string"\n' >"$tmp/unknown.sps"
node "$check" "$tmp/unknown.sps" >"$tmp/out" 2>&1 && bad "unknown characters not reported (exit 0)"
got=$(grep -c ': unscoped ' "$tmp/out")
[ "$got" -eq 2 ] || { bad "expected 2 unscoped findings, got $got"; cat "$tmp/out"; }
grep -qx "$tmp/unknown.sps:1:15: unscoped '??'" "$tmp/out" || { bad "'??' not reported at 1:15"; cat "$tmp/out"; }
grep -qx "$tmp/unknown.sps:1:20: unscoped '~'" "$tmp/out" || { bad "'~' not reported at 1:20"; cat "$tmp/out"; }
# The golden scenes with bytes the lexer rejects: the findings are at the lexer's own
# "unexpected character" positions (stylephase check's golden text), and nowhere else.
for f in $lexbad; do
  node "$check" "$f" >"$tmp/out" 2>&1 && bad "$f: no findings"
  want=$(grep -o '^[^ ]*:[0-9]*:[0-9]*: error: unexpected character' "${f%.sps}.expected" | sed 's/: error.*//' | sort)
  got=$(grep ': unscoped ' "$tmp/out" | sed 's/: unscoped.*//' | sort)
  [ -n "$want" ] && [ "$got" = "$want" ] || bad "$f: findings at '$got', the lexer's errors at '$want'"
  grep -q ': wrong ' "$tmp/out" && bad "$f: wrong-scope findings: $(grep ': wrong ' "$tmp/out" | head -3)"
done
# A grammar missing a rule fails on the shipped scenes: numbers left unscoped, comments
# tokenised as code ("wrong").
node "$check" --drop number scenes/walk.sps >"$tmp/out" 2>&1 && bad "--drop number: no findings"
grep -q ": unscoped '[0-9]" "$tmp/out" || bad "--drop number: no unscoped number reported"
node "$check" --drop comment scenes/walk.sps >"$tmp/out" 2>&1 && bad "--drop comment: no findings"
grep -q "(a comment scoped " "$tmp/out" || bad "--drop comment: no wrong-scope comment reported"

# 4. The front end's fuzz corpus: tokenising hostile text must not throw (findings allowed).
node "$check" tests/fuzz/corpus/* >"$tmp/out" 2>&1
rc=$?
[ "$rc" -le 1 ] || { bad "fuzz corpus: exit $rc"; tail -5 "$tmp/out"; }

# 5. The extension's manifest and configuration, and the Neovim snippet.
node -e '
  const fs = require("fs");
  const pkg = JSON.parse(fs.readFileSync("editors/vscode/package.json"));
  const lang = pkg.contributes.languages[0], gr = pkg.contributes.grammars[0];
  if (lang.id !== "sps" || !lang.extensions.includes(".sps")) throw "language";
  if (gr.scopeName !== "source.sps" || !fs.existsSync("editors/vscode/" + gr.path)) throw "grammar path";
  const conf = JSON.parse(fs.readFileSync("editors/vscode/" + lang.configuration));
  if (conf.comments.lineComment !== "#") throw "comment";
  if (JSON.stringify(conf.brackets) !== JSON.stringify([["{","}"],["[","]"],["(",")"]])) throw "brackets";
' || bad "editors/vscode/package.json or language-configuration.json"
if command -v nvim >/dev/null; then
  # Neovim headless with the snippet: filetype, comment string, the syntax groups of a line.
  printf 'param x = 1.5 m # c\n' >"$tmp/a.sps"
  out=$(timeout 60 nvim --headless --clean -c "luafile editors/nvim/sps.lua" -c "edit $tmp/a.sps" \
        -c 'lua local n = {vim.bo.filetype, vim.bo.commentstring} for _, c in ipairs({1, 11, 17}) do n[#n+1] = vim.fn.synIDattr(vim.fn.synID(1, c, 1), "name") end io.stdout:write(table.concat(n, "|") .. "\n")' \
        -c 'qa!' 2>&1 | tr -d '\r')
  [ "$out" = "sps|# %s|spsDecl|spsNumber|spsComment" ] || bad "nvim: got '$out', expected 'sps|# %s|spsDecl|spsNumber|spsComment'"
else
  echo "note: nvim is not installed (tools/setup.sh installs Debian's neovim); editors/nvim/sps.lua not run"
  grep -q 'vim.filetype.add' editors/nvim/sps.lua || bad "editors/nvim/sps.lua: no filetype detection"
fi

[ "$fail" -eq 0 ] && echo "editor_grammar: all passed"
exit "$fail"
