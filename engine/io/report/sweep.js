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
app.appendChild(el('div', {class: 'help'}, 'Points that did not complete are marked (a red line, and their value drawn as a hollow red ring: a window the run cut short); ' +
  'a metric whose window the run did not reach has no point. ' +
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
const stopped = r => !!(r.p.outcome && r.p.outcome !== 'completed');
const stops = rows.filter(stopped).map(r => ({x: numberOf(r.par[xName]), label: r.p.outcome + (typeof r.p.stopped_at === 'number' ? ` at ${fmt(r.p.stopped_at)} s` : '')}));
// A metric's unit, from a point's manifest (report.metrics[].unit).
const metricUnit = m => { for (const r of rows) { const w = (r.p.windows || []).find(w => w.name === m); if (w && w.unit !== undefined) return w.unit; } return undefined; };
// Whether a point's window for metric m was cut by its stop (the value covers only part of it).
const cutAt = (r, m) => {
  if (!stopped(r) || typeof r.p.stopped_at !== 'number') return null;
  const w = (r.p.windows || []).find(w => w.name === m);
  const to = w ? (w.to === null ? Infinity : w.to) : Infinity;
  return to > r.p.stopped_at ? r.p.stopped_at : null;
};

const marksPlugin = () => ({hooks: {draw: [u => {
  const c = u.ctx, dpr = devicePixelRatio || 1;
  c.save();
  c.strokeStyle = '#C00000'; c.fillStyle = '#C00000'; c.textAlign = 'left'; c.lineWidth = dpr; c.setLineDash([4 * dpr, 3 * dpr]);
  c.font = `${10 * dpr}px system-ui,sans-serif`;
  for (const s of stops) {
    const px = u.valToPos(s.x, 'x', true);
    if (!Number.isFinite(px) || px < u.bbox.left || px > u.bbox.left + u.bbox.width) continue;
    c.beginPath(); c.moveTo(px, u.bbox.top); c.lineTo(px, u.bbox.top + u.bbox.height); c.stroke();
    const w = c.measureText(s.label).width;   // to the left of its line at the right edge
    c.fillText(s.label, px + 3 * dpr + w > u.bbox.left + u.bbox.width ? px - 3 * dpr - w : px + 3 * dpr, u.bbox.top + 12 * dpr);
  }
  c.restore();
}]}});

if (xName !== undefined && xs.length) {
  for (const m of metricNames) {
    const box = el('div', {class: 'fig', 'data-figure': m});
    figBox.appendChild(box);
    box.appendChild(el('h3', {}, `${esc(m)} against ${esc(xName)}`));
    // per group: the completed points (a line) and the points that stopped (hollow red rings)
    const data = [xs], series = [];
    groups.forEach((g, i) => {
      const at = x => rows.find(r => groupKey(r) === g && numberOf(r.par[xName]) === x);
      const val = r => { const v = r && r.p.metrics ? r.p.metrics[m] : null; return typeof v === 'number' && Number.isFinite(v) ? v : null; };
      data.push(xs.map(x => { const r = at(x); return r && !stopped(r) ? val(r) : null; }));
      series.push({label: g || m, stroke: COLORS[i % COLORS.length], width: 1.5, spanGaps: true,
                   points: {show: true, size: 7, fill: COLORS[i % COLORS.length]}, value: (u, v) => v === null ? '\u2013' : fmt(v, 5)});
      const fell = xs.map(x => { const r = at(x); return r && stopped(r) ? val(r) : null; });
      if (fell.some(v => v !== null)) {
        data.push(fell);
        series.push({label: (g ? g + ', ' : '') + 'did not complete', stroke: '#C00000', width: 0, fill: undefined, paths: () => null,
                     points: {show: true, size: 10, width: 2, stroke: '#C00000', fill: '#ffffff'}, value: (u, v) => v === null ? '\u2013' : fmt(v, 5)});
      }
    });
    const unit = metricUnit(m);
    const width = () => Math.max(320, box.clientWidth - 16);
    const u = new uPlot({
      width: width(), height: 260,
      scales: {x: {time: false, distr: logX ? 3 : 1}},
      cursor: {drag: {x: true, y: false, setScale: true}},
      axes: [{label: `${xName}${xUnit ? ' [' + xUnit.trim() + ']' : ''}${logX ? ' (log scale)' : ''}`, grid: {stroke: '#eee'}},
             {label: `${m}${unit === undefined ? '' : unit === '1' ? ' (dimensionless)' : unit === '' ? ' [unit not known]' : ` [${unit}]`}`,
              grid: {stroke: '#eee'}, size: 84, values: tickValues}],
      series: [{label: xName, value: (u, v) => v === null ? '' : fmt(v)}, ...series],
      plugins: [marksPlugin()],
    }, data, box);
    dashSamples(u, true);
    SP.charts.push({name: m, u, fallen: data.slice(1).filter((d, i) => series[i].label.endsWith('did not complete')).reduce((a, d) => a + d.filter(v => v !== null).length, 0)});
    new ResizeObserver(() => { const w = width(); if (Math.abs(w - u.width) > 2) u.setSize({width: w, height: 260}); }).observe(box);
  }
}

// ---- the table ----
app.appendChild(el('h2', {}, 'Points'));
const head = `<tr><th>point</th>${swept.map(s => `<th>${esc(s)}</th>`).join('')}<th>outcome</th>` +
  metricNames.map(m => `<th>${esc(m)}</th>`).join('') + '<th>report</th>' + (DATA.compare ? '<th>overlay</th>' : '') + '</tr>';
let pageIndex = 0;   // a point's place among those with pages: its run in compare.html
const body = rows.map(({p, par}) => {
  const fell = p.outcome && p.outcome !== 'completed';
  const cells = metricNames.map(m => {
    const v = p.metrics ? p.metrics[m] : undefined;
    const cut = cutAt({p}, m);
    if (typeof v === 'number') return `<td class="num${cut !== null ? ' cut' : ''}">${fmt(v, 5)}${cut !== null ? `<div class="small nr">window cut at ${fmt(cut)} s</div>` : ''}</td>`;
    const w = (p.windows || []).find(w => w.name === m);
    const notReached = v === null && (w && typeof p.end === 'number' ? w.from >= p.end : fell);
    return `<td class="nr">${notReached ? 'not reached' : v === null ? 'no value' : ''}</td>`;
  }).join('');
  const out = esc(p.outcome || (p.error ? 'error' : 'not run')) + (p.stopped_at !== undefined ? ` at ${fmt(p.stopped_at)} s` : '') +
    (p.stop_reason ? `<div class="small">${esc(p.stop_reason)}</div>` : '') + (p.manifest_missing ? '<div class="small nr">no manifest.json</div>' : '') +
    (p.error ? `<div class="small nr">${esc(p.error)}</div>` : '') + (p.skipped ? `<div class="small muted">${esc(p.skipped)}</div>` : '');
  return `<tr><td>${esc(p.point ?? '')}</td>${swept.map(s => `<td>${esc(par[s] || '')}</td>`).join('')}<td>${out}</td>${cells}` +
    `<td>${p.report ? `<a href="${esc(p.report)}">report</a>` : ''}</td>` +
    (DATA.compare ? `<td>${p.report ? `<label><input type="checkbox" class="pick" data-run="${pageIndex++}"> overlay</label>` : ''}</td>` : '') + '</tr>';
}).join('');
app.appendChild(el('div', {id: 'points'}, `<table class="data">${head}${body}</table>`));
if (DATA.compare) {
  // compare.html (beside this page) overlays every point that has a page; #runs= shows the picked ones
  const cmp = el('p', {id: 'compare'}, '<a id="compare-link" href="' + esc(DATA.compare) + '">overlay every point\u2019s figures</a> ' +
    '<span class="small muted">(tick points in the table to overlay only those)</span>');
  app.appendChild(cmp);
  const link = cmp.querySelector('a');
  document.querySelectorAll('#points input.pick').forEach(i => i.addEventListener('change', () => {
    const picked = [...document.querySelectorAll('#points input.pick:checked')].map(x => x.dataset.run);
    link.href = DATA.compare + (picked.length ? '#runs=' + picked.join(',') : '');
    link.textContent = picked.length ? `overlay the ${picked.length} ticked points` : 'overlay every point\u2019s figures';
  }));
}
app.appendChild(el('p', {class: 'small muted'}, 'To overlay any runs, report their directories together: <code>stylephase report ' +
  esc(points.filter(p => p.report).slice(0, 2).map(p => (DATA.dir ? DATA.dir.replace(/\/+$/, '') + '/' : '') + p.dir).join(' ')) + ' ...</code> (one page, their figures overlaid).'));
SP.ready = true;
