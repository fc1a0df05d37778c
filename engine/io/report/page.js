// The run report (docs/report.md): banner, metrics, figures (uPlot), 3D replay (replay.js).
// DATA = {manifest, metrics, report: {figures, metrics, events, units, bodies, couplings,
// ground_z}, rows, t (float64, base64), series: {name: float32 base64}, replay}.
'use strict';
const SP = window.SP = {charts: [], replay: null, errors: [], timing: {script: performance.now()}};
const TAU = 2 * Math.PI;

const M = DATA.manifest || {}, R = DATA.report || {}, UNITS = R.units || {};
const T = Array.from(new Float64Array(b64bytes(DATA.t)));
const SERIES = {};
for (const [k, v] of Object.entries(DATA.series || {})) SERIES[k] = withGaps(new Float32Array(b64bytes(v)));
const stoppedAt = (M.outcome && M.outcome !== 'completed' && typeof M.stopped_at === 'number') ? M.stopped_at : null;

// Events marked on every chart and on the replay's scrubber: node times and the fall.
const EVENTS = (R.events || []).slice();
if (stoppedAt !== null) EVENTS.push({t: stoppedAt, label: M.outcome === 'fell' ? 'fell' : M.outcome, stop: true});

function unitOf(name) {
  const u = UNITS[name];
  return u === undefined ? '' : u;
}
function unitText(u) { return u === '1' ? '' : u; }
function axisLabel(names, prefix = '') {
  const us = [...new Set(names.map(unitOf))];
  const q = prefix ? prefix + ' ' : '';
  if (us.length === 1) return us[0] === '1' ? (q || 'value') + ' (dimensionless)' : us[0] === '' ? (q || 'value') + ' [unit not known]' : `${q}[${us[0]}]`;
  return q + '[' + us.map(u => u === '' ? '?' : u).join(', ') + ']';
}

// ---- banner, metrics, manifest ----
const app = document.getElementById('app');
const x = M.experiment || {};
app.appendChild(el('h1', {}, `Experiment <b>${esc(x.name || '')}</b>`));
const outcome = M.outcome || 'unknown';
app.appendChild(el('div', {class: 'banner ' + esc(outcome), id: 'banner'},
  `<b>${esc(M.outcome_text || outcome)}</b>` + (M.complete ? '' : ' &mdash; the data covers only part of the experiment') +
  `<div class="small muted">duration ${fmt(x.duration)} s, step ${fmt(x.step)} s, recorded every ${fmt(x.record_every)} s ` +
  `(${DATA.rows} rows), seed ${esc(x.seed)}; scene ${esc((M.scene_files || []).map(f => f.path).join(', '))}` +
  (Object.keys(M.overrides || {}).length ? '; --set ' + esc(Object.entries(M.overrides).map(([k, v]) => k + '=' + v).join(' ')) : '') + '</div>'));

function metricRows() {
  const values = DATA.metrics || {}, defs = {};
  const end = stoppedAt !== null ? stoppedAt : (typeof x.duration === 'number' ? x.duration : null);
  for (const d of R.metrics || []) defs[d.name] = d;
  return Object.keys(values).map(name => {
    const v = values[name], d = defs[name];
    const to = d ? (d.to === null ? (x.duration !== undefined ? x.duration : Infinity) : d.to) : null;
    const win = d ? `${d.reducer} from ${fmt(d.from)} s to ${d.to === null ? 'the end' : fmt(d.to) + ' s'}` : '';
    let value, note = '';
    if (v === null || v === undefined) {
      // not reached: the window starts at or after the end of the data (the fall, or the end
      // of a shortened experiment)
      const notReached = end !== null && (d ? d.from >= end : stoppedAt !== null);
      value = `<span class="nr">${notReached ? 'not reached' : 'no value'}</span>`;
      if (notReached) note = stoppedAt !== null ? `the run stopped at ${fmt(stoppedAt)} s, before the window` : `the run ended at ${fmt(end)} s, before the window`;
    } else {
      value = fmt(v, 5);
      if (stoppedAt !== null && d && to > stoppedAt) note = `window cut at ${fmt(stoppedAt)} s (the run stopped)`;
    }
    return `<tr><td>${esc(name)}</td><td class="num" data-metric="${esc(name)}">${value}</td><td>${win}</td><td class="small">${note}</td></tr>`;
  }).join('');
}
app.appendChild(el('h2', {}, 'Metrics'));
app.appendChild(el('div', {id: 'metrics'}, Object.keys(DATA.metrics || {}).length
  ? `<table><tr><th>metric</th><th>value</th><th>window</th><th></th></tr>${metricRows()}</table>` : '<p class="muted">none</p>'));

