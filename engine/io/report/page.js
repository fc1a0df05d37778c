// The run report (docs/report.md): banner, metrics, figures (uPlot), 3D replay (replay.js);
// or, with DATA.overlay, several runs' figures overlaid. A run's DATA = {manifest, metrics,
// report: {figures, metrics, events, units, bodies, couplings, ground_z}, rows, state, notes,
// blob (deflated columns, base64), t, series: {name: column}, replay: {t, rows, rate, cols}}.
'use strict';
const SP = window.SP = {charts: [], replay: null, errors: [], timing: {script: performance.now()}};
const TAU = 2 * Math.PI;
const OVERLAY = !!DATA.overlay;
const RUNS = OVERLAY ? DATA.runs : [DATA];
const app = document.getElementById('app');

async function unpackRun(D) {
  const buf = D.blob ? await inflate(b85bytes(D.blob)) : new Uint8Array(0);
  const T = D.t ? unpack(buf, D.t) : new Float64Array(0);
  const S = {};
  for (const [k, c] of Object.entries(D.series || {})) S[k] = unpack(buf, c);
  let replay = null;
  if (D.replay) {
    const cols = {};
    for (const [k, c] of Object.entries(D.replay.cols)) {
      const q = unpack(buf, c), v = new Float32Array(q.length);
      for (let i = 0; i < q.length; i++) v[i] = q[i] === -32768 ? NaN : c.lo + (q[i] + 32767) * c.scale;
      cols[k] = v;
    }
    replay = {t: unpack(buf, D.replay.t), cols, rate: D.replay.rate};
  }
  return {T, S, replay};
}
function lowerBound(a, v) { let lo = 0, hi = a.length; while (lo < hi) { const m = (lo + hi) >> 1; if (a[m] < v) lo = m + 1; else hi = m; } return lo; }
// The rows of [min, max] (and one more on each side) for a chart `width` pixels wide: every
// row when they are at most two per pixel column (or `full`), otherwise per pixel column the
// first and last row's times carrying the column's minimum and maximum (in their order).
function decimate(T, cols, min, max, width, full) {
  const n = T.length, out = [[], ...cols.map(() => [])];
  if (!n) return out;
  const i0 = Math.max(0, lowerBound(T, min) - 1), i1 = Math.min(n - 1, lowerBound(T, max));
  const put = i => { out[0].push(T[i]); for (let s = 0; s < cols.length; s++) { const v = cols[s][i]; out[s + 1].push(Number.isFinite(v) ? v : null); } };
  if (full || i1 - i0 + 1 <= 2 * width) { for (let i = i0; i <= i1; i++) put(i); return out; }
  const dx = (max - min) / width, col = t => Math.min(width - 1, Math.floor((t - min) / dx));
  for (let i = i0; i <= i1;) {
    if (T[i] < min || T[i] > max) { put(i); i++; continue; }
    const b = col(T[i]);
    let j = i;
    while (j + 1 <= i1 && T[j + 1] <= max && col(T[j + 1]) === b) j++;
    if (j === i) { put(i); i++; continue; }
    out[0].push(T[i], T[j]);
    for (let s = 0; s < cols.length; s++) {
      const c = cols[s], o = out[s + 1];
      let lo = Infinity, hi = -Infinity, ilo = -1, ihi = -1;
      for (let k = i; k <= j; k++) { const v = c[k]; if (v < lo) { lo = v; ilo = k; } if (v > hi) { hi = v; ihi = k; } }
      if (ilo < 0) o.push(null, null); else if (ilo <= ihi) o.push(lo, hi); else o.push(hi, lo);
    }
    i = j + 1;
  }
  return out;
}
function wrapPi(v) { return v - TAU * Math.floor((v + Math.PI) / TAU); }
const basename = p => String(p || '').replace(/\/+$/, '').split('/').pop();

if (!OVERLAY && DATA.replay && typeof threeModule === 'function') threeModule().catch(() => {});   // early (replay.js)
(async () => {
  const U = await Promise.all(RUNS.map(unpackRun));
  SP.timing.data = performance.now();
  build(U);
})().catch(e => {
  SP.errors.push(String(e && e.stack || e));
  app.appendChild(el('p', {class: 'nr', id: 'page-error'}, 'The page could not start: ' + esc(e && e.message || e)));
  SP.failed = String(e && e.message || e);
  SP.ready = true;
});

