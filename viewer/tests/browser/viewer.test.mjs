// The viewer in a real browser: Debian's Chromium, headless, driven by playwright-core. The
// pages are written by `hump view` from results of `hump plan` (CTest's fixture plans
// examples/scenarios/drink_pick.yaml and pick_place_move.yaml; see tests/viewer/CMakeLists.txt).
// Environment: HUMP_CLI (the hump binary), HUMP_TEST_RESULTS (':'-separated results, drink
// first), HUMP_TEST_FAILED (a result whose last movement failed: T2O4TN), HUMP_TEST_DIR (a
// scratch folder), HUMP_CHROMIUM (default /usr/bin/chromium).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { get } from 'node:http';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { decodePng, differingFraction, luminanceVariance } from './png.mjs';

const env = (name, fallback) => {
  const v = process.env[name] || fallback;
  if (!v) throw new Error(`${name} is not set (run these tests through CTest: docs/viewer.md)`);
  return v;
};
const cli = env('HUMP_CLI');
const [drinkResult, ppmResult] = env('HUMP_TEST_RESULTS').split(':');
const failedResult = env('HUMP_TEST_FAILED');
const scratch = resolve(env('HUMP_TEST_DIR'));
const chromiumPath = env('HUMP_CHROMIUM', '/usr/bin/chromium');

let browser;
let drink;  // the drink page, opened once for the tests that only look at it
const drinkDir = join(scratch, 'drink');
const ppmDir = join(scratch, 'pick_place_move');

before(async () => {
  rmSync(scratch, { recursive: true, force: true });
  mkdirSync(scratch, { recursive: true });
  execFileSync(cli, ['view', drinkResult, '-o', drinkDir]);
  execFileSync(cli, ['view', ppmResult, '-o', ppmDir]);
  browser = await chromium.launch({ executablePath: chromiumPath, headless: true });
  drink = await open(fileUrl(drinkDir));
});

after(async () => {
  if (browser) await browser.close();
});

const fileUrl = (dir, hash = '') => `file://${join(dir, 'index.html')}${hash}`;

// Opens a page and waits until the viewer is ready or shows an error; collects console errors.
async function open(url) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.humpViewer && (window.humpViewer.ready || window.humpViewer.error),
    null, { timeout: 20000 });
  return { page, errors };
}

// Scrubs as a user does: a click on the time slider at `fraction` of its width. Returns the
// time the page went to.
async function scrubTo(page, fraction) {
  const slider = page.locator('#time');
  const box = await slider.boundingBox();
  const before = await page.evaluate(() => window.humpViewer.time);
  await slider.click({ position: { x: fraction * box.width, y: box.height / 2 } });
  await page.waitForFunction((t) => window.humpViewer.time !== t, before).catch(() => {});
  return page.evaluate(() => window.humpViewer.time);
}

function sampleCount(result, movement = null) {
  let n = 0;
  result.movements.forEach((m, i) => {
    if (movement === null || i === movement) for (const ph of m.phases) n += ph.samples.t.length;
  });
  return n;
}

test('the drink page loads from file:// with no console errors', { timeout: 60000 }, async () => {
  const { page, errors } = drink;
  assert.equal(await page.evaluate(() => window.humpViewer.error), null);
  assert.deepEqual(errors, []);
  assert.match(await page.locator('#title').textContent(), /aros_right · .*drink_pick\.yaml/);
  assert.equal(await page.locator('#error').isHidden(), true);
});

test('the 3D view is not blank', { timeout: 60000 }, async () => {
  const { page } = drink;
  const img = decodePng(await page.locator('#view3d canvas').screenshot());
  const variance = luminanceVariance(img);
  assert.ok(img.width > 400 && img.height > 300, `canvas ${img.width}×${img.height}`);
  // A cleared canvas has variance 0; the drawn scene (floor grid, table, robot) ~1000.
  assert.ok(variance > 200, `luminance variance ${variance}`);
  console.log(`luminance variance ${variance.toFixed(0)}`);
});

