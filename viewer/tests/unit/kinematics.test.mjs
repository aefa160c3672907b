// Forward kinematics in JS against its definition (modified D-H as docs/conventions.md states
// it, built from elementary transforms) and against the C++ planner's palm positions stored in
// real results (every sample, to 1e-9 m).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  compose, dhTransform, forwardKinematics, frameOriginVelocity, inverse, keyPoint, transformPoint,
} from '../../src/kinematics.js';
import { distance, random, skipWithoutResults, testResults } from './support.mjs';

const rotX = (a) => ({ R: [1, 0, 0, 0, Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a)], p: [0, 0, 0] });
const rotZ = (a) => ({ R: [Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a), 0, 0, 0, 1], p: [0, 0, 0] });
const trans = (x, y, z) => ({ R: [1, 0, 0, 0, 1, 0, 0, 0, 1], p: [x, y, z] });

function maxDiff(A, B) {
  return Math.max(...A.R.map((v, i) => Math.abs(v - B.R[i])), ...A.p.map((v, i) => Math.abs(v - B.p[i])));
}

test('a D-H row is RotX(alpha)·TransX(a)·RotZ(theta)·TransZ(d)', () => {
  const r = random(1);
  for (let i = 0; i < 200; ++i) {
    const row = { alpha: r(-4, 4), a: r(-1, 1), d: r(-1, 1) };
    const theta = r(-7, 7);
    const expected = [rotX(row.alpha), trans(row.a, 0, 0), rotZ(theta), trans(0, 0, row.d)].reduce(compose);
    assert.ok(maxDiff(dhTransform(row, theta), expected) < 1e-14);
  }
});

test('compose and inverse are a rigid group', () => {
  const r = random(2);
  for (let i = 0; i < 50; ++i) {
    const X = [rotX(r(-3, 3)), rotZ(r(-3, 3)), trans(r(), r(), r()), rotX(r(-3, 3))].reduce(compose);
    const I = compose(X, inverse(X));
    assert.ok(maxDiff(I, trans(0, 0, 0)) < 1e-14);
    const p = [r(), r(), r()];
    assert.ok(distance(transformPoint(inverse(X), transformPoint(X, p)), p) < 1e-14);
  }
});

test('palm positions match the C++ planner at every sample', { skip: skipWithoutResults() }, () => {
  for (const { name, result } of testResults()) {
    let worst = 0, count = 0;
    for (const m of result.movements)
      for (const ph of m.phases)
        ph.samples.q.forEach((q, i) => {
          const X = forwardKinematics(result.model, q);
          worst = Math.max(worst, distance(X[result.model.palm_frame].p, ph.palm[i]));
          ++count;
        });
    assert.ok(count > 10, `${name}: ${count} samples`);
    assert.ok(worst <= 1e-9, `${name}: largest palm difference ${worst} m over ${count} samples`);
  }
});

test('ARoS check values of docs/conventions.md', { skip: skipWithoutResults() }, () => {
  const { result } = testResults()[0];
  assert.equal(result.robot, 'aros_right');
  const zero = new Array(result.dof).fill(0);
  const X = forwardKinematics(result.model, zero);
  assert.ok(distance(keyPoint(result.model, X, 'elbow'), [0, 0.78, 1.5]) < 1e-12);
  assert.ok(distance(keyPoint(result.model, X, 'wrist'), [0, 1.154, 1.5]) < 1e-12);
  assert.ok(distance(keyPoint(result.model, X, 'palm'), [0, 1.434, 1.5]) < 1e-12);
  const home = forwardKinematics(result.model, result.model.home);
  assert.ok(distance(keyPoint(result.model, home, 'palm'), [-0.2219, 0.3951, 1.0162]) < 1e-4);
});

