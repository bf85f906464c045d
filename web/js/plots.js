// The plots under the map, against time, linked to the scrubber (a cursor at the current time; clicking or
// dragging seeks). For a trajectory: each wheel's steering angle, its steering rate with the ±φ̇max limit, and the
// speed with the ±v_max limit (the a_max ramps are its straight slopes). For a path without a trajectory: the
// wheel angles and wheel speeds at v_ref. Behind them the mode bands, and the dwells shaded (at rest switching
// mode, darker; at rest turning the wheels, lighter). With Track on (tracking.js), a fourth panel: the tracked
// robot's lateral and longitudinal error, and the time axis runs to the later of the plan's end and the tracked
// robot's. `drawn` says what the last draw showed (for the tests).
import { MODE_COLORS } from './config.js';
import { wheelName } from './robot-labels.js';
import { angleDiff, drivenSpeed, wheelTurn } from './timeline.js';
import { errorPanel } from './tracking.js';
import { fitCanvasToCss, niceStep } from './viewport.js';

export const WHEEL_COLORS = ['#ff7f0e', '#17becf', '#8c564b', '#e377c2'];
export const LIMIT_COLOR = '#dc2626';
const SPEED_COLOR = '#1f2937';
const DWELL_FILL = { switch: 'rgba(0,0,0,0.13)', steer: 'rgba(0,0,0,0.06)' };
const PAD = { l: 54, r: 12, t: 8, b: 22 };
const GAP = 6;
const DEG = 180 / Math.PI;

