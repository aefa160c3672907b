// The planner's closed-form phases, re-evaluated from the result (docs/result-format.md,
// "Re-evaluating a phase exactly"; formulas in docs/trajectory.md), so the animation is the
// planned movement at every instant and not an interpolation of its few samples. Direct (22),
// approach (26) and retreat (29) are quintics in τ = t/T; composite (23) and back-and-forth (14)
// add A·s(τ), A = θ_b − θ₀, s the unit back-and-forth shape.
import { compose, forwardKinematics, inverse, poseFromJson } from './kinematics.js';

/** ϑ = −ln 2 / ln t_b (exact at 1/2 and 1/4 as in the C++). */
export function backAndForthExponent(tb) {
  if (!(tb > 0 && tb < 1)) throw new Error(`back-and-forth: t_b = ${tb} should lie in (0, 1)`);
  if (tb === 0.5) return 1;
  if (tb === 0.25) return 0.5;
  return -Math.log(2) / Math.log(tb);
}

/** s(τ) = c τ(1−τ) sin²(π τ^ϑ), c = 1/(t_b(1−t_b)), with s′ and s″ (τ-derivatives). */
export function backAndForthShape(tau, tb) {
  const th = backAndForthExponent(tb);
  const c = 1 / (tb * (1 - tb));
  if (tau <= 0) {
    // s ≈ cπ²τ^(1+2ϑ) near 0: s″(0) is finite only for ϑ ≥ 1/2.
    return { s: 0, ds: 0, d2s: th < 0.5 ? Infinity : th === 0.5 ? 2 * Math.PI * Math.PI * c : 0 };
  }
  const u = Math.pow(tau, th);
  const sn = Math.sin(Math.PI * u), cs = Math.cos(Math.PI * u);
  const h = sn * sn, S = 2 * sn * cs, C = cs * cs - sn * sn;
  const R = u > 0 ? S / u : 2 * Math.PI;
  const g = tau * (1 - tau), dg = 1 - 2 * tau;
  const pt = Math.PI * th;
  const th2 = 2 * pt * pt * C + pt * (th - 1) * R;
  return {
    s: c * g * h,
    ds: c * (dg * h + (1 - tau) * pt * u * S),
    d2s: c * (-2 * h + Math.pow(tau, 2 * th - 1) * (2 * dg * pt * R + (1 - tau) * th2)),
  };
}

// Monomial coefficients c[j][k] (τ^j, joint k) of the quintic part of a phase.
function quinticCoefficients(phase) {
  const T = phase.duration;
  const s = phase.start_state, e = phase.target_state;
  const n = s.q.length;
  const c = Array.from({ length: 6 }, () => new Array(n).fill(0));
  for (let k = 0; k < n; ++k) {
    const delta = e.q[k] - s.q[k];
    c[0][k] = s.q[k];
    switch (phase.kind) {
      case 'direct':
      case 'composite': {
        const v0 = s.qd[k] * T, v1 = e.qd[k] * T;
        const a0 = s.qdd[k] * T * T, a1 = e.qdd[k] * T * T;
        c[1][k] = v0;
        c[2][k] = 0.5 * a0;
        c[3][k] = 10 * delta - 6 * v0 - 4 * v1 - 1.5 * a0 + 0.5 * a1;
        c[4][k] = -15 * delta + 8 * v0 + 7 * v1 + 1.5 * a0 - a1;
        c[5][k] = 6 * delta - 3 * v0 - 3 * v1 - 0.5 * a0 + 0.5 * a1;
        break;
      }
      case 'back_and_forth':
        break;
      case 'approach':  // (26)'s start, a smooth stop: Δ(5τ/4 + 5τ³/2 − 5τ⁴ + 9τ⁵/4)
        c[1][k] = 1.25 * delta;
        c[3][k] = 2.5 * delta;
        c[4][k] = -5 * delta;
        c[5][k] = 2.25 * delta;
        break;
      case 'retreat':
        c[4][k] = (5 / 3) * delta;
        c[5][k] = (-2 / 3) * delta;
        break;
      case 'via':  // evaluated from its pieces (viaPieces)
        break;
      default:
        throw new Error(`unknown phase kind "${phase.kind}"`);
    }
  }
  return c;
}

