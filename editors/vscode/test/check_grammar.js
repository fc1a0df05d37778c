#!/usr/bin/env node
// Tokenises .sps files with the TextMate grammar (../syntaxes/sps.tmLanguage.json) using the
// libraries VS Code itself uses (vscode-textmate, vscode-oniguruma; pinned by package-lock.json,
// installed by tools/setup.sh), and checks the result against the language's own tokens.
//
// The check, per file: a reference lexer (a transcription of dsl/lex/lexer.cc's token rules)
// splits the text into comments, strings, numbers, identifiers and operators/punctuation, and
// anything else ("unknown": bytes the language has no token for). For every non-blank
// character:
//   unscoped  its innermost scope is the grammar's root `source.sps` (the default scope);
//   wrong     it is inside a language token but carries no scope of that token's class:
//               comment -> comment.*, string -> string.*, number -> constant.numeric.*,
//               identifier -> storage.* entity.* keyword.* variable.* support.* constant.language.*
//               (a unit, e.g. `m` in `1 m`, is keyword.other.unit), operator/punctuation ->
//               keyword.operator.* or punctuation.*.
// Unknown characters are unscoped by design, so they are always reported: the negative test
// feeds such a sequence and expects exactly it back.
//
// Usage: node check_grammar.js [--grammar G] [--drop RULE] [--dump] FILE...   (FILE may be a docs .md:
// its ```sps blocks are checked). Prints one line per finding, `file:line:col: kind 'text' ...`,
// and a summary; exit 1 if anything was found, 0 otherwise.
'use strict';
const fs = require('fs');
const path = require('path');
const vsctm = require('vscode-textmate');
const oniguruma = require('vscode-oniguruma');

function lexClasses(line) {
  // One class letter per character: c comment, s string, n number, i identifier, o operator
  // or punctuation, ' ' blank, u unknown. Mirrors dsl/lex/lexer.cc (one line at a time: no
  // token of the language spans a newline).
  const cls = new Array(line.length).fill(' ');
  const identStart = (c) => /[A-Za-z_]/.test(c);
  const identChar = (c) => /[A-Za-z0-9_]/.test(c);
  const digit = (c) => c >= '0' && c <= '9';
  const validStart = (c) => identChar(c) || ' \t\r\n#"{}()[],;:=.@+-*/^<>!&|'.includes(c);
  let p = 0;
  const mark = (b, e, k) => { for (let j = b; j < e; j++) cls[j] = k; };
  while (p < line.length) {
    const c = line[p];
    const b = p;
    if (c === ' ' || c === '\t' || c === '\r') { p++; continue; }
    if (c === '#') { mark(p, line.length, 'c'); break; }
    if (identStart(c)) {
      while (p < line.length && identChar(line[p])) p++;
      mark(b, p, 'i');
    } else if (digit(c) || (c === '.' && digit(line[p + 1] || ''))) {
      while (p < line.length && digit(line[p])) p++;
      if (line[p] === '.') { p++; while (p < line.length && digit(line[p])) p++; }
      if (line[p] === 'e' || line[p] === 'E') {
        let k = p + 1;
        if (line[k] === '+' || line[k] === '-') k++;
        if (digit(line[k] || '')) { p = k; while (p < line.length && digit(line[p])) p++; }
      }
      mark(b, p, 'n');
    } else if (c === '"') {
      p++;
      while (p < line.length) {
        if (line[p] === '"') { p++; break; }
        if (line[p] === '\\' && p + 1 < line.length) p += 2; else p++;
      }
      mark(b, p, 's');
    } else if ('{}()[],;:.@+-*/^'.includes(c)) {
      p++; mark(b, p, 'o');
    } else if ('=<>!'.includes(c)) {
      p += line[p + 1] === '=' ? 2 : 1; mark(b, p, 'o');
    } else if ((c === '&' || c === '|') && line[p + 1] === c) {
      p += 2; mark(b, p, 'o');
    } else {
      p++;
      while (p < line.length && !validStart(line[p])) p++;
      mark(b, p, 'u');
    }
  }
  return cls;
}

const FAMILY = {
  c: [/^comment\./],
  s: [/^string\./],
  n: [/^constant\.numeric\./],
  i: [/^storage\./, /^entity\./, /^keyword\./, /^variable\./, /^support\./, /^constant\.language\./],
  o: [/^keyword\.operator\./, /^punctuation\./],
};
const CLASS_NAME = { c: 'comment', s: 'string', n: 'number', i: 'identifier', o: 'operator' };

