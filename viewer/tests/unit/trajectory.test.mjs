// The closed forms re-evaluated in JS reproduce the planner's samples (q, q̇, q̈ at every sample
// of every phase); phases join; grasps, releases and the held object follow the planner's rule.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  PhaseFunction, Timeline, backAndForthShape, graspEvents, motionAt, objectMotions,
} from '../../src/trajectory.js';
import { compose, forwardKinematics, poseFromJson } from '../../src/kinematics.js';
import { distance, failedResult, skipWithoutResults, testResults } from './support.mjs';

test('back-and-forth shape: ends at 0, passes 1 at t_b, derivatives agree', () => {
  for (const tb of [0.25, 0.3, 0.5, 0.62, 0.8]) {
    assert.equal(backAndForthShape(0, tb).s, 0);
    assert.ok(Math.abs(backAndForthShape(1, tb).s) < 1e-15);
    assert.ok(Math.abs(backAndForthShape(tb, tb).s - 1) < 1e-12, `t_b = ${tb}`);
    const h = 1e-6;
    for (const tau of [0.1, 0.37, 0.5, 0.9]) {
      const d = backAndForthShape(tau, tb);
      const fd1 = (backAndForthShape(tau + h, tb).s - backAndForthShape(tau - h, tb).s) / (2 * h);
      const fd2 = (backAndForthShape(tau + h, tb).ds - backAndForthShape(tau - h, tb).ds) / (2 * h);
      assert.ok(Math.abs(d.ds - fd1) < 1e-7, `s' at ${tau}, t_b ${tb}`);
      assert.ok(Math.abs(d.d2s - fd2) < 1e-6, `s'' at ${tau}, t_b ${tb}`);
    }
  }
});

test('closed forms reproduce every planner sample', { skip: skipWithoutResults() }, () => {
  const kinds = new Set();
  for (const { name, result } of testResults()) {
    let dq = 0, dqd = 0, dqdd = 0;
    for (const m of result.movements)
      for (const ph of m.phases) {
        kinds.add(ph.kind);
        const fn = new PhaseFunction(ph);
        ph.samples.t.forEach((t, i) => {
          const s = fn.evaluate(t);
          s.q.forEach((v, k) => (dq = Math.max(dq, Math.abs(v - ph.samples.q[i][k]))));
          s.qd.forEach((v, k) => (dqd = Math.max(dqd, Math.abs(v - ph.samples.qd[i][k]))));
          s.qdd.forEach((v, k) => {
            const w = ph.samples.qdd[i][k];
            if (w !== null && Number.isFinite(v)) dqdd = Math.max(dqdd, Math.abs(v - w));
          });
        });
      }
    assert.ok(dq < 1e-9, `${name}: q off by ${dq} rad`);
    assert.ok(dqd < 1e-9, `${name}: qd off by ${dqd} rad/s`);
    assert.ok(dqdd < 1e-8, `${name}: qdd off by ${dqdd} rad/s²`);
  }
  // The fixtures cover the quintic phases and the composite one (bounce term).
  for (const k of ['direct', 'composite', 'approach', 'retreat'])
    if (testResults().length > 1) assert.ok(kinds.has(k), `no ${k} phase in the test results`);
});

test('the timeline joins phases and picks the later one at a boundary', { skip: skipWithoutResults() }, () => {
  for (const { name, result } of testResults()) {
    const tl = new Timeline(result);
    const armDof = result.arm_dof;
    for (let i = 1; i < tl.segments.length; ++i) {
      const prev = tl.segments[i - 1], seg = tl.segments[i];
      assert.ok(Math.abs(prev.end - seg.start) < 1e-9, `${name}: gap before segment ${i}`);
      assert.equal(tl.locate(seg.start), seg);
      const a = prev.fn.evaluate(prev.end - prev.start), b = seg.fn.evaluate(0);
      for (let k = 0; k < armDof; ++k) {
        assert.ok(Math.abs(a.q[k] - b.q[k]) < 1e-9, `${name}: q${k + 1} jumps at ${seg.start} s`);
        assert.ok(Math.abs(a.qd[k] - b.qd[k]) < 1e-9, `${name}: qd${k + 1} jumps at ${seg.start} s`);
      }
    }
    assert.deepEqual(tl.range(null), [tl.segments[0].start, tl.segments.at(-1).end]);
    assert.equal(tl.stops()[0], tl.start);  // the task starts at rest
  }
});

