// Shared by the run page (page.js) and the sweep page (sweep.js).
'use strict';
// Okabe & Ito's colour-blind-safe palette (without its yellow, too light on white), darkest
// first: every pair stays apart under protan-, deutan- and tritanopia (tests/report/check_report.mjs).
const COLORS = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#E69F00', '#56B4E9', '#000000'];
const STOP_COLOR = '#C00000', EVENT_COLOR = '#595959';
function b64bytes(s) {
  const bin = atob(s), out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}
const B85 = '!#()*+,-./0123456789:;=?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[]^_abcdefghijklmnopqrstuvwxyz{|}~';
// engine/io/report.cc's base 85: 5 digits per 4 bytes (big-endian), k + 1 digits for a last k bytes.
function b85bytes(s) {
  const len = Math.floor(s.length / 5) * 4 + (s.length % 5 ? s.length % 5 - 1 : 0);
  const val = new Uint8Array(128);
  for (let i = 0; i < 85; i++) val[B85.charCodeAt(i)] = i;
  const c = new TextEncoder().encode(s);   // ASCII: one byte per digit
  const out = new Uint8Array(len), full = Math.floor(len / 4);
  for (let g = 0, i = 0; g < full; g++, i += 5) {
    const v = (((val[c[i]] * 85 + val[c[i + 1]]) * 85 + val[c[i + 2]]) * 85 + val[c[i + 3]]) * 85 + val[c[i + 4]];
    out[4 * g] = v >>> 24; out[4 * g + 1] = (v >>> 16) & 0xff; out[4 * g + 2] = (v >>> 8) & 0xff; out[4 * g + 3] = v & 0xff;
  }
  const k = len - 4 * full;
  if (k) {   // the last k bytes: k + 1 digits, padded with the highest digit
    const i = 5 * full;
    let v = 0;
    for (let j = 0; j < 5; j++) v = v * 85 + (j <= k ? val[c[i + j]] : 84);
    for (let j = 0; j < k; j++) out[4 * full + j] = Math.floor(v / 2 ** (24 - 8 * j)) & 0xff;
  }
  return out;
}
async function inflate(bytes) {   // zlib (RFC 1950) data, as engine/io/report.cc deflates it
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}
// One column of the inflated buffer {off, n, w} (engine/io/report.cc, Packer): byte planes
// joined, then float64 deltas summed, or float32 and int16 zigzag residuals added to the
// linear prediction 2 w[i-1] - w[i-2], modulo 2^(8w); returns Float64Array (w 8), Float32Array
// (w 4) or Int16Array (w 2).
function unpack(buf, c) {
  const {off, n, w} = c, bytes = new Uint8Array(n * w);
  for (let b = 0; b < w; b++) { const p = off + b * n; for (let i = 0; i < n; i++) bytes[i * w + b] = buf[p + i]; }
  if (w === 2 || w === 4) {
    const z = w === 2 ? new Uint16Array(bytes.buffer) : new Uint32Array(bytes.buffer);
    const out = w === 2 ? new Int16Array(bytes.buffer) : new Int32Array(bytes.buffer);
    let p1 = 0, p2 = 0;
    for (let i = 0; i < n; i++) {
      const q = z[i], d = (q >>> 1) ^ -(q & 1), v = d + 2 * p1 - p2;
      out[i] = v;   // the typed array wraps it to 16 or 32 bits
      p2 = p1; p1 = out[i];
    }
    return w === 2 ? out : new Float32Array(bytes.buffer);
  }
  const u = new Uint32Array(bytes.buffer);   // 64-bit words as (low, high) pairs, with the carry
  for (let i = 1; i < n; i++) {
    const lo = u[2 * i] + u[2 * i - 2];
    u[2 * i] = lo;
    u[2 * i + 1] += u[2 * i - 1] + (lo > 0xffffffff ? 1 : 0);
  }
  return new Float64Array(bytes.buffer);
}
function esc(s) { return String(s).replace(/[&<>"]/g, c => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c])); }
function fmt(v, d = 4) {
  if (v === null || v === undefined) return '';
  if (typeof v !== 'number') return esc(v);
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(d - 1) : String(+v.toPrecision(d));
}
// Tick labels with as many decimals as the tick spacing needs (0.0035, 0.004, 0.0045).
function tickValues(u, ticks) {
  if (ticks.length < 2) return ticks.map(v => fmt(v));
  const step = Math.abs(ticks[1] - ticks[0]), big = Math.max(...ticks.map(Math.abs));
  if (big >= 1e5 || (big > 0 && big < 1e-4)) return ticks.map(v => v.toExponential(Math.max(0, Math.ceil(-Math.log10(step / big)))));
  const dec = Math.min(12, Math.max(0, Math.ceil(-Math.log10(step) - 1e-9)));
  return ticks.map(v => v.toFixed(dec));
}
function el(tag, attrs = {}, html = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (html) e.innerHTML = html;
  return e;
}
// A legend sample of a series' stroke and dash (an SVG line in place of uPlot's box).
function dashSamples(u, points = false) {   // points: the series draw markers (the sweep's)
  u.root.querySelectorAll('.u-legend .u-series').forEach((tr, i) => {
    const s = u.series[i], mk = tr.querySelector('.u-marker');
    if (!i || !mk || !s) return;
    const stroke = typeof s._stroke === 'string' ? s._stroke : (typeof s.stroke === 'function' ? s.stroke(u, i) : s.stroke);
    const dash = (s.dash || []).join(' ');
    mk.className = 'u-marker sp-sample';
    mk.removeAttribute('style');
    mk.innerHTML = `<svg width="30" height="10" aria-hidden="true"><line x1="1" y1="5" x2="29" y2="5" stroke="${esc(stroke)}" ` +
      `stroke-width="2"${dash ? ` stroke-dasharray="${dash}"` : ''}${points && !s.width ? ' stroke-opacity="0"' : ''}/>` +
      (points ? `<circle cx="15" cy="5" r="3" fill="${esc(s.points.fill(u, i) || stroke)}" stroke="${esc(stroke)}"/>` : '') + '</svg>';
  });
}
// Downloads (figure export): a blob under a file name.
function download(name, blob) {
  const a = el('a', {href: URL.createObjectURL(blob), download: name});
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}
// A chart as SVG: the plot area, the axes' ticks and labels, the drawn (visible) data, the
// extra lines (events) and the legend. opts: {title, lines: [{x, color, dash, label}], legend}.
function chartSvg(u, opts = {}) {   // opts.points: the series draw markers (the sweep's)
  const W = u.width, H = u.height + 60, top = 30, bb = u.bbox, dpr = devicePixelRatio || 1;
  const L = bb.left / dpr, T = bb.top / dpr + top, PW = bb.width / dpr, PH = bb.height / dpr;
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="11">`,
    `<rect width="${W}" height="${H}" fill="#fff"/>`, `<text x="8" y="18" font-size="14" font-weight="bold">${esc(opts.title || '')}</text>`,
    `<rect x="${L}" y="${T}" width="${PW}" height="${PH}" fill="none" stroke="#999"/>`];
  const xs = u.axes[0]._splits || [], ys = u.axes[1]._splits || [];
  const xv = u.axes[0]._values || xs.map(v => fmt(v)), yv = u.axes[1]._values || ys.map(v => fmt(v));
  xs.forEach((v, i) => { const px = L + u.valToPos(v, 'x'); if (px < L - 0.5 || px > L + PW + 0.5) return;
    out.push(`<line x1="${px}" y1="${T}" x2="${px}" y2="${T + PH}" stroke="#eee"/><text x="${px}" y="${T + PH + 14}" text-anchor="middle">${esc(xv[i])}</text>`); });
  const yKey = u.series[1] ? u.series[1].scale : 'y';
  ys.forEach((v, i) => { const py = T + u.valToPos(v, yKey); if (py < T - 0.5 || py > T + PH + 0.5) return;
    out.push(`<line x1="${L}" y1="${py}" x2="${L + PW}" y2="${py}" stroke="#eee"/><text x="${L - 4}" y="${py + 4}" text-anchor="end">${esc(yv[i])}</text>`); });
  out.push(`<text x="${L + PW / 2}" y="${T + PH + 30}" text-anchor="middle">${esc(u.axes[0].label || '')}</text>`);
  out.push(`<text transform="translate(12 ${T + PH / 2}) rotate(-90)" text-anchor="middle">${esc(u.axes[1].label || '')}</text>`);
  out.push(`<clipPath id="plot"><rect x="${L}" y="${T}" width="${PW}" height="${PH}"/></clipPath><g clip-path="url(#plot)">`);
  const {min, max} = u.scales.x;
  for (let s = 1; s < u.series.length; s++) {
    const ser = u.series[s];
    if (!ser.show) continue;
    const stroke = typeof ser._stroke === 'string' ? ser._stroke : ser.stroke;
    let pts = [];
    const flush = () => { if (pts.length) out.push(`<polyline fill="none" stroke="${esc(stroke)}" stroke-width="1.4"${ser.dash && ser.dash.length ? ` stroke-dasharray="${ser.dash.join(' ')}"` : ''} points="${pts.join(' ')}"/>`); pts = []; };
    const X = u.data[0], Y = u.data[s];
    for (let i = 0; i < X.length; i++) {
      if (Y[i] === null || Y[i] === undefined || X[i] < min - (max - min) || X[i] > max + (max - min)) { if (Y[i] === null) flush(); continue; }
      pts.push(`${(L + u.valToPos(X[i], 'x')).toFixed(2)},${(T + u.valToPos(Y[i], ser.scale)).toFixed(2)}`);
    }
    flush();
    if (opts.points) for (let i = 0; i < X.length; i++) if (Y[i] !== null && Y[i] !== undefined)
      out.push(`<circle cx="${(L + u.valToPos(X[i], 'x')).toFixed(2)}" cy="${(T + u.valToPos(Y[i], ser.scale)).toFixed(2)}" r="3" fill="${esc(ser.points.fill(u, s) || stroke)}"/>`);
  }
  for (const ln of opts.lines || []) {
    const px = L + u.valToPos(ln.x, 'x');
    if (px < L || px > L + PW) continue;
    out.push(`<line x1="${px}" y1="${T}" x2="${px}" y2="${T + PH}" stroke="${ln.color}"${ln.dash ? ` stroke-dasharray="${ln.dash}"` : ''}/>`);
    if (ln.label) out.push(`<text x="${px + 3}" y="${T + 11}" fill="${ln.color}" font-size="10">${esc(ln.label)}</text>`);
  }
  out.push('</g>');
  let lx = 8;
  for (let s = 1; s < u.series.length; s++) {
    const ser = u.series[s], stroke = typeof ser._stroke === 'string' ? ser._stroke : ser.stroke;
    out.push(`<line x1="${lx}" y1="${H - 10}" x2="${lx + 24}" y2="${H - 10}" stroke="${esc(stroke)}" stroke-width="2"${ser.dash && ser.dash.length ? ` stroke-dasharray="${ser.dash.join(' ')}"` : ''}/>` +
             `<text x="${lx + 28}" y="${H - 6}">${esc(ser.label)}</text>`);
    lx += 40 + 6.5 * String(ser.label).length;
  }
  out.push('</svg>');
  return out.join('\n');
}
// A chart as PNG: title, the chart's canvas (HiDPI as drawn) and the legend's labels.
function chartPng(u, title) {
  const dpr = devicePixelRatio || 1, src = u.ctx.canvas;
  const labels = u.series.slice(1).map(s => s.label);
  const rows = Math.ceil(labels.length / 3);
  const c = document.createElement('canvas');
  c.width = src.width; c.height = src.height + (30 + 16 * rows) * dpr;
  const g = c.getContext('2d');
  g.fillStyle = '#fff'; g.fillRect(0, 0, c.width, c.height);
  g.fillStyle = '#000'; g.font = `bold ${14 * dpr}px sans-serif`; g.fillText(title || '', 8 * dpr, 18 * dpr);
  g.drawImage(src, 0, 26 * dpr);
  g.font = `${11 * dpr}px sans-serif`;
  labels.forEach((l, i) => {
    const s = u.series[i + 1], x = (8 + (i % 3) * (c.width / dpr / 3)) * dpr, y = src.height + (40 + 16 * Math.floor(i / 3)) * dpr;
    g.strokeStyle = typeof s._stroke === 'string' ? s._stroke : s.stroke; g.lineWidth = 2 * dpr;
    g.setLineDash((s.dash || []).map(d => d * dpr));
    g.beginPath(); g.moveTo(x, y - 4 * dpr); g.lineTo(x + 24 * dpr, y - 4 * dpr); g.stroke();
    g.setLineDash([]); g.fillStyle = '#000'; g.fillText(l, x + 28 * dpr, y);
  });
  return new Promise(res => c.toBlob(res, 'image/png'));
}
// Keyboard on a chart (its plot area is focusable): arrows pan, + and - zoom, 0 shows all.
function chartKeys(u, full, setRange) {
  u.over.tabIndex = 0;
  u.over.setAttribute('role', 'img');
  u.over.addEventListener('keydown', e => {
    const {min, max} = u.scales.x, w = max - min, c = (min + max) / 2;
    let r = null;
    if (e.key === 'ArrowLeft') r = [min - 0.1 * w, max - 0.1 * w];
    else if (e.key === 'ArrowRight') r = [min + 0.1 * w, max + 0.1 * w];
    else if (e.key === '+' || e.key === '=') r = [c - 0.4 * w, c + 0.4 * w];
    else if (e.key === '-' || e.key === '_') r = [c - 0.625 * w, c + 0.625 * w];
    else if (e.key === '0' || e.key === 'Home') r = full();
    if (!r) return;
    e.preventDefault();
    const [a, b] = full();
    if (r[1] - r[0] >= b - a) r = [a, b];
    if (r[0] < a) r = [a, a + (r[1] - r[0])];
    if (r[1] > b) r = [b - (r[1] - r[0]), b];
    setRange(u, r[0], r[1]);
  });
}
