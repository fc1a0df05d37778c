// Shared by the run page (page.js) and the sweep page (sweep.js).
'use strict';
const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#7f7f7f', '#bcbd22'];
function b64bytes(s) {
  const bin = atob(s), out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out.buffer;
}
function withGaps(a) {   // uPlot draws null as a gap; NaN (a value that was not finite) becomes null
  const out = new Array(a.length);
  for (let i = 0; i < a.length; i++) out[i] = Number.isFinite(a[i]) ? a[i] : null;
  return out;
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

