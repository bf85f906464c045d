// One map canvas: a cached scene layer (grid, obstacles, search tree, paths, poses, a highlight of path pieces; around
// them the axis labels, legend, title and scale bar, map-chrome.js) redrawn only when something in it changes, and
// per frame the tool overlay and the animated robot on top, inside the drawing area (never over the margins).
import { axisLayout, chromeLayout, drawAxisLabels, drawChrome, drawingArea, fitMargins, paintMargins } from './map-chrome.js';
import { drawPathHighlight } from './path-highlight.js';
import { RAW_PATH_STYLE, drawBackground, drawGrid, drawObstacles, drawPath, drawPoses, drawTrace, headingLength } from './render.js';
import { drawRobot, robotOf } from './robot-draw.js';
import { drawSearchSteps } from './search-steps.js';
import { MODE_COLORS } from './config.js';
import { TRACKED_PATH_STYLE } from './tracking.js';
import { Viewport } from './viewport.js';

const pick = ({ t, x, y, theta }) => ({ t, x, y, theta });

export class WorldView {
  /** getScene() → {doc, raster, trace, steps (search-steps.js), paths: [{points, color, dash, dashAll, width, alpha, markers, footprints, planner, source, role}], legend, baseline, raw, title, titleColor, robot: {pose, wheels, color}, tracked: {pose, wheels, color}} */
  constructor(canvas, getScene) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.getScene = getScene;
    this.vp = new Viewport(canvas);
    this.layer = document.createElement('canvas');
    this.layerCtx = this.layer.getContext('2d');
    this.sceneDirty = true;
    this.frameQueued = false;
    this.overlays = [];
    this.topOverlays = []; // drawn last, unclipped: the path readout (path-probe.js), which keeps itself in the canvas
    this.linked = [];
    this.fitted = false;
    // While the view is as fitMap left it (no pan or zoom since), a new size (the window, the failure banner under
    // the map) fits the map again — but never under a pointer that holds something: then once it lets go.
    this.autoFit = true;
    this.holding = false;
    this.refitPending = false;
    this.fitSize = '';
    new ResizeObserver(() => { if (this.resize()) this.invalidateScene(); }).observe(canvas);
  }

  /** Matches the viewport to the canvas's size (true when it changed), and fits the map again if it should. */
  resize() {
    const changed = this.vp.resize();
    const shown = !this.canvas.hidden && this.vp.width > 1 && this.vp.height > 1;
    if (shown && (!this.fitted || this.autoFit) && `${this.vp.width}x${this.vp.height}` !== this.fitSize) {
      if (this.holding) this.refitPending = true; else this.fitMap();
    }
    return changed;
  }

  /**
   * Fits the map (and the start and goal with their heading arrows, where they reach past it) into the canvas below
   * the band of title, legend and scale bar — the tallest band of the linked views, which share the viewport.
   */
  fitMap() {
    const s = this.getScene();
    if (!s || !s.doc) return;
    const m = s.doc.map, [ox, oy] = m.origin || [0, 0];
    this.vp.resize();
    const views = [this, ...this.linked.filter((v) => !v.canvas.hidden)];
    for (let pass = 0; pass < 2; pass++) {
      let x0 = ox, y0 = oy, x1 = ox + m.width, y1 = oy + m.height;
      if (pass > 0) {
        // what of the poses reaches past the map at this scale: the footprint and the heading arrow with its handle
        const robot = robotOf(s.doc), reach = Math.hypot(robot.length, robot.width) / 2, len = headingLength(this.vp, robot) + this.vp.px(8);
        for (const p of [s.doc.start, s.doc.goal]) {
          if (!p) continue;
          const tips = [[p.x, p.y, reach]];
          if (typeof p.theta === 'number') tips.push([p.x + len * Math.cos(p.theta), p.y + len * Math.sin(p.theta), this.vp.px(6)]);
          for (const [x, y, r] of tips) { x0 = Math.min(x0, x - r); y0 = Math.min(y0, y - r); x1 = Math.max(x1, x + r); y1 = Math.max(y1, y + r); }
        }
      }
      const bands = views.map((v) => v.chrome(v === this ? s : v.getScene()));
      const top = Math.max(...bands.map((b) => b.layout.top)), left = Math.max(...bands.map((b) => b.axes.left));
      this.vp.fit(x0, y0, x1, y1, fitMargins(top, left));
    }
    this.fitSize = `${this.vp.width}x${this.vp.height}`;
    this.fitted = true;
    this.autoFit = true;
    this.refitPending = false;
    this.syncLinked();
    for (const v of views) { const sc = v === this ? s : v.getScene(); v.fitKey = sc && sc.doc ? v.chrome(sc).layout.key : ''; }
    this.invalidateScene();
  }

  /** The band's layout and the axis labels of a scene at this view's viewport (map-chrome.js). */
  chrome(s) {
    if (!s || !s.doc) return { layout: { top: 0, key: '' }, axes: { left: 0 } };
    this.vp.resize();
    const layout = chromeLayout(this.layerCtx, this.vp, s, RAW_PATH_STYLE, TRACKED_PATH_STYLE);
    return { layout, axes: axisLayout(this.layerCtx, this.vp, s.doc.map, layout.top) };
  }

  /** A pointer holds something on the map (editor gestures): no refit until it lets go. */
  hold(on) {
    this.holding = on;
    if (!on && this.refitPending) this.fitMap();
  }

  zoomAt(px, py, f) { this.vp.zoomAt(px, py, f); this.autoFit = false; this.syncLinked(); this.invalidateScene(); }
  pan(dx, dy) { this.vp.pan(dx, dy); this.autoFit = false; this.syncLinked(); this.invalidateScene(); }

  syncLinked() {
    for (const v of this.linked) {
      v.vp.resize();
      Object.assign(v.vp, { scale: this.vp.scale, ox: this.vp.ox, oy: this.vp.oy });
      v.autoFit = this.autoFit;
      v.fitSize = this.fitSize;
      v.refitPending = false;
      v.invalidateScene();
    }
  }

  invalidateScene() { this.sceneDirty = true; this.queue(); }
  invalidateOverlay() { this.queue(); }

  queue() {
    if (this.frameQueued) return;
    this.frameQueued = true;
    requestAnimationFrame(() => { this.frameQueued = false; this.draw(); });
  }

  drawScene(s) {
    const vp = this.vp, L = this.layer, ctx = this.layerCtx;
    if (L.width !== this.canvas.width || L.height !== this.canvas.height) { L.width = this.canvas.width; L.height = this.canvas.height; }
    let { layout, axes } = this.chrome(s);
    // a band that changed (a title now with numbers, another legend) while the view is as fitted: fit again below it
    if (this.autoFit && this.fitted && !this.holding && layout.key !== this.fitKey) {
      this.fitMap();
      ({ layout, axes } = this.chrome(s));
    }
    const area = drawingArea(vp, layout.top, axes);
    this.area = area;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, L.width, L.height);
    drawBackground(ctx, vp, s.doc.map);
    ctx.save();
    vp.screenTransform(ctx);
    ctx.beginPath();
    ctx.rect(area.x0, area.y0, area.x1 - area.x0, area.y1 - area.y0);
    ctx.clip();
    drawGrid(ctx, vp, s.doc.map);
    // the search step by step when its player shows (it draws the tree up to its step), else the whole tree
    const steps = s.steps ? drawSearchSteps(ctx, vp, s.steps) : null;
    if (!steps && s.trace && s.trace.count) drawTrace(ctx, vp, s.trace);
    drawObstacles(ctx, vp, s.doc.map, s.raster);
    const robot = robotOf(s.doc);
    const paths = (s.paths || []).map((p) => ({ planner: p.planner, source: p.source, role: p.role, stale: !!p.stale, ...drawPath(ctx, vp, p.points, { ...p, robot }) }));
    const highlight = drawPathHighlight(ctx, vp, s.paths || [], s.pathHighlight);
    // what was drawn of the paths, start, goal and goal region, and around the map (tests read it)
    const poses = drawPoses(ctx, vp, s.doc, s.highlight, { x0: area.x0 + 2, y0: area.y0 + 2, x1: area.x1 - 2, y1: area.y1 - 2 }, [...axes.x, ...axes.y]);
    ctx.restore();
    paintMargins(ctx, vp, area);
    drawAxisLabels(ctx, vp, axes);
    const chrome = drawChrome(ctx, vp, layout);
    const [ox, oy] = s.doc.map.origin || [0, 0];
    const [mx0, my0] = vp.toScreen(ox, oy + s.doc.map.height), [mx1, my1] = vp.toScreen(ox + s.doc.map.width, oy);
    this.drawn = { ...poses, paths, highlight, axisLabels: { x: axes.x, y: axes.y, step: axes.step, digits: axes.digits }, area, searchSteps: steps,
      map: { x0: mx0, y0: my0, x1: mx1, y1: my1 }, band: { x0: 0, y0: 0, x1: vp.width, y1: layout.top }, canvas: { width: vp.width, height: vp.height },
      ...chrome };
  }

  draw() {
    const s = this.getScene();
    if (!s || !s.doc) return;
    this.resize();
    if (this.sceneDirty) { this.drawScene(s); this.sceneDirty = false; }
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.drawImage(this.layer, 0, 0);
    // the tools' previews and the robots inside the drawing area, never over the band, the strips or their labels
    const a = this.area;
    ctx.save();
    if (a) {
      this.vp.screenTransform(ctx);
      ctx.beginPath();
      ctx.rect(a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
      ctx.clip();
    }
    for (const o of this.overlays) o(ctx, this.vp);
    if (s.robot) {
      this.vp.worldTransform(ctx);
      const r = s.robot;
      ctx.save();
      if (r.alpha !== undefined) ctx.globalAlpha = r.alpha; // a stale plan's robot, as faint as its path
      drawRobot(ctx, r.pose, robotOf(s.doc), { color: r.color || MODE_COLORS[r.pose.mode], fill: 0.35, wheels: r.wheels,
        px: this.vp.px(1), lineWidth: 2, arrows: r.arrows || 0 });
      ctx.restore();
    }
    if (s.tracked) {
      // the tracked robot: translucent over the planned one, so that both show where they differ
      this.vp.worldTransform(ctx);
      ctx.save();
      ctx.globalAlpha = 0.7;
      drawRobot(ctx, s.tracked.pose, robotOf(s.doc), { color: s.tracked.color, fill: 0.18, wheels: s.tracked.wheels,
        px: this.vp.px(1), lineWidth: 1.6, dashed: true });
      ctx.restore();
    }
    ctx.restore();
    for (const o of this.topOverlays) o(ctx, this.vp);
    // where the robots stood in this frame (tests): the planned one and the tracked one
    this.robots = { robot: s.robot ? pick(s.robot.pose) : null, tracked: s.tracked ? pick(s.tracked.pose) : null };
  }

  /** The canvas as drawn now, as a PNG blob. */
  toBlob() {
    this.draw();
    return new Promise((resolve) => this.canvas.toBlob(resolve, 'image/png'));
  }
}
