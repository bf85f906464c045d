// The curve explorer (paper Fig. 3): every mode's analytic curve between two draggable poses, as the planner
// computes it (WASM curve("all", from, to, scenario), through the worker); reverse pieces dashed; beside them the
// key to the words and each mode's curvature for the robot shown (curve-key.js).
import { MODE_COLORS, MODES } from './config.js';
import { renderCurveKey } from './curve-key.js';
import { escapeHtml } from './metrics.js';
import { arrow, drawRobot, headingHandle, robotOf } from './robot-draw.js';
import { Viewport, paintPlainGrid } from './viewport.js';

export class CurveExplorer {
  /** curves(from, to) → Promise<array of curve JSON>; getDoc() → scenario document. */
  constructor(root, curves, getDoc) {
    this.root = root;
    this.curves = curves;
    this.getDoc = getDoc;
    this.canvas = root.querySelector('canvas');
    this.ctx = this.canvas.getContext('2d');
    this.vp = new Viewport(this.canvas);
    this.table = root.querySelector('#curve-table');
    this.key = root.querySelector('#curve-key');
    // two different headings from the start (a left turn of 90°), so that the modes differ at once: parallel and spin
    // have no curve between them; "Same heading" lines them up
    this.poses = { from: { x: 1.2, y: 1.2, theta: 0 }, to: { x: 4.6, y: 2.6, theta: Math.PI / 2 } };
    this.posesEl = root.querySelector('#curve-poses');
    this.hidden = new Set();
    this.result = null;
    this.error = '';
    this.inflight = false;
    this.again = false;
    let drag = null;
    this.canvas.addEventListener('pointerdown', (e) => {
      const [px, py] = this.local(e);
      drag = this.hit(px, py);
      if (drag) this.canvas.setPointerCapture(e.pointerId);
    });
    this.canvas.addEventListener('pointermove', (e) => {
      const [px, py] = this.local(e);
      if (!drag) { const h = this.hit(px, py); this.canvas.style.cursor = h ? (h.part === 'heading' ? 'crosshair' : 'grab') : 'default'; return; }
      const [x, y] = this.vp.toWorld(px, py);
      const p = this.poses[drag.name];
      if (drag.part === 'heading') p.theta = Math.atan2(y - p.y, x - p.x);
      else { p.x = x; p.y = y; }
      this.update();
    });
    this.canvas.addEventListener('pointerup', () => (drag = null));
    root.querySelector('#curve-swap').addEventListener('click', () => {
      [this.poses.from, this.poses.to] = [this.poses.to, this.poses.from];
      this.update();
    });
    root.querySelector('#curve-align').addEventListener('click', () => { this.poses.to.theta = this.poses.from.theta; this.update(); });
    new ResizeObserver(() => { if (this.vp.resize()) this.draw(); }).observe(this.canvas);
  }

  local(e) { const r = this.canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; }

  handle(p) { return [p.x + 0.8 * Math.cos(p.theta), p.y + 0.8 * Math.sin(p.theta)]; }

  hit(px, py) {
    for (const name of ['to', 'from']) {
      const p = this.poses[name];
      const [hx, hy] = this.vp.toScreen(...this.handle(p));
      if (Math.hypot(px - hx, py - hy) < 10) return { name, part: 'heading' };
      const [sx, sy] = this.vp.toScreen(p.x, p.y);
      if (Math.hypot(px - sx, py - sy) < 0.45 * this.vp.scale) return { name, part: 'move' };
    }
    return null;
  }

  async update() {
    renderCurveKey(this.key, this.getDoc()); // the robot may have changed
    if (this.inflight) { this.again = true; this.draw(); return; }
    this.inflight = true;
    try {
      const { from, to } = this.poses;
      this.result = await this.curves([from.x, from.y, from.theta], [to.x, to.y, to.theta]);
      this.error = '';
    } catch (e) {
      if (e.name !== 'CancelledError') { this.result = null; this.error = e.message; }
    }
    this.inflight = false;
    this.draw();
    this.renderTable();
    if (this.again) { this.again = false; this.update(); }
  }

