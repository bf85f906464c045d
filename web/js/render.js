// Draws the world: metric grid, obstacles (exact shapes and raster cells), paths coloured by mode (each mode with its
// own cue besides its colour, mode-cues.js), the search tree, start/goal markers. Pure drawing: state comes in. The
// axis labels, legend, title and scale bar stand around the map in the canvas's margins (map-chrome.js).
import { MODE_COLORS, MODE_CUES } from './config.js';
import { drawRunCues, railWidths } from './mode-cues.js';
import { gridOf } from './raster.js';
import { modeIndex, nodeCount } from './search-nodes.js';
import { arrow, drawRobot, headingHandle, robotOf } from './robot-draw.js';
import { anyHeading, goalRegion } from './state.js';
import { niceStep } from './viewport.js';

const OBSTACLE_FILL = '#3d4451';
const FONT = '11px system-ui, -apple-system, "Segoe UI", sans-serif';

export function drawBackground(ctx, vp, map) {
  vp.screenTransform(ctx);
  ctx.fillStyle = '#e9ecf1';
  ctx.fillRect(0, 0, vp.width, vp.height);
  vp.worldTransform(ctx);
  const [ox, oy] = map.origin || [0, 0];
  ctx.fillStyle = '#fff';
  ctx.fillRect(ox, oy, map.width, map.height);
}

/** Draws the grid lines over the map (the axis labels are map-chrome.js drawAxisLabels). */
export function drawGrid(ctx, vp, map) {
  const [ox, oy] = map.origin || [0, 0];
  const step = niceStep(48 / vp.scale), major = step * 5;
  vp.worldTransform(ctx);
  ctx.save();
  ctx.beginPath();
  ctx.rect(ox, oy, map.width, map.height);
  ctx.clip();
  for (const [s, color] of [[step, '#eef0f4'], [major, '#d9dde5']]) {
    ctx.beginPath();
    for (let x = Math.ceil(ox / s) * s; x <= ox + map.width + 1e-9; x += s) { ctx.moveTo(x, oy); ctx.lineTo(x, oy + map.height); }
    for (let y = Math.ceil(oy / s) * s; y <= oy + map.height + 1e-9; y += s) { ctx.moveTo(ox, y); ctx.lineTo(ox + map.width, y); }
    ctx.strokeStyle = color;
    ctx.lineWidth = vp.px(1);
    ctx.stroke();
  }
  ctx.restore();
}

const overlap = (a, b) => Math.max(0, Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0)) * Math.max(0, Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0));

/** An offscreen canvas, one pixel per raster cell, occupied cells opaque. */
export function rasterImage(cells, g) {
  const c = document.createElement('canvas');
  c.width = g.cols;
  c.height = g.rows;
  const cx = c.getContext('2d');
  const img = cx.createImageData(g.cols, g.rows);
  const data = new Uint32Array(img.data.buffer);
  const on = 0xff51443d; // OBSTACLE_FILL as little-endian ABGR
  for (let r = 0; r < g.rows; r++) {
    const src = r * g.cols, dst = (g.rows - 1 - r) * g.cols; // row 0 is at the bottom
    for (let col = 0; col < g.cols; col++) if (cells[src + col]) data[dst + col] = on;
  }
  cx.putImageData(img, 0, 0);
  return c;
}

export function drawObstacles(ctx, vp, map, raster) {
  vp.worldTransform(ctx);
  if (raster) {
    const g = gridOf(map);
    ctx.save();
    ctx.imageSmoothingEnabled = false;
    // the image's top row is the map's top: flip back the world transform's y for drawImage
    ctx.translate(g.ox, g.oy + g.rows * g.res);
    ctx.scale(g.res, -g.res);
    ctx.drawImage(raster, 0, 0);
    ctx.restore();
  }
  ctx.fillStyle = OBSTACLE_FILL;
  ctx.beginPath();
  for (const o of map.obstacles || []) obstaclePath(ctx, o);
  ctx.fill('nonzero');
  // the map border is a wall
  const [ox, oy] = map.origin || [0, 0];
  ctx.strokeStyle = '#1f2430';
  ctx.lineWidth = vp.px(2);
  ctx.strokeRect(ox, oy, map.width, map.height);
}

