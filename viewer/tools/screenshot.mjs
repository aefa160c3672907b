// Photographs a page written by `hump view` in headless Chromium (the real page, as a user sees
// it): node tools/screenshot.mjs PAGE/index.html OUT.png [--time S | --at grasp] [--width W
// --height H]. Used by scripts/viewer-screenshot for docs/images/viewer-drink.png.
import { chromium } from 'playwright-core';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: {
    time: { type: 'string' },
    at: { type: 'string', default: 'grasp' },
    width: { type: 'string', default: '1280' },
    height: { type: 'string', default: '760' },
    chromium: { type: 'string', default: process.env.HUMP_CHROMIUM || '/usr/bin/chromium' },
  },
});
if (positionals.length !== 2) {
  console.error('usage: node tools/screenshot.mjs PAGE/index.html OUT.png [--time S | --at grasp]');
  process.exit(2);
}
const [pagePath, out] = positionals;
const browser = await chromium.launch({ executablePath: values.chromium });
try {
  const page = await browser.newPage({ viewport: { width: Number(values.width), height: Number(values.height) } });
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`file://${resolve(pagePath)}`);
  await page.waitForFunction(() => window.humpViewer && (window.humpViewer.ready || window.humpViewer.error));
  const error = await page.evaluate(() => window.humpViewer.error);
  if (error) throw new Error(`the page shows an error: ${error}`);
  // At a given time, or at the first grasp (the hand around the object, its path behind it).
  const t = await page.evaluate(({ time, at }) => {
    const v = window.humpViewer;
    if (time !== undefined) return Number(time);
    const ev = v.events.find((e) => e.type === at);
    return ev ? ev.time : v.range[0] + 0.75 * (v.range[1] - v.range[0]);
  }, { time: values.time, at: values.at });
  await page.evaluate((s) => window.humpViewer.setTime(s), t);
  await page.screenshot({ path: out });
  if (errors.length) throw new Error(`console errors: ${errors.join('; ')}`);
  console.log(`wrote ${out} (t = ${t.toFixed(2)} s)`);
} finally {
  await browser.close();
}