export class WheelPlots {
  constructor(canvas, onSeek) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.onSeek = onSeek;
    this.timeline = null;
    this.tracked = null;
    this.span = 0;  // the time axis: the timeline's duration, or the tracked run's when that is longer [s]
    this.panels = null;
    this.t = 0;
    this.drawn = null;
    // the plots are drawn once into this layer (a trajectory may have 20,000 samples); a frame adds the cursor
    this.layer = document.createElement('canvas');
    this.layerKey = '';
    let dragging = false;
    const seek = (e) => {
      if (!this.timeline) return;
      const r = canvas.getBoundingClientRect();
      const f = (e.clientX - r.left - PAD.l) / (r.width - PAD.l - PAD.r);
      this.onSeek(Math.max(0, Math.min(1, f)) * this.span);
    };
    canvas.addEventListener('pointerdown', (e) => { dragging = true; canvas.setPointerCapture(e.pointerId); seek(e); });
    canvas.addEventListener('pointermove', (e) => dragging && seek(e));
    canvas.addEventListener('pointerup', () => (dragging = false));
    new ResizeObserver(() => this.draw()).observe(canvas);
  }

  /** A timeline (animation.js), or null to clear. */
  setTimeline(timeline) {
    this.timeline = timeline && timeline.duration > 0 ? timeline : null;
    this.base = this.timeline ? (this.timeline.kind === 'trajectory' ? trajectoryPanels(this.timeline) : pathPanels(this.timeline)) : null;
    this.rebuild();
  }

  /** The tracked run of the plan shown (tracking.js trackedTimeline), or null: adds or removes the error panel. */
  setTracking(tracked) {
    this.tracked = tracked || null;
    this.rebuild();
  }

  rebuild() {
    const tracked = this.timeline && this.tracked;
    this.panels = this.base ? [...this.base, ...(tracked ? [errorPanel(this.tracked)] : [])] : null;
    this.span = this.timeline ? Math.max(this.timeline.duration, tracked ? this.tracked.duration : 0) : 0;
    this.canvas.classList.toggle('tracking', !!tracked);
    this.layerKey = '';
    this.draw();
  }

  setTime(t) { this.t = t; this.draw(); }

  /** The cached plots, redrawn when the timeline or the size changed, and the cursor at the current time. */
  draw() {
    const c = this.canvas;
    const { W, H, dpr } = fitCanvasToCss(c);
    const key = `${W}x${H}@${dpr}`;
    if (key !== this.layerKey) {
      this.layer.width = c.width;
      this.layer.height = c.height;
      this.drawLayer(this.layer.getContext('2d'), W, H, dpr);
      this.layerKey = key;
    }
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.layer, 0, 0);
    if (!this.drawn) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.strokeStyle = '#111';
    ctx.lineWidth = 1;
    const T = this.span;
    for (const p of this.drawn.panels) {
      const cx = Math.round(p.x0 + ((p.x1 - p.x0) * Math.min(this.t, T)) / T) + 0.5;
      ctx.beginPath(); ctx.moveTo(cx, p.y0); ctx.lineTo(cx, p.y1); ctx.stroke();
    }
  }

  drawLayer(ctx, W, H, dpr) {
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#fff'; // opaque: the bands' tints then read as the colours shown
    ctx.fillRect(0, 0, W, H);
    ctx.font = '11px system-ui, sans-serif';
    if (!this.panels) {
      this.drawn = null;
      ctx.fillStyle = '#8a94a6';
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText('Wheel steering angles, rates and the speed appear here once a path is planned.', W / 2, H / 2);
      return;
    }
    const n = this.panels.length;
    const h = (H - PAD.b - GAP * (n - 1)) / n; // every panel the same plotting height; the last also has the time axis
    this.drawn = {
      kind: this.timeline.kind, duration: this.timeline.duration, span: this.span, dpr,
      panels: this.panels.map((p, i) => this.panel(ctx, p, { x: 0, y: i * (h + GAP), w: W, h: h + (i === n - 1 ? PAD.b : 0) }, i === n - 1)),
    };
  }

  /** One panel in box; returns where it drew: {key, x0, x1, y0, y1, lo, hi, limits: [{value, y}]}. */
  panel(ctx, p, box, xAxis) {
    const { timeline } = this;
    const x0 = box.x + PAD.l, x1 = box.x + box.w - PAD.r, y0 = box.y + PAD.t, y1 = box.y + box.h - (xAxis ? PAD.b : 4);
    const T = this.span || 1;
    const X = (t) => x0 + ((x1 - x0) * t) / T;
    let lo = Infinity, hi = -Infinity;
    for (const s of p.lines) for (const v of s.v) { if (v === null) continue; if (v < lo) lo = v; if (v > hi) hi = v; }
    for (const v of p.limits || []) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    if (p.minSpan) { lo = Math.min(lo, -p.minSpan); hi = Math.max(hi, p.minSpan); }
    if (!Number.isFinite(lo)) { lo = -1; hi = 1; }
    if (hi - lo < 1e-6) { lo -= 1; hi += 1; }
    const m = (hi - lo) * 0.08; lo -= m; hi += m;
    const Y = (v) => y1 - ((y1 - y0) * (v - lo)) / (hi - lo);
    // mode bands, then the dwells over them
    for (const b of timeline.bands) {
      ctx.fillStyle = MODE_COLORS[b.mode];
      ctx.globalAlpha = 0.1;
      ctx.fillRect(X(b.t0), y0, Math.max(1, X(b.t1) - X(b.t0)), y1 - y0);
    }
    ctx.globalAlpha = 1;
    for (const d of timeline.dwells) {
      ctx.fillStyle = DWELL_FILL[d.phase] || DWELL_FILL.switch;
      ctx.fillRect(X(d.t0), y0, Math.max(1, X(d.t1) - X(d.t0)), y1 - y0);
    }
    // axes and ticks
    ctx.strokeStyle = '#c9ced8';
    ctx.lineWidth = 1;
    ctx.strokeRect(x0 + 0.5, y0 + 0.5, x1 - x0, y1 - y0);
    ctx.fillStyle = '#6b7280';
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    const ys = p.degrees ? degreeStep((hi - lo) / 3.5) : niceStep((hi - lo) / 2.5);
    const limits = (p.limits || []).map((value) => ({ value, y: Y(value) }));
    for (let v = Math.ceil(lo / ys) * ys; v <= hi; v += ys) {
      // a limit's own value stands on the axis instead of a tick too close to it
      if (!limits.some((l) => Math.abs(l.y - Y(v)) < 11)) ctx.fillText(Math.abs(v) < 1e-9 ? '0' : String(+v.toFixed(2)), x0 - 4, Y(v));
      ctx.beginPath(); ctx.moveTo(x0, Math.round(Y(v)) + 0.5); ctx.lineTo(x1, Math.round(Y(v)) + 0.5);
      ctx.strokeStyle = Math.abs(v) < 1e-9 ? '#b8bfcc' : '#eceef2'; ctx.stroke();
    }
    ctx.fillStyle = LIMIT_COLOR;
    for (const l of limits) ctx.fillText(String(+l.value.toFixed(2)), x0 - 4, l.y);
    ctx.fillStyle = '#6b7280';
    if (xAxis) {
      ctx.textAlign = 'center';
      ctx.textBaseline = 'top';
      const xs = niceStep(T / 8);
      for (let t = 0; t <= T + 1e-9; t += xs) ctx.fillText(`${+t.toFixed(1)}`, X(t), y1 + 4);
      ctx.textAlign = 'right';
      ctx.fillText('t [s]', x0 - 6, y1 + 4);
    }
    ctx.save();
    ctx.translate(10, (y0 + y1) / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#4b5563';
    // a panel too low for its label (four panels in a small window) gives it without the unit: "speed", not "speed [m/s]"
    const label = ctx.measureText(p.label).width > y1 - y0 + 6 ? p.label.replace(/\s*\[.*\]$/, '') : p.label;
    ctx.fillText(label, 0, 0);
    ctx.restore();
    // the limits: straight lines the series stays within
    ctx.save();
    ctx.strokeStyle = LIMIT_COLOR;
    ctx.lineWidth = 1.2;
    ctx.setLineDash([5, 3]);
    for (const { y } of limits) { ctx.beginPath(); ctx.moveTo(x0, Math.round(y) + 0.5); ctx.lineTo(x1, Math.round(y) + 0.5); ctx.stroke(); }
    ctx.restore();
    // series
    ctx.save();
    ctx.beginPath(); ctx.rect(x0, y0, x1 - x0, y1 - y0); ctx.clip();
    for (const s of p.lines) {
      ctx.strokeStyle = s.color;
      ctx.lineWidth = s.width || 1.6;
      ctx.beginPath();
      let pen = false;
      for (let j = 0; j < s.t.length; j++) {
        if (s.v[j] === null || Number.isNaN(s.v[j])) { pen = false; continue; }
        if (!pen) ctx.moveTo(X(s.t[j]), Y(s.v[j])); else ctx.lineTo(X(s.t[j]), Y(s.v[j]));
        pen = true;
      }
      ctx.stroke();
    }
    ctx.restore();
    legend(ctx, p.legend || [], x1 - 4, y0 + 3);
    return { key: p.key, label: p.label, x0, x1, y0, y1, lo, hi, limits, limitName: p.limitName || null, lines: p.lines.length,
      points: p.lines.map((s) => s.v.filter((v) => v !== null && !Number.isNaN(v)).length) };
  }
}

