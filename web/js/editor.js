// World editing on the map canvas: tools move (drag start/goal, pan), brush and eraser (raster cells), rectangle,
// polygon, start and goal (click to place, drag to set the heading); wheel zooms, right/middle drag pans.
// Every finished gesture is one undoable edit of the ScenarioState; live drags dispatch 'preview' changes.
import { drawObstacle, gridOf, obstacleNear, paintSegment } from './raster.js';
import { headingLength, ringRadius } from './render.js';
import { robotOf } from './robot-draw.js';
import { anyHeading } from './state.js';

export const TOOLS = ['move', 'brush', 'erase', 'rect', 'polygon', 'start', 'goal'];

export class WorldEditor extends EventTarget {
  constructor(view, state) {
    super();
    this.view = view; // WorldView
    this.state = state;
    this.tool = 'move';
    this.brushRadius = 0.25;
    this.gesture = null;
    this.polygon = null; // [[x, y], …] while drawing
    this.hover = null; // world point under the pointer
    this.hoverTarget = null;
    const c = view.canvas;
    c.addEventListener('pointerdown', (e) => this.down(e));
    c.addEventListener('pointermove', (e) => this.move(e));
    c.addEventListener('pointerup', (e) => this.up(e));
    c.addEventListener('pointercancel', () => { this.gesture = null; this.view.hold(false); });
    c.addEventListener('pointerleave', () => { this.hover = null; this.view.invalidateOverlay(); });
    c.addEventListener('dblclick', (e) => { if (this.tool === 'polygon') { e.preventDefault(); this.closePolygon(); } });
    c.addEventListener('contextmenu', (e) => e.preventDefault());
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      const [px, py] = this.local(e);
      this.view.zoomAt(px, py, Math.exp(-e.deltaY * 0.0015));
    }, { passive: false });
  }

  setTool(tool) {
    if (this.polygon && tool !== 'polygon') this.cancelPolygon();
    this.tool = tool;
    this.view.canvas.dataset.tool = tool;
    this.dispatchEvent(new CustomEvent('tool', { detail: tool }));
    this.view.invalidateOverlay();
  }

  local(e) {
    const r = this.view.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  world(e) { const [px, py] = this.local(e); return this.view.vp.toWorld(px, py); }

  /**
   * What of start/goal lies under the screen point: 'start', 'start-heading', 'goal', 'goal-heading' or null.
   * A goal with any heading has no heading handle; its ring is its body.
   */
  hitPose(px, py) {
    const doc = this.state.doc, vp = this.view.vp, robot = robotOf(doc);
    for (const name of ['goal', 'start']) {
      const p = doc[name];
      if (anyHeading(p)) continue;
      const len = headingLength(vp, robot);
      const [hx, hy] = vp.toScreen(p.x + len * Math.cos(p.theta), p.y + len * Math.sin(p.theta));
      if (Math.hypot(px - hx, py - hy) <= 9) return name + '-heading';
    }
    for (const name of ['goal', 'start']) {
      const p = doc[name];
      const [wx, wy] = vp.toWorld(px, py);
      const dx = wx - p.x, dy = wy - p.y;
      if (anyHeading(p)) {
        if (Math.hypot(dx, dy) <= Math.max(ringRadius(robot), vp.px(9)) + vp.px(3)) return name;
        continue;
      }
      const lx = dx * Math.cos(p.theta) + dy * Math.sin(p.theta), ly = -dx * Math.sin(p.theta) + dy * Math.cos(p.theta);
      if (Math.abs(lx) <= robot.length / 2 + vp.px(3) && Math.abs(ly) <= robot.width / 2 + vp.px(3)) return name;
    }
    return null;
  }

  down(e) {
    const [px, py] = this.local(e);
    const [x, y] = this.view.vp.toWorld(px, py);
    this.view.canvas.setPointerCapture(e.pointerId);
    this.view.canvas.focus({ preventScroll: true });
    this.view.hold(true); // the map stays put under the pointer until it lets go
    if (e.button === 1 || e.button === 2) { this.gesture = { kind: 'pan', px, py }; return; }
    const tool = this.tool;
    if (tool === 'move') {
      const hit = this.hitPose(px, py);
      if (!hit) { this.gesture = { kind: 'pan', px, py }; return; }
      const [name, part] = hit.split('-');
      const p = this.state.doc[name];
      this.gesture = { kind: part ? 'heading' : 'drag', name, dx: p.x - x, dy: p.y - y, before: this.state.snapshot(), moved: false };
    } else if (tool === 'start' || tool === 'goal') {
      const before = this.state.snapshot();
      const p = this.state.doc[tool];
      [p.x, p.y] = this.onMap(x, y);
      this.gesture = { kind: 'place', name: tool, px, py, before, moved: true };
      this.state.changed('preview');
    } else if (tool === 'brush' || tool === 'erase') {
      this.gesture = { kind: 'paint', before: this.state.snapshot(), x, y, changed: false };
      this.paint(x, y, x, y);
    } else if (tool === 'rect') {
      this.gesture = { kind: 'rect', x0: x, y0: y, x1: x, y1: y };
    } else if (tool === 'polygon') {
      const g = gridOf(this.state.doc.map);
      if (!this.polygon) this.polygon = [];
      const first = this.polygon[0];
      if (first && this.polygon.length >= 3) {
        const [fx, fy] = this.view.vp.toScreen(first[0], first[1]);
        if (Math.hypot(px - fx, py - fy) < 9) { this.closePolygon(); return; }
      }
      this.polygon.push([snap(x, g.res), snap(y, g.res)]);
      this.view.invalidateOverlay();
    }
  }

  move(e) {
    const [px, py] = this.local(e);
    const [x, y] = this.view.vp.toWorld(px, py);
    this.hover = [x, y];
    const g = this.gesture;
    if (!g) {
      if (this.tool === 'move') {
        const hit = this.hitPose(px, py);
        if (hit !== this.hoverTarget) { this.hoverTarget = hit; this.view.canvas.dataset.hover = hit ? (hit.includes('heading') ? 'rotate' : 'grab') : ''; }
      }
      if (['brush', 'erase', 'polygon', 'rect'].includes(this.tool)) this.view.invalidateOverlay();
      return;
    }
    if (g.kind === 'pan') { this.view.pan(px - g.px, py - g.py); g.px = px; g.py = py; return; }
    const doc = this.state.doc;
    if (g.kind === 'drag') {
      [doc[g.name].x, doc[g.name].y] = this.onMap(x + g.dx, y + g.dy); g.moved = true;
      this.state.changed('preview');
    } else if (g.kind === 'heading' || (g.kind === 'place' && Math.hypot(px - g.px, py - g.py) > 6)) {
      const p = doc[g.name];
      if (anyHeading(p)) return; // a goal with any heading has none to set
      p.theta = round(Math.atan2(y - p.y, x - p.x), 1e4);
      g.moved = true;
      this.state.changed('preview');
    } else if (g.kind === 'paint') {
      this.paint(g.x, g.y, x, y);
      g.x = x; g.y = y;
    } else if (g.kind === 'rect') {
      g.x1 = x; g.y1 = y;
      this.view.invalidateOverlay();
    }
  }

  up(e) {
    const g = this.gesture;
    this.gesture = null;
    this.view.hold(false);
    if (!g) return;
    if (g.kind === 'drag' || g.kind === 'heading' || g.kind === 'place') {
      if (g.moved) this.commit(g.before, 'pose');
    } else if (g.kind === 'paint') {
      if (g.changed) this.commit(g.before, 'paint');
    } else if (g.kind === 'rect') {
      const res = gridOf(this.state.doc.map).res;
      const r = this.clipToMap(g);
      this.view.invalidateOverlay();
      if (!r) return;
      const m = this.state.doc.map, [ox, oy] = m.origin || [0, 0];
      const x0 = Math.max(ox, snap(r.x0, res)), x1 = Math.min(ox + m.width, snap(r.x1, res));
      const y0 = Math.max(oy, snap(r.y0, res)), y1 = Math.min(oy + m.height, snap(r.y1, res));
      if (x1 - x0 >= res / 2 && y1 - y0 >= res / 2)
        this.state.edit((d) => d.map.obstacles.push({ type: 'rect', x: x0, y: y0, w: round(x1 - x0), h: round(y1 - y0) }), 'obstacle');
    }
  }

  /**
   * A dragged or placed pose's position, rounded, and held on the map at its edge: the validator refuses a start or
   * goal off the map (as the x and y fields do), so a drag past the edge stops there instead of making the whole
   * scenario invalid.
   */
  onMap(x, y) {
    const m = this.state.doc.map, [ox, oy] = m.origin || [0, 0];
    return [round(Math.min(ox + m.width, Math.max(ox, x))), round(Math.min(oy + m.height, Math.max(oy, y)))];
  }

  /** A rectangle gesture's box clipped to the map ({x0, y0, x1, y1}), or null when none of it is on the map. */
  clipToMap(g) {
    const m = this.state.doc.map, [ox, oy] = m.origin || [0, 0];
    const x0 = Math.max(ox, Math.min(g.x0, g.x1)), x1 = Math.min(ox + m.width, Math.max(g.x0, g.x1));
    const y0 = Math.max(oy, Math.min(g.y0, g.y1)), y1 = Math.min(oy + m.height, Math.max(g.y0, g.y1));
    return x1 > x0 && y1 > y0 ? { x0, y0, x1, y1 } : null;
  }

  /** Records an edit made live since `before` as one undo step. */
  commit(before, kind) {
    this.state.undoStack.push(before);
    this.state.redoStack = [];
    this.state.changed(kind);
  }

  paint(x0, y0, x1, y1) {
    const st = this.state, g = gridOf(st.doc.map), cells = st.ensureCells();
    const r = this.brushRadius;
    let changed = false;
    if (this.tool === 'erase') {
      // shapes under the eraser become raster cells first, so that erasing removes exactly what it covers
      const keep = [];
      for (const o of st.doc.map.obstacles) {
        if (obstacleNear(o, x1, y1, r) || obstacleNear(o, x0, y0, r)) { drawObstacle(cells, g, o); changed = true; } else keep.push(o);
      }
      st.doc.map.obstacles = keep;
    }
    changed = paintSegment(cells, g, x0, y0, x1, y1, r, this.tool === 'brush' ? 1 : 0) || changed;
    if (changed) {
      this.gesture.changed = true;
      st.rasterVersion++;
      st.changed('preview-paint');
    }
  }

  closePolygon() {
    const pts = this.polygon;
    this.polygon = null;
    this.view.invalidateOverlay();
    if (!pts) return;
    const unique = pts.filter((p, i) => i === 0 || p[0] !== pts[i - 1][0] || p[1] !== pts[i - 1][1]);
    if (unique.length >= 3) this.state.edit((d) => d.map.obstacles.push({ type: 'polygon', points: unique }), 'obstacle');
  }

  cancelPolygon() { this.polygon = null; this.view.invalidateOverlay(); }

  /** Keyboard while the map has focus: Enter closes a polygon, Escape cancels it, Backspace drops its last vertex. */
  key(e) {
    if (!this.polygon) return false;
    if (e.key === 'Enter') { this.closePolygon(); return true; }
    if (e.key === 'Escape') { this.cancelPolygon(); return true; }
    if (e.key === 'Backspace') { this.polygon.pop(); if (!this.polygon.length) this.polygon = null; this.view.invalidateOverlay(); return true; }
    return false;
  }

  /** Tool previews drawn over the scene, in world coordinates. */
  drawOverlay(ctx, vp) {
    vp.worldTransform(ctx);
    const g = this.gesture;
    if (g && g.kind === 'rect') {
      // the dragged box thin and dashed; what it adds (its part on the map) filled
      ctx.strokeStyle = '#1f2430';
      ctx.lineWidth = vp.px(1);
      ctx.setLineDash([vp.px(4), vp.px(3)]);
      ctx.strokeRect(Math.min(g.x0, g.x1), Math.min(g.y0, g.y1), Math.abs(g.x1 - g.x0), Math.abs(g.y1 - g.y0));
      ctx.setLineDash([]);
      const r = this.clipToMap(g);
      if (r) {
        ctx.fillStyle = 'rgba(61,68,81,0.45)';
        ctx.fillRect(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
      }
    }
    if (this.polygon) {
      const pts = this.hover ? [...this.polygon, this.hover] : this.polygon;
      ctx.beginPath();
      ctx.moveTo(pts[0][0], pts[0][1]);
      for (const p of pts.slice(1)) ctx.lineTo(p[0], p[1]);
      ctx.closePath();
      ctx.fillStyle = 'rgba(61,68,81,0.35)';
      ctx.fill();
      ctx.strokeStyle = '#1f2430';
      ctx.lineWidth = vp.px(1.5);
      ctx.stroke();
      for (const [i, p] of this.polygon.entries()) {
        ctx.beginPath();
        ctx.arc(p[0], p[1], vp.px(i === 0 ? 5 : 3), 0, 2 * Math.PI);
        ctx.fillStyle = i === 0 ? '#fff' : '#1f2430';
        ctx.fill();
        ctx.stroke();
      }
    }
    if (this.hover && (this.tool === 'brush' || this.tool === 'erase')) {
      ctx.beginPath();
      ctx.arc(this.hover[0], this.hover[1], this.brushRadius, 0, 2 * Math.PI);
      ctx.strokeStyle = this.tool === 'brush' ? '#1f2430' : '#dc2626';
      ctx.lineWidth = vp.px(1.5);
      ctx.setLineDash(this.tool === 'erase' ? [vp.px(3), vp.px(3)] : []);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }
}

/** Rounds to 1e-4 m (a tenth of a millimetre) so that hashes and exports stay short. */
function round(v, q = 1e4) { return Math.round(v * q) / q; }
/** Snaps to the map resolution's grid. */
function snap(v, res) { return round(Math.round(v / res) * res); }