async function loadGrammar(grammarPath, drop) {
  const wasm = fs.readFileSync(require.resolve('vscode-oniguruma/release/onig.wasm')).buffer;
  await oniguruma.loadWASM(wasm);
  const raw = JSON.parse(fs.readFileSync(grammarPath, 'utf8'));
  for (const rule of drop) {   // for the negative test: a grammar without one rule
    if (!raw.repository[rule]) throw new Error('no rule ' + rule);
    raw.patterns = raw.patterns.filter((p) => p.include !== '#' + rule);
  }
  const registry = new vsctm.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (s) => new oniguruma.OnigScanner(s),
      createOnigString: (s) => new oniguruma.OnigString(s),
    }),
    loadGrammar: async (scope) => (scope === 'source.sps' ? vsctm.parseRawGrammar(JSON.stringify(raw), 'g.json') : null),
  });
  return registry.loadGrammar('source.sps');
}

// The text to check and its first line number: a .sps file, or each ```sps block of a .md.
function sources(file) {
  const text = fs.readFileSync(file, 'utf8');
  if (!file.endsWith('.md')) return [{ lines: text.split('\n'), first: 1 }];
  const out = [];
  const lines = text.split('\n');
  for (let k = 0; k < lines.length; k++) {
    if (lines[k].trim() !== '```sps') continue;
    const block = [];
    const first = k + 2;
    for (k++; k < lines.length && lines[k].trim() !== '```'; k++) block.push(lines[k]);
    out.push({ lines: block, first });
  }
  return out;
}

async function main() {
  const args = process.argv.slice(2);
  let grammarPath = path.join(__dirname, '..', 'syntaxes', 'sps.tmLanguage.json');
  const drop = [];
  const files = [];
  let dump = false;   // --dump: print each grammar token, `line:col 'text' innermost-scope`
  for (let k = 0; k < args.length; k++) {
    if (args[k] === '--grammar') grammarPath = args[++k];
    else if (args[k] === '--drop') drop.push(args[++k]);
    else if (args[k] === '--dump') dump = true;
    else files.push(args[k]);
  }
  const grammar = await loadGrammar(grammarPath, drop);
  let findings = 0, chars = 0, tokens = 0, nfiles = 0, blocks = 0;
  for (const file of files) {
    nfiles++;
    for (const src of sources(file)) {
      blocks++;
      let state = vsctm.INITIAL;
      src.lines.forEach((line, li) => {
        const r = grammar.tokenizeLine(line, state);
        state = r.ruleStack;
        const cls = lexClasses(line);
        tokens += r.tokens.length;
        if (dump) {
          for (const t of r.tokens) {
            const text = line.slice(t.startIndex, t.endIndex);
            if (text.trim() !== '') console.log(`${src.first + li}:${t.startIndex + 1} '${text}' ${t.scopes[t.scopes.length - 1]}`);
          }
        }
        let run = null;   // consecutive findings of one kind are one report
        const flush = () => {
          if (!run) return;
          findings++;
          console.log(`${file}:${src.first + li}:${run.b + 1}: ${run.kind} '${line.slice(run.b, run.e)}'` +
                      (run.detail ? ` (${run.detail})` : ''));
          run = null;
        };
        for (const t of r.tokens) {
          const inner = t.scopes.slice(1);   // scopes[0] is source.sps
          for (let j = t.startIndex; j < Math.min(t.endIndex, line.length); j++) {
            const k = cls[j];
            if (k === ' ') { flush(); continue; }
            chars++;
            let kind = null, detail = '';
            if (inner.length === 0) kind = 'unscoped';
            else if (k !== 'u' && !inner.some((s) => FAMILY[k].some((re) => re.test(s)))) {
              kind = 'wrong';
              detail = `a ${CLASS_NAME[k]} scoped ${inner.join(' ')}`;
            }
            if (run && (run.kind !== kind || run.detail !== detail || run.e !== j)) flush();
            if (kind) { if (run) run.e = j + 1; else run = { kind, detail, b: j, e: j + 1 }; }
          }
        }
        flush();
      });
    }
  }
  console.log(`checked ${nfiles} files (${blocks} texts), ${chars} characters in ${tokens} grammar tokens: ${findings} findings`);
  process.exit(findings ? 1 : 0);
}
main().catch((e) => { console.error(e.stack || String(e)); process.exit(2); });