export function obstaclePath(ctx, o) {
  if (o.type === 'rect') ctx.rect(o.x, o.y, o.w, o.h);
  else if (o.type === 'circle') { ctx.moveTo(o.x + o.r, o.y); ctx.arc(o.x, o.y, o.r, 0, 2 * Math.PI); }
  else if (o.type === 'polygon' && o.points.length) {
    ctx.moveTo(o.points[0][0], o.points[0][1]);
    for (const [x, y] of o.points.slice(1)) ctx.lineTo(x, y);
    ctx.closePath();
  }
}

/** The expanded nodes (planWithTrace), each an edge from its parent, coloured by mode. */
export function drawTrace(ctx, vp, trace) {
  vp.worldTransform(ctx);
  ctx.lineWidth = vp.px(1);
  ctx.globalAlpha = 0.45;
  const r = vp.px(1.6), n = nodeCount(trace), { pose, parent } = trace;
  for (const mode of Object.keys(MODE_COLORS)) {
    const m = modeIndex(trace, mode);
    if (m < 0) continue;
    ctx.strokeStyle = MODE_COLORS[mode];
    ctx.fillStyle = MODE_COLORS[mode];
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      if (trace.mode[i] !== m) continue;
      const x = pose[3 * i], y = pose[3 * i + 1], p = parent[i];
      if (p >= 0) {
        ctx.moveTo(pose[3 * p], pose[3 * p + 1]);
        ctx.lineTo(x, y);
      }
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
}

/** The raw path's look: thin and dashed, dark so that it shows on top of the coloured trajectory. */
export const RAW_PATH_STYLE = { color: '#111827', width: 1.4, dashAll: [4, 3], markers: false };

/** The switch and cusp markers of a waypoint path: where the mode changes (two waypoints at one pose) or the direction. */
export function waypointMarkers(waypoints) {
  const out = [];
  for (let k = 1; k < waypoints.length; k++) {
    const p = waypoints[k - 1], w = waypoints[k];
    if (p.mode !== w.mode) out.push({ kind: 'switch', x: w.x, y: w.y, color: MODE_COLORS[w.mode] });
    else if (p.direction !== w.direction) out.push({ kind: 'cusp', x: w.x, y: w.y, color: MODE_COLORS[w.mode] });
  }
  return out;
}

/**
 * A path: points ({x, y, mode, direction, s}: waypoints, or a trajectory's samples) in runs of one mode and
 * direction as polylines (reverse dashed), switch markers (white circles) and cusp markers (diamonds). opts: color
 * (one colour for all, e.g. the baseline), width, dash (forward runs), dashAll (every run: the raw path), markers
 * (an array of {kind, x, y, color}, false for none, or left out: the waypoints' own), footprints (every
 * `footprints` metres), robot, cues (false: no mode cues). Returns what it drew: {points, markers, cues: per mode the glyphs drawn
 * (lateral ticks, spin rings) or the runs drawn with rails (parallel)}.
 */
export function drawPath(ctx, vp, points, opts = {}) {
  if (!points || points.length < 2) return { points: 0, markers: 0 };
  vp.worldTransform(ctx);
  ctx.save();
  if (opts.alpha !== undefined) ctx.globalAlpha = opts.alpha;  // a faint path (the tracked robot's)
  const width = opts.width ?? 3;
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  if (opts.footprints && opts.robot) {
    let next = 0;
    for (const w of points) {
      if (w.s + 1e-9 >= next) {
        drawRobot(ctx, w, opts.robot, { color: opts.color || MODE_COLORS[w.mode], fill: 0, px: vp.px(1), lineWidth: 0.8 });
        next = w.s + opts.footprints;
      }
    }
  }
  const px = (d) => d.map((v) => vp.px(v));
  // each mode's cue besides its colour, on a path drawn in the modes' colours (not the baseline's grey, the raw path)
  const cued = !opts.color && !opts.dashAll && opts.cues !== false;
  const runs = [];
  let i = 0;
  while (i < points.length - 1) {
    const a = points[i];
    let j = i + 1;
    while (j < points.length - 1 && points[j].mode === a.mode && points[j].direction === a.direction) j++;
    ctx.beginPath();
    ctx.moveTo(a.x, a.y);
    for (let k = i + 1; k <= j; k++) ctx.lineTo(points[k].x, points[k].y);
    ctx.strokeStyle = opts.color || MODE_COLORS[a.mode] || '#000';
    const rails = cued && MODE_CUES[a.mode] === 'rails', [outer, core] = railWidths(width);
    ctx.lineWidth = vp.px(rails ? outer : width);
    ctx.setLineDash(opts.dashAll ? px(opts.dashAll) : a.direction < 0 ? px([7, 5]) : opts.dash ? px(opts.dash) : []);
    ctx.stroke();
    if (rails) {
      // parallel: two rails, the line's white core (dashed with it in reverse)
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = vp.px(core);
      ctx.stroke();
    }
    if (cued) runs.push([a.mode, i, a.mode === points[j].mode ? j : j - 1, rails]);
    i = j;
  }
  ctx.setLineDash([]);
  const cues = {};
  if (cued) {
    vp.screenTransform(ctx);
    for (const [mode, from, to, rails] of runs) {
      if (rails) { cues[mode] = (cues[mode] || 0) + 1; continue; } // a run with rails
      const pts = [];
      for (let k = from; k <= to; k++) pts.push(vp.toScreen(points[k].x, points[k].y));
      const n = drawRunCues(ctx, mode, pts, MODE_COLORS[mode]);
      if (n) cues[mode] = (cues[mode] || 0) + n;
    }
    vp.worldTransform(ctx);
  }
  const markers = opts.markers === false ? [] : Array.isArray(opts.markers) ? opts.markers : waypointMarkers(points);
  for (const m of markers) {
    const r = vp.px(5);
    ctx.beginPath();
    if (m.kind === 'switch') ctx.arc(m.x, m.y, r, 0, 2 * Math.PI);
    else { ctx.moveTo(m.x, m.y + r); ctx.lineTo(m.x + r, m.y); ctx.lineTo(m.x, m.y - r); ctx.lineTo(m.x - r, m.y); ctx.closePath(); }
    ctx.fillStyle = '#fff';
    ctx.fill();
    ctx.lineWidth = vp.px(m.kind === 'switch' ? 2 : 1.5);
    ctx.strokeStyle = m.kind === 'cusp' && opts.color ? opts.color : m.color;
    ctx.stroke();
  }
  ctx.restore();
  return { points: points.length, markers: markers.length, cues };
}

export const START_COLOR = '#0f766e';
export const GOAL_COLOR = '#b45309';

/** The length of a pose's heading arrow (and radius of the goal's heading sector) [m]. */
export function headingLength(vp, robot) { return Math.max(robot.length * 0.9, vp.px(34)); }

/** The radius of the heading-free goal marker (a goal that accepts any heading) [m]. */
export function ringRadius(robot) { return robot.width / 2; }

/**
 * The goal region under the goal marker: a dashed circle of radius xy around the goal position (where the path
 * may end), and a sector of ±theta around the goal heading (the accepted final headings). Returns what it drew,
 * in screen coordinates, for tests and the PNG export's reader: {x, y, xyPx, sector: [from, to] | null}.
 */
export function drawGoalRegion(ctx, vp, goal, robot) {
  const region = goalRegion(goal);
  const [sx, sy] = vp.toScreen(goal.x, goal.y);
  const drawn = { x: sx, y: sy, xy: region.xy, xyPx: region.xy * vp.scale, theta: region.theta, any: region.any, sector: null };
  vp.worldTransform(ctx);
  ctx.save();
  if (!region.any && region.theta > 0) {
    const r = headingLength(vp, robot) * 0.92, a0 = goal.theta - region.theta, a1 = goal.theta + region.theta;
    ctx.beginPath();
    if (region.theta >= Math.PI - 1e-9) ctx.arc(goal.x, goal.y, r, 0, 2 * Math.PI);
    else { ctx.moveTo(goal.x, goal.y); ctx.arc(goal.x, goal.y, r, a0, a1); ctx.closePath(); }
    shadeRegion(ctx, 0.16, 0.75, vp.px(1.2));
    drawn.sector = [a0, a1];
  }
  if (region.xy > 0) {
    ctx.beginPath();
    ctx.arc(goal.x, goal.y, region.xy, 0, 2 * Math.PI);
    ctx.setLineDash([vp.px(6), vp.px(4)]);
    shadeRegion(ctx, 0.08, 0.9, vp.px(1.6));
  }
  ctx.restore();
  return drawn;
}

/** Fills the current path faintly and outlines it in the goal colour (the goal region's parts). */
function shadeRegion(ctx, fillAlpha, strokeAlpha, lineWidth) {
  ctx.globalAlpha = fillAlpha;
  ctx.fillStyle = GOAL_COLOR;
  ctx.fill();
  ctx.globalAlpha = strokeAlpha;
  ctx.strokeStyle = GOAL_COLOR;
  ctx.lineWidth = lineWidth;
  ctx.stroke();
}

/** An almost closed circle with an arrowhead: "turns any way". */
function turnArrow(ctx, vp, x, y, ra) {
  const a0 = 0.35, a1 = 2 * Math.PI - 0.35;
  ctx.beginPath();
  ctx.arc(x, y, ra, a0, a1);
  ctx.lineWidth = vp.px(1.5);
  ctx.stroke();
  const hx = x + ra * Math.cos(a1), hy = y + ra * Math.sin(a1), h = Math.min(ra * 0.55, vp.px(6));
  ctx.beginPath();
  ctx.moveTo(hx + h * Math.cos(a1 + Math.PI / 2 + 0.5), hy + h * Math.sin(a1 + Math.PI / 2 + 0.5));
  ctx.lineTo(hx, hy);
  ctx.lineTo(hx + h * Math.cos(a1 + Math.PI / 2 - 2.2), hy + h * Math.sin(a1 + Math.PI / 2 - 2.2));
  ctx.stroke();
}

/** A goal without a heading: a ring of the robot's width with a centre dot and a turn-any-way arrow, no front. */
function drawHeadingFreeGoal(ctx, vp, p, robot, color, bold) {
  const r = Math.max(ringRadius(robot), vp.px(8));
  ctx.save();
  ctx.beginPath();
  ctx.arc(p.x, p.y, r, 0, 2 * Math.PI);
  ctx.globalAlpha = 0.12;
  ctx.fillStyle = color;
  ctx.fill();
  ctx.globalAlpha = 1;
  ctx.strokeStyle = color;
  ctx.lineWidth = vp.px(bold ? 3 : 1.8);
  ctx.setLineDash([vp.px(4), vp.px(3)]);
  ctx.stroke();
  ctx.setLineDash([]);
  // a circular arrow (any final heading will do), where there is room for one
  if (r * 0.6 >= vp.px(7)) turnArrow(ctx, vp, p.x, p.y, r * 0.6);
  ctx.beginPath();
  ctx.arc(p.x, p.y, vp.px(2.2), 0, 2 * Math.PI);
  ctx.fillStyle = color;
  ctx.fill();
  ctx.restore();
}

/** The goal's label: mode and region, e.g. "goal · any heading · ±0.50 m", "goal · lateral · ±0.30 m · ±10°". */
export function goalLabel(goal) {
  const region = goalRegion(goal);
  const parts = ['goal'];
  if (goal.mode) parts.push(goal.mode);
  if (region.any) parts.push('any heading');
  if (region.xy > 0) parts.push(`±${+region.xy.toFixed(2)} m`);
  if (region.theta > 0) parts.push(`±${+((region.theta * 180) / Math.PI).toFixed(1)}°`);
  return parts.join(' · ');
}

/**
 * Start (solid) and goal (dashed) footprints with heading arrows and labels, and the goal region under the goal;
 * a goal with any heading is a heading-free ring. `bounds` (screen px): where the labels must stand (the map's
 * drawing area, clear of the margins that hold the legend, title, scale bar and axis labels); `avoid`: boxes the
 * labels must not cover either (the axis labels). Returns {goal: what drawGoalRegion drew, goalMarker, labels}.
 */
export function drawPoses(ctx, vp, doc, highlight = null, bounds = null, avoid = []) {
  const robot = robotOf(doc);
  const drawn = {};
  if (doc.goal) {
    drawn.goal = drawGoalRegion(ctx, vp, doc.goal, robot);
  }
  vp.worldTransform(ctx);
  const items = [['start', doc.start, START_COLOR], ['goal', doc.goal, GOAL_COLOR]];
  for (const [name, p, color] of items) {
    if (!p) continue;
    if (name === 'goal' && anyHeading(p)) {
      drawHeadingFreeGoal(ctx, vp, p, robot, color, highlight === name);
      drawn.goalMarker = 'ring';
      continue;
    }
    drawRobot(ctx, p, robot, { color, fill: 0.12, px: vp.px(1), dashed: name === 'goal', lineWidth: highlight === name ? 3 : 1.8 });
    if (name === 'goal') drawn.goalMarker = 'robot';
    const len = headingLength(vp, robot);
    const hx = p.x + len * Math.cos(p.theta), hy = p.y + len * Math.sin(p.theta);
    arrow(ctx, p.x, p.y, hx, hy, vp.px(1), color, 2.2, 9);
    headingHandle(ctx, hx, hy, highlight === name + '-heading' ? 7 : 4.5, vp.px(1), color);
  }
  drawn.labels = drawPoseLabels(ctx, vp, items.filter(([, p]) => p), robot, bounds, avoid);
  return drawn;
}

const LABEL_H = 16;

/**
 * The start and goal labels, each on a light background with a rim of its colour (readable over obstacles), placed
 * beside its pose where it covers neither pose, heading arrow nor the other label and stays inside `bounds` (the
 * drawing area; the canvas when none): above, else right, left, below or a corner — the place that covers least. Returns the boxes drawn: [{name, text, x0, y0, x1, y1}] in screen px.
 */
function drawPoseLabels(ctx, vp, items, robot, bounds, avoid) {
  const inside = bounds || { x0: 0, y0: 0, x1: vp.width, y1: vp.height };
  vp.screenTransform(ctx);
  ctx.font = '600 11px system-ui, sans-serif';
  const reach = (Math.max(robot.length, robot.width) / 2) * vp.scale;
  // what a label must not cover: each robot (a square round its centre) and its heading arrow with the handle
  const keepClear = items.flatMap(([name, p]) => {
    const [sx, sy] = vp.toScreen(p.x, p.y);
    const r = name === 'goal' && anyHeading(p) ? Math.max(ringRadius(robot) * vp.scale, 8) : reach;
    const out = [{ x0: sx - r, y0: sy - r, x1: sx + r, y1: sy + r }];
    if (!(name === 'goal' && anyHeading(p))) {
      const len = headingLength(vp, robot) * vp.scale;
      const hx = sx + len * Math.cos(p.theta), hy = sy - len * Math.sin(p.theta);
      out.push({ x0: Math.min(sx, hx) - 8, y0: Math.min(sy, hy) - 8, x1: Math.max(sx, hx) + 8, y1: Math.max(sy, hy) + 8 });
    }
    return out;
  }).concat(avoid);
  const placed = [];
  for (const [name, p, color] of items) {
    const [sx, sy] = vp.toScreen(p.x, p.y);
    let off = reach + 5;
    if (name === 'goal') off = Math.max(off, goalRegion(p).xy * vp.scale + 4);
    const text = name === 'start' ? `start · ${p.mode || 'ackermann'}` : goalLabel(p);
    const w = ctx.measureText(text).width + 10, h = LABEL_H, d = off * Math.SQRT1_2;
    const at = (cx, cy) => ({ x0: cx - w / 2, y0: cy - h / 2, x1: cx + w / 2, y1: cy + h / 2 });
    const candidates = [at(sx, sy - off - h / 2), at(sx + off + w / 2, sy), at(sx - off - w / 2, sy), at(sx, sy + off + h / 2),
      at(sx + d + w / 2, sy - d - h / 2), at(sx - d - w / 2, sy - d - h / 2), at(sx + d + w / 2, sy + d + h / 2), at(sx - d - w / 2, sy + d + h / 2)];
    const area = w * h;
    const cost = (b) => placed.reduce((c, q) => c + 10 * overlap(b, q), 0) + keepClear.reduce((c, q) => c + overlap(b, q), 0) +
      4 * (area - overlap(b, inside));
    let best = candidates[0], bestCost = cost(best);
    for (const b of candidates.slice(1)) { const c = cost(b); if (c < bestCost - 1e-6) { best = b; bestCost = c; } }
    ctx.beginPath();
    ctx.roundRect(best.x0, best.y0, w, h, 4);
    ctx.fillStyle = 'rgba(255,255,255,0.94)';
    ctx.fill();
    ctx.lineWidth = 1;
    ctx.strokeStyle = color;
    ctx.globalAlpha = 0.55;
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.fillStyle = color;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, (best.x0 + best.x1) / 2, (best.y0 + best.y1) / 2 + 0.5);
    placed.push({ name, text, ...best });
  }
  return placed;
}