// A via phase's quintic pieces as written (docs/result-format.md): piece s spans τ ∈
// [knots[s], knots[s+1]], coefficients c[joint][j] of x^j with x the piece's own 0…1.
function viaPieces(phase) {
  const knots = [0, ...phase.via.t, 1];
  return { knots, pieces: phase.via.pieces };
}

/** A phase of the result as a function of its own time t ∈ [0, duration] (s). */
export class PhaseFunction {
  constructor(phase) {
    this.kind = phase.kind;
    this.T = phase.duration;
    this.coeffs = quinticCoefficients(phase);
    this.via = this.kind === 'via' ? viaPieces(phase) : null;
    this.bounce = phase.bounce && (this.kind === 'composite' || this.kind === 'back_and_forth')
      ? { tb: phase.bounce.t_b, A: phase.bounce.q.map((b, k) => b - phase.start_state.q[k]) }
      : null;
  }

  /** Posture q (rad), velocity qd (rad/s) and acceleration qdd (rad/s²) at t (s). */
  evaluate(t) {
    const T = this.T;
    const tau = Math.min(1, Math.max(0, t / T));
    if (this.via) return this.evaluateVia(tau);
    const t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau, t5 = t4 * tau;
    const p0 = [1, tau, t2, t3, t4, t5];
    const p1 = [0, 1, 2 * tau, 3 * t2, 4 * t3, 5 * t4];
    const p2 = [0, 0, 2, 6 * tau, 12 * t2, 20 * t3];
    const c = this.coeffs;
    const n = c[0].length;
    const q = new Array(n), qd = new Array(n), qdd = new Array(n);
    const shape = this.bounce ? backAndForthShape(tau, this.bounce.tb) : null;
    for (let k = 0; k < n; ++k) {
      let x = 0, v = 0, a = 0;
      for (let j = 0; j < 6; ++j) {
        x += c[j][k] * p0[j];
        v += c[j][k] * p1[j];
        a += c[j][k] * p2[j];
      }
      if (shape) {
        const A = this.bounce.A[k];
        if (A !== 0) {
          x += A * shape.s;
          v += A * shape.ds;
          a += A * shape.d2s;
        }
      }
      q[k] = x;
      qd[k] = v / T;
      qdd[k] = a / (T * T);
    }
    return { q, qd, qdd };
  }

  evaluateVia(tau) {
    const { knots, pieces } = this.via;
    let s = 0;
    while (s < pieces.length - 1 && tau > knots[s + 1]) ++s;
    const h = (knots[s + 1] - knots[s]) * this.T;
    const x = Math.min(1, Math.max(0, (tau - knots[s]) / (knots[s + 1] - knots[s])));
    const q = [], qd = [], qdd = [];
    for (const c of pieces[s]) {
      let p = 0, v = 0, a = 0;
      for (let j = 5; j >= 0; --j) p = p * x + c[j];
      for (let j = 5; j >= 1; --j) v = v * x + j * c[j];
      for (let j = 5; j >= 2; --j) a = a * x + j * (j - 1) * c[j];
      q.push(p);
      qd.push(v / h);
      qdd.push(a / (h * h));
    }
    return { q, qd, qdd };
  }
}

/**
 * The task on one time axis: every phase of every movement, in order (s from the task's start).
 * Movements without phases (failed before any) take no time.
 */
export class Timeline {
  constructor(result) {
    this.segments = [];
    result.movements.forEach((m, mi) => {
      m.phases.forEach((ph, pi) => {
        this.segments.push({
          movement: mi,
          phase: pi,
          name: ph.name,
          start: ph.start_time,
          end: ph.start_time + ph.duration,
          fn: new PhaseFunction(ph),
          data: ph,
        });
      });
    });
    this.start = this.segments.length ? this.segments[0].start : 0;
    this.end = this.segments.length ? this.segments[this.segments.length - 1].end : 0;
    this.startPosture = result.start_posture;
  }

  /** The segments of movement mi, or every segment when mi is null. */
  segmentsOf(mi = null) {
    return mi === null || mi === undefined ? this.segments : this.segments.filter((s) => s.movement === mi);
  }

  /**
   * The segment playing at t among those of movement mi (every movement's when null): at a
   * boundary the later one, past the end the last; null when there is none (a failed movement
   * has no phases: the planner returns none of it).
   */
  locate(t, mi = null) {
    const segs = this.segmentsOf(mi);
    if (!segs.length) return null;
    for (let i = segs.length - 1; i >= 0; --i) if (t >= segs[i].start) return segs[i];
    return segs[0];
  }