test('frame velocities match finite differences of the kinematics', { skip: skipWithoutResults() }, () => {
  const { result } = testResults()[0];
  const model = result.model;
  const r = random(3);
  const h = 1e-6;
  for (let i = 0; i < 50; ++i) {
    const q = model.q_min.map((lo, k) => r(lo, model.q_max[k]));
    const qd = q.map(() => r(-1, 1));
    const X = forwardKinematics(model, q);
    const plus = forwardKinematics(model, q.map((v, k) => v + h * qd[k]));
    const minus = forwardKinematics(model, q.map((v, k) => v - h * qd[k]));
    for (let f = 0; f < model.frames.length; ++f) {
      const v = frameOriginVelocity(model, X, f, qd);
      const fd = [0, 1, 2].map((k) => (plus[f].p[k] - minus[f].p[k]) / (2 * h));
      assert.ok(distance(v, fd) < 1e-8, `frame ${f}: ${v} vs ${fd}`);
    }
  }
});

// A URDF robot's chain frames: origin · a turn about (or a shift along) the axis.
const toJson = (X) => ({ position: X.p, rotation: [X.R.slice(0, 3), X.R.slice(3, 6), X.R.slice(6, 9)] });

test('a chain frame about z with the D-H row as its origin is that D-H frame', () => {
  const r = random(7);
  for (let i = 0; i < 100; ++i) {
    const rows = [0, 1, 2, 3].map(() => ({ alpha: r(-3, 3), a: r(-0.5, 0.5), d: r(-0.5, 0.5), theta_offset: r(-3, 3) }));
    const base = { position: [0, 0, 0], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] };
    const dh = { base, frames: [{ parent: -1, joint: -1 }, ...rows.map((row, k) => ({ ...row, parent: k, joint: k, coupling: 1 }))] };
    // RotX(alpha)·TransX(a)·RotZ(theta_offset + q)·TransZ(d) = [RotX·TransX·RotZ(offset)·TransZ(d)]·RotZ(q).
    const chain = { base, frames: [{ parent: -1, joint: -1 }, ...rows.map((row, k) => ({
      origin: toJson(compose(dhTransform(row, row.theta_offset), trans(0, 0, 0))),
      axis: [0, 0, 1], prismatic: false, parent: k, joint: k, coupling: 1,
    }))] };
    const q = [0, 1, 2, 3].map(() => r(-3, 3));
    const A = forwardKinematics(dh, q), B = forwardKinematics(chain, q);
    for (let f = 1; f < A.length; ++f) assert.ok(maxDiff(A[f], B[f]) < 1e-12, `frame ${f}`);
  }
});

test('chain frame origin velocities match finite differences, prismatic joints too', () => {
  const r = random(8);
  const base = { position: [0.1, 0, 0.2], rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] };
  for (let i = 0; i < 100; ++i) {
    const frames = [{ parent: -1, joint: -1 }];
    for (let k = 0; k < 5; ++k) {
      const a = [r(-1, 1), r(-1, 1), r(-1, 1)];
      const n = Math.hypot(...a);
      frames.push({
        origin: toJson(compose(compose(rotX(r(-3, 3)), rotZ(r(-3, 3))), trans(r(-0.3, 0.3), r(-0.3, 0.3), r(-0.3, 0.3)))),
        axis: a.map((v) => v / n), prismatic: k === 2, parent: k, joint: k, coupling: 1,
      });
    }
    const model = { base, frames };
    const q = frames.slice(1).map(() => r(-2, 2)), qd = q.map(() => r(-1, 1));
    const h = 1e-6;
    const plus = forwardKinematics(model, q.map((v, k) => v + h * qd[k]));
    const minus = forwardKinematics(model, q.map((v, k) => v - h * qd[k]));
    const v = frameOriginVelocity(model, forwardKinematics(model, q), 5, qd);
    for (let k = 0; k < 3; ++k) assert.ok(Math.abs(v[k] - (plus[5].p[k] - minus[5].p[k]) / (2 * h)) < 1e-6);
  }
});
