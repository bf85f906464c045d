// Per-wheel steering angle and speed over time, with mode bands and the switch pauses (wheels turning, speed 0),
// linked to the scrubber: a cursor at the current time, and clicking or dragging seeks.
import { MODE_COLORS, WHEEL_NAMES } from './config.js';
import { angleDiff } from './animation.js';
import { fitCanvasToCss, niceStep } from './viewport.js';

export const WHEEL_COLORS = ['#ff7f0e', '#17becf', '#8c564b', '#e377c2'];
const PAD = { l: 54, r: 12, t: 8, b: 22 };

export class WheelPlots {
  constructor(canvas, onSeek) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.onSeek = onSeek;
    this.data = null;
    this.t = 0;
    let dragging = false;
    const seek = (e) => {
      if (!this.data) return;
      const r = canvas.getBoundingClientRect();
      const f = (e.clientX - r.left - PAD.l) / (r.width - PAD.l - PAD.r);
      this.onSeek(Math.max(0, Math.min(1, f)) * this.data.timeline.duration);
    };
    canvas.addEventListener('pointerdown', (e) => { dragging = true; canvas.setPointerCapture(e.pointerId); seek(e); });
    canvas.addEventListener('pointermove', (e) => dragging && seek(e));
    canvas.addEventListener('pointerup', () => (dragging = false));
    new ResizeObserver(() => this.draw()).observe(canvas);
  }

  /** waypoints + timeline (animation.js), or null to clear. */
  setPath(waypoints, timeline) {
    this.data = waypoints && waypoints.length > 1 ? { waypoints, timeline, series: series(waypoints, timeline) } : null;
    this.draw();
  }

  setTime(t) { this.t = t; this.draw(); }

  draw() {
    const c = this.canvas, ctx = this.ctx;
    const { W, H, dpr } = fitCanvasToCss(c);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, W, H);
    ctx.font = '11px system-ui, sans-serif';
    if (!this.data) {
      ctx.fillStyle = '#8a94a6';
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText('Wheel steering angles and speeds appear here once a path is planned.', W / 2, H / 2);
      return;
    }
    const half = (H - 6) / 2;
    this.panel(ctx, { x: 0, y: 0, w: W, h: half }, 'angle', 'angle [°]');
    this.panel(ctx, { x: 0, y: half + 6, w: W, h: half }, 'speed', 'speed [m/s]', true);
  }

  panel(ctx, box, key, label, xAxis = false) {
    const { timeline, series: S } = this.data;
    const x0 = box.x + PAD.l, x1 = box.x + box.w - PAD.r, y0 = box.y + PAD.t, y1 = box.y + box.h - (xAxis ? PAD.b : 4);
    const T = timeline.duration || 1;
    const X = (t) => x0 + ((x1 - x0) * t) / T;
    let lo = Infinity, hi = -Infinity;
    for (const s of S[key]) for (const v of s.v) { if (v < lo) lo = v; if (v > hi) hi = v; }
    if (key === 'angle') { lo = Math.min(lo, -30); hi = Math.max(hi, 30); }
    if (hi - lo < 1e-6) { lo -= 1; hi += 1; }
    const m = (hi - lo) * 0.08; lo -= m; hi += m;
    const Y = (v) => y1 - ((y1 - y0) * (v - lo)) / (hi - lo);
    // mode bands
    for (const b of timeline.bands) {
      ctx.fillStyle = MODE_COLORS[b.mode];
      ctx.globalAlpha = 0.1;
      ctx.fillRect(X(b.t0), y0, Math.max(1, X(b.t1) - X(b.t0)), y1 - y0);
    }
    ctx.globalAlpha = 1;
    for (const p of timeline.pauses) {
      ctx.fillStyle = 'rgba(0,0,0,0.07)';
      ctx.fillRect(X(p.t0), y0, Math.max(1, X(p.t1) - X(p.t0)), y1 - y0);
    }
    // axes and ticks
    ctx.strokeStyle = '#c9ced8';
    ctx.lineWidth = 1;
    ctx.strokeRect(x0 + 0.5, y0 + 0.5, x1 - x0, y1 - y0);
    ctx.fillStyle = '#6b7280';
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    const ys = niceStep((hi - lo) / 3);
    for (let v = Math.ceil(lo / ys) * ys; v <= hi; v += ys) {
      ctx.fillText(Math.abs(v) < 1e-9 ? '0' : String(+v.toFixed(2)), x0 - 4, Y(v));
      ctx.beginPath(); ctx.moveTo(x0, Math.round(Y(v)) + 0.5); ctx.lineTo(x1, Math.round(Y(v)) + 0.5);
      ctx.strokeStyle = Math.abs(v) < 1e-9 ? '#b8bfcc' : '#eceef2'; ctx.stroke();
    }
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
    ctx.fillText(label, 0, 0);
    ctx.restore();
    // series
    ctx.save();
    ctx.beginPath(); ctx.rect(x0, y0, x1 - x0, y1 - y0); ctx.clip();
    S[key].forEach((s, i) => {
      ctx.strokeStyle = WHEEL_COLORS[i];
      ctx.lineWidth = 1.6;
      ctx.beginPath();
      let pen = false;
      for (let j = 0; j < s.t.length; j++) {
        if (s.v[j] === null || Number.isNaN(s.v[j])) { pen = false; continue; }
        if (!pen) ctx.moveTo(X(s.t[j]), Y(s.v[j])); else ctx.lineTo(X(s.t[j]), Y(s.v[j]));
        pen = true;
      }
      ctx.stroke();
    });
    ctx.restore();
    // legend (top panel only) and cursor
    if (!xAxis) {
      let lx = x1 - 4;
      ctx.textBaseline = 'top';
      for (let i = 3; i >= 0; i--) {
        ctx.textAlign = 'right';
        ctx.fillStyle = '#333';
        ctx.fillText(WHEEL_NAMES[i], lx, y0 + 3);
        lx -= ctx.measureText(WHEEL_NAMES[i]).width + 4;
        ctx.fillStyle = WHEEL_COLORS[i];
        ctx.fillRect(lx - 12, y0 + 8, 12, 3);
        lx -= 20;
      }
    }
    const cx = Math.round(X(Math.min(this.t, T))) + 0.5;
    ctx.strokeStyle = '#111';
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(cx, y0); ctx.lineTo(cx, y1); ctx.stroke();
  }
}