/**
 * A legend right-aligned at (right, top) on a white ground (it stands over the curves): items {text, color,
 * swatch: 'line' (default) | 'box' | 'dash' | 'none'}.
 */
function legend(ctx, items, right, top) {
  if (!items.length) return;
  const width = items.reduce((w, it) => w + ctx.measureText(it.text).width + (it.swatch === 'none' ? 10 : 24), 0);
  ctx.fillStyle = 'rgba(255,255,255,0.85)';
  ctx.fillRect(right - width - 2, top - 2, width + 6, 15);
  let x = right;
  ctx.textBaseline = 'top';
  for (let i = items.length - 1; i >= 0; i--) {
    const it = items[i];
    ctx.textAlign = 'right';
    ctx.fillStyle = '#333';
    ctx.fillText(it.text, x, top);
    x -= ctx.measureText(it.text).width + 4;
    if (it.swatch === 'none') { x -= 6; continue; }
    ctx.fillStyle = it.color;
    if (it.swatch === 'box') ctx.fillRect(x - 10, top + 2, 10, 9);
    else if (it.swatch === 'dash') { ctx.fillRect(x - 12, top + 6, 5, 1.5); ctx.fillRect(x - 5, top + 6, 5, 1.5); }
    else ctx.fillRect(x - 12, top + 5, 12, 3);
    x -= 20;
  }
}

/** Tick steps for degrees (and degrees per second): the usual fractions of a turn. */
function degreeStep(target) {
  for (const step of [5, 10, 15, 30, 45, 90, 180, 360, 720]) if (step >= target) return step;
  return niceStep(target);
}

const wheelLegend = () => WHEEL_COLORS.map((color, i) => ({ text: wheelName(i), color }));
const dwellLegend = (dwells) => [
  ...(dwells.some((d) => d.phase === 'switch') ? [{ text: 'switching mode', color: DWELL_FILL.switch, swatch: 'box' }] : []),
  ...(dwells.some((d) => d.phase === 'steer') ? [{ text: 'turning wheels', color: DWELL_FILL.steer, swatch: 'box' }] : []),
];