function build(U) {
  const D0 = RUNS[0], M = D0.manifest || {}, R = D0.report || {}, x = M.experiment || {};
  const runLabels = RUNS.map((D, j) => {
    const ov = Object.entries((D.manifest || {}).overrides || {}).map(([k, v]) => `${k}=${v}`).join(' ');
    return basename(D.dir) || ov || `run ${j + 1}`;
  });
  if (new Set(runLabels).size < runLabels.length) runLabels.forEach((l, j) => { runLabels[j] = `${j + 1}: ${l}`; });
  const stopOf = D => { const m = D.manifest || {}; return m.outcome && m.outcome !== 'completed' && typeof m.stopped_at === 'number' ? m.stopped_at : null; };
  const stoppedAt = stopOf(D0);

  // ---- the shared time axis and the chart columns: one run's, or every run's on the union of their times ----
  let T, COLS = {}, UNITS = {}, LABEL = {};
  const keyOf = (j, n) => OVERLAY ? `${j}|${n}` : n;
  if (!OVERLAY) {
    T = U[0].T;
    COLS = U[0].S;
    Object.assign(UNITS, R.units || {});
    for (const n of Object.keys(COLS)) LABEL[n] = n;
  } else {
    const same = U.every(u => u.T.length === U[0].T.length && u.T.every((v, i) => v === U[0].T[i]));
    if (same) T = U[0].T;
    else { const all = new Float64Array(U.reduce((a, u) => a + u.T.length, 0)); let o = 0; for (const u of U) { all.set(u.T, o); o += u.T.length; }
      all.sort(); T = all.filter((v, i) => i === 0 || v !== all[i - 1]); }
    U.forEach((u, j) => {
      const map = same ? null : Array.from(u.T, t => lowerBound(T, t));
      for (const [n, c] of Object.entries(u.S)) {
        let col = c;
        if (map) { col = new Float32Array(T.length).fill(NaN); for (let i = 0; i < c.length; i++) col[map[i]] = c[i]; }
        const k = keyOf(j, n);
        COLS[k] = col;
        UNITS[k] = ((RUNS[j].report || {}).units || {})[n];
        if (UNITS[k] === undefined) UNITS[k] = '';
        LABEL[k] = `${runLabels[j]}: ${n}`;
      }
    });
  }
  const NAMES = [...new Set(U.flatMap(u => Object.keys(u.S)))];   // signal names (of any run)
  const t0 = T.length ? T[0] : 0;
  const tEnd = Math.max(T.length ? T[T.length - 1] : 0, ...RUNS.map(stopOf).filter(v => v !== null));
  SP.range = [t0, tEnd];
  SP.data = {T, cols: COLS};

  // Events on every chart and the replay's scrubber: the scene's node times before the stop, and the stop.
  const EVENTS = (R.events || []).filter(e => stoppedAt === null || e.t <= stoppedAt).map(e => ({...e}));
  RUNS.forEach((D, j) => { const s = stopOf(D), m = D.manifest || {};
    if (s !== null) EVENTS.push({t: s, label: (OVERLAY ? runLabels[j] + ' ' : '') + (m.outcome === 'fell' ? 'fell' : m.outcome), stop: true}); });
  EVENTS.sort((a, b) => a.t - b.t);
  EVENTS.forEach((e, i) => { e.n = i + 1; });
  SP.events = EVENTS;

  const unitOf = k => { const u = UNITS[k]; return u === undefined ? '' : u; };
  const unitText = u => u === '1' ? '' : u;
  function axisLabel(keys, prefix = '') {
    const us = [...new Set(keys.map(unitOf))];
    const q = prefix ? prefix + ' ' : '';
    if (us.length === 1) return us[0] === '1' ? (q || 'value') + ' (dimensionless)' : us[0] === '' ? (q || 'value') + ' [unit not known]' : `${q}[${us[0]}]`;
    return q + '[' + us.map(u => u === '' ? '?' : u).join(', ') + ']';
  }

  // ---- banner(s), metrics ----
  app.appendChild(el('h1', {}, OVERLAY ? `${RUNS.length} runs compared` : `Experiment <b>${esc(x.name || '')}</b>`));
  RUNS.forEach((D, j) => {
    const m = D.manifest || {}, st = D.state || {}, xx = m.experiment || {};
    let outcome = m.outcome || (st.manifest === false ? 'unknown' : 'unknown');
    let head = esc(m.outcome_text || outcome);
    const notes = (D.notes || []).slice();
    if (st.truncated) {
      head = `data truncated` + (m.outcome ? ` (the manifest says: ${esc(m.outcome_text || m.outcome)})` : '');
      outcome = 'truncated';
    } else if (st.manifest === false) { head = 'outcome unknown: manifest.json is missing'; outcome = 'partial'; }
    else if (m.complete === false && (!m.outcome || m.outcome === 'completed')) {
      // a manifest written for a run that did not end (interrupted, or still running)
      head = 'incomplete run' + (m.outcome_text && m.outcome_text !== 'completed' ? ': ' + esc(m.outcome_text) : '');
      outcome = 'partial';
    }
    const reason = m.stop_reason || m.stopped_because || m.interrupted;
    const incomplete = m.complete === false || st.truncated || st.manifest === false;
    const b = el('div', {class: 'banner ' + esc(outcome), id: j ? 'banner-' + j : 'banner', role: 'status'},
      (OVERLAY ? `<span class="runlabel">${esc(runLabels[j])}</span>: ` : '') + `<b>${head}</b>` +
      (incomplete ? ' &mdash; the data covers only part of the experiment' : '') +
      (reason ? `<div>stopped: ${esc(typeof reason === 'string' ? reason : JSON.stringify(reason))}</div>` : '') +
      notes.map(n => `<div class="note">${esc(n)}</div>`).join('') +
      `<div class="small muted">duration ${fmt(xx.duration)} s, step ${fmt(xx.step)} s, recorded every ${fmt(xx.record_every)} s ` +
      `(${D.rows} rows${st.recorded_rows !== undefined ? ` of ${st.recorded_rows} recorded` : ''}), seed ${esc(xx.seed)}; scene ${esc((m.scene_files || []).map(f => f.path).join(', '))}` +
      (Object.keys(m.overrides || {}).length ? '; --set ' + esc(Object.entries(m.overrides).map(([k, v]) => k + '=' + v).join(' ')) : '') + '</div>');
    app.appendChild(b);
  });

  // overlay: each run shown or hidden on every chart (#runs=0,2 shows runs 0 and 2 only)
  if (OVERLAY) {
    const box = el('div', {id: 'runs', class: 'small'}, 'Runs shown: ' + runLabels.map((l, j) =>
      `<label><input type="checkbox" data-run="${j}" checked> ${esc(l)}</label>`).join(' '));
    app.appendChild(box);
  }
  function metricCell(D, name) {
    const m = D.manifest || {}, xx = m.experiment || {}, values = D.metrics || {}, stop = stopOf(D);
    const d = ((D.report || {}).metrics || []).find(q => q.name === name);
    const end = stop !== null ? stop : (typeof xx.duration === 'number' ? xx.duration : null);
    const v = values[name], unit = d && d.unit ? unitText(d.unit) : '';
    const to = d ? (d.to === null ? (xx.duration !== undefined ? xx.duration : Infinity) : d.to) : null;
    if (!(name in values)) return {value: '', note: ''};
    if (v === null || v === undefined) {
      const notReached = end !== null && (d ? d.from >= end : stop !== null);
      return {value: `<span class="nr">${notReached ? 'not reached' : 'no value'}</span>`,
              note: notReached ? (stop !== null ? `the run stopped at ${fmt(stop, 6)} s, before the window` : `the run ended at ${fmt(end)} s, before the window`) : ''};
    }
    return {value: fmt(v, 5) + (OVERLAY && unit ? `&nbsp;<span class="unit">${esc(unit)}</span>` : ''),
            note: stop !== null && d && to > stop ? `window cut at ${fmt(stop, 6)} s (the run stopped)` : ''};
  }
  const metricNames = [...new Set(RUNS.flatMap(D => Object.keys(D.metrics || {})))];
  app.appendChild(el('h2', {}, 'Metrics'));
  if (!metricNames.length) app.appendChild(el('div', {id: 'metrics'}, '<p class="muted">none</p>'));
  else {
    const defs = {};
    for (const D of RUNS) for (const d of (D.report || {}).metrics || []) defs[d.name] = defs[d.name] || d;
    const win = d => d ? `${d.reducer} from ${fmt(d.from)} s to ${d.to === null ? 'the end' : fmt(d.to) + ' s'}` : '';
    const head = OVERLAY ? `<tr><th>metric</th>${runLabels.map(l => `<th>${esc(l)}</th>`).join('')}<th>unit</th><th>window</th></tr>`
                         : '<tr><th>metric</th><th>value</th><th>unit</th><th>window</th><th></th></tr>';
    const rows = metricNames.map(name => {
      const d = defs[name], unit = d && d.unit !== undefined ? (d.unit === '1' ? 'dimensionless' : d.unit === '' ? 'not known' : d.unit) : '';
      if (OVERLAY) return `<tr><td>${esc(name)}</td>${RUNS.map((D, j) => { const c = metricCell(D, name); return `<td class="num" data-metric="${esc(name)}" data-run="${j}" title="${esc(c.note)}">${c.value}</td>`; }).join('')}<td>${esc(unit)}</td><td>${win(d)}</td></tr>`;
      const c = metricCell(D0, name);
      return `<tr><td>${esc(name)}</td><td class="num" data-metric="${esc(name)}">${c.value}</td><td data-unit="${esc(name)}">${esc(unit)}</td><td>${win(d)}</td><td class="small">${c.note}</td></tr>`;
    }).join('');
    app.appendChild(el('div', {id: 'metrics'}, `<table class="data">${head}${rows}</table>`));
  }

  // ---- figures ----
  const has = n => COLS[keyOf(0, n)] || (OVERLAY && U.some((u, j) => COLS[keyOf(j, n)]));
  function defaultFigures() {
    const names = NAMES, used = new Set(), figs = [];
    const phases = names.filter(n => /\.phase(_pred)?(\[\d+\])?$/.test(n) && (((R.units || {})[n]) === 'rad' || (R.units || {})[n] === undefined));
    if (phases.length) {
      figs.push({name: 'phases', title: 'Phases', signals: phases});
      if (phases.length > 1) figs.push({name: 'phase_differences', title: `Phase differences (each minus ${phases[0]})`, signals: phases, differences: true});
      phases.forEach(n => used.add(n));
    }
    const styles = names.filter(n => /\.(style|w)(\[\d+\])?$/.test(n));
    const byIndex = {};
    for (const n of styles) { const m = n.match(/\[(\d+)\]$/); (byIndex[m ? m[1] : '0'] = byIndex[m ? m[1] : '0'] || []).push(n); used.add(n); }
    for (const [i, s] of Object.entries(byIndex)) figs.push({name: 'style_' + i, title: `Style component ${+i + 1}`, signals: s});
    const errs = names.filter(n => /\.error(\[\d+\])?$/.test(n));
    if (errs.length) { figs.push({name: 'error', title: 'Tracking error E(t)', signals: errs}); errs.forEach(n => used.add(n)); }
    for (const r of R.references || []) r.joints.forEach((j, i) => {
      const ref = `${r.target}[${i}]`;
      const angle = [`${r.body}.${j.name}.angle`, j.index === null ? null : `${r.body}.joints.angle[${j.index}]`].find(n => n && has(n));
      if (!angle || !has(ref)) return;
      RUNS.forEach((D, k) => { if (!unitOf(keyOf(k, ref))) UNITS[keyOf(k, ref)] = unitOf(keyOf(k, angle)); });
      figs.push({name: `reference_${r.body}_${j.name}`, title: `${r.body}.${j.name}: angle and its reference (${r.node}.target = ${r.target})`, signals: [angle, ref]});
      used.add(angle); used.add(ref);
    });
    const angles = names.filter(n => /\.angle$/.test(n) && !used.has(n));
    if (angles.length) { figs.push({name: 'joint_angles', title: 'Joint angles', signals: angles}); angles.forEach(n => used.add(n)); }
    const groups = {};
    for (const n of names) if (!used.has(n)) (groups[n.replace(/\[\d+\]$/, '')] = groups[n.replace(/\[\d+\]$/, '')] || []).push(n);
    for (const [g, s] of Object.entries(groups)) figs.push({name: g, title: g, signals: s});
    return figs;
  }
  function expand(sig) {
    if (NAMES.includes(sig)) return [sig];
    const e = NAMES.filter(n => n.startsWith(sig + '['));
    if (e.length) return e;
    if (sig.endsWith('.*')) return NAMES.filter(n => n.startsWith(sig.slice(0, -1)));
    return [];
  }

  const declared = (R.figures || []).length > 0;
  const FIGS = declared ? R.figures : defaultFigures();
  app.appendChild(el('h2', {}, 'Figures' + (declared ? '' : ' <span class="small muted">(defaults: the experiment declares no `figure`)</span>')));
  app.appendChild(el('div', {class: 'help'}, 'Drag to zoom in time, mouse wheel to zoom, Shift+drag to pan, double-click to show all; ' +
    'with the keyboard (Tab to a chart): arrows pan, + and \u2212 zoom, 0 shows all. ' +
    'Hover for values (the legend shows the recorded value at the cursor); the time cursor is shared by every chart and the replay. ' +
    'Charts draw each pixel column\u2019s minimum and maximum when there are more rows than pixels. ' +
    '<label><input type="checkbox" id="linkx" checked> zoom all charts together</label> ' +
    '<label><input type="checkbox" id="fulldata"> draw every row (no decimation)</label> ' +
    '<button id="copylink" type="button">copy link</button> <input id="link-out" class="small" readonly aria-label="link to this view" size="40" hidden>'));
  if (EVENTS.length) app.appendChild(el('div', {class: 'small events', id: 'events'}, 'Events: ' + EVENTS.map(e =>
    `<a href="#" data-t="${e.t}" class="${e.stop ? 'stop' : ''}">[${e.n}] ${esc(e.label)} (${fmt(+e.t, 6)} s)</a>`).join(', ')));
  const figBox = el('div', {id: 'figures'});
  app.appendChild(figBox);
  const linked = () => document.getElementById('linkx').checked;
  const fullData = () => document.getElementById('fulldata').checked;

  // Event lines and labels: a label goes in the first of four rows where it overlaps no other
  // label (to the left of its line when it would leave the plot), else its number [n] does,
  // else no label (the line stays; the list above the charts has them all).
  const eventsPlugin = () => ({hooks: {draw: [u => {
    const c = u.ctx, dpr = devicePixelRatio || 1, top = u.bbox.top, h = u.bbox.height, left = u.bbox.left, right = left + u.bbox.width;
    const rows = [[], [], [], []], placed = [];
    c.save();
    c.font = `${10 * dpr}px system-ui,sans-serif`;
    c.textBaseline = 'alphabetic';
    for (const e of EVENTS) {
      const px = u.valToPos(e.t, 'x', true);
      if (!(px >= left - 0.5 && px <= right + 0.5)) continue;
      c.strokeStyle = e.stop ? STOP_COLOR : EVENT_COLOR;
      c.lineWidth = (e.stop ? 2 : 1) * dpr;
      c.setLineDash(e.stop ? [] : [4 * dpr, 3 * dpr]);
      c.beginPath(); c.moveTo(px, top); c.lineTo(px, top + h); c.stroke();
      for (const text of [e.label, `[${e.n}]`]) {
        const w = c.measureText(text).width, pad = 3 * dpr;
        let x0 = px + pad;
        if (x0 + w > right) x0 = px - pad - w;
        if (x0 < left) continue;
        const r = rows.findIndex(row => row.every(([a, b]) => x0 + w + pad < a || x0 > b + pad));
        if (r < 0) continue;
        rows[r].push([x0, x0 + w]);
        const y = top + (11 + 12 * r) * dpr;
        c.fillStyle = 'rgba(255,255,255,0.85)';
        c.fillRect(x0 - dpr, y - 9 * dpr, w + 2 * dpr, 11 * dpr);
        c.fillStyle = e.stop ? STOP_COLOR : '#404040';
        c.textAlign = 'left';
        c.fillText(text, x0, y);
        placed.push({text, n: e.n, x0: x0 / dpr, x1: (x0 + w) / dpr, y0: (y - 9 * dpr) / dpr, y1: (y + 2 * dpr) / dpr, stop: !!e.stop});
        break;
      }
    }
    c.restore();
    u._spLabels = placed;
  }]}});

  // Decimated data for the chart's visible range (redone after every zoom and resize).
  function redecimate(ch) {
    const u = ch.u, {min, max} = u.scales.x, w = Math.max(50, Math.round(u.bbox.width / (devicePixelRatio || 1)));
    const key = `${min},${max},${w},${fullData()}`;
    if (key === ch.decKey) return;
    ch.decKey = key;
    ch.data = decimate(T, ch.cols, min, max, w, fullData());
    u.setData(ch.data);
  }
  function setRange(u, min, max) { u.setScale('x', {min, max}); }
  let syncing = false;
  function onScale(u, key) {
    if (key !== 'x') return;
    const ch = u._sp;
    if (ch) queueMicrotask(() => redecimate(ch));
    if (syncing || !linked()) return;
    syncing = true;
    const {min, max} = u.scales.x;
    for (const c of SP.charts) if (c.u && c.u !== u && (c.u.scales.x.min !== min || c.u.scales.x.max !== max)) c.u.setScale('x', {min, max});
    syncing = false;
  }
  function wheelZoomPlugin() {
    return {hooks: {ready: [u => {
      const over = u.over;
      over.addEventListener('wheel', e => {
        e.preventDefault();
        const {min, max} = u.scales.x, f = e.deltaY < 0 ? 0.8 : 1.25;
        const at = u.posToVal(e.offsetX, 'x');
        let a = at - (at - min) * f, b = at + (max - at) * f;
        if (b - a >= tEnd - t0) { a = t0; b = tEnd; }
        setRange(u, Math.max(t0, a), Math.min(tEnd, b));
      }, {passive: false});
      let pan = null;
      over.addEventListener('mousedown', e => {
        if (!e.shiftKey) return;
        e.stopImmediatePropagation(); e.preventDefault();
        pan = {x: e.clientX, min: u.scales.x.min, max: u.scales.x.max};
      }, true);
      window.addEventListener('mousemove', e => {
        if (!pan) return;
        const d = (e.clientX - pan.x) / u.bbox.width * (devicePixelRatio || 1) * (pan.max - pan.min);
        setRange(u, pan.min - d, pan.max - d);
      });
      window.addEventListener('mouseup', () => { pan = null; });
    }]}};
  }
  function valueAt(ch, s, u, idx) {   // the recorded value at the cursor's row (not the drawn envelope)
    if (idx === null || idx === undefined || !u.data[0].length) return '\u2013';
    const t = u.data[0][idx], i = Math.min(T.length - 1, lowerBound(T, t));
    const v = ch.cols[s - 1][i];
    return Number.isFinite(v) ? fmt(v, 5) : '\u2013';
  }

  const DASH = [[], [7, 4], [2, 3], [10, 3, 2, 3]];
  function makeChart(fig) {
    const box = el('div', {class: 'fig', 'data-figure': fig.name});
    figBox.appendChild(box);
    const head = el('div', {class: 'fighead'});
    head.appendChild(el('h3', {}, esc(fig.title || fig.name)));
    box.appendChild(head);
    // Colour per declared signal; the elements of a vector share it with a dash pattern each
    // (overlay: each run its own dash, each signal its own colour).
    const sigs = [];   // {name, colour index, dash}
    fig.signals.forEach((s, i) => expand(s).forEach((n, j, all) => sigs.push({n, ci: all.length > 1 ? i : sigs.length, dash: all.length > 1 ? DASH[j % DASH.length] : []})));
    let keys = [], style = [], labels = [], cols = [], runOf = [];
    if (fig.differences) {
      RUNS.forEach((D, r) => {
        const ref = COLS[keyOf(r, sigs.length ? sigs[0].n : '')];
        if (!ref) return;
        sigs.slice(1).forEach((s, i) => {
          const c = COLS[keyOf(r, s.n)];
          if (!c) return;
          const d = new Float32Array(T.length);
          for (let k = 0; k < T.length; k++) d[k] = wrapPi(c[k] - ref[k]);
          keys.push(keyOf(r, s.n)); cols.push(d); runOf.push(r);
          labels.push((OVERLAY ? runLabels[r] + ': ' : '') + `${s.n} \u2212 ${sigs[0].n}`);
          style.push({stroke: COLORS[i % COLORS.length], dash: OVERLAY ? DASH[r % DASH.length] : []});
        });
      });
    } else {
      RUNS.forEach((D, r) => sigs.forEach((s, i) => {
        const k = keyOf(r, s.n);
        if (!COLS[k]) return;
        keys.push(k); cols.push(COLS[k]); labels.push(LABEL[k]); runOf.push(r);
        style.push(OVERLAY ? {stroke: COLORS[i % COLORS.length], dash: DASH[r % DASH.length]} : {stroke: COLORS[s.ci % COLORS.length], dash: s.dash});
      }));
    }
    if (!cols.length) {
      box.appendChild(el('p', {class: 'nr'}, 'none of its signals is recorded: ' + esc(fig.signals.join(', '))));
      SP.charts.push({name: fig.name, u: null, missing: true});
      return;
    }
    const tools = el('span', {class: 'tools'}, '<button type="button" data-export="png">PNG</button> <button type="button" data-export="svg">SVG</button> ' +
      '<button type="button" data-export="csv" title="the visible time range, every recorded row">CSV</button>');
    head.appendChild(tools);
    const yLabel = fig.differences ? axisLabel(keys, 'difference') : axisLabel(keys);
    const width = () => Math.max(320, box.clientWidth - 16);
    const ch = {name: fig.name, fig, keys, cols, series: labels, runOf};
    const opts = {
      width: width(), height: 260,
      cursor: {sync: {key: 'sp-time', setSeries: false, filters: {pub: type => type !== 'mousedown' && type !== 'mouseup' && type !== 'dblclick'}},
               drag: {x: true, y: false, setScale: true},
               bind: {dblclick: u => () => { setRange(u, t0, tEnd); return null; }}},
      scales: {x: {time: false, auto: false, range: (u, mn, mx) => (mn === null || mx === null ? [t0, tEnd] : [mn, mx])}},
      axes: [{label: 't [s]', grid: {stroke: '#eee'}, ticks: {stroke: '#ccc'}},
             {label: yLabel, grid: {stroke: '#eee'}, ticks: {stroke: '#ccc'}, size: 64, values: tickValues}],
      series: [{label: 't [s]', value: (u, v) => v === null ? '\u2013' : v.toFixed(3)},
               ...labels.map((l, i) => ({label: l + (unitText(unitOf(keys[i])) ? ` [${unitOf(keys[i])}]` : ''),
                                         stroke: style[i].stroke, dash: style[i].dash, width: 1.4, points: {show: false}, spanGaps: OVERLAY,
                                         value: (u, v, s, idx) => valueAt(ch, s, u, idx)}))],
      hooks: {setScale: [onScale],
              setSize: [u => { if (u._sp) queueMicrotask(() => redecimate(u._sp)); }],
              setCursor: [u => { if (SP.replay && u.cursor.idx !== null && u.cursor.idx !== undefined && u.data[0].length) SP.replay.hover(u.data[0][u.cursor.idx]); }]},
      plugins: [eventsPlugin(), wheelZoomPlugin()],
    };
    if (fig.differences) opts.scales.y = {range: () => [-Math.PI, Math.PI]};
    ch.data = decimate(T, cols, t0, tEnd, width() - 80, fullData());
    const u = new uPlot(opts, ch.data, box);
    u._sp = ch;
    ch.u = u;
    u.setScale('x', {min: t0, max: tEnd});
    dashSamples(u);
    chartKeys(u, () => [t0, tEnd], setRange);
    u.over.setAttribute('aria-label', `${fig.title || fig.name}: chart of ${labels.join(', ')}; arrows pan, + and - zoom, 0 shows all`);
    const cur = el('div', {class: 'cursor'});
    u.over.appendChild(cur);
    ch.cursor = cur;
    SP.charts.push(ch);
    tools.addEventListener('click', async e => {
      const b = e.target.closest('button[data-export]');
      if (!b) return;
      const kind = b.dataset.export, title = fig.title || fig.name;
      if (kind === 'png') download(`${fig.name}.png`, await chartPng(u, title));
      else if (kind === 'svg') download(`${fig.name}.svg`, new Blob([SP.svgOf(fig.name)], {type: 'image/svg+xml'}));
      else download(`${fig.name}.csv`, new Blob([SP.csvOf(fig.name)], {type: 'text/csv'}));
    });
    new ResizeObserver(() => { const w = width(); if (Math.abs(w - u.width) > 2) u.setSize({width: w, height: 260}); }).observe(box);
  }
  FIGS.forEach(makeChart);
  SP.timing.charts = performance.now();
  SP.redecimate = () => SP.charts.forEach(c => c.u && redecimate(c));
  document.getElementById('fulldata').addEventListener('change', SP.redecimate);

  // Figure export: SVG of the chart as drawn, CSV of every recorded row in the visible range.
  SP.svgOf = name => {
    const c = SP.charts.find(q => q.name === name);
    return chartSvg(c.u, {title: c.fig.title || c.fig.name,
      lines: EVENTS.map(e => ({x: e.t, color: e.stop ? STOP_COLOR : EVENT_COLOR, dash: e.stop ? '' : '4 3', label: e.label}))});
  };
  SP.csvOf = name => {
    const c = SP.charts.find(q => q.name === name), {min, max} = c.u.scales.x;
    const head = ['t [s]', ...c.u.series.slice(1).map(s => s.label)].map(h => /[",]/.test(h) ? `"${h.replace(/"/g, '""')}"` : h).join(',');
    const lines = [head];
    for (let i = lowerBound(T, min); i < T.length && T[i] <= max; i++)
      lines.push([String(T[i]), ...c.cols.map(col => Number.isFinite(col[i]) ? String(+col[i].toPrecision(9)) : '')].join(','));
    return lines.join('\n') + '\n';
  };

  // The replay's time on every chart (a thin line; cheap, no redraw of the chart).
  SP.showTime = t => {
    SP.time = t;
    for (const c of SP.charts) {
      if (!c.u) continue;
      const px = c.u.valToPos(t, 'x');
      const inside = px >= 0 && px <= c.u.over.clientWidth;
      c.cursor.style.display = inside ? 'block' : 'none';
      c.cursor.style.left = px + 'px';
      c.cursor.style.height = c.u.over.clientHeight + 'px';
    }
  };

  // ---- "copy link": the zoom and the time in the page's address (#x=min,max&t=time) ----
  const linkOut = document.getElementById('link-out');
  SP.link = () => {
    const c = SP.charts.find(q => q.u);
    const parts = [];
    if (c) parts.push(`x=${+c.u.scales.x.min.toPrecision(10)},${+c.u.scales.x.max.toPrecision(10)}`);
    const t = SP.replay && SP.replay.time() !== null ? SP.replay.time() : SP.time;
    if (typeof t === 'number') parts.push(`t=${+t.toPrecision(10)}`);
    if (OVERLAY) parts.push('runs=' + [...document.querySelectorAll('#runs input[data-run]:checked')].map(x => x.dataset.run).join(','));
    return location.href.split('#')[0] + '#' + parts.join('&');
  };
  document.getElementById('copylink').addEventListener('click', () => {
    const url = SP.link();
    history.replaceState(null, '', url);
    linkOut.hidden = false;
    linkOut.value = url;
    linkOut.select();
    if (navigator.clipboard) navigator.clipboard.writeText(url).catch(() => {});
  });
  SP.showRuns = shown => {   // overlay: the runs (indices) whose series are drawn
    document.querySelectorAll('#runs input[data-run]').forEach(i => { i.checked = shown.includes(+i.dataset.run); });
    for (const c of SP.charts) if (c.u) c.runOf.forEach((r, i) => { const show = shown.includes(r); if (c.u.series[i + 1].show !== show) c.u.setSeries(i + 1, {show}); });
  };
  document.querySelectorAll('#runs input[data-run]').forEach(i => i.addEventListener('change', () =>
    SP.showRuns([...document.querySelectorAll('#runs input[data-run]:checked')].map(x => +x.dataset.run))));
  function applyHash() {
    const h = new URLSearchParams(location.hash.slice(1));
    const runs = (h.get('runs') || '').split(',').filter(v => v !== '').map(Number).filter(Number.isInteger);
    if (OVERLAY && runs.length) SP.showRuns(runs);
    const xr = (h.get('x') || '').split(',').map(Number);
    if (xr.length === 2 && xr.every(Number.isFinite) && xr[1] > xr[0]) {
      for (const c of SP.charts) if (c.u) c.u.setScale('x', {min: xr[0], max: xr[1]});
    }
    const t = parseFloat(h.get('t'));
    if (Number.isFinite(t)) { SP.showTime(t); if (SP.replay) SP.replay.setTime(t); }
    return Number.isFinite(t) ? t : null;
  }
  const hashTime = applyHash();
  window.addEventListener('hashchange', applyHash);
  document.querySelectorAll('#events a[data-t]').forEach(a => a.onclick = e => {
    e.preventDefault();
    const t = +a.dataset.t;
    SP.showTime(t);
    if (SP.replay) SP.replay.setTime(t);
  });

  // ---- replay (a run page with recorded link positions; three.js is embedded only then) ----
  if (!OVERLAY) {
    app.appendChild(el('h2', {}, '3D replay'));
    const replayBox = el('div', {id: 'replay'});
    app.appendChild(replayBox);
    if (typeof startReplay === 'function' && U[0].replay) {
      startReplay(replayBox, D0, U[0].replay, EVENTS).then(r => {
        SP.timing.replay = performance.now(); SP.replay = r;
        if (hashTime !== null) r.setTime(hashTime);
      }).catch(e => {
        replayBox.innerHTML = `<p class="nr">The replay could not start: ${esc(e.message || e)}</p>`;
        SP.replayError = String(e.message || e);
      });
    } else {
      replayBox.innerHTML = '<p class="muted" id="no-replay">No link positions were recorded, so there is nothing to replay ' +
        '(add e.g. <code>robot.pelvis.pos, robot.l_foot.pos, ...</code> to <code>record</code>).</p>';
      SP.replayError = 'nothing to replay';
      SP.noReplay = true;
    }
  }

  app.appendChild(el('h2', {}, 'Manifest'));
  RUNS.forEach((D, j) => {
    const det = el('details', {}, `<summary>manifest.json${OVERLAY ? ' of ' + esc(runLabels[j]) : ''}</summary>`);
    det.appendChild(el('pre', {}, esc(JSON.stringify(D.report ? {...(D.manifest || {}), report: D.report} : (D.manifest || {}), null, 2))));
    app.appendChild(det);
  });
  SP.ready = true;
}
