// Opens stylephase reports in headless Chromium (Debian's /usr/bin/chromium driven by
// playwright-core from engine/io/report/node_modules) and checks what a reader relies on.
// Usage: node check_report.mjs <source-dir> <run-report.html> <sweep-report.html> <two-body-report.html> [screenshot-dir]
// Prints "ok   ..." / "FAIL ..." lines; exits 1 on any failure. Prints the load time.
import {createRequire} from 'node:module';
import path from 'node:path';
import fs from 'node:fs';
import * as colour from './colour.mjs';

const [src, runPage, sweepPage, twoPage, shotDir] = process.argv.slice(2);
const require = createRequire(path.join(src, 'engine/io/report/package.json'));
const {chromium} = require('playwright-core');

let fail = 0;
const check = (name, cond, detail = '') => {
  console.log(`${cond ? 'ok  ' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
  if (!cond) fail = 1;
};

const browser = await chromium.launch({
  executablePath: process.env.SP_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({viewport: {width: 1280, height: 900}, deviceScaleFactor: 1});
  const errors = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));

  // ---- the run report ----
  const t0 = Date.now();
  await page.goto('file://' + path.resolve(runPage));
  await page.waitForFunction(() => window.SP && window.SP.ready && (window.SP.replay || window.SP.replayError), null, {timeout: 30000});
  const loadMs = Date.now() - t0;
  const timing = await page.evaluate(() => SP.timing);
  console.log(`load time of ${path.basename(runPage)} (${(fs.statSync(runPage).size / 1e6).toFixed(2)} MB): ${loadMs} ms to a ready page; ` +
              `in the page: script start ${timing.script.toFixed(0)} ms, charts drawn ${timing.charts.toFixed(0)} ms, replay ready ${(timing.replay || 0).toFixed(0)} ms`);
  const info = await page.evaluate(() => {
    // A chart "drew" when its canvas has many non-background pixels and its series have data.
    return SP.charts.map(c => {
      if (!c.u) return {name: c.name, drawn: false, missing: true};
      const cv = c.u.ctx.canvas, d = c.u.ctx.getImageData(0, 0, cv.width, cv.height).data;
      let ink = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200)) ink++;
      const n = c.u.data.slice(1).reduce((a, s) => a + s.filter(v => v !== null).length, 0);
      return {name: c.name, drawn: ink > 500 && n > 0, ink, n, ylabel: c.u.axes[1].label, xlabel: c.u.axes[0].label};
    });
  });
  const declared = await page.evaluate(() => (DATA.report.figures || []).map(f => f.name));
  check('the run report has figures', info.length > 0, info.map(i => i.name).join(', '));
  for (const f of declared) {
    const c = info.find(i => i.name === f);
    check(`declared figure ${f} drew`, c && c.drawn, c ? `ink ${c.ink}, ${c.n} values` : 'no chart');
  }
  for (const c of info) check(`figure ${c.name} has a t [s] axis and a y label`, c.xlabel === 't [s]' && !!c.ylabel, c.ylabel);
  const phases = info.find(i => /phase/.test(i.name));
  check('a phase figure is labelled in rad', phases && /\[rad\]/.test(phases.ylabel), phases && phases.ylabel);

  // zoom: a drag selection over the first chart narrows its x range (and, linked, the others')
  const before = await page.evaluate(() => ({min: SP.charts[0].u.scales.x.min, max: SP.charts[0].u.scales.x.max}));
  const over = await page.evaluate(() => { const r = SP.charts[0].u.over.getBoundingClientRect(); return {x: r.x, y: r.y, w: r.width, h: r.height}; });
  await page.mouse.move(over.x + over.w * 0.3, over.y + over.h / 2);
  await page.mouse.down();
  await page.mouse.move(over.x + over.w * 0.5, over.y + over.h / 2, {steps: 5});
  await page.mouse.up();
  const after = await page.evaluate(() => SP.charts.map(c => c.u ? {min: c.u.scales.x.min, max: c.u.scales.x.max} : null));
  check('drag-zoom changes the x range', after[0].max - after[0].min < 0.5 * (before.max - before.min),
        `[${before.min.toFixed(3)}, ${before.max.toFixed(3)}] -> [${after[0].min.toFixed(3)}, ${after[0].max.toFixed(3)}]`);
  check('the zoom is linked across charts', after.every(a => !a || Math.abs(a.min - after[0].min) < 1e-9));
  await page.mouse.move(over.x + over.w * 0.4, over.y + over.h / 2);
  await page.mouse.wheel(0, -300);
  await page.waitForTimeout(100);
  const wheeled = await page.evaluate(() => ({min: SP.charts[0].u.scales.x.min, max: SP.charts[0].u.scales.x.max}));
  check('the wheel zooms in further', wheeled.max - wheeled.min < after[0].max - after[0].min,
        `${(after[0].max - after[0].min).toFixed(3)} s -> ${(wheeled.max - wheeled.min).toFixed(3)} s`);
  await page.mouse.dblclick(over.x + over.w * 0.4, over.y + over.h / 2);
  const reset = await page.evaluate(() => ({min: SP.charts[0].u.scales.x.min, max: SP.charts[0].u.scales.x.max}));
  check('double-click shows everything again', Math.abs(reset.max - before.max) < 1e-9 && Math.abs(reset.min - before.min) < 1e-9);

  // the replay advances with time, and its picture changes
  const rerr = await page.evaluate(() => SP.replayError || null);
  check('the replay started', !rerr, rerr || '');
  if (!rerr) {
    const box = await page.$('#replay canvas');
    await box.scrollIntoViewIfNeeded();
    const shot1 = await box.screenshot();
    const r0 = await page.evaluate(() => ({t: SP.replay.time(), f: SP.replay.frames()}));
    await page.click('#rp-play');
    // until it has played 0.3 s of simulated time over at least 3 new frames (software WebGL on
    // a loaded machine draws a few frames a second)
    await page.waitForFunction(r0 => SP.replay.time() > r0.t + 0.3 && SP.replay.frames() > r0.f + 3, r0, {timeout: 20000}).catch(() => {});
    const r1 = await page.evaluate(() => ({t: SP.replay.time(), f: SP.replay.frames(), playing: SP.replay.playing()}));
    await page.click('#rp-play');
    const shot2 = await box.screenshot();
    check('the replay advances in simulated time', r1.t > r0.t + 0.3, `t ${r0.t.toFixed(3)} -> ${r1.t.toFixed(3)} s, ${r1.f - r0.f} frames`);
    check('the replay redraws', r1.f > r0.f + 3 && !shot1.equals(shot2), `${r1.f - r0.f} frames`);
    // the scrubber sets the simulated time
    await page.$eval('#rp-scrub', e => { e.value = '500'; e.dispatchEvent(new Event('input')); });
    await page.waitForTimeout(100);
    const mid = await page.evaluate(() => SP.replay.time());
    check('the scrubber moves the replay', mid > r1.t || Math.abs(mid - r1.t) > 1e-6, `t = ${mid.toFixed(3)} s`);
  }
  const metricCells = await page.$$eval('#metrics td[data-metric]', tds => tds.map(t => t.textContent));
  check('no metric prints a null as a number', metricCells.every(t => t !== 'null' && t !== 'NaN' && t !== 'undefined'), metricCells.join(' | '));
  const nullMetrics = await page.evaluate(() => Object.entries(DATA.metrics || {}).filter(([k, v]) => v === null).map(([k]) => k));
  for (const m of nullMetrics) {
    const txt = await page.$eval(`#metrics td[data-metric="${m}"]`, t => t.textContent);
    check(`metric ${m} (null, its window after the end of the run) reads not reached`, txt === 'not reached', txt);
  }
  if (shotDir) {
    for (const c of info) {
      const h = await page.$(`.fig[data-figure="${c.name}"]`);
      if (h) { await h.scrollIntoViewIfNeeded(); await h.screenshot({path: path.join(shotDir, `report-${c.name}.png`)}); }
    }
    const rp = await page.$('#replay');
    if (rp) { await page.evaluate(() => SP.replay && SP.replay.setTime(DATA.manifest.experiment.duration * 0.8)); await page.waitForTimeout(200); await rp.screenshot({path: path.join(shotDir, 'report-replay.png')}); }
  }

  // ---- issue 26: zoom link, legend, hover, contrast, palette, keyboard, export, link ----
  const xr = () => page.evaluate(() => SP.charts.filter(c => c.u).map(c => [c.u.scales.x.min, c.u.scales.x.max]));
  const drag = async (i, a, b) => {
    const o = await page.evaluate(i => { const r = SP.charts[i].u.over.getBoundingClientRect(); return {x: r.x, y: r.y, w: r.width, h: r.height}; }, i);
    await page.mouse.move(o.x + o.w * a, o.y + o.h / 2);
    await page.mouse.down();
    await page.mouse.move(o.x + o.w * b, o.y + o.h / 2, {steps: 5});
    await page.mouse.up();
    await page.waitForTimeout(50);
    return o;
  };
  await page.evaluate(() => { SP.charts[0].u.over.scrollIntoView(); });
  await page.uncheck('#linkx');
  const full0 = await xr();
  const o0 = await drag(0, 0.2, 0.4);
  let now = await xr();
  check('unticked "zoom all charts together": a drag zooms only its chart', now[0][1] - now[0][0] < 0.5 * (full0[0][1] - full0[0][0]) &&
        now.slice(1).every((r, i) => r[0] === full0[i + 1][0] && r[1] === full0[i + 1][1]), JSON.stringify(now.slice(0, 2)));
  await page.mouse.move(o0.x + o0.w * 0.5, o0.y + o0.h / 2);
  await page.mouse.wheel(0, -300);
  await page.waitForTimeout(100);
  now = await xr();
  check('unticked: the wheel zooms only its chart', now.slice(1).every((r, i) => r[0] === full0[i + 1][0] && r[1] === full0[i + 1][1]));
  await page.mouse.dblclick(o0.x + o0.w * 0.5, o0.y + o0.h / 2);
  await page.check('#linkx');
  await page.waitForTimeout(50);
  // legend: a dash sample per series; no two series of a chart look alike; no table CSS from the page
  const legends = await page.evaluate(() => SP.charts.filter(c => c.u).map(c => {
    const rows = [...c.u.root.querySelectorAll('.u-legend .u-series')].slice(1);
    const samples = rows.map(r => { const l = r.querySelector('.u-marker svg line'); return l ? `${l.getAttribute('stroke')} ${l.getAttribute('stroke-dasharray') || 'solid'}` : null; });
    const td = c.u.root.querySelector('.u-legend td, .u-legend th');
    return {name: c.name, samples, border: td ? getComputedStyle(td).borderTopWidth : '0px', bg: td ? getComputedStyle(td).backgroundColor : ''};
  }));
  check('every legend entry has a line sample with its dash', legends.every(l => l.samples.every(s => s !== null)), legends.map(l => l.samples.join('|')).join(' / ').slice(0, 300));
  check('no two series of a chart have the same colour and dash', legends.every(l => new Set(l.samples).size === l.samples.length));
  const styles = legends.find(l => /style/.test(l.name));
  check('a vector\'s elements share a colour with different dashes (style[0], style[1])', styles && new Set(styles.samples.map(s => s.split(' ')[0])).size < styles.samples.length &&
        new Set(styles.samples.map(s => s.split(' ').slice(1).join(' '))).size > 1, styles && styles.samples.join(', '));
  check('the page\'s table CSS does not reach the legend', legends.every(l => l.border === '0px' && (l.bg === 'rgba(0, 0, 0, 0)' || l.bg === 'transparent')), legends[0].border + ' ' + legends[0].bg);
  // hovering must not change the layout
  const layout = () => page.evaluate(() => [document.documentElement.scrollHeight, ...[...document.querySelectorAll('.fig')].map(f => f.getBoundingClientRect().height)].join(','));
  const beforeHover = await layout();
  for (const f of [0.1, 0.5, 0.9]) { await page.mouse.move(o0.x + o0.w * f, o0.y + o0.h / 2); await page.waitForTimeout(30); }
  const duringHover = await layout();
  const hoverVal = await page.evaluate(() => SP.charts[0].u.root.querySelectorAll('.u-legend .u-value')[1].textContent);
  await page.mouse.move(5, 5);
  check('hovering a chart does not change the page\'s layout', beforeHover === duringHover && /\d/.test(hoverVal), `${beforeHover.split(',')[0]} px -> ${duringHover.split(',')[0]} px; legend value ${hoverVal}`);
  // contrast of every visible text against its background (WCAG AA: 4.5:1)
  const textColours = await page.evaluate(() => {
    const out = [];
    const bgOf = e => { for (; e; e = e.parentElement) { const b = getComputedStyle(e).backgroundColor; if (b && b !== 'transparent' && !/rgba\(.*, 0\)$/.test(b)) return b; } return 'rgb(255, 255, 255)'; };
    for (const e of document.querySelectorAll('body *')) {
      if (!e.offsetParent && getComputedStyle(e).position !== 'fixed') continue;
      if (![...e.childNodes].some(n => n.nodeType === 3 && n.textContent.trim())) continue;
      const cs = getComputedStyle(e);
      if (cs.visibility === 'hidden' || +cs.opacity === 0) continue;
      out.push({tag: e.tagName.toLowerCase() + (e.className ? '.' + String(e.className).split(' ')[0] : ''), fg: cs.color, bg: bgOf(e), text: e.textContent.trim().slice(0, 30)});
    }
    return out;
  });
  const low = textColours.map(t => ({...t, ratio: colour.contrast(colour.parse(t.fg), colour.parse(t.bg))})).sort((a, b) => a.ratio - b.ratio);
  check('every text has a contrast of at least 4.5:1 with its background', low.length > 20 && low[0].ratio >= 4.5,
        `${low.length} texts, lowest ${low[0].ratio.toFixed(2)}:1 (${low[0].tag} "${low[0].text}" ${low[0].fg} on ${low[0].bg})`);
  // the charts' colours stay apart for colour-blind readers
  const strokes = await page.evaluate(() => SP.charts.filter(c => c.u).map(c => ({name: c.name, s: [...new Set(c.u.series.slice(1).map(s => s._stroke || s.stroke))]})));
  const worst = strokes.filter(s => s.s.length > 1).map(s => ({name: s.name, ...colour.worstPair(s.s)})).sort((a, b) => a.d - b.d)[0];
  check('the colours of a chart stay apart under protan-, deutan- and tritanopia (CIE76 Delta E >= 15)', worst && worst.d >= 15,
        worst && `worst ${worst.d.toFixed(1)} (${worst.name}: ${worst.pair.join(' vs ')}, ${worst.vision})`);
  // keyboard: Tab reaches the controls, a chart, an export button, the replay; keys work there
  await page.evaluate(() => { document.activeElement && document.activeElement.blur(); window.scrollTo(0, 0); });
  const reached = new Set();
  for (let i = 0; i < 80; i++) {
    await page.keyboard.press('Tab');
    reached.add(await page.evaluate(() => { const a = document.activeElement; if (!a) return ''; return a.id ? '#' + a.id : a.classList.contains('u-over') ? 'chart' : a.dataset.export ? 'export' : a.tagName === 'CANVAS' ? 'canvas' : a.tagName.toLowerCase(); }));
  }
  check('Tab reaches the zoom link box, a chart, an export button, copy link and the replay\'s play button and view',
        ['#linkx', 'chart', 'export', '#copylink', '#rp-play', 'canvas'].every(k => reached.has(k)), [...reached].join(' '));
  await page.evaluate(() => SP.charts[0].u.over.focus());
  const k0 = await xr();
  await page.keyboard.press('+'); await page.keyboard.press('+');
  await page.waitForTimeout(50);
  const k1 = await xr();
  await page.keyboard.press('ArrowRight');
  await page.waitForTimeout(50);
  const k2 = await xr();
  await page.keyboard.press('0');
  await page.waitForTimeout(50);
  const k3 = await xr();
  check('on a focused chart + zooms, an arrow pans, 0 shows all', k1[0][1] - k1[0][0] < 0.7 * (k0[0][1] - k0[0][0]) && k2[0][0] > k1[0][0] && k3[0][0] === k0[0][0] && k3[0][1] === k0[0][1],
        `${JSON.stringify(k0[0])} -> ${JSON.stringify(k1[0])} -> ${JSON.stringify(k2[0])} -> ${JSON.stringify(k3[0])}`);
  if (!rerr) {
    await page.evaluate(() => { SP.replay.setTime(1); SP.replay.canvas.focus(); });
    const f0 = await page.evaluate(() => SP.replay.time()), rate = await page.evaluate(() => DATA.replay.rate);
    await page.keyboard.press('ArrowRight');
    const f1 = await page.evaluate(() => SP.replay.time());
    await page.keyboard.press(' ');
    const p1 = await page.evaluate(() => SP.replay.playing());
    await page.keyboard.press(' ');
    const p2 = await page.evaluate(() => SP.replay.playing());
    check('on the focused replay Right steps one frame and Space plays and pauses', f1 > f0 && f1 - f0 <= 1 / rate + 1e-9 && p1 && !p2, `${f0} -> ${f1} s`);
  }
  // the page's data is the recorded data (float32 of signals.csv)
  const csvPath = path.join(path.dirname(runPage), 'signals.csv');
  if (fs.existsSync(csvPath)) {
    const lines = fs.readFileSync(csvPath, 'utf8').trim().split('\n'), hdr = lines[0].split(',');
    const col = hdr.indexOf('pg.phase');
    const rec = lines.slice(1).map(l => l.split(',')).map(r => [+r[0], +r[col]]);
    const got = await page.evaluate(() => { const c = SP.charts.find(c => c.u); return null; });
    const page_ = await page.evaluate(() => ({t: Array.from(SP.data.T), v: Array.from(SP.data.cols['pg.phase'])}));
    const bad = rec.findIndex((r, i) => page_.t[i] !== r[0] || Math.abs(page_.v[i] - r[1]) > 1e-6 * Math.max(1, Math.abs(r[1])));
    check('the page holds every row of signals.csv (t exactly, values as float32)', page_.t.length === rec.length && bad < 0, `${page_.t.length} of ${rec.length} rows, first difference at ${bad}`);
  }
  // export: PNG, SVG and CSV of the visible range of fig9_phases
  await page.evaluate(() => { for (const c of SP.charts) if (c.u) c.u.setScale('x', {min: 1, max: 2}); });
  await page.waitForTimeout(50);
  const exp = {};
  for (const kind of ['png', 'svg', 'csv']) {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`.fig[data-figure="fig9_phases"] button[data-export="${kind}"]`)]);
    exp[kind] = {name: dl.suggestedFilename(), bytes: fs.readFileSync(await dl.path())};
  }
  const png = exp.png.bytes;
  check('PNG export: a PNG of the chart', exp.png.name === 'fig9_phases.png' && png.slice(1, 4).toString() === 'PNG' && png.readUInt32BE(16) >= 320 && png.readUInt32BE(20) >= 260,
        `${exp.png.name}, ${png.length} bytes, ${png.readUInt32BE(16)} x ${png.readUInt32BE(20)}`);
  const svgInfo = await page.evaluate(text => {
    const d = new DOMParser().parseFromString(text, 'image/svg+xml');
    return {error: !!d.querySelector('parsererror'), root: d.documentElement.tagName, lines: d.querySelectorAll('polyline').length,
            series: SP.charts.find(c => c.name === 'fig9_phases').u.series.length - 1};
  }, exp.svg.bytes.toString());
  check('SVG export: valid SVG with a line per series', !svgInfo.error && svgInfo.root === 'svg' && svgInfo.lines >= svgInfo.series && svgInfo.series > 0, JSON.stringify(svgInfo));
  const csvRows = exp.csv.bytes.toString().trim().split('\n');
  const csvWant = await page.evaluate(() => { const c = SP.charts.find(c => c.name === 'fig9_phases'); const T = SP.data.T; let n = 0, first = -1;
    for (let i = 0; i < T.length; i++) if (T[i] >= 1 && T[i] <= 2) { n++; if (first < 0) first = i; }
    return {n, series: c.u.series.length - 1, t: T[first], v: c.cols[0][first]}; });
  const firstRow = csvRows[1].split(',').map(Number);
  check('CSV export: every recorded row of the visible range [1 s, 2 s], a column per series', csvRows.length - 1 === csvWant.n && csvRows[0].split(',').length === csvWant.series + 1 &&
        firstRow[0] === csvWant.t && Math.abs(firstRow[1] - csvWant.v) < 1e-6, `${csvRows.length - 1} rows (want ${csvWant.n}), header ${csvRows[0].slice(0, 60)}`);
  // copy link: zoom and time restored from the address
  if (!rerr) await page.evaluate(() => SP.replay.setTime(1.5));
  await page.click('#copylink');
  const link = await page.$eval('#link-out', e => e.value);
  const page2 = await browser.newPage({viewport: {width: 1280, height: 900}});
  await page2.goto(link);
  await page2.waitForFunction(() => window.SP && window.SP.ready && (window.SP.replay || window.SP.replayError), null, {timeout: 30000});
  await page2.waitForTimeout(100);
  const restored = await page2.evaluate(() => ({x: SP.charts.filter(c => c.u).map(c => [c.u.scales.x.min, c.u.scales.x.max]), t: SP.replay && SP.replay.time ? SP.replay.time() : SP.time}));
  await page2.close();
  check('"copy link" gives an address that restores the zoom and the time', /#x=1,2&t=1\.5$/.test(link) && restored.x.every(r => Math.abs(r[0] - 1) < 1e-9 && Math.abs(r[1] - 2) < 1e-9) &&
        Math.abs(restored.t - 1.5) < 1e-9, `${link.split('#')[1]} -> ${JSON.stringify(restored.x[0])}, t ${restored.t}`);
  await page.evaluate(() => { for (const c of SP.charts) if (c.u) c.u.setScale('x', {min: SP.range[0], max: SP.range[1]}); });
  check('the run report logs no console errors', errors.length === 0, errors.join(' | '));

  // ---- the sweep report ----
  errors.length = 0;
  await page.goto('file://' + path.resolve(sweepPage));
  await page.waitForFunction(() => window.SP && window.SP.ready, null, {timeout: 30000});
  const sw = await page.evaluate(() => ({
    charts: SP.charts.map(c => ({name: c.name, n: c.u.data.slice(1).reduce((a, s) => a + s.filter(v => v !== null).length, 0), xlabel: c.u.axes[0].label})),
    rows: document.querySelectorAll('#points tr').length - 1, points: DATA.points.length,
    links: [...document.querySelectorAll('#points a')].map(a => a.getAttribute('href')),
  }));
  check('the sweep page has one row per point', sw.rows === sw.points && sw.points > 1, `${sw.rows} rows, ${sw.points} points`);
  // the test's sweep has metrics E_mean and height (values at every point) and late (its
  // window starts after the 1 s runs: null at every point, "not reached")
  const plotted = n => (sw.charts.find(c => c.name === n) || {n: -1}).n;
  const testSweep = sw.charts.some(c => c.name === 'late');   // the test's own sweep (not a full one for docs/)
  if (testSweep) check('the sweep page plots each metric against the swept value', plotted('E_mean') === sw.points && plotted('height') === sw.points,
        sw.charts.map(c => `${c.name}: ${c.n}`).join(', '));
  check('a sweep figure has the swept value and its unit on the x axis', /k_h \[\/s\]/.test(sw.charts[0].xlabel), sw.charts[0].xlabel);
  const late = await page.$$eval('#points td.nr', tds => tds.map(t => t.textContent));
  if (testSweep) check('a window that no point reached reads "not reached"', late.length === sw.points && late.every(t => t === 'not reached'), late.join(' | '));
  check('every point links its report, and the file exists', sw.links.length === sw.points &&
        sw.links.every(l => fs.existsSync(path.join(path.dirname(sweepPage), l))), sw.links.join(' '));
  // a point's report, through its link: the servo's reference is drawn with the joint angle
  if (testSweep) {
    await page.click('#points a');
    await page.waitForFunction(() => window.SP && window.SP.ready && (window.SP.replay || window.SP.replayError), null, {timeout: 30000});
    const ref = await page.evaluate(() => {
      const c = SP.charts.find(c => c.name === 'reference_robot_r_knee');
      return c ? {series: c.series, label: c.u.axes[1].label} : null;
    });
    check("a point's report draws robot.r_knee.angle against its PD reference handover.y[k]",
          ref && ref.series.length === 2 && /handover\.y\[\d+\]/.test(ref.series[1]) && ref.label === '[rad]', JSON.stringify(ref));
    await page.goBack();
    await page.waitForFunction(() => window.SP && window.SP.ready, null, {timeout: 30000});
  }
  if (testSweep) {
    // the sweep page overlays the points ticked in its table (compare.html#runs=...)
    const picks = await page.$$('#points input.pick');
    check('the sweep page offers each point with a page for the overlay', picks.length === sw.points, `${picks.length} checkboxes`);
    if (picks.length === 3) {
      await picks[0].check(); await picks[2].check();
      const href = await page.$eval('#compare-link', a => a.getAttribute('href'));
      await page.click('#compare-link');
      await page.waitForFunction(() => window.SP && window.SP.ready, null, {timeout: 30000});
      const cmp = await page.evaluate(() => ({runs: DATA.runs.length, shown: SP.charts.filter(c => c.u).map(c => c.runOf.map((r, i) => `${r}:${c.u.series[i + 1].show ? 1 : 0}`).join(' ')),
        boxes: [...document.querySelectorAll('#runs input')].map(i => i.checked)}));
      check('the overlay of the ticked points 0 and 2 draws those two of the 3 points on every chart', href === 'compare.html#runs=0,2' && cmp.runs === 3 &&
            cmp.shown.every(s => /0:1/.test(s) && /2:1/.test(s) && /1:0/.test(s) && !/0:0|2:0|1:1/.test(s)) && cmp.boxes.join() === 'true,false,true', `${href}: ${cmp.shown[0]}`);
      await page.goBack();
      await page.waitForFunction(() => window.SP && window.SP.ready, null, {timeout: 30000});
    }
  }
  if (shotDir) {
    const h = await page.$('.fig');
    if (h) await h.screenshot({path: path.join(shotDir, 'report-sweep.png')});
  }
  check('the sweep report logs no console errors', errors.length === 0, errors.join(' | '));

  // ---- two bodies with cuffs, CoP and support polygon recorded ----
  errors.length = 0;
  await page.goto('file://' + path.resolve(twoPage));
  await page.waitForFunction(() => window.SP && window.SP.ready && (window.SP.replay || window.SP.replayError), null, {timeout: 30000});
  const st = await page.evaluate(() => SP.replayError ? {error: SP.replayError} : SP.replay.stats);
  check('the two-body replay draws both bodies, 4 feet, 2 CoPs and support polygons, 4 cuffs as springs',
        st.bodies === 2 && st.links === 52 && st.feet === 4 && st.cops === 2 && st.polygons === 2 && st.springs === 4, JSON.stringify(st));
  const charted = await page.evaluate(() => Object.keys(DATA.series));
  check('neither link positions nor support polygons are charted', !charted.some(n => /\.(pelvis|l_foot|r_knee)\.pos|support\.polygon/.test(n)), charted.join(', '));
  if (shotDir && !st.error) {
    await page.evaluate(() => SP.replay.setTime(1.5));
    const cvh = await page.$('#replay canvas');
    await cvh.scrollIntoViewIfNeeded();
    const cv = await cvh.boundingBox();
    await page.mouse.move(cv.x + cv.width / 2, cv.y + cv.height / 2);
    for (let i = 0; i < 9; i++) await page.mouse.wheel(0, -100);   // closer: the cuffs
    await page.waitForTimeout(300);
    await (await page.$('#replay')).screenshot({path: path.join(shotDir, 'report-two-body-replay.png')});
  }
  check('the two-body report logs no console errors', errors.length === 0, errors.join(' | '));

  // ---- issue 26: pages made for its defects (tests/cli/report_browser.sh writes them) ----
  const X = process.env.SP_EXTRA;
  if (X) {
    const open = async (f, replay = true) => {
      errors.length = 0;
      const t0 = Date.now();
      await page.goto('file://' + path.resolve(X, f));
      await page.waitForFunction(r => window.SP && window.SP.ready && (!r || window.SP.replay || window.SP.replayError), replay, {timeout: 60000});
      return Date.now() - t0;
    };
    // a fall after the last recorded row; 13 events, three after the fall
    await open('fall/report.html');
    const fall = await page.evaluate(() => {
      const stop = DATA.manifest.stopped_at, dpr = devicePixelRatio || 1;
      return {stop, last: SP.data.T[SP.data.T.length - 1], charts: SP.charts.filter(c => c.u).map(c => {
        const u = c.u, px = Math.round(u.valToPos(stop, 'x', true)), d = u.ctx.getImageData(px - 1, u.bbox.top, 3, u.bbox.height).data;
        let red = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] > 150 && d[i + 1] < 60 && d[i + 2] < 60) red++;
        const L = u._spLabels || [], left = u.bbox.left / dpr, right = (u.bbox.left + u.bbox.width) / dpr;
        const overlap = L.some((a, i) => L.some((b, j) => j > i && a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1));
        return {name: c.name, max: u.scales.x.max, red, labels: L.length, full: L.filter(l => !/^\[\d+\]$/.test(l.text)).length,
                stopLabel: L.some(l => l.stop), overlap, inside: L.every(l => l.x0 >= left - 0.5 && l.x1 <= right + 0.5),
                after: L.filter(l => !l.stop && SP.events.find(e => e.n === l.n).t > stop).length};
      }),
      listed: [...document.querySelectorAll('#events a')].map(a => a.textContent), replayListed: [...document.querySelectorAll('#rp-events a')].map(a => a.textContent),
      cut: document.querySelector('#metrics td[data-metric="E_cut"]').parentElement.textContent, late: document.querySelector('#metrics td[data-metric="E_late"]').textContent,
      unit: document.querySelector('#metrics td[data-unit="E_cut"]').textContent};
    });
    check('the fall (at 1.2345 s, after the last row at 1.23 s) is inside every chart\'s x range', fall.stop > fall.last && fall.charts.every(c => c.max >= fall.stop), `stop ${fall.stop}, last row ${fall.last}`);
    check('the fall line is drawn (red) on every chart, and labelled', fall.charts.every(c => c.red >= 50 && c.stopLabel), fall.charts.map(c => `${c.name}: ${c.red} red px`).join(', '));
    check('13 event labels: none overlaps another, none leaves the plot', fall.charts.every(c => !c.overlap && c.inside && c.labels >= 5),
          fall.charts.map(c => `${c.name}: ${c.labels} labels (${c.full} in full)`).join(', '));
    check('events after the fall are neither drawn nor listed (in the event list and the replay)', fall.charts.every(c => c.after === 0) &&
          fall.listed.length === 11 && fall.replayListed.length === 11 && !fall.listed.some(t => /node_1[012]/.test(t)), fall.listed.join(', '));
    check('a metric whose window the fall cut says so; one past the fall reads not reached; units shown', /window cut at 1\.2345 s/.test(fall.cut) && fall.late === 'not reached' && fall.unit === 'dimensionless',
          `${fall.cut} | ${fall.late} | ${fall.unit}`);
    check('the fall page logs no console errors', errors.length === 0, errors.join(' | '));
    // truncated and partial data
    for (const [dir, want] of [['trunc', /data truncated.*200 of the 401 rows/s], ['cut', /data truncated.*cut short/s],
                               ['nomanifest', /manifest\.json is missing/], ['interrupted', /covers only part.*stopped: interrupted \(stop requested/s], ['unfinished', /^incomplete run.*covers only part/s]]) {
      await open(dir + '/report.html', false);
      const b = await page.evaluate(() => ({text: document.getElementById('banner').textContent, cls: document.getElementById('banner').className,
        drawn: SP.charts.filter(c => c.u && c.u.data[1] && c.u.data[1].some(v => v !== null)).length, failed: SP.failed || null}));
      check(`${dir}: the banner says so, not "completed", and the charts are drawn`, want.test(b.text) && !/^completed/.test(b.text) && !/\bcompleted\b/.test(b.cls) && b.drawn > 0 && !b.failed,
            `${b.cls}: ${b.text.slice(0, 160)}; ${b.drawn} charts`);
      check(`${dir}: no console errors`, errors.length === 0, errors.join(' | '));
      if (dir === 'nomanifest') {
        const nomani = await page.evaluate(() => ({three: document.getElementById('three-src').textContent.length, noReplay: !!SP.noReplay}));
        check('a page with nothing to replay (no bodies known) embeds no three.js', nomani.three === 0 && nomani.noReplay, JSON.stringify(nomani));
      }
    }
    // cuffs on their limbs while walking
    await open('cuff/report.html');
    const cuff = await page.evaluate(() => {
      if (!SP.replay || !SP.replay.cuffCheck) return null;
      let worst = 0, unrot = 0, n = 0, at = null;
      for (let k = 0; k < SP.replay.cuffCheck(0).frames; k++) { const c = SP.replay.cuffCheck(k); if (c.worst > worst) { worst = c.worst; at = k; } unrot = Math.max(unrot, c.unrotated); n = c.n; }
      return {worst, unrot, n, at, springs: SP.replay.stats.springs};
    });
    check('cuffs on thighs, shanks, upper arms and feet placed from positions alone within 1 cm of where the recorded orientations put them (walking limbs: up to >= 3 cm without the rotation)',
          cuff && cuff.n === 16 && cuff.worst <= 0.01 && cuff.unrot >= 0.03, cuff && `worst ${(cuff.worst * 100).toFixed(2)} cm at frame ${cuff.at}, without rotation ${(cuff.unrot * 100).toFixed(1)} cm, ${cuff.n} ends, ${cuff.springs} cuffs`);
    // link volumes from the bodies' shapes, drawn and toggled
    const vols = await page.evaluate(() => SP.replay.stats.volumes);
    const cv = await page.$('#replay canvas');
    await cv.scrollIntoViewIfNeeded();
    await page.evaluate(() => SP.replay.setTime(4.5));
    await page.waitForTimeout(300);
    const withVol = await cv.screenshot();
    await page.uncheck('#rp-volumes');
    await page.waitForTimeout(300);
    const withoutVol = await cv.screenshot();
    await page.check('#rp-volumes');
    check('every link of both bodies is drawn as a volume from its shape, and they can be turned off', vols === 52 && !withVol.equals(withoutVol), `${vols} volumes`);
    const arrows = await page.evaluate(() => SP.replay.forceArrows());
    check('the recorded feet\'s ground forces are drawn as arrows from their CoP, 1 mm per newton', arrows.length === 2 && arrows.some(a => a.visible) &&
          arrows.every(a => !a.visible || (Math.abs(a.length - a.force * 0.001) < 1e-6 && Math.abs(a.at[0] - a.cop[0]) < 1e-9 && Math.abs(a.at[1] - a.cop[1]) < 1e-9)),
          arrows.map(a => `${a.link}: ${a.force.toFixed(0)} N, ${a.visible ? a.length.toFixed(3) + ' m' : 'hidden'}`).join(', '));
    const vis = await page.evaluate(async () => {
      const show = document.querySelector('input[data-show="exo"]'), clear = document.querySelector('input[data-clear="user"]');
      show.click(); clear.click();
      return {exo: SP.replay.visible('exo'), user: SP.replay.visible('user'), opacity: SP.replay.opacity('user')};
    });
    check('a body can be hidden and made see-through', vis.exo === false && vis.user === true && vis.opacity < 1, JSON.stringify(vis));
    check('the cuff page logs no console errors', errors.length === 0, errors.join(' | '));
    // the 60 s two-body page: size, decimated charts, every row one click away
    const size = fs.statSync(path.join(X, 'assist/report.html')).size;
    const ms = await open('assist/report.html');
    const tm = await page.evaluate(() => SP.timing);
    console.log(`60 s assist_fig12a page: ${(size / 1e6).toFixed(2)} MB, ready in ${ms} ms; in the page: charts drawn ${tm.charts.toFixed(0)} ms, replay ready ${(tm.replay || 0).toFixed(0)} ms`);
    check('the 60 s two-body page (scenes/assist_fig12a.sps) is at most 2 MB', size <= 2e6, `${size} bytes`);
    const dec = await page.evaluate(async () => {
      const c = SP.charts.find(c => c.name === 'phases'), u = c.u, w = u.bbox.width / (devicePixelRatio || 1);
      const env = s => { const v = u.data[s].filter(x => x !== null); return [Math.min(...v), Math.max(...v)]; };
      const fullEnv = s => { let a = Infinity, b = -Infinity; for (const v of c.cols[s - 1]) if (Number.isFinite(v)) { a = Math.min(a, v); b = Math.max(b, v); } return [a, b]; };
      const r = {rows: SP.data.T.length, width: Math.round(w), drawn: u.data[0].length, env: env(1), full: fullEnv(1)};
      document.getElementById('fulldata').click();
      await new Promise(res => setTimeout(res, 50));
      r.all = u.data[0].length;
      document.getElementById('fulldata').click();
      u.setScale('x', {min: 30, max: 31});
      await new Promise(res => setTimeout(res, 50));
      const T = SP.data.T;
      let i0 = 0; while (T[i0] < 30) i0++;
      r.zoomed = u.data[0].length;
      r.exact = u.data[0].every((t, i) => { const k = T.indexOf(t); return k >= 0 && (u.data[1][i] === null ? !Number.isFinite(c.cols[0][k]) : u.data[1][i] === c.cols[0][k]); });
      return r;
    });
    check('charts are decimated for display: at most 2 points per pixel column, with the same envelope', dec.drawn <= 2 * dec.width + 4 && dec.drawn < dec.rows &&
          dec.env[0] === dec.full[0] && dec.env[1] === dec.full[1], `${dec.rows} rows drawn as ${dec.drawn} points on ${dec.width} px`);
    check('"draw every row" draws every row; zoomed to 1 s every recorded value is drawn as it is', dec.all === dec.rows && dec.zoomed >= 101 && dec.zoomed <= 103 && dec.exact,
          `all: ${dec.all} points; 30-31 s: ${dec.zoomed} points, exact ${dec.exact}`);
    check('the 60 s page logs no console errors', errors.length === 0, errors.join(' | '));
    // sweep: point 0's index, the fallen point marked, metric units on the y axes
    await open(path.relative(X, sweepPage), false);
    const sw2 = await page.evaluate(() => ({first: document.querySelector('#points tr:nth-child(2) td').textContent,
      fallen: SP.charts.map(c => c.fallen), ylabels: SP.charts.map(c => c.u.axes[1].label), cut: [...document.querySelectorAll('#points td.cut')].map(t => t.textContent)}));
    if (sw2.ylabels.some(l => /^E_mean/.test(l))) {
      check("the sweep table shows point 0's index", sw2.first === '0', sw2.first);
      check('the point that fell is drawn marked (not as a completed point), its cut window said', sw2.fallen.some(n => n >= 1) && sw2.cut.some(t => /window cut at 0\.6/.test(t)), `${sw2.fallen.join(',')}; ${sw2.cut.join(' | ')}`);
      check('sweep plots\' y axes carry the metric\'s unit', sw2.ylabels.includes('height [m]') && sw2.ylabels.includes('E_mean (dimensionless)'), sw2.ylabels.join(', '));
    }
    // two runs overlaid
    await open('compare.html', false);
    const ov = await page.evaluate(() => ({banners: document.querySelectorAll('.banner').length, runs: DATA.runs.length,
      phases: (SP.charts.find(c => c.name === 'fig9_phases') || {series: []}).series, cols: document.querySelectorAll('#metrics tr:first-child th').length,
      drawn: SP.charts.filter(c => c.u).every(c => c.u.data.slice(1).every(s => s.some(v => v !== null)))}));
    check('report A B: both runs\' banners, each figure\'s signals of both runs, a metrics column per run', ov.runs === 2 && ov.banners === 2 &&
          ov.phases.some(l => /^imitation: pg\.phase/.test(l)) && ov.phases.some(l => /^fall: pg\.phase/.test(l)) && ov.cols === 5 && ov.drawn, JSON.stringify(ov).slice(0, 300));
    check('the overlay page logs no console errors', errors.length === 0, errors.join(' | '));
  }
} finally {
  await browser.close();
}
process.exit(fail);