test('two times show two arm poses', { timeout: 60000 }, async () => {
  const { page } = drink;
  const [t0, t1] = await page.evaluate(() => window.humpViewer.range);
  const ta = await scrubTo(page, 0.2);
  const boxA = await page.evaluate(() => window.humpViewer.armScreenBox());
  const tb = await scrubTo(page, 0.7);
  assert.ok(ta > t0 + 0.1 * (t1 - t0) && tb > ta + 0.3 * (t1 - t0), `scrubbed to ${ta} s and ${tb} s`);
  const boxB = await page.evaluate(() => window.humpViewer.armScreenBox());
  // The region that holds the arm at either time.
  const x = Math.floor(Math.min(boxA.x, boxB.x)), y = Math.floor(Math.min(boxA.y, boxB.y));
  const clip = {
    x, y,
    width: Math.ceil(Math.max(boxA.x + boxA.width, boxB.x + boxB.width)) - x,
    height: Math.ceil(Math.max(boxA.y + boxA.height, boxB.y + boxB.height)) - y,
  };
  assert.ok(clip.width > 50 && clip.height > 50, `arm region ${JSON.stringify(clip)}`);
  const shotB = decodePng(await page.screenshot({ clip }));
  assert.equal(await scrubTo(page, 0.2), ta);
  const shotA = decodePng(await page.screenshot({ clip }));
  assert.equal(await scrubTo(page, 0.7), tb);
  const shotB2 = decodePng(await page.screenshot({ clip }));
  const same = differingFraction(shotB, shotB2);
  const moved = differingFraction(shotA, shotB);
  assert.ok(same < 0.001, `the same time drawn twice differs in ${same} of the pixels`);
  assert.ok(moved > 0.03, `the arm region differs in only ${moved} of the pixels`);
  console.log(`arm region: ${(100 * moved).toFixed(1)} % of pixels differ, ${(100 * same).toFixed(2)} % when redrawn`);
});

test('the plot has a point per planner sample, for the task and per movement', { timeout: 60000 }, async () => {
  const result = JSON.parse(readFileSync(ppmResult, 'utf8'));
  const { page } = await open(fileUrl(ppmDir));
  const plot = page.locator('#plot');
  assert.equal(Number(await plot.getAttribute('data-samples')), sampleCount(result));
  const counts = await page.evaluate(() => window.humpViewer.counts);
  assert.equal(counts.plotDots, sampleCount(result));
  assert.equal(counts.resultSamples, sampleCount(result));
  await page.locator('#show-joints').check();
  assert.equal(await plot.getAttribute('data-mode'), 'joints');
  assert.equal(Number(await plot.getAttribute('data-samples')), sampleCount(result));
  await page.close();

  // #movement=1 opens the place movement: its time range and its samples.
  const m = 1;
  const one = await open(fileUrl(ppmDir, `#movement=${m}`));
  const range = await one.page.evaluate(() => window.humpViewer.range);
  const mv = result.movements[m];
  assert.ok(Math.abs(range[0] - mv.start_time) < 1e-9 && Math.abs(range[1] - (mv.start_time + mv.duration)) < 1e-9,
    `range ${range} for movement ${m}`);
  assert.equal(await one.page.locator('#scope').inputValue(), String(m));
  assert.equal(Number(await one.page.locator('#plot').getAttribute('data-samples')), sampleCount(result, m));
  assert.deepEqual(one.errors, []);
  await one.page.close();
});

test('play advances the time and pause stops it', { timeout: 60000 }, async () => {
  const { page, errors } = drink;
  await page.evaluate(() => window.humpViewer.setTime(0));
  await page.locator('#speed').selectOption('2');
  await page.locator('#play').click();
  await page.waitForFunction(() => window.humpViewer.time > 0.2, null, { timeout: 10000 });
  await page.locator('#play').click();
  const t = await page.evaluate(() => window.humpViewer.time);
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.humpViewer.time), t);
  assert.deepEqual(errors, []);  // nothing went wrong while scrubbing and playing either
});

// The side panel as {label: value}.
async function panel(page) {
  return page.evaluate(() => {
    const out = {};
    for (const dt of document.querySelectorAll('#info dt')) out[dt.textContent] = dt.nextElementSibling.textContent;
    return out;
  });
}

