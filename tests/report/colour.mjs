// Colour checks for tests/report/check_report.mjs: WCAG contrast ratios, and how far apart
// colours stay for readers with protanopia, deuteranopia and tritanopia (the simulation of
// Machado, Oliveira and Fernandes 2009 at full severity, in linear RGB; distance as CIE76
// Delta E in CIELAB).
const lin = c => { c /= 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
const gam = c => 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
export function parse(css) {
  const m = String(css).match(/^#([0-9a-f]{6})$/i);
  if (m) return [0, 2, 4].map(i => parseInt(m[1].slice(i, i + 2), 16));
  const r = String(css).match(/rgba?\(([^)]+)\)/);
  if (r) { const p = r[1].split(/[ ,/]+/).filter(Boolean).map(Number); return p.length > 3 ? p : [...p, 1]; }
  throw new Error('colour ' + css);
}
export function luminance([r, g, b]) { return 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b); }
export function contrast(a, b) { const la = luminance(a), lb = luminance(b); return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05); }
const CVD = {
  protanopia: [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
  deuteranopia: [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]],
  tritanopia: [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]],
};
function simulate(rgb, m) {
  const l = rgb.slice(0, 3).map(lin);
  return m.map(row => gam(Math.min(1, Math.max(0, row[0] * l[0] + row[1] * l[1] + row[2] * l[2]))));
}
function lab(rgb) {
  const [r, g, b] = rgb.slice(0, 3).map(lin);
  const X = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, Y = 0.2126 * r + 0.7152 * g + 0.0722 * b, Z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const f = t => t > 216 / 24389 ? Math.cbrt(t) : (24389 / 27 * t + 16) / 116;
  return [116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))];
}
const dE = (a, b) => { const p = lab(a), q = lab(b); return Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]); };
// The smallest distance between two of `colours` (CSS colours) under any of the three
// deficiencies (and normal vision), with the pair and the vision that gives it.
export function worstPair(colours) {
  let worst = {d: Infinity};
  const cs = colours.map(parse);
  for (const [vision, m] of [['normal', null], ...Object.entries(CVD)])
    for (let i = 0; i < cs.length; i++) for (let j = i + 1; j < cs.length; j++) {
      const a = m ? simulate(cs[i], m) : cs[i], b = m ? simulate(cs[j], m) : cs[j], d = dE(a, b);
      if (d < worst.d) worst = {d, vision, pair: [colours[i], colours[j]]};
    }
  return worst;
}