  draw() {
    const vp = this.vp, ctx = this.ctx;
    vp.resize();
    vp.fit(-0.5, -0.5, 7, 4.5, 12);
    paintPlainGrid(vp, ctx);
    const robot = robotOf(this.getDoc());
    const drawn = [];
    for (const c of this.result || []) {
      if (!c.exists || this.hidden.has(c.mode) || c.waypoints.length < 2) continue;
      const color = MODE_COLORS[c.mode];
      // footprints with wheels every ~0.6 m
      let next = 0;
      ctx.globalAlpha = 0.3;
      for (const w of c.waypoints) if (w.s >= next) { drawRobot(ctx, w, robot, { color, fill: 0, wheels: w.wheels, px: vp.px(1), lineWidth: 0.8 }); next = w.s + 1.0; }
      ctx.globalAlpha = 1;
      // one polyline per run of one direction, so that the dash pattern runs on along it (stroked segment by
      // segment, every few-pixel segment would start a new dash: reverse would look solid)
      const pts = c.waypoints;
      for (let i = 0; i + 1 < pts.length;) {
        const dir = pts[i].direction;
        let j = i + 1;
        while (j + 1 < pts.length && pts[j].direction === dir) j++;
        const dash = dir < 0 ? [6, 4] : [];
        ctx.beginPath();
        ctx.moveTo(pts[i].x, pts[i].y);
        for (let k = i + 1; k <= j; k++) ctx.lineTo(pts[k].x, pts[k].y);
        ctx.strokeStyle = color;
        ctx.lineWidth = vp.px(3);
        ctx.setLineDash(dash.map((d) => vp.px(d)));
        ctx.stroke();
        drawn.push({ mode: c.mode, direction: dir, dash, points: pts.slice(i, j + 1).map((w) => vp.toScreen(w.x, w.y)) });
        i = j;
      }
      ctx.setLineDash([]);
    }
    // what the last draw showed (for the tests): each run of one direction in CSS px, its dash pattern, the poses
    this.canvas.drawn = { runs: drawn, scale: vp.scale, poses: { from: { ...this.poses.from }, to: { ...this.poses.to } } };
    this.renderPoses();
    for (const [name, color] of [['from', '#0f766e'], ['to', '#b45309']]) {
      const p = this.poses[name];
      drawRobot(ctx, p, robot, { color, fill: 0.15, px: vp.px(1), lineWidth: 2, dashed: name === 'to' });
      const [hx, hy] = this.handle(p);
      arrow(ctx, p.x, p.y, hx, hy, vp.px(1), color, 2);
      headingHandle(ctx, hx, hy, 5, vp.px(1), color);
    }
    vp.screenTransform(ctx);
    ctx.font = '12px system-ui, sans-serif';
    ctx.fillStyle = '#4b5563';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    // on two lines where one does not fit the canvas
    const hint = ['Drag a robot to move it, its round handle to turn it.', 'Dashed: reverse.'];
    const lines = ctx.measureText(hint.join(' ')).width + 20 <= vp.width ? [hint.join(' ')] : hint;
    lines.forEach((t, i) => ctx.fillText(t, 10, 8 + 16 * i));
    if (this.error) { ctx.fillStyle = '#b91c1c'; ctx.fillText(this.error, 10, 8 + 16 * lines.length + 2); }
  }

  /** The two poses in numbers (position and heading), under the buttons. */
  renderPoses() {
    if (!this.posesEl) return;
    const deg = (t) => `${(Math.atan2(Math.sin(t), Math.cos(t)) * 180 / Math.PI).toFixed(1)}°`;
    const pose = (name, label) => {
      const p = this.poses[name];
      return `<span class="pose-${name}" data-pose="${name}" data-theta="${p.theta}">${label} (${p.x.toFixed(2)}, ${p.y.toFixed(2)}) m, θ = ${deg(p.theta)}</span>`;
    };
    const html = `${pose('from', 'From')} → ${pose('to', 'to')}`;
    if (this.posesEl.innerHTML !== html) this.posesEl.innerHTML = html;
  }

  renderTable() {
    const rows = (this.result || []).map((c) => {
      const on = !this.hidden.has(c.mode);
      const info = c.exists ? `<td>${escapeHtml(c.word || '')}</td><td>${c.length.toFixed(3)}</td><td>${c.cost.toFixed(3)}</td>`
        : `<td colspan="3" class="muted">no curve${c.mode === 'parallel' ? ' (headings differ)' : c.mode === 'spin' ? ' (positions differ)' : ''}</td>`;
      return `<tr data-mode="${c.mode}"><td><label><input type="checkbox" ${on ? 'checked' : ''} data-mode="${c.mode}"><span class="swatch" style="background:${MODE_COLORS[c.mode]}"></span>${c.mode}</label></td>${info}</tr>`;
    }).join('');
    this.table.innerHTML = `<thead><tr><th>mode</th><th>word</th><th>length [m]</th><th>cost</th></tr></thead><tbody>${rows}</tbody>`;
    this.table.querySelectorAll('input[type=checkbox]').forEach((cb) => cb.addEventListener('change', () => {
      if (cb.checked) this.hidden.delete(cb.dataset.mode); else this.hidden.add(cb.dataset.mode);
      this.draw();
    }));
  }
}

export { MODES };