test('the panel calls the clearance a margin above the required clearance', { timeout: 60000 }, async () => {
  const { page } = drink;
  await page.evaluate(() => window.humpViewer.setTime(1));
  assert.match((await panel(page)).clearance, /^-?\d+\.\d mm margin above the required clearance \(.+ \/ .+\)$/);
});

test('a failed movement shows its failure, the arm at rest and an empty plot', { timeout: 60000 }, async () => {
  const result = JSON.parse(readFileSync(failedResult, 'utf8'));
  const mi = result.movements.findIndex((m) => m.status !== 'ok');
  const m = result.movements[mi];
  assert.ok(mi > 0 && m.phases.length === 0 && m.failure.reason, 'the fixture fails after a planned movement');
  const dir = join(scratch, 'failed');
  execFileSync(cli, ['view', failedResult, '-o', dir]);
  const { page, errors } = await open(fileUrl(dir));
  // The bar names the failed movement; the menu marks it.
  assert.equal(await page.locator('#status').textContent(), `plan failed at movement ${mi} (${m.name})`);
  const label = `${mi}: ${m.name} (${m.type}, failed)`;
  assert.equal(await page.locator(`#scope option[value="${mi}"]`).textContent(), label);
  // Picked as a user does, from the menu.
  await page.locator('#scope').selectOption({ label });
  assert.equal(await page.evaluate(() => window.humpViewer.scope), mi);
  const rows = await panel(page);
  assert.equal(rows.movement, `${mi}: ${m.name} (${m.type})`);
  assert.equal(rows.status, 'failed');
  assert.equal(rows['failed in'], [m.failure.phase, m.failure.nlp].filter(Boolean).join(' · '));
  assert.equal(rows.reason, m.failure.reason);
  assert.match(rows.reason, /clearance .+ \/ obstacle short by [\d.]+ mm/);  // the pair and the shortfall
  assert.equal(rows.clearance, undefined);
  // No motion: the movement takes no time where the planned phases end, at their last posture.
  const last = result.movements[mi - 1].phases.at(-1);
  const end = last.start_time + last.duration;
  assert.deepEqual(await page.evaluate(() => window.humpViewer.range), [end, end]);
  const q = await page.evaluate(() => window.humpViewer.q);
  q.forEach((v, k) => assert.ok(Math.abs(v - last.target_state.q[k]) < 1e-12, `q${k + 1} ${v}`));
  await page.locator('#play').click();
  await page.waitForTimeout(300);
  assert.deepEqual(await page.evaluate(() => window.humpViewer.q), q);
  // An empty plot that says why.
  const plot = page.locator('#plot');
  assert.equal(await plot.getAttribute('data-samples'), '0');
  assert.equal(await page.evaluate(() => window.humpViewer.counts.plotDots), 0);
  assert.match(await plot.getAttribute('data-message'), new RegExp(`^no motion: ${m.name} failed in its ${m.failure.phase}`));
  // The whole task, then the bar's link back to the failed movement.
  await page.locator('#scope').selectOption('all');
  assert.equal((await panel(page)).status, 'ok');
  await page.locator('#status a').click();
  await page.waitForFunction((i) => window.humpViewer.scope === i, mi);
  assert.equal((await panel(page)).status, 'failed');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a malformed result shows a readable error on the page', { timeout: 60000 }, async () => {
  const text = readFileSync(drinkResult, 'utf8');
  const cases = [
    // Cut in the middle: a JSON syntax error, located.
    { name: 'truncated', json: text.slice(0, Math.floor(text.length / 2)), expect: /drink\.json:\d+:\d+: not valid JSON/ },
    // Valid JSON, but a sample has a joint too few: named by its key path.
    {
      name: 'short-sample',
      json: (() => {
        const d = JSON.parse(text);
        d.movements[0].phases[0].samples.q[2].pop();
        return JSON.stringify(d);
      })(),
      expect: /movements\[0\]\.phases\[0\]\.samples\.q\[2\]: found an array of 10, expected an array of 11/,
    },
  ];
  for (const c of cases) {
    const dir = join(scratch, `bad-${c.name}`);
    cpSync(drinkDir, dir, { recursive: true });
    writeFileSync(join(dir, 'result-data.js'),
      `window.HUMP_RESULT_SOURCE = "drink.json";\nwindow.HUMP_RESULT_JSON = ${JSON.stringify(c.json)};\n`);
    const { page, errors } = await open(fileUrl(dir));
    const box = page.locator('#error');
    assert.equal(await box.isVisible(), true, c.name);
    const message = await box.textContent();
    assert.match(message, /This result cannot be shown/);
    assert.match(message, c.expect);
    assert.deepEqual(errors, [], c.name);
    await page.close();
  }
  // No data file at all.
  const dir = join(scratch, 'bad-missing');
  cpSync(drinkDir, dir, { recursive: true });
  rmSync(join(dir, 'result-data.js'));
  const { page } = await open(fileUrl(dir));
  assert.match(await page.locator('#error').textContent(), /No result data: result-data\.js is missing/);
  await page.close();
});