/**
 * A trajectory's panels from its samples (linear between them, as the animation interpolates): the wheel angles
 * unwrapped (a wheel turning through ±180° is drawn on, not folded back), the rates and the speed, in degrees.
 */
function trajectoryPanels(timeline) {
  const { samples, times, limits } = timeline;
  const t = Array.from(times);
  const angle = [0, 1, 2, 3].map((i) => {
    const v = new Array(samples.length);
    let u = samples.length ? samples[0].wheels[i].angle : 0;
    samples.forEach((s, k) => {
      if (k > 0) {
        const a = samples[k - 1].wheels[i], b = s.wheels[i];
        u += wheelTurn(a.angle, b.angle, a.rate, b.rate, times[k] - times[k - 1]);
      }
      v[k] = u * DEG;
    });
    return { t, v, color: WHEEL_COLORS[i] };
  });
  const rate = [0, 1, 2, 3].map((i) => ({ t, v: samples.map((s) => s.wheels[i].rate * DEG), color: WHEEL_COLORS[i] }));
  const speed = samples.map(drivenSpeed);
  const rateLimit = limits.max_steer_rate * DEG;
  const speedLimits = [limits.v_max, ...(speed.some((v) => v < 0) ? [-limits.v_max] : [])]; // −v_max only when it reverses
  const limitLegend = { text: 'limits ±φ̇max, ±v_max', color: LIMIT_COLOR, swatch: 'dash' };
  return [
    { key: 'angle', label: 'angle [°]', degrees: true, lines: angle, minSpan: 30,
      legend: [...dwellLegend(timeline.dwells), ...wheelLegend(), limitLegend] },
    { key: 'rate', label: 'rate [°/s]', degrees: true, lines: rate, limits: [rateLimit, -rateLimit], limitName: 'max_steer_rate' },
    { key: 'speed', label: 'speed [m/s]', lines: [{ t, v: speed, color: SPEED_COLOR, width: 1.8 }], limits: speedLimits, limitName: 'v_max' },
  ];
}

/** A path's panels: step series (each waypoint's input holds until the next), linear through the switch pauses. */
function pathPanels(timeline) {
  const { waypoints, times } = timeline;
  const angle = [0, 1, 2, 3].map((i) => ({ t: [], v: [], color: WHEEL_COLORS[i] }));
  const speed = [0, 1, 2, 3].map((i) => ({ t: [], v: [], color: WHEEL_COLORS[i] }));
  for (let k = 0; k < waypoints.length; k++) {
    const w = waypoints[k], next = waypoints[k + 1];
    const t0 = times[k], t1 = next ? times[k + 1] : times[k];
    const switching = next && next.mode !== w.mode;
    for (let i = 0; i < 4; i++) {
      const A = angle[i], V = speed[i];
      const a = w.wheels[i].angle * DEG;
      const prev = A.v.length ? A.v[A.v.length - 1] : null;
      if (prev !== null && Math.abs(a - prev) > 180) { A.t.push(t0); A.v.push(null); }
      A.t.push(t0); A.v.push(a);
      if (switching) {
        // the wheels turn the short way to the new mode's angles while the robot stands still
        const b = a + angleDiff(w.wheels[i].angle, next.wheels[i].angle) * DEG;
        A.t.push(t1); A.v.push(b);
        if (Math.abs(b - next.wheels[i].angle * DEG) > 1e-6) { A.t.push(t1); A.v.push(null); }
        V.t.push(t0, t0, t1); V.v.push(w.wheels[i].speed, 0, 0);
      } else {
        A.t.push(t1); A.v.push(a);
        V.t.push(t0, t1); V.v.push(w.wheels[i].speed, w.wheels[i].speed);
      }
    }
  }
  return [
    { key: 'angle', label: 'angle [°]', degrees: true, lines: angle, minSpan: 30,
      legend: [{ text: 'no trajectory: the path at v_ref', swatch: 'none' }, ...dwellLegend(timeline.dwells), ...wheelLegend()] },
    { key: 'wheel_speed', label: 'wheel speed [m/s]', lines: speed },
  ];
}
