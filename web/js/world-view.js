// One map canvas: a cached scene layer (grid, obstacles, search tree, paths, poses, legend, scale bar) redrawn
// only when something in it changes, and per frame the tool overlay and the animated robot on top.
import { RAW_PATH_STYLE, drawBackground, drawGrid, drawLegend, drawObstacles, drawPath, drawPoses, drawScaleBar, drawTitle, drawTrace } from './render.js';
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

  fitMap() {
    const s = this.getScene();
    if (!s || !s.doc) return;
    const m = s.doc.map, [ox, oy] = m.origin || [0, 0];
    this.vp.resize();
    this.vp.fit(ox, oy, ox + m.width, oy + m.height, 30);
    this.fitSize = `${this.vp.width}x${this.vp.height}`;
    this.fitted = true;
    this.autoFit = true;
    this.refitPending = false;
    this.syncLinked();
    this.invalidateScene();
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
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, L.width, L.height);
    drawBackground(ctx, vp, s.doc.map);
    const axisLabels = drawGrid(ctx, vp, s.doc.map);
    // the search step by step when its player shows (it draws the tree up to its step), else the whole tree
    const steps = s.steps ? drawSearchSteps(ctx, vp, s.steps) : null;
    if (!steps && s.trace && s.trace.length) drawTrace(ctx, vp, s.trace);
    drawObstacles(ctx, vp, s.doc.map, s.raster);
    const robot = robotOf(s.doc);
    const paths = (s.paths || []).map((p) => ({ planner: p.planner, source: p.source, role: p.role, stale: !!p.stale, ...drawPath(ctx, vp, p.points, { ...p, robot }) }));
    // what was drawn of the paths, start, goal and goal region (tests read it)
    this.drawn = { ...drawPoses(ctx, vp, s.doc, s.highlight), paths, axisLabels, searchSteps: steps };
    drawLegend(ctx, vp, s.legend || [], s.baseline, s.raw ? RAW_PATH_STYLE : null, s.tracked ? TRACKED_PATH_STYLE : null);
    if (s.title) drawTitle(ctx, vp, s.title, s.titleColor, 28); // below the legend
    this.drawn.scaleBar = drawScaleBar(ctx, vp, axisLabels.x);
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
    // where the robots stood in this frame (tests): the planned one and the tracked one
    this.robots = { robot: s.robot ? pick(s.robot.pose) : null, tracked: s.tracked ? pick(s.tracked.pose) : null };
  }

  /** The canvas as drawn now, as a PNG blob. */
  toBlob() {
    this.draw();
    return new Promise((resolve) => this.canvas.toBlob(resolve, 'image/png'));
  }
}
