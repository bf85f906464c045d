// The curve explorer (paper Fig. 3): every mode's analytic curve between two draggable poses, as the planner
// computes it (WASM curve("all", from, to, scenario), through the worker); reverse pieces dashed; each curve with its
// mode's cue besides its colour (mode-cues.js, as on the map) and its mode's name beside it (curve-labels.js places
// the names); beside them the key to the words and each mode's curvature for the robot shown (curve-key.js).
import { MODE_COLORS, MODE_CUES, MODES } from './config.js';
import { renderCurveKey } from './curve-key.js';
import { nearestOnBox, placeLabels, pointAlong } from './curve-labels.js';
import { escapeHtml } from './metrics.js';
import { cueSampleHtml, drawCueSample, drawRunCues, paintCueSamples, railWidths } from './mode-cues.js';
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
      else {
        // within 8 px of the other robot's centre it snaps onto it: between equal positions spin has its curve
        const o = this.poses[drag.name === 'from' ? 'to' : 'from'], [ox, oy] = this.vp.toScreen(o.x, o.y);
        if (Math.hypot(px - ox, py - oy) < 8) { p.x = o.x; p.y = o.y; } else { p.x = x; p.y = y; }
      }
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
    const drawn = [], shown = [];
    for (const c of this.result || []) {
      if (!c.exists || this.hidden.has(c.mode) || c.waypoints.length < 2) continue;
      const color = MODE_COLORS[c.mode];
      shown.push(c);
      // footprints with wheels every ~0.6 m
      let next = 0;
      ctx.globalAlpha = 0.3;
      for (const w of c.waypoints) if (w.s >= next) { drawRobot(ctx, w, robot, { color, fill: 0, wheels: w.wheels, px: vp.px(1), lineWidth: 0.8 }); next = w.s + 1.0; }
      ctx.globalAlpha = 1;
      // one polyline per run of one direction, so that the dash pattern runs on along it (stroked segment by
      // segment, every few-pixel segment would start a new dash: reverse would look solid); parallel's line has
      // the map's rails, its white core dashed with it in reverse (mode-cues.js)
      const pts = c.waypoints, rails = MODE_CUES[c.mode] === 'rails', [outer, core] = railWidths(3);
      for (let i = 0; i + 1 < pts.length;) {
        const dir = pts[i].direction;
        let j = i + 1;
        while (j + 1 < pts.length && pts[j].direction === dir) j++;
        const dash = dir < 0 ? [6, 4] : [];
        ctx.beginPath();
        ctx.moveTo(pts[i].x, pts[i].y);
        for (let k = i + 1; k <= j; k++) ctx.lineTo(pts[k].x, pts[k].y);
        ctx.strokeStyle = color;
        ctx.lineWidth = vp.px(rails ? outer : 3);
        ctx.setLineDash(dash.map((d) => vp.px(d)));
        ctx.stroke();
        if (rails) { ctx.strokeStyle = '#fff'; ctx.lineWidth = vp.px(core); ctx.stroke(); }
        drawn.push({ mode: c.mode, direction: dir, dash, cue: MODE_CUES[c.mode], points: pts.slice(i, j + 1).map((w) => vp.toScreen(w.x, w.y)) });
        i = j;
      }
      ctx.setLineDash([]);
    }
    this.renderPoses();
    const poseBoxes = {};
    for (const [name, color] of [['from', '#0f766e'], ['to', '#b45309']]) {
      const p = this.poses[name];
      drawRobot(ctx, p, robot, { color, fill: 0.15, px: vp.px(1), lineWidth: 2, dashed: name === 'to' });
      const [hx, hy] = this.handle(p);
      arrow(ctx, p.x, p.y, hx, hy, vp.px(1), color, 2);
      headingHandle(ctx, hx, hy, 5, vp.px(1), color);
      poseBoxes[name] = this.poseBox(p, robot);
    }
    vp.screenTransform(ctx);
    // each mode's cue besides its colour, as on the map (lateral's ticks, spin's ring), on top of the poses: spin
    // turns where both robots stand
    const cues = {};
    for (const r of drawn) {
      const n = r.cue === 'rails' ? 1 : drawRunCues(ctx, r.mode, r.points, MODE_COLORS[r.mode]);
      if (n) cues[r.mode] = (cues[r.mode] || 0) + n;
    }
    ctx.font = '12px system-ui, sans-serif';
    ctx.fillStyle = '#4b5563';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    // on two lines where one does not fit the canvas
    const hint = ['Drag a robot to move it, its round handle to turn it.', 'Dashed: reverse.'];
    const lines = ctx.measureText(hint.join(' ')).width + 20 <= vp.width ? [hint.join(' ')] : hint;
    lines.forEach((t, i) => ctx.fillText(t, 10, 8 + 16 * i));
    let textBottom = 8 + 16 * lines.length;
    if (this.error) { ctx.fillStyle = '#b91c1c'; ctx.fillText(this.error, 10, textBottom + 2); textBottom += 18; }
    const hintBox = { x0: 6, y0: 4, x1: 14 + Math.max(...lines.map((t) => ctx.measureText(t).width)), y1: textBottom + 2 };
    const labels = this.drawLabels(shown, drawn, [poseBoxes.from, poseBoxes.to, hintBox]);
    // what the last draw showed (for the tests): each run of one direction in CSS px, its dash pattern and cue, the
    // cues drawn per mode (glyphs, or runs with rails), each mode's label, the poses and the boxes around them
    this.canvas.drawn = { runs: drawn, cues, labels, poseBoxes, hintBox, scale: vp.scale,
      poses: { from: { ...this.poses.from }, to: { ...this.poses.to } } };
  }

  /** The screen box [CSS px] around a pose's robot, its heading arrow and its round handle. */
  poseBox(p, robot) {
    const c = Math.cos(p.theta), s = Math.sin(p.theta), hl = robot.length / 2, hw = robot.width / 2;
    const pts = [[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]].map(([u, v]) => this.vp.toScreen(p.x + u * c - v * s, p.y + u * s + v * c));
    const [hx, hy] = this.vp.toScreen(...this.handle(p));
    pts.push([hx - 7, hy - 7], [hx + 7, hy + 7]);
    const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
    return { x0: Math.min(...xs), y0: Math.min(...ys), x1: Math.max(...xs), y1: Math.max(...ys) };
  }

  /**
   * Each shown curve's mode named beside it (curve-labels.js places the boxes): a white box with the mode's cue
   * sample (the map legend's) and its name, rimmed in its colour, and a thin line to the point of the curve it names.
   */
  drawLabels(shown, runs, blocked) {
    const ctx = this.ctx, H = 18, SAMPLE = 20;
    ctx.font = '600 12px system-ui, sans-serif';
    const inks = [];
    for (const r of runs) for (let k = 1; k < r.points.length; k++) {
      const [ax, ay] = r.points[k - 1], [bx, by] = r.points[k], n = Math.ceil(Math.hypot(bx - ax, by - ay) / 3);
      for (let t = 0; t < n; t++) inks.push([ax + ((bx - ax) * t) / n, ay + ((by - ay) * t) / n]);
    }
    const items = shown.map((c) => {
      const pts = runs.filter((r) => r.mode === c.mode).flatMap((r) => r.points);
      const item = { mode: c.mode, w: SAMPLE + 14 + ctx.measureText(c.mode).width, h: H, pts };
      if (!pointAlong(pts, 0.5)) { item.point = pts[0]; item.clear = 10; } // spin: around its ring
      return item;
    });
    const placed = placeLabels(items, blocked, inks, { width: this.vp.width, height: this.vp.height });
    // the leaders first, from the curve (spin: its ring) to the box's nearest point, then the boxes over them
    for (const l of placed) {
      const [nx, ny] = nearestOnBox(l.box, l.anchor);
      const d = Math.hypot(nx - l.anchor[0], ny - l.anchor[1]), start = MODE_CUES[l.mode] === 'ring' ? 8 : 3;
      if (d <= start + 2) continue;
      ctx.beginPath();
      ctx.moveTo(l.anchor[0] + ((nx - l.anchor[0]) * start) / d, l.anchor[1] + ((ny - l.anchor[1]) * start) / d);
      ctx.lineTo(nx, ny);
      ctx.strokeStyle = MODE_COLORS[l.mode];
      ctx.lineWidth = 1;
      ctx.setLineDash([]);
      ctx.stroke();
    }
    for (const l of placed) {
      const color = MODE_COLORS[l.mode], b = l.box;
      ctx.fillStyle = 'rgba(255, 255, 255, 0.94)';
      ctx.fillRect(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
      ctx.strokeStyle = color;
      ctx.lineWidth = 1.5;
      ctx.strokeRect(b.x0 + 0.75, b.y0 + 0.75, b.x1 - b.x0 - 1.5, b.y1 - b.y0 - 1.5);
      drawCueSample(ctx, l.mode, b.x0 + 5, b.x0 + 5 + SAMPLE, (b.y0 + b.y1) / 2, color, 3);
      ctx.fillStyle = '#111827';
      ctx.textAlign = 'left';
      ctx.textBaseline = 'middle';
      ctx.fillText(l.mode, b.x0 + SAMPLE + 9, (b.y0 + b.y1) / 2 + 0.5);
    }
    return placed.map((l) => ({ mode: l.mode, text: l.mode, box: l.box, anchor: l.anchor, free: l.free }));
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
      return `<tr data-mode="${c.mode}"><td><label><input type="checkbox" ${on ? 'checked' : ''} data-mode="${c.mode}">${cueSampleHtml(c.mode)}${c.mode}</label></td>${info}</tr>`;
    }).join('');
    this.table.innerHTML = `<thead><tr><th>mode</th><th>word</th><th>length [m]</th><th>cost</th></tr></thead><tbody>${rows}</tbody>`;
    paintCueSamples(this.table, MODE_COLORS); // each row's sample of its mode's cue, as the curve's label shows it
    this.table.querySelectorAll('input[type=checkbox]').forEach((cb) => cb.addEventListener('change', () => {
      if (cb.checked) this.hidden.delete(cb.dataset.mode); else this.hidden.add(cb.dataset.mode);
      this.draw();
    }));
  }
}

export { MODES };