// ---- figures ----
function defaultFigures() {
  const names = Object.keys(SERIES), used = new Set(), figs = [];
  const phases = names.filter(n => /\.phase(_pred)?(\[\d+\])?$/.test(n) && unitOf(n) === 'rad');
  if (phases.length) {
    figs.push({name: 'phases', title: 'Phases', signals: phases});
    if (phases.length > 1) figs.push({name: 'phase_differences', title: `Phase differences (each minus ${phases[0]})`, signals: phases, differences: true});
    phases.forEach(n => used.add(n));
  }
  // Style components: one figure per component, every style signal's component overlaid.
  const styles = names.filter(n => /\.(style|w)(\[\d+\])?$/.test(n));
  const byIndex = {};
  for (const n of styles) { const m = n.match(/\[(\d+)\]$/); (byIndex[m ? m[1] : '0'] = byIndex[m ? m[1] : '0'] || []).push(n); used.add(n); }
  for (const [i, s] of Object.entries(byIndex)) figs.push({name: 'style_' + i, title: `Style component ${+i + 1}`, signals: s});
  const errs = names.filter(n => /\.error(\[\d+\])?$/.test(n));
  if (errs.length) { figs.push({name: 'error', title: 'Tracking error E(t)', signals: errs}); errs.forEach(n => used.add(n)); }
  // Joint angle against its PD reference (Fig. 16), where both are recorded.
  for (const r of R.references || []) r.joints.forEach((j, i) => {
    const ref = `${r.target}[${i}]`;
    const angle = [`${r.body}.${j.name}.angle`, j.index === null ? null : `${r.body}.joints.angle[${j.index}]`].find(n => n && SERIES[n]);
    if (!angle || !SERIES[ref]) return;
    if (!unitOf(ref)) UNITS[ref] = unitOf(angle);   // a servo's reference is in its joint's unit
    figs.push({name: `reference_${r.body}_${j.name}`, title: `${r.body}.${j.name}: angle and its reference (${r.node}.target = ${r.target})`, signals: [angle, ref]});
    used.add(angle); used.add(ref);
  });
  const angles = names.filter(n => /\.angle$/.test(n) && !used.has(n));
  if (angles.length) { figs.push({name: 'joint_angles', title: 'Joint angles', signals: angles}); angles.forEach(n => used.add(n)); }
  // Everything else, one figure per signal (its elements together).
  const groups = {};
  for (const n of names) if (!used.has(n)) (groups[n.replace(/\[\d+\]$/, '')] = groups[n.replace(/\[\d+\]$/, '')] || []).push(n);
  for (const [g, s] of Object.entries(groups)) figs.push({name: g, title: g, signals: s});
  return figs;
}
// A declared signal may name a whole vector ("robot.base.pos"): its recorded elements.
function expand(sig) {
  if (SERIES[sig]) return [sig];
  const el = Object.keys(SERIES).filter(n => n.startsWith(sig + '['));
  if (el.length) return el;
  if (sig.endsWith('.*')) return Object.keys(SERIES).filter(n => n.startsWith(sig.slice(0, -1)));
  return [];
}
function wrapPi(v) { return v - TAU * Math.floor((v + Math.PI) / TAU); }

const declared = (R.figures || []).length > 0;
const FIGS = declared ? R.figures : defaultFigures();
app.appendChild(el('h2', {}, 'Figures' + (declared ? '' : ' <span class="small muted">(defaults: the experiment declares no `figure`)</span>')));
app.appendChild(el('div', {class: 'help'}, 'Drag to zoom in time, mouse wheel to zoom, Shift+drag to pan, double-click to show all. ' +
  'Hover for values; the time cursor is shared by every chart and the replay (hover a chart while the replay is paused to move it). ' +
  '<label><input type="checkbox" id="linkx" checked> zoom all charts together</label>'));
const figBox = el('div', {id: 'figures'});
app.appendChild(figBox);

const eventsPlugin = () => ({hooks: {draw: [u => {
  const c = u.ctx, top = u.bbox.top, h = u.bbox.height, dpr = devicePixelRatio || 1;
  c.save();
  c.font = `${10 * dpr}px system-ui,sans-serif`;
  let lastX = -1e9, row = 0;
  for (const e of EVENTS) {
    const px = u.valToPos(e.t, 'x', true);
    if (px < u.bbox.left || px > u.bbox.left + u.bbox.width) continue;
    c.strokeStyle = e.stop ? '#c00' : '#888';
    c.lineWidth = (e.stop ? 2 : 1) * dpr;
    c.setLineDash(e.stop ? [] : [4 * dpr, 3 * dpr]);
    c.beginPath(); c.moveTo(px, top); c.lineTo(px, top + h); c.stroke();
    row = px - lastX < 90 * dpr ? row + 1 : 0;
    lastX = px;
    c.fillStyle = e.stop ? '#c00' : '#555';
    c.fillText(e.label, px + 3 * dpr, top + (11 + 11 * (row % 4)) * dpr);
  }
  c.restore();
}]}});

let syncing = false;
function onScale(u, key) {
  if (key !== 'x' || syncing || !document.getElementById('linkx').checked) return;
  syncing = true;
  const {min, max} = u.scales.x;
  for (const c of SP.charts) if (c.u !== u) c.u.setScale('x', {min, max});
  syncing = false;
}
function wheelZoomPlugin() {
  return {hooks: {ready: [u => {
    const over = u.over;
    over.addEventListener('wheel', e => {
      e.preventDefault();
      const {min, max} = u.scales.x, f = e.deltaY < 0 ? 0.8 : 1.25;
      const at = u.posToVal(e.offsetX, 'x');
      const t0 = T[0], t1 = T[T.length - 1];
      let a = at - (at - min) * f, b = at + (max - at) * f;
      if (b - a >= t1 - t0) { a = t0; b = t1; }
      u.setScale('x', {min: Math.max(t0, a), max: Math.min(t1, b)});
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
      u.setScale('x', {min: pan.min - d, max: pan.max - d});
    });
    window.addEventListener('mouseup', () => { pan = null; });
  }]}};
}

