// The robot of the animation, enlarged and in its own frame (front to the right): each wheel at its steering
// angle with its speed arrow, named as the paper numbers it (φ₁ FL … φ₄ RR) with its angle in degrees, the
// wheelbase L and the track W dimensioned, the body coloured by mode, and what it is doing at rest.
import { DEG, MODE_COLORS, fixed } from './config.js';
import { drawRobot, robotOf, wheelOffsets, wheelSize } from './robot-draw.js';
import { LABEL_FONT, drawDimensions, drawWheelLabels, wheelName } from './robot-labels.js';
import { Viewport } from './viewport.js';

const DIM_TOP = 20; // the band above the robot for the L dimension [CSS px]
const DIM_LEFT = 18; // the band left of it for the W dimension, between the robot and the rear wheels' labels
const ROW = 16; // a row of wheel labels above or below the robot, in a narrow card [CSS px]

export class WheelView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.vp = new Viewport(canvas);
    this.last = null;
    new ResizeObserver(() => { if (this.vp.resize() && this.last) this.draw(...this.last); }).observe(canvas);
  }

  /**
   * sample: a timeline's sampleAt(t) (timeline.js), or null; doc: the scenario (robot). The view fits the body, the
   * wheels where they are (outside the body too), the speed arrows of the fastest wheel speed the robot can reach
   * (speedBound) and the angle labels, so that nothing is cut off; `canvas.drawn` says where they went (CSS px).
   * opts.color: the body's colour instead of the mode's (a drawing of no mode in particular).
   */
  draw(sample, doc, opts = {}) {
    this.last = [sample, doc, opts];
    const vp = this.vp, ctx = this.ctx;
    vp.resize();
    vp.screenTransform(ctx);
    ctx.clearRect(0, 0, vp.width, vp.height);
    this.canvas.drawn = null;
    if (!sample) return;
    const robot = robotOf(doc);
    const offsets = wheelOffsets(robot);
    const [wl] = wheelSize(robot);
    // the arrows reach at most `reach` metres from a wheel's centre, in any direction: the fastest wheel speed
    // possible (or shown) maps to it
    const reach = 0.36 * Math.max(robot.length, robot.width);
    const fastest = Math.max(speedBound(robot, doc), ...sample.wheels.map((w) => Math.abs(w.speed)));
    const perSpeed = Math.min(0.3, reach / fastest); // metres of arrow per m/s
    const ex = Math.max(robot.length / 2, robot.wheelbase / 2 + Math.max(wl / 2, reach));
    const ey = Math.max(robot.width / 2, robot.track / 2 + Math.max(wl / 2, reach));
    ctx.font = LABEL_FONT;
    const labels = sample.wheels.map((w, i) => `${wheelName(i)} ${fixed(w.angle / DEG, 1)}°`);
    const labelW = Math.max(ctx.measureText('φ₄ RR -180.0°').width, ...labels.map((t) => ctx.measureText(t).width)) + 4;
    const bottom = 16; // the line under the robot at rest
    // the labels beside the robot, or — in a card too narrow for that, where rows draw it larger — in a row above it
    // and one below (at 1024 px wide text on both sides left the robot 19 px long)
    const beside = Math.min((vp.width - 2 * labelW - DIM_LEFT - 8) / (2 * ex), (vp.height - DIM_TOP - bottom - 8) / (2 * ey));
    const rowsFit = 2 * labelW + 6 <= vp.width - DIM_LEFT;
    const stacked = rowsFit ? Math.min((vp.width - DIM_LEFT - 8) / (2 * ex), (vp.height - DIM_TOP - 2 * ROW - bottom - 8) / (2 * ey)) : 0;
    const rows = stacked > beside;
    vp.scale = Math.max(1e-3, rows ? stacked : beside);
    vp.ox = (vp.width + DIM_LEFT) / 2;
    vp.oy = DIM_TOP + (vp.height - DIM_TOP - bottom) / 2;
    vp.worldTransform(ctx);
    const color = opts.color || MODE_COLORS[sample.switching ? sample.switching.to : sample.mode];
    drawRobot(ctx, { x: 0, y: 0, theta: 0 }, robot, { color, fill: 0.16, wheels: sample.wheels, px: vp.px(1), lineWidth: 2,
      arrows: perSpeed, arrowColor: '#e07b00' });
    vp.screenTransform(ctx);
    const drawn = { t: sample.t, width: vp.width, height: vp.height, scale: vp.scale, perSpeed, wheels: [], arrows: [], labels: [],
      robot: { length: robot.length, width: robot.width, wheelbase: robot.wheelbase, track: robot.track } };
    // L above the drawing's reach, W left of it: the arrows and labels never run into them
    drawn.dimensions = drawDimensions(ctx, vp, robot, { lineY: DIM_TOP / 2, lineX: vp.ox - ex * vp.scale - DIM_LEFT / 2 - 1 });
    offsets.forEach(([wx, wy], i) => {
      const [sx, sy] = vp.toScreen(wx, wy);
      const w = sample.wheels[i];
      const [tx, ty] = vp.toScreen(wx + w.speed * perSpeed * Math.cos(w.angle), wy + w.speed * perSpeed * Math.sin(w.angle));
      drawn.wheels.push({ x: sx, y: sy });
      drawn.arrows.push({ x0: sx, y0: sy, x1: tx, y1: ty });
    });
    // the angle beside its wheel, outside the arrows' reach: front wheels on the right, rear ones on the left
    drawn.labels = drawWheelLabels(ctx, vp, robot, labels, ex, { leftGap: DIM_LEFT, rows, halfY: ey });
    drawn.labelLayout = rows ? 'rows' : 'beside';
    if (sample.dwell) {
      // at rest: say so, and how far through the dwell (the wheels turn at their max rate, then wait for t_switch)
      ctx.textAlign = 'center';
      ctx.fillStyle = '#111';
      ctx.font = '600 11px system-ui, sans-serif';
      const what = sample.dwell.phase === 'switch' ? 'switching mode at rest' : 'at rest, turning the wheels';
      ctx.fillText(`${what} (${Math.round(sample.dwell.f * 100)} %)`, vp.width / 2, vp.height - 8);
    }
    this.canvas.drawn = drawn;
  }
}

/**
 * The fastest any wheel can roll: the body's speed limit (the trajectory's v_max, else v_ref) times
 * 1 + κmax·r, r the wheels' distance from the centre and κmax = 2·tan φmax / min(L, W) the sharpest curvature
 * (ackermann and lateral); in parallel every wheel rolls at v, and in spin at the rim speed, which v_max bounds.
 */
export function speedBound(robot, doc) {
  const tr = (doc && doc.trajectory) || {};
  const v = typeof tr.v_max === 'number' ? tr.v_max : robot.v_ref;
  const kappa = (2 * Math.tan((robot.max_steer_deg * Math.PI) / 180)) / Math.min(robot.wheelbase, robot.track);
  return v * (1 + kappa * Math.hypot(robot.wheelbase / 2, robot.track / 2));
}