test('each movement of a report opens the viewer at that movement', { timeout: 60000 }, async () => {
  // `hump plan --report` puts the viewer page into the report's viewer/ (docs/experiments.md).
  const scenario = fileURLToPath(new URL('../../../examples/scenarios/pick_place_move.yaml', import.meta.url));
  const dir = join(scratch, 'report');
  execFileSync(cli, ['plan', scenario, '--report', dir, '-q']);
  const result = JSON.parse(readFileSync(join(dir, 'result.json'), 'utf8'));
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`file://${join(dir, 'index.html')}`);
  const links = page.locator('a.viewer');
  assert.equal(await links.count(), result.movements.length);
  for (let i = 0; i < result.movements.length; ++i)
    assert.equal(await links.nth(i).getAttribute('href'), `viewer/index.html#movement=${i}`);
  // Follow the second movement's link as a reader does.
  const m = 1;
  await links.nth(m).click();
  await page.waitForURL(/\/viewer\/index\.html#movement=1$/);
  await page.waitForFunction(() => window.humpViewer && (window.humpViewer.ready || window.humpViewer.error),
    null, { timeout: 20000 });
  assert.equal(await page.evaluate(() => window.humpViewer.error), null);
  assert.equal(await page.locator('#scope').inputValue(), String(m));
  const range = await page.evaluate(() => window.humpViewer.range);
  const mv = result.movements[m];
  assert.ok(Math.abs(range[0] - mv.start_time) < 1e-9 && Math.abs(range[1] - (mv.start_time + mv.duration)) < 1e-9,
    `range ${range} for movement ${m} (${mv.name})`);
  assert.deepEqual(errors, []);
  await page.close();
});

// GET on the server; resolves {status, body}.
function httpGet(url) {
  return new Promise((ok, fail) => {
    get(url, (res) => {
      let body = '';
      res.on('data', (d) => (body += d));
      res.on('end', () => ok({ status: res.statusCode, body }));
    }).on('error', fail);
  });
}

test('--serve serves the page on 127.0.0.1', { timeout: 60000 }, async () => {
  const dir = join(scratch, 'served');
  const server = spawn(cli, ['view', drinkResult, '-o', dir, '--serve', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
  try {
    const url = await new Promise((ok, fail) => {
      let out = '';
      server.stdout.on('data', (d) => {
        out += d;
        const m = /serving .* at (http:\/\/127\.0\.0\.1:\d+\/)/.exec(out);
        if (m) ok(m[1]);
      });
      server.on('exit', (code) => fail(new Error(`hump view --serve exited with ${code}: ${out}`)));
    });
    const { page, errors } = await open(url + '#movement=0');
    assert.equal(await page.evaluate(() => window.humpViewer.ready), true);
    assert.deepEqual(errors, []);
    await page.close();
    assert.equal((await httpGet(url + 'viewer.css')).status, 200);
    assert.equal((await httpGet(url + 'no-such-file.js')).status, 404);
    assert.equal((await httpGet(url + '..%2f..%2fetc%2fpasswd')).status, 404);
  } finally {
    server.kill('SIGTERM');
  }
});
