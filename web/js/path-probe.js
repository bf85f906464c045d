// The path readout on a map: with the Move tool, the pointer near a plan's path (within PROBE_PX, not over the start
// or goal, not while dragging) shows the nearest point's mode and segment, the four wheel angles, the distance s and
// the cost so far (path-cost.js). With the map focused from the keyboard it shows the point where the robot is now,
// and follows it as ←/→ scrub; a live region says the same in words. The readout only reads the pointer: the
// editor's gestures (editor.js) are untouched. `view.readout` says what is shown, for the tests.
import { DEG, MODE_COLORS, WHEEL_NAMES, fixed } from './config.js';
import { pointReadout } from './path-cost.js';
import { haloRing } from './path-highlight.js';

export const PROBE_PX = 8;

/** The index of the point of `points` nearest to the screen point (px, py), within `reach` px of the polyline. */
export function nearestPoint(vp, points, px, py, reach = PROBE_PX) {
  let best = -1, bestD = Infinity;
  let prev = null;
  for (let k = 0; k < points.length; k++) {
    const [x, y] = vp.toScreen(points[k].x, points[k].y);
    if (prev) {
      // the distance to the piece from the previous point, then the nearer of its two ends
      const [ax, ay] = prev, dx = x - ax, dy = y - ay, l2 = dx * dx + dy * dy;
      const f = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2)) : 0;
      const d = Math.hypot(ax + f * dx - px, ay + f * dy - py);
      if (d < bestD - 1e-9) { bestD = d; best = f < 0.5 ? k - 1 : k; }
    } else {
      const d = Math.hypot(x - px, y - py);
      if (d < bestD) { bestD = d; best = k; }
    }
    prev = [x, y];
  }
  return bestD <= reach ? best : -1;
}

/** The readout's lines: mode and segment; the wheel angles; s and the cost so far. */
export function readoutLines(v) {
  const dir = v.mode === 'spin' ? '' : v.direction < 0 ? ', reverse' : '';
  return [
    `${v.mode}${dir} · segment ${v.segment + 1} of ${v.segments}`,
    v.wheels.map((a, i) => `${WHEEL_NAMES[i]} ${fixed(a / DEG, 1)}°`).join('  '),
    `s = ${fixed(v.s, 2)} m · cost so far ${fixed(v.cost, 2)}`,
  ];
}

export class PathProbe {
  /** view: a WorldView; editor: its WorldEditor; planner: the plan whose path it reads ('multi' or 'baseline'). */
  constructor(view, editor, planner) {
    this.view = view;
    this.editor = editor;
    this.planner = planner;
    this.pointer = null;
    this.view.readout = null;
    const c = view.canvas;
    c.addEventListener('pointermove', (e) => { this.pointer = e.buttons ? null : this.editor.local(e); view.invalidateOverlay(); });
    c.addEventListener('pointerdown', () => { this.pointer = null; view.invalidateOverlay(); });
    c.addEventListener('pointerleave', () => { this.pointer = null; view.invalidateOverlay(); });
    c.addEventListener('focus', () => view.invalidateOverlay());
    c.addEventListener('blur', () => { view.invalidateOverlay(); this.say(''); });
    // words for screen readers, from the keyboard only (a pointer's hover would chatter)
    this.live = document.createElement('p');
    this.live.className = 'sr-only';
    this.live.setAttribute('aria-live', 'polite');
    c.after(this.live);
    this.spoken = '';
    view.topOverlays.push((ctx, vp) => this.draw(ctx, vp));
  }

  say(text) { if (text !== this.spoken) { this.spoken = text; this.live.textContent = text; } }

  /** The path this view shows of its planner, as drawn. */
  path(scene) {
    // not a faded one (scene.js shownPlan): its numbers are of a pose left behind while re-planning
    return scene && (scene.paths || []).find((p) => p.planner === this.planner && p.role === 'path' && !p.stale && p.result && p.points.length > 1);
  }

