// A small canvas plot: curves over time, the planner's samples as dots, phase bands, stops and
// a cursor that follows the animation. Dragging on it scrubs. No plotting library: a line chart
// with a cursor is a few dozen lines of canvas calls.

const BAND_COLORS = { transport: '#e3ecf9', approach: '#e3f3e0', retreat: '#fbeedb' };
export const CURVE_COLORS = ['#1d4ed8', '#dc2626', '#16a34a', '#9333ea', '#ea580c', '#0891b2',
  '#4d7c0f', '#be185d', '#78716c', '#a16207', '#0f766e'];

export class Plot {
  constructor(canvas, onScrub) {
    this.canvas = canvas;
    this.onScrub = onScrub;
    this.data = null;
    this.cursor = 0;
    this.pad = { left: 54, right: 12, top: 16, bottom: 22 };
    let dragging = false;
    const scrub = (e) => {
      if (!this.data) return;
      const r = canvas.getBoundingClientRect();
      const x = e.clientX - r.left;
      const [t0, t1] = this.data.range;
      const w = r.width - this.pad.left - this.pad.right;
      this.onScrub(t0 + Math.min(1, Math.max(0, (x - this.pad.left) / w)) * (t1 - t0));
    };
    canvas.addEventListener('pointerdown', (e) => {
      dragging = true;
      canvas.setPointerCapture(e.pointerId);
      scrub(e);
    });
    canvas.addEventListener('pointermove', (e) => dragging && scrub(e));
    canvas.addEventListener('pointerup', () => (dragging = false));
  }

  /**
   * data: {range: [t0, t1], unit, title, curves: [{name, color, points: [[t, v]]}],
   *        dots: [{color, points: [[t, v]]}], bands: [{start, end, name}], stops: [t], events: [{time, label}],
   *        message}: `message`, when set, is written across an otherwise empty plot.
   */
  setData(data) {
    this.data = data;
    let lo = Infinity, hi = -Infinity;
    for (const c of [...data.curves, ...data.dots])
      for (const [, v] of c.points) {
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
    if (!Number.isFinite(lo)) (lo = 0), (hi = 1);
    if (data.fromZero) lo = Math.min(0, lo);
    if (hi - lo < 1e-9) hi = lo + 1;
    const margin = 0.06 * (hi - lo);
    this.yRange = [data.fromZero && lo === 0 ? 0 : lo - margin, hi + margin];
    this.draw();
  }

  setCursor(t) {
    this.cursor = t;
    this.draw();
  }

  draw() {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = c.clientWidth, h = c.clientHeight;
    if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
    const g = c.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, w, h);
    if (!this.data) return;
    const { range, curves, dots, bands, stops, events } = this.data;
    const p = this.pad;
    const pw = w - p.left - p.right, ph = h - p.top - p.bottom;
    const [t0, t1] = range;
    const [y0, y1] = this.yRange;
    const X = (t) => p.left + ((t - t0) / Math.max(1e-9, t1 - t0)) * pw;
    const Yp = (v) => p.top + (1 - (v - y0) / (y1 - y0)) * ph;

    for (const b of bands) {
      g.fillStyle = BAND_COLORS[b.name] || '#eeeeee';
      g.fillRect(X(b.start), p.top, X(b.end) - X(b.start), ph);
    }
    // Axes, ticks and labels.
    g.strokeStyle = '#9ca3af';
    g.lineWidth = 1;
    g.strokeRect(p.left, p.top, pw, ph);
    g.fillStyle = '#374151';
    g.font = '11px system-ui, sans-serif';
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const v of ticks(y0, y1, 4)) {
      g.fillText(formatTick(v), p.left - 4, Yp(v));
      g.strokeStyle = '#e5e7eb';
      g.beginPath();
      g.moveTo(p.left, Yp(v));
      g.lineTo(p.left + pw, Yp(v));
      g.stroke();
    }
    g.textAlign = 'center';
    g.textBaseline = 'top';
    for (const t of ticks(t0, t1, 8)) g.fillText(`${formatTick(t)} s`, X(t), p.top + ph + 4);
    g.textAlign = 'left';
    g.fillText(this.data.title, p.left + 4, 2);
    if (curves.length > 1) {
      // Legend: the curves' names in their colours, right-aligned on the title line.
      g.textAlign = 'right';
      let x = w - p.right;
      for (const cv of [...curves].reverse()) {
        g.fillStyle = cv.color;
        g.fillText(cv.name, x, 2);
        x -= g.measureText(cv.name).width + 8;
      }
      g.fillStyle = '#374151';
    }

    g.save();
    g.beginPath();
    g.rect(p.left, p.top, pw, ph);
    g.clip();
    for (const cv of curves) {
      g.strokeStyle = cv.color;
      g.lineWidth = 1.5;
      g.beginPath();
      cv.points.forEach(([t, v], i) => (i ? g.lineTo(X(t), Yp(v)) : g.moveTo(X(t), Yp(v))));
      g.stroke();
    }
    for (const d of dots) {
      g.fillStyle = d.color;
      for (const [t, v] of d.points) {
        g.beginPath();
        g.arc(X(t), Yp(v), 2.2, 0, 2 * Math.PI);
        g.fill();
      }
    }
    g.strokeStyle = '#b91c1c';
    g.setLineDash([3, 3]);
    for (const t of stops) {
      g.beginPath();
      g.moveTo(X(t), p.top);
      g.lineTo(X(t), p.top + ph);
      g.stroke();
    }
    g.setLineDash([]);
    g.fillStyle = '#7c2d12';
    for (const e of events || []) g.fillText(e.label, X(e.time) + 3, p.top + 2);
    if (this.data.message) {
      g.fillStyle = '#6b7280';
      g.font = '13px system-ui, sans-serif';
      g.textAlign = 'center';
      g.textBaseline = 'middle';
      g.fillText(this.data.message, p.left + pw / 2, p.top + ph / 2);
    }
    // The cursor.
    g.strokeStyle = '#111827';
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(X(this.cursor), p.top);
    g.lineTo(X(this.cursor), p.top + ph);
    g.stroke();
    g.restore();
  }
}

function ticks(lo, hi, count) {
  const span = hi - lo;
  if (!(span > 0)) return [lo];
  const raw = span / count;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw) || raw;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-12; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
  return out;
}

function formatTick(v) {
  const a = Math.abs(v);
  return a >= 100 ? v.toFixed(0) : a >= 10 ? v.toFixed(1) : a >= 1 ? v.toFixed(1) : v.toFixed(2);
}