function makeChart(fig, idx) {
  const box = el('div', {class: 'fig', 'data-figure': fig.name});
  figBox.appendChild(box);
  // Colour per declared signal; the elements of a vector share it with a dash pattern each.
  let names = [], style = {};
  const DASH = [[], [7, 4], [2, 3], [10, 3, 2, 3]];
  fig.signals.forEach((s, i) => expand(s).forEach((n, j, all) => {
    names.push(n);
    style[n] = {stroke: COLORS[(all.length > 1 ? i : names.length - 1) % COLORS.length], dash: all.length > 1 ? DASH[j % DASH.length] : []};
  }));
  box.appendChild(el('h3', {}, esc(fig.title || fig.name)));
  if (!names.length) {
    box.appendChild(el('p', {class: 'nr'}, 'none of its signals is recorded: ' + esc(fig.signals.join(', '))));
    SP.charts.push({name: fig.name, u: null, missing: true});
    return;
  }
  let data, labels;
  if (fig.differences) {
    const ref = SERIES[names[0]];
    labels = names.slice(1).map(n => `${n} \u2212 ${names[0]}`);
    data = [T, ...names.slice(1).map(n => SERIES[n].map((v, i) => v === null || ref[i] === null ? null : wrapPi(v - ref[i])))];
  } else {
    labels = names;
    data = [T, ...names.map(n => SERIES[n])];
  }
  const yLabel = fig.differences ? axisLabel(names, 'difference') : axisLabel(names);
  const width = () => Math.max(320, box.clientWidth - 16);
  const opts = {
    width: width(), height: 260,
    cursor: {sync: {key: 'sp-time', setSeries: false}, drag: {x: true, y: false, setScale: true}},
    scales: {x: {time: false}},
    axes: [{label: 't [s]', grid: {stroke: '#eee'}, ticks: {stroke: '#ccc'}},
           {label: yLabel, grid: {stroke: '#eee'}, ticks: {stroke: '#ccc'}, size: 64, values: tickValues}],
    series: [{label: 't [s]', value: (u, v) => v === null ? '' : v.toFixed(3)},
             ...labels.map((l, i) => ({label: l + (unitText(unitOf(names[fig.differences ? i + 1 : i])) ? ` [${unitOf(names[fig.differences ? i + 1 : i])}]` : ''),
                                       stroke: style[names[fig.differences ? i + 1 : i]].stroke, dash: style[names[fig.differences ? i + 1 : i]].dash,
                                       width: 1.4, points: {show: false},
                                       value: (u, v) => v === null ? '\u2013' : fmt(v, 5)}))],
    hooks: {setScale: [onScale], setCursor: [u => { if (SP.replay && u.cursor.idx !== null && u.cursor.idx !== undefined) SP.replay.hover(T[u.cursor.idx]); }]},
    plugins: [eventsPlugin(), wheelZoomPlugin()],
  };
  if (fig.differences) opts.scales.y = {range: () => [-Math.PI, Math.PI]};
  const u = new uPlot(opts, data, box);
  const cur = el('div', {class: 'cursor'});
  u.over.appendChild(cur);
  SP.charts.push({name: fig.name, u, cursor: cur, series: labels});
  new ResizeObserver(() => { const w = width(); if (Math.abs(w - u.width) > 2) u.setSize({width: w, height: 260}); }).observe(box);
}
FIGS.forEach(makeChart);
SP.timing.charts = performance.now();

// The replay's time on every chart (a thin line; cheap, no redraw of the chart).
SP.showTime = t => {
  for (const c of SP.charts) {
    if (!c.u) continue;
    const px = c.u.valToPos(t, 'x');
    const inside = px >= 0 && px <= c.u.over.clientWidth;
    c.cursor.style.display = inside ? 'block' : 'none';
    c.cursor.style.left = px + 'px';
    c.cursor.style.height = c.u.over.clientHeight + 'px';
  }
};

// ---- replay ----
app.appendChild(el('h2', {}, '3D replay'));
const replayBox = el('div', {id: 'replay'});
app.appendChild(replayBox);
if (typeof startReplay === 'function') {
  startReplay(replayBox, DATA, EVENTS).then(r => { SP.timing.replay = performance.now(); SP.replay = r; }).catch(e => {
    replayBox.innerHTML = `<p class="nr">The replay could not start: ${esc(e.message || e)}</p>`;
    SP.replayError = String(e.message || e);
  });
}

app.appendChild(el('h2', {}, 'Manifest'));
const det = el('details', {}, '<summary>manifest.json</summary>');
det.appendChild(el('pre', {}, esc(JSON.stringify(M, null, 2))));
app.appendChild(det);
SP.ready = true;
