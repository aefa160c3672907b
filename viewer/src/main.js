// The viewer page: reads the result that `hump view` wrote into result-data.js (or one the user
// opens), checks it, and plays it: 3D scene, timeline with phases and stops, hand-speed plot.
// `#movement=N` (0-based index into the result's movements) opens movement N. The page's state
// is exposed as window.humpViewer for the browser tests (docs/viewer.md).
import { parseResult, sampleCount } from './result.js';
import { SceneView } from './scene3d.js';
import { Plot, CURVE_COLORS } from './plot.js';
import { Timeline, graspEvents } from './trajectory.js';
import { palmSpeed } from './kinematics.js';

const $ = (id) => document.getElementById(id);
const api = (window.humpViewer = { ready: false, error: null });

function showError(message) {
  const box = $('error');
  box.innerHTML = '';
  const h = document.createElement('h2');
  h.textContent = 'This result cannot be shown';
  const pre = document.createElement('pre');
  pre.textContent = message;
  const p = document.createElement('p');
  p.textContent = 'Write the page again with `hump view RESULT.json -o DIR` from a result of ' +
    '`hump plan`, or open another result file above.';
  box.append(h, pre, p);
  box.hidden = false;
  document.body.classList.add('failed');
  api.ready = false;
  api.error = message;
}

