// Shared by the unit tests: the results that CTest's fixtures wrote (HUMP_TEST_RESULTS, a
// ':'-separated list of `hump plan` outputs) and a seeded random generator.
import { readFileSync } from 'node:fs';
import { basename } from 'node:path';

/** [{name, result}] for every file in HUMP_TEST_RESULTS; empty when unset. */
export function testResults() {
  const list = (process.env.HUMP_TEST_RESULTS || '').split(':').filter(Boolean);
  return list.map((path) => ({ name: basename(path), result: JSON.parse(readFileSync(path, 'utf8')) }));
}

/** Why the data-driven tests are skipped, or false when they run. */
export function skipWithoutResults() {
  return testResults().length ? false : 'HUMP_TEST_RESULTS not set (CTest sets it; see docs/viewer.md)';
}

/** A small seeded generator (mulberry32): uniform in [lo, hi). */
export function random(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return (lo = 0, hi = 1) => lo + (hi - lo) * next();
}

export function distance(a, b) {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** The result with a failed movement (HUMP_TEST_FAILED), or null when unset. */
export function failedResult() {
  const path = process.env.HUMP_TEST_FAILED;
  return path ? JSON.parse(readFileSync(path, 'utf8')) : null;
}
