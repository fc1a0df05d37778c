// The sweep index page (docs/report.md): one row per point (swept values, outcome, metrics,
// a link to the point's report) and each metric plotted against the swept value.
// DATA = {scene, swept: [names], points: [{point, dir, params?: {name: {value, text}},
// outcome, complete, error?, metrics: {name: number|null}, report?}]}.
'use strict';
const SP = window.SP = {charts: [], errors: []};
// The swept values of a point: from "params" (the current sweep.json) or parsed from its
// name "k_h=10 /s,k_r=40 /s" (the older one).
function params(p) {
  if (p.params && typeof p.params === 'object') {
    const out = {};
    for (const [k, v] of Object.entries(p.params)) out[k] = typeof v === 'object' && v !== null ? (v.text !== undefined ? String(v.text) : String(v.value)) : String(v);
    return out;
  }
  const out = {};
  for (const part of String(p.point || '').split(',')) {
    const i = part.indexOf('=');
    if (i > 0) out[part.slice(0, i)] = part.slice(i + 1);
  }
  return out;
}
const numberOf = text => parseFloat(text);
const unitOf = text => String(text).replace(/^\s*[-+0-9.eE]+\s*/, '');

const points = DATA.points || [];
const swept = (DATA.swept && DATA.swept.length) ? DATA.swept : Object.keys(points.length ? params(points[0]) : {});
const metricNames = [...new Set(points.flatMap(p => Object.keys(p.metrics || {})))];
const app = document.getElementById('app');
app.appendChild(el('h1', {}, `Sweep${DATA.scene ? ' of ' + esc(DATA.scene) : ''}: ${esc(swept.join(' \u00d7 '))}`));
const counts = {};
for (const p of points) counts[p.outcome || 'not run'] = (counts[p.outcome || 'not run'] || 0) + 1;
app.appendChild(el('div', {class: 'banner ' + (counts.completed === points.length ? 'completed' : 'fell'), id: 'banner'},
  `<b>${points.length} points</b>: ` + Object.entries(counts).map(([k, v]) => `${v} ${esc(k)}`).join(', ')));

// ---- plots: each metric against the first swept parameter (one line per value of the others) ----
app.appendChild(el('h2', {}, 'Metrics against the swept values'));
app.appendChild(el('div', {class: 'help'}, 'Points that did not complete are marked (red lines); a metric whose window the run did not reach has no point. ' +
  'Drag to zoom, double-click to show all.'));
const figBox = el('div', {id: 'figures'});
app.appendChild(figBox);
const xName = swept[0];
const rows = points.map(p => ({p, par: params(p)}));
const xs = [...new Set(rows.map(r => numberOf(r.par[xName])).filter(Number.isFinite))].sort((a, b) => a - b);
const xUnit = rows.length ? unitOf(rows[0].par[xName] || '') : '';
const logX = xs.length > 2 && xs[0] > 0 && xs[xs.length - 1] / xs[0] >= 30;
const others = swept.slice(1);
const groupKey = r => others.map(o => `${o}=${r.par[o]}`).join(', ');
const groups = [...new Set(rows.map(groupKey))];
const stops = rows.filter(r => r.p.outcome && r.p.outcome !== 'completed').map(r => ({x: numberOf(r.par[xName]), label: r.p.outcome}));

const marksPlugin = () => ({hooks: {draw: [u => {
  const c = u.ctx, dpr = devicePixelRatio || 1;
  c.save();
  c.strokeStyle = '#c00'; c.fillStyle = '#c00'; c.lineWidth = dpr; c.setLineDash([4 * dpr, 3 * dpr]);
  c.font = `${10 * dpr}px system-ui,sans-serif`;
  for (const s of stops) {
    const px = u.valToPos(s.x, 'x', true);
    if (!Number.isFinite(px) || px < u.bbox.left || px > u.bbox.left + u.bbox.width) continue;
    c.beginPath(); c.moveTo(px, u.bbox.top); c.lineTo(px, u.bbox.top + u.bbox.height); c.stroke();
    c.fillText(s.label, px + 3 * dpr, u.bbox.top + 12 * dpr);
  }
  c.restore();
}]}});

if (xName !== undefined && xs.length) {
  for (const m of metricNames) {
    const box = el('div', {class: 'fig', 'data-figure': m});
    figBox.appendChild(box);
    box.appendChild(el('h3', {}, `${esc(m)} against ${esc(xName)}`));
    const data = [xs];
    for (const g of groups) data.push(xs.map(x => {
      const r = rows.find(r => groupKey(r) === g && numberOf(r.par[xName]) === x);
      const v = r && r.p.metrics ? r.p.metrics[m] : null;
      return typeof v === 'number' && Number.isFinite(v) ? v : null;
    }));
    const width = () => Math.max(320, box.clientWidth - 16);
    const u = new uPlot({
      width: width(), height: 260,
      scales: {x: {time: false, distr: logX ? 3 : 1}},
      cursor: {drag: {x: true, y: false, setScale: true}},
      axes: [{label: `${xName}${xUnit ? ' [' + xUnit.trim() + ']' : ''}${logX ? ' (log scale)' : ''}`, grid: {stroke: '#eee'}},
             {label: m, grid: {stroke: '#eee'}, size: 64, values: tickValues}],
      series: [{label: xName, value: (u, v) => v === null ? '' : fmt(v)},
               ...groups.map((g, i) => ({label: g || m, stroke: COLORS[i % COLORS.length], width: 1.5, spanGaps: false,
                                         points: {show: true, size: 7, fill: COLORS[i % COLORS.length]},
                                         value: (u, v) => v === null ? '\u2013' : fmt(v, 5)}))],
      plugins: [marksPlugin()],
    }, data, box);
    SP.charts.push({name: m, u});
    new ResizeObserver(() => { const w = width(); if (Math.abs(w - u.width) > 2) u.setSize({width: w, height: 260}); }).observe(box);
  }
}

// ---- the table ----
app.appendChild(el('h2', {}, 'Points'));
const head = `<tr><th>point</th>${swept.map(s => `<th>${esc(s)}</th>`).join('')}<th>outcome</th>` +
  metricNames.map(m => `<th>${esc(m)}</th>`).join('') + '<th>report</th></tr>';
const body = rows.map(({p, par}) => {
  const fell = p.outcome && p.outcome !== 'completed';
  const cells = metricNames.map(m => {
    const v = p.metrics ? p.metrics[m] : undefined;
    if (typeof v === 'number') return `<td class="num">${fmt(v, 5)}</td>`;
    const w = (p.windows || []).find(w => w.name === m);
    const notReached = v === null && (w && typeof p.end === 'number' ? w.from >= p.end : fell);
    return `<td class="nr">${notReached ? 'not reached' : v === null ? 'no value' : ''}</td>`;
  }).join('');
  const out = esc(p.outcome || (p.error ? 'error' : 'not run')) + (p.stopped_at !== undefined ? ` at ${fmt(p.stopped_at)} s` : '') +
    (p.error ? `<div class="small nr">${esc(p.error)}</div>` : '') + (p.skipped ? `<div class="small muted">${esc(p.skipped)}</div>` : '');
  return `<tr><td>${esc(p.point || '')}</td>${swept.map(s => `<td>${esc(par[s] || '')}</td>`).join('')}<td>${out}</td>${cells}` +
    `<td>${p.report ? `<a href="${esc(p.report)}">report</a>` : ''}</td></tr>`;
}).join('');
app.appendChild(el('div', {id: 'points'}, `<table>${head}${body}</table>`));
SP.ready = true;
