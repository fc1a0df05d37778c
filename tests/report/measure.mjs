// Page sizes and load times of stylephase reports in headless Chromium (tools/report_screenshots.sh).
// Usage: node measure.mjs <source-dir> <page.html>... ; opens each page 3 times, prints its size,
// the time to a ready page and, from the page's SP.timing (ms from navigation start), when its
// data was decoded, its charts drawn and its replay ready, and the JS heap in use.
import {createRequire} from 'node:module';
import path from 'node:path';
import fs from 'node:fs';

const [src, ...pages] = process.argv.slice(2);
const require = createRequire(path.join(src, 'engine/io/report/package.json'));
const {chromium} = require('playwright-core');
const browser = await chromium.launch({
  executablePath: process.env.SP_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--enable-precise-memory-info'],
});
const ms = v => (v === undefined ? '-' : v.toFixed(0));
try {
  for (const p of pages) {
    const runs = [];
    for (let i = 0; i < 3; i++) {
      const page = await browser.newPage({viewport: {width: 1280, height: 900}});
      const t0 = Date.now();
      await page.goto('file://' + path.resolve(p));
      await page.waitForFunction(() => window.SP && window.SP.ready && (!window.startReplay || window.SP.replay || window.SP.replayError), null, {timeout: 120000});
      const ready = Date.now() - t0;
      const r = await page.evaluate(() => ({...SP.timing, heap: performance.memory ? performance.memory.usedJSHeapSize / 1e6 : undefined}));
      runs.push({ready, ...r});
      await page.close();
    }
    const range = k => { const v = runs.map(r => r[k]).filter(x => x !== undefined); return v.length ? `${ms(Math.min(...v))}-${ms(Math.max(...v))}` : '-'; };
    console.log(`${p}: ${(fs.statSync(p).size / 1e6).toFixed(2)} MB; ready ${range('ready')} ms; data decoded ${range('data')} ms, ` +
                `charts drawn ${range('charts')} ms, replay ready ${range('replay')} ms; JS heap ${range('heap')} MB`);
  }
} finally {
  await browser.close();
}