  /**
   * Where the arm rests before movement mi: the end posture of the last phase planned before
   * it, or the task's start posture.
   */
  restBefore(mi) {
    let last = null;
    for (const s of this.segments) if (s.movement < mi) last = s;
    return last ? last.data.target_state.q.slice() : this.startPosture.slice();
  }

  /**
   * {q, qd, qdd, segment} at task time t (s), within movement mi when given. A movement without
   * phases holds the posture it would have started from, at rest (segment null).
   */
  at(t, mi = null) {
    const seg = this.locate(t, mi);
    if (!seg) {
      const q = mi === null || mi === undefined ? this.startPosture.slice() : this.restBefore(mi);
      return { q, qd: q.map(() => 0), qdd: q.map(() => 0), segment: null };
    }
    return { ...seg.fn.evaluate(t - seg.start), segment: seg };
  }

  /**
   * [start, end] (s) of movement mi, or of the task when mi is null. A movement without phases
   * takes no time: it sits where the phases before it end.
   */
  range(mi) {
    if (mi === null || mi === undefined) return [this.start, this.end];
    const segs = this.segmentsOf(mi);
    if (segs.length) return [segs[0].start, segs[segs.length - 1].end];
    let t = this.start;
    for (const s of this.segments) if (s.movement < mi) t = s.end;
    return [t, t];
  }

  /**
   * Instants where the arm is at rest between phases or movements (every joint speed below
   * `tol` rad/s): the stops the timeline marks.
   */
  stops(tol = 1e-6) {
    const out = [];
    for (const seg of this.segments) {
      for (const [t, state] of [
        [seg.start, seg.data.start_state],
        [seg.end, seg.data.target_state],
      ]) {
        const still = state.qd.every((v) => Math.abs(v) < tol);
        if (still && !out.some((s) => Math.abs(s - t) < 1e-9)) out.push(t);
      }
    }
    return out.sort((a, b) => a - b);
  }
}

/**
 * Grasps and releases: a pick holds its object from the end of its last phase before the
 * retreat (the approach, or the transport without one); a place lets go at the same point.
 * The planner does the same (src/plan/planner.cpp). Returns [{time, movement, object, type}].
 */
export function graspEvents(result) {
  const events = [];
  let held = null;
  result.movements.forEach((m, mi) => {
    const spec = (result.task || [])[mi] || {};
    if (m.status !== 'ok' || (m.type !== 'pick' && m.type !== 'place')) return;
    const before = m.phases.filter((p) => p.name !== 'retreat');
    if (!before.length) return;
    const last = before[before.length - 1];
    const time = last.start_time + last.duration;
    if (m.type === 'pick') {
      held = spec.object || null;
      if (held) events.push({ time, movement: mi, object: held, type: 'grasp' });
    } else {
      const object = spec.object || held;
      if (object) events.push({ time, movement: mi, object, type: 'release' });
      held = null;
    }
  });
  return events;
}

/**
 * Where each object is over time: in place until its grasp, then rigidly with the palm
 * (X_PO fixed at the grasp instant, as the planner does), then where it was released.
 */
export function objectMotions(result, timeline) {
  const poses = new Map(result.scene.objects.map((o) => [o.name, poseFromJson(o.pose)]));
  const palmAt = (t) => forwardKinematics(result.model, timeline.at(t).q)[result.model.palm_frame];
  const motions = new Map([...poses.keys()].map((name) => [name, [{ from: -Infinity, pose: poses.get(name) }]]));
  const held = new Map();
  for (const e of graspEvents(result)) {
    if (!motions.has(e.object)) continue;
    const list = motions.get(e.object);
    if (e.type === 'grasp') {
      const X_PO = compose(inverse(palmAt(e.time)), list[list.length - 1].pose);
      held.set(e.object, X_PO);
      list.push({ from: e.time, X_PO });
    } else if (held.has(e.object)) {
      list.push({ from: e.time, pose: compose(palmAt(e.time), held.get(e.object)) });
      held.delete(e.object);
    }
  }
  return motions;
}

/** World pose of an object at time t from its motion list, given the palm's pose then. */
export function motionAt(list, t, X_WP) {
  let m = list[0];
  for (const entry of list) if (t >= entry.from) m = entry;
  return m.X_PO ? compose(X_WP, m.X_PO) : m.pose;
}