/** Step series (each waypoint's value holds until the next), linear through switch pauses, broken at ±180° wraps. */
function series(waypoints, timeline) {
  const { times } = timeline;
  const out = { angle: [0, 1, 2, 3].map(() => ({ t: [], v: [] })), speed: [0, 1, 2, 3].map(() => ({ t: [], v: [] })) };
  const deg = 180 / Math.PI;
  for (let k = 0; k < waypoints.length; k++) {
    const w = waypoints[k], next = waypoints[k + 1];
    const t0 = times[k], t1 = next ? times[k + 1] : times[k];
    const switching = next && next.mode !== w.mode;
    for (let i = 0; i < 4; i++) {
      const A = out.angle[i], V = out.speed[i];
      const a = w.wheels[i].angle * deg;
      const prev = A.v.length ? A.v[A.v.length - 1] : null;
      if (prev !== null && Math.abs(a - prev) > 180) { A.t.push(t0); A.v.push(null); }
      A.t.push(t0); A.v.push(a);
      if (switching) {
        // the wheels turn the short way to the new mode's angles while the robot stands still
        const b = a + angleDiff(w.wheels[i].angle, next.wheels[i].angle) * deg;
        A.t.push(t1); A.v.push(b);
        if (Math.abs(b - next.wheels[i].angle * deg) > 1e-6) { A.t.push(t1); A.v.push(null); }
        V.t.push(t0, t0, t1); V.v.push(w.wheels[i].speed, 0, 0);
      } else {
        A.t.push(t1); A.v.push(a);
        V.t.push(t0, t1); V.v.push(w.wheels[i].speed, w.wheels[i].speed);
      }
    }
  }
  return out;
}