function scopeFromHash(result) {
  const m = /(?:^#|&)movement=(\d+)/.exec(window.location.hash);
  if (!m) return null;
  const i = Number(m[1]);
  return i < result.movements.length ? i : null;
}

// The planner's samples as [t, v] on the task's time axis, per movement in scope.
function samplePoints(result, scope, value) {
  const out = [];
  result.movements.forEach((m, mi) => {
    if (scope !== null && scope !== mi) return;
    for (const ph of m.phases)
      ph.samples.t.forEach((t, i) => out.push([ph.start_time + t, value(ph.samples.q[i], ph.samples.qd[i])]));
  });
  return out;
}

class App {
  constructor(result) {
    this.result = result;
    this.timeline = new Timeline(result);
    this.view = new SceneView($('view3d'), result, this.timeline);
    this.plot = new Plot($('plot'), (t) => this.seek(t, true));
    this.events = graspEvents(result);
    this.stops = this.timeline.stops();
    // The planner stops at the first failure: a failed movement is the last one, without phases.
    this.failed = result.movements.findIndex((m) => m.status !== 'ok');
    this.speed = 1;
    this.playing = false;
    this.time = 0;
    this.jointsPlot = $('show-joints').checked;
    this.view.spheres.visible = $('show-spheres').checked;
    this.view.showGhost = $('show-ghost').checked;
    this.view.trace.visible = $('show-trace').checked;
    this.view.targets.visible = $('show-targets').checked;
    $('title').textContent = `hump viewer · ${result.robot} · ${result.scenario}`;
    const select = $('scope');
    select.innerHTML = '';
    select.add(new Option(`whole task (${result.movements.length} movements)`, 'all'));
    result.movements.forEach((m, i) =>
      select.add(new Option(`${i}: ${m.name} (${m.type}${m.status === 'ok' ? '' : ', failed'})`, String(i))));
    this.showStatus();
    this.setScope(scopeFromHash(result));
    this.last = performance.now();
    this.frame = requestAnimationFrame((now) => this.tick(now));
  }

  setScope(scope) {
    this.scope = scope;
    $('scope').value = scope === null ? 'all' : String(scope);
    [this.t0, this.t1] = this.timeline.range(scope);
    const slider = $('time');
    slider.min = String(this.t0);
    slider.max = String(this.t1);
    slider.step = 'any';
    this.view.setTraceRange(this.t0, this.t1);
    this.buildPhaseBar();
    this.buildPlot();
    api.range = [this.t0, this.t1];
    api.scope = scope;
    this.seek(this.t0, false);
  }

  buildPhaseBar() {
    const bar = $('phases');
    bar.innerHTML = '';
    const span = Math.max(1e-9, this.t1 - this.t0);
    const pct = (t) => `${(100 * (t - this.t0)) / span}%`;
    for (const seg of this.timeline.segments) {
      if (this.scope !== null && seg.movement !== this.scope) continue;
      const d = document.createElement('div');
      d.className = `phase ${seg.name}`;
      d.style.left = pct(seg.start);
      d.style.width = `${(100 * (seg.end - seg.start)) / span}%`;
      const m = this.result.movements[seg.movement];
      d.title = `${m.name}: ${seg.name} (${seg.data.kind}), ${seg.data.duration.toFixed(2)} s`;
      d.textContent = seg.phase === 0 && this.scope === null ? `${m.name} · ${seg.name}` : seg.name;
      d.addEventListener('click', () => this.seek(seg.start, true));
      bar.append(d);
    }
    for (const t of this.stops) {
      if (t < this.t0 - 1e-9 || t > this.t1 + 1e-9) continue;
      const s = document.createElement('div');
      s.className = 'stop';
      s.style.left = pct(t);
      s.title = `stop at ${t.toFixed(2)} s`;
      bar.append(s);
    }
    for (const e of this.events) {
      if (e.time < this.t0 - 1e-9 || e.time > this.t1 + 1e-9) continue;
      const s = document.createElement('div');
      s.className = `event ${e.type}`;
      s.style.left = pct(e.time);
      s.title = `${e.type} ${e.object} at ${e.time.toFixed(2)} s`;
      bar.append(s);
    }
  }

  buildPlot() {
    const { result, timeline } = this;
    const model = result.model;
    const bands = timeline.segments
      .filter((s) => this.scope === null || s.movement === this.scope)
      .map((s) => ({ start: s.start, end: s.end, name: s.name }));
    // Dense curves from the closed forms; dots at the planner's samples.
    const n = Math.max(50, Math.min(4000, Math.ceil((this.t1 - this.t0) / 0.01)));
    const times = Array.from({ length: n + 1 }, (_, i) => this.t0 + ((this.t1 - this.t0) * i) / n);
    for (const b of bands) times.push(b.start, b.end);
    times.sort((a, b) => a - b);
    const states = times.map((t) => timeline.at(t, this.scope));
    let data;
    if (!timeline.segmentsOf(this.scope).length) {
      // Nothing moves: an empty plot that says why.
      data = {
        title: this.jointsPlot ? 'joint angles, rad' : 'hand (palm) speed, m/s',
        curves: [],
        dots: [{ color: '#111827', points: [] }],
        message: this.noMotionMessage(),
      };
    } else if (!this.jointsPlot) {
      const speed = (q, qd) => palmSpeed(model, q, qd);
      data = {
        title: 'hand (palm) speed, m/s',
        fromZero: true,
        curves: [{ name: 'speed', color: CURVE_COLORS[0], points: states.map((s, i) => [times[i], speed(s.q, s.qd)]) }],
        dots: [{ color: '#111827', points: samplePoints(result, this.scope, speed) }],
      };
    } else {
      const dof = result.dof;
      data = {
        title: `joint angles, rad (arm q1–q${result.arm_dof}, then hand spread, f1–f3)`,
        curves: Array.from({ length: dof }, (_, k) => ({
          name: k < result.arm_dof ? `q${k + 1}` : ['spread', 'f1', 'f2', 'f3'][k - result.arm_dof] ?? `q${k + 1}`,
          color: CURVE_COLORS[k % CURVE_COLORS.length],
          points: states.map((s, i) => [times[i], s.q[k]]),
        })),
        dots: Array.from({ length: dof }, (_, k) => ({
          color: CURVE_COLORS[k % CURVE_COLORS.length],
          points: samplePoints(result, this.scope, (q) => q[k]),
        })),
      };
    }
    data.range = [this.t0, this.t1];
    data.bands = bands;
    data.stops = this.stops.filter((t) => t >= this.t0 - 1e-9 && t <= this.t1 + 1e-9);
    data.events = this.events
      .filter((e) => e.time >= this.t0 - 1e-9 && e.time <= this.t1 + 1e-9)
      .map((e) => ({ time: e.time, label: `${e.type} ${e.object}` }));
    this.plot.setData(data);
    const samples = sampleCount(result, this.scope);
    $('plot').dataset.samples = String(samples);
    $('plot').dataset.mode = this.jointsPlot ? 'joints' : 'speed';
    $('plot').dataset.message = data.message || '';
    api.counts = { resultSamples: sampleCount(result), plotSamples: samples, plotDots: data.dots[0].points.length };
  }

  // Why the plot of the shown scope is empty.
  noMotionMessage() {
    const mi = this.scope ?? (this.failed >= 0 ? this.failed : null);
    const m = mi === null ? null : this.result.movements[mi];
    if (!m || m.status === 'ok') return 'no planned phases';
    const f = m.failure || {};
    return `no motion: ${m.name} failed${f.phase ? ` in its ${f.phase}` : ''}` +
      `${f.nlp ? ` (${f.nlp})` : ''}, and the planner returns no phase of a failed movement`;
  }

  seek(t, pause) {
    if (pause) this.setPlaying(false);
    this.time = Math.min(this.t1, Math.max(this.t0, t));
    this.show();
  }

  setPlaying(on) {
    if (on && this.time >= this.t1 - 1e-9) this.time = this.t0;
    this.playing = on;
    $('play').textContent = on ? '❚❚' : '▶';
    $('play').setAttribute('aria-label', on ? 'pause' : 'play');
  }

  show() {
    const t = this.time;
    const state = this.timeline.at(t, this.scope);
    const seg = state.segment;
    const bounce = seg && seg.data.bounce ? seg.data.bounce.q : this.movementBounce(seg);
    this.view.update(t, state.q, bounce);
    this.view.render();
    $('time').value = String(t);
    // Task time; within a movement also the time into it.
    $('clock').textContent = this.scope === null
      ? `${t.toFixed(2)} / ${this.t1.toFixed(2)} s`
      : `${t.toFixed(2)} s · ${(t - this.t0).toFixed(2)} / ${(this.t1 - this.t0).toFixed(2)}`;
    this.plot.setCursor(t);
    this.showInfo(t, state);
    api.time = t;
    api.q = state.q;
  }

  // The bounce of the movement's phase that has one, so the ghost stays up for the movement.
  movementBounce(seg) {
    if (!seg) return null;
    const ph = this.result.movements[seg.movement].phases.find((p) => p.bounce);
    return ph ? ph.bounce.q : null;
  }

  showInfo(t, state) {
    const seg = state.segment;
    const info = $('info');
    // The movement shown: the phase's, else the chosen one (a failed movement has no phases),
    // else, for the whole task with nothing planned, the failed one.
    const mi = seg ? seg.movement : this.scope ?? (this.failed >= 0 ? this.failed : null);
    if (mi === null) {
      info.textContent = 'no planned phases';
      return;
    }
    const m = this.result.movements[mi];
    const held = this.view.heldAt(t);
    const rows = [
      ['movement', `${mi}: ${m.name} (${m.type})`],
      ['status', m.status === 'ok' ? 'ok' : 'failed'],
    ];
    if (m.strategy) rows.push(['strategy', m.strategy]);
    if (m.status !== 'ok') {
      const f = m.failure || {};
      rows.push(['failed in', [f.phase, f.nlp].filter(Boolean).join(' · ') || '—'],
        ['reason', f.reason || '—']);
    }
    if (seg) {
      const speed = palmSpeed(this.result.model, state.q, state.qd);
      rows.push(
        ['phase', `${seg.name} (${seg.data.kind}${seg.data.bounce_used ? ', bounce' : ''}${seg.data.via ? `, ${seg.data.via.t.length} via-postures` : ''})`],
        ['phase time', `${(t - seg.start).toFixed(2)} / ${seg.data.duration.toFixed(2)} s`],
        ['hand speed', `${speed.toFixed(3)} m/s`],
        ['holding', held.length ? held.join(', ') : '—'],
        // The planner's g: distance less the required clearance, not the distance itself.
        ['clearance', `${(1000 * seg.data.min_clearance).toFixed(1)} mm margin above the required ` +
          `clearance (${seg.data.min_clearance_pair})`],
      );
    } else {
      rows.push(['phase', 'none planned: the arm stays where the planned phases end'],
        ['holding', held.length ? held.join(', ') : '—']);
    }
    const ms = m.measures;
    if (ms) rows.push(['NJS · NMU', `${fmt(ms.njs)} · ${ms.nmu}`], ['duration', `${fmt(ms.duration)} s`]);
    info.innerHTML = '';
    const dl = document.createElement('dl');
    for (const [k, v] of rows) {
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = v;
      if (k === 'status' && v !== 'ok') dd.className = 'failed';
      dl.append(dt, dd);
    }
    info.append(dl);
  }

  // The bar's note on a failed plan, linking the failed movement.
  showStatus() {
    const box = $('status');
    if (this.failed < 0) {
      box.textContent = '';
      return;
    }
    const m = this.result.movements[this.failed];
    const a = document.createElement('a');
    a.href = `#movement=${this.failed}`;
    a.textContent = `movement ${this.failed} (${m.name})`;
    box.replaceChildren('plan failed at ', a);
  }

  tick(now) {
    const dt = Math.min(0.1, (now - this.last) / 1000);
    this.last = now;
    if (this.playing) {
      this.time += dt * this.speed;
      if (this.time >= this.t1) {
        this.time = this.t1;
        this.setPlaying(false);
      }
      this.show();
    } else if (this.view.dirty) {
      this.view.render();  // orbiting, resizing: draw only when something changed
    }
    this.frame = requestAnimationFrame((n) => this.tick(n));
  }

  dispose() {
    cancelAnimationFrame(this.frame);
    this.view.dispose();
  }
}

function fmt(v) {
  return v === null || v === undefined ? '—' : Number(v).toFixed(2);
}

let app = null;

function start(text, source) {
  if (app) {
    app.dispose();
    app = null;
  }
  try {
    const result = parseResult(text, source);
    $('error').hidden = true;
    document.body.classList.remove('failed');
    app = new App(result);
    api.error = null;
    api.ready = true;
    api.result = result;
    api.duration = app.t1 - app.t0;
    api.events = app.events;  // grasps and releases: [{time, movement, object, type}]
  } catch (e) {
    console.warn(e);  // not console.error: a bad file is the user's, not the page's
    showError(e.message || String(e));
  }
}

function bindControls() {
  $('play').addEventListener('click', () => app && app.setPlaying(!app.playing));
  $('time').addEventListener('input', (e) => app && app.seek(Number(e.target.value), true));
  $('speed').addEventListener('change', (e) => app && (app.speed = Number(e.target.value)));
  $('scope').addEventListener('change', (e) => {
    if (!app) return;
    const v = e.target.value;
    const scope = v === 'all' ? null : Number(v);
    history.replaceState(null, '', location.pathname + location.search + (scope === null ? '' : `#movement=${scope}`));
    app.setScope(scope);
  });
  window.addEventListener('hashchange', () => app && app.setScope(scopeFromHash(app.result)));
  const toggle = (id, fn) => $(id).addEventListener('change', (e) => app && (fn(e.target.checked), app.show()));
  toggle('show-spheres', (on) => (app.view.spheres.visible = on));
  toggle('show-ghost', (on) => (app.view.showGhost = on));
  toggle('show-trace', (on) => (app.view.trace.visible = on));
  toggle('show-targets', (on) => (app.view.targets.visible = on));
  toggle('show-joints', (on) => {
    app.jointsPlot = on;
    app.buildPlot();
  });
  window.addEventListener('resize', () => {
    if (!app) return;
    app.view.resize();
    app.show();
  });
  window.addEventListener('keydown', (e) => {
    if (!app || e.target.tagName === 'SELECT' || (e.target.tagName === 'INPUT' && e.target.type !== 'range')) return;
    if (e.code === 'Space') {
      e.preventDefault();
      app.setPlaying(!app.playing);
    } else if (e.code === 'ArrowRight' || e.code === 'ArrowLeft') {
      e.preventDefault();
      app.seek(app.time + (e.code === 'ArrowRight' ? 0.1 : -0.1), true);
    }
  });
  $('open-file').addEventListener('change', (e) => {
    const file = e.target.files && e.target.files[0];
    if (!file) return;
    const reader = new FileReader();
    reader.onload = () => start(String(reader.result), file.name);
    reader.onerror = () => showError(`${file.name}: cannot be read`);
    reader.readAsText(file);
  });
}

api.setTime = (t) => app && app.seek(t, true);  // task time, s
api.setScope = (scope) => app && app.setScope(scope);
api.play = () => app && app.setPlaying(true);
api.pause = () => app && app.setPlaying(false);
api.armScreenBox = () => app && app.view.armScreenBox();
api.resetCamera = () => app && (app.view.resetCamera(), app.show());
api.setCamera = (position, target) => app && (app.view.setCamera(position, target), app.show());

bindControls();
window.addEventListener('error', (e) => showError(`the viewer failed: ${e.message}`));
if (typeof window.HUMP_RESULT_JSON !== 'string') {
  showError('No result data: result-data.js is missing or did not load. Write this folder with ' +
    '`hump view RESULT.json -o DIR`.');
} else {
  start(window.HUMP_RESULT_JSON, window.HUMP_RESULT_SOURCE || 'result-data.js');
}
