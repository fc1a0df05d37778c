// Opens stylephase reports in headless Chromium (Debian's /usr/bin/chromium driven by
// playwright-core from engine/io/report/node_modules) and checks what a reader relies on.
// Usage: node check_report.mjs <source-dir> <run-report.html> <sweep-report.html> <two-body-report.html> [screenshot-dir]
// Prints "ok   ..." / "FAIL ..." lines; exits 1 on any failure. Prints the load time.
import {createRequire} from 'node:module';
import path from 'node:path';
import fs from 'node:fs';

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
} finally {
  await browser.close();
}
process.exit(fail);