  /** What to show now: {index, source: 'pointer' | 'keyboard'} on the path, or null. */
  target(scene, path) {
    const ed = this.editor, vp = this.view.vp;
    if (ed.gesture) return null; // a drag, a stroke: the readout would stand in the way
    if (this.pointer) {
      const [px, py] = this.pointer, a = this.view.area;
      if (ed.tool !== 'move' || ed.hitPose(px, py)) return null;
      if (a && (px < a.x0 || px > a.x1 || py < a.y0 || py > a.y1)) return null;
      const k = nearestPoint(vp, path.points, px, py);
      return k >= 0 ? { index: k, source: 'pointer' } : null;
    }
    const c = this.view.canvas;
    if (document.activeElement === c && c.matches(':focus-visible') && scene.robot && scene.robot.pose) {
      // the point where the robot is: the last sample (waypoint) it has reached
      const pose = scene.robot.pose, pts = path.points, key = path.source === 'trajectory' ? 't' : 's';
      const at = key === 't' ? pose.t : pose.s;
      if (typeof at !== 'number') return null;
      let lo = 0, hi = pts.length - 1;
      while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (pts[mid][key] <= at + 1e-9) lo = mid; else hi = mid - 1; }
      return { index: lo, source: 'keyboard' };
    }
    return null;
  }

  draw(ctx, vp) {
    const scene = this.view.getScene(), path = this.path(scene);
    const hit = path ? this.target(scene, path) : null;
    if (!hit) { this.view.readout = null; if (!this.pointer) this.say(''); return; }
    const doc = (scene && scene.doc) || {};
    const v = pointReadout(path.result, plannedDocOf(path, doc), path.source, hit.index);
    const p = path.points[hit.index], [sx, sy] = vp.toScreen(p.x, p.y);
    const lines = readoutLines(v);
    vp.screenTransform(ctx);
    ctx.save();
    haloRing(ctx, sx, sy, 6, 2, MODE_COLORS[v.mode] || '#111'); // the point, in the mode's colour
    // the box: beside the point, turned to the side with room, inside the map's drawing area
    ctx.font = '11.5px system-ui, -apple-system, "Segoe UI", sans-serif';
    const w = Math.max(...lines.map((l) => ctx.measureText(l).width)) + 16, h = lines.length * 16 + 10;
    const a = this.view.area || { x0: 0, y0: 0, x1: vp.width, y1: vp.height };
    let x0 = sx + 14, y0 = sy - h - 10;
    if (x0 + w > a.x1 - 2) x0 = sx - 14 - w;
    if (y0 < a.y0 + 2) y0 = sy + 12;
    x0 = Math.max(a.x0 + 2, Math.min(x0, a.x1 - 2 - w));
    y0 = Math.max(a.y0 + 2, Math.min(y0, a.y1 - 2 - h));
    ctx.fillStyle = 'rgba(17,24,39,0.92)';
    ctx.beginPath();
    ctx.roundRect(x0, y0, w, h, 6);
    ctx.fill();
    ctx.fillStyle = MODE_COLORS[v.mode] || '#fff';
    ctx.fillRect(x0, y0 + 6, 3, h - 12);
    ctx.fillStyle = '#fff';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    lines.forEach((l, i) => ctx.fillText(l, x0 + 9, y0 + 13 + i * 16));
    ctx.restore();
    this.view.readout = { source: hit.source, planner: this.planner, pathSource: path.source, index: hit.index, x: sx, y: sy,
      box: { x0, y0, x1: x0 + w, y1: y0 + h }, lines, values: v };
    if (hit.source === 'keyboard') this.say(`Path at the robot: ${lines.join('; ')}`);
  }
}

/** The scenario a path's costs are in: the planned request's (scene.js keeps it on the path), else the one shown. */
function plannedDocOf(path, doc) { return path.doc || doc; }