test('a picked object rides with the palm and lands on the place target', { skip: skipWithoutResults() }, () => {
  const found = testResults().find(({ result }) => result.movements.some((m) => m.type === 'place'));
  if (!found) return;
  const { result } = found;
  const events = graspEvents(result);
  const pick = result.movements.findIndex((m) => m.type === 'pick');
  const place = result.movements.findIndex((m) => m.type === 'place');
  const approachEnd = (m) => {
    const ph = result.movements[m].phases.find((p) => p.name === 'approach');
    return ph.start_time + ph.duration;
  };
  assert.deepEqual(events.map((e) => e.type), ['grasp', 'release']);
  assert.ok(Math.abs(events[0].time - approachEnd(pick)) < 1e-12);
  assert.ok(Math.abs(events[1].time - approachEnd(place)) < 1e-12);
  const object = events[0].object;
  const tl = new Timeline(result);
  const list = objectMotions(result, tl).get(object);
  const palm = (t) => forwardKinematics(result.model, tl.at(t).q)[result.model.palm_frame];
  const initial = poseFromJson(result.scene.objects.find((o) => o.name === object).pose);
  // Still before the grasp, moving with the palm while held, still after the release.
  assert.deepEqual(motionAt(list, events[0].time - 1, palm(events[0].time - 1)), initial);
  const mid = 0.5 * (events[0].time + events[1].time);
  const inHand = motionAt(list, mid, palm(mid));
  assert.ok(distance(inHand.p, initial.p) > 0.05, 'the held object moved');
  const gripped = motionAt(list, events[0].time, palm(events[0].time));
  assert.ok(distance(gripped.p, initial.p) < 1e-12, 'no jump at the grasp');
  const placed = motionAt(list, events[1].time + 1, palm(events[1].time + 1));
  // The grasp frame of the placed object is on the place target, as the planner aims it.
  const spec = result.task[place];
  const target = poseFromJson(result.scene.targets.find((t) => t.name === spec.target).pose);
  const grasp = poseFromJson(result.scene.grasps.find((g) => g.object === object).X_OG);
  const landed = compose(placed, grasp);
  assert.ok(distance(landed.p, target.p) < 0.005, `grasp frame ${landed.p} vs target ${target.p}`);
});

test('a failed movement takes no time and holds the last planned posture at rest',
  { skip: failedResult() ? false : 'HUMP_TEST_FAILED not set (CTest sets it; see docs/viewer.md)' }, () => {
    const result = failedResult();
    const failed = result.movements.findIndex((m) => m.status !== 'ok');
    assert.ok(failed > 0, 'the fixture fails after a planned movement');
    assert.equal(result.movements[failed].phases.length, 0);
    const tl = new Timeline(result);
    const before = tl.segments.filter((s) => s.movement < failed).at(-1);
    // It sits where the planned phases end, for no time.
    assert.deepEqual(tl.range(failed), [before.end, before.end]);
    assert.equal(tl.locate(before.end, failed), null);
    for (const t of [before.end, before.end + 1, 0]) {
      const s = tl.at(t, failed);
      assert.equal(s.segment, null);
      assert.deepEqual(s.q, before.data.target_state.q);
      assert.ok(s.qd.every((v) => v === 0) && s.qdd.every((v) => v === 0));
    }
    // Within a movement, its own end is its last phase (not the next movement's start).
    const first = tl.segmentsOf(0);
    assert.equal(tl.locate(first.at(-1).end, 0), first.at(-1));
    // A failed first movement holds the start posture.
    const none = structuredClone(result);
    none.movements = [{ ...result.movements[failed], phases: [] }];
    const empty = new Timeline(none);
    assert.deepEqual(empty.range(0), [0, 0]);
    assert.deepEqual(empty.at(0, 0).q, result.start_posture);
  });

test('a via phase is evaluated from its pieces, with time derivatives', () => {
  // Two joints, knots 0, 0.4, 1; arbitrary coefficients (the C++ writes the solved ones).
  const pieces = [
    [[0.1, 0.2, -0.3, 0.4, 0.05, -0.02], [1, 0, 0.5, 0, 0, 0]],
    [[0.43, -0.1, 0.2, 0.3, -0.4, 0.1], [1.5, 1, 0, 0, 0, 0]],
  ];
  const phase = { kind: 'via', duration: 2.5, via: { t: [0.4], pieces },
    start_state: { q: [0.1, 1], qd: [0, 0], qdd: [0, 0] }, target_state: { q: [0, 0], qd: [0, 0], qdd: [0, 0] } };
  const fn = new PhaseFunction(phase);
  const poly = (c, x) => c.reduce((s, a, j) => s + a * x ** j, 0);
  assert.ok(Math.abs(fn.evaluate(0).q[0] - 0.1) < 1e-15);
  assert.ok(Math.abs(fn.evaluate(0.25 * 2.5).q[1] - poly(pieces[0][1], 0.25 / 0.4)) < 1e-12);
  assert.ok(Math.abs(fn.evaluate(0.7 * 2.5).q[0] - poly(pieces[1][0], 0.5)) < 1e-12);
  const h = 1e-6;
  for (const tau of [0.2, 0.7]) {
    const t = tau * 2.5;
    const a = fn.evaluate(t - h), b = fn.evaluate(t + h), m = fn.evaluate(t);
    for (let k = 0; k < 2; ++k) {
      assert.ok(Math.abs((b.q[k] - a.q[k]) / (2 * h) - m.qd[k]) < 1e-6, `qd at ${tau}`);
      assert.ok(Math.abs((b.qd[k] - a.qd[k]) / (2 * h) - m.qdd[k]) < 1e-5, `qdd at ${tau}`);
    }
  }
});
