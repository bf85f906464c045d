// The robot of the animation, enlarged and in its own frame (front to the right): each wheel at its steering
// angle with its speed arrow and its angle in degrees, the body coloured by mode, and what it is doing at rest.
import { DEG, MODE_COLORS, WHEEL_NAMES } from './config.js';
import { drawRobot, robotOf, wheelOffsets } from './robot-draw.js';
import { Viewport } from './viewport.js';

export class WheelView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.vp = new Viewport(canvas);
    this.last = null;
    new ResizeObserver(() => { if (this.vp.resize() && this.last) this.draw(...this.last); }).observe(canvas);
  }

  /** sample: a timeline's sampleAt(t) (timeline.js), or null; doc: the scenario (robot). */
  draw(sample, doc) {
    this.last = [sample, doc];
    const vp = this.vp, ctx = this.ctx;
    vp.resize();
    vp.screenTransform(ctx);
    ctx.clearRect(0, 0, vp.width, vp.height);
    if (!sample) return;
    const robot = robotOf(doc);
    const hx = robot.length / 2 + 0.42, hy = robot.width / 2 + 0.2;
    vp.fit(-hx, -hy, hx, hy, 4);
    vp.worldTransform(ctx);
    const color = MODE_COLORS[sample.switching ? sample.switching.to : sample.mode];
    drawRobot(ctx, { x: 0, y: 0, theta: 0 }, robot, { color, fill: 0.16, wheels: sample.wheels, px: vp.px(1), lineWidth: 2,
      arrows: 0.3, arrowColor: '#e07b00' });
    vp.screenTransform(ctx);
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    wheelOffsets(robot).forEach(([wx, wy], i) => {
      const [sx, sy] = vp.toScreen(wx, wy);
      const dx = wx > 0 ? 1 : -1;
      ctx.textAlign = dx > 0 ? 'left' : 'right';
      const x = sx + dx * 0.2 * vp.scale, y = sy + (wy > 0 ? -10 : 10);
      ctx.fillStyle = '#374151';
      ctx.fillText(`${WHEEL_NAMES[i]} ${(sample.wheels[i].angle / DEG).toFixed(1)}°`, x, y);
    });
    if (sample.dwell) {
      // at rest: say so, and how far through the dwell (the wheels turn at their max rate, then wait for t_switch)
      ctx.textAlign = 'center';
      ctx.fillStyle = '#111';
      ctx.font = '600 11px system-ui, sans-serif';
      const what = sample.dwell.phase === 'switch' ? 'switching mode at rest' : 'at rest, turning the wheels';
      ctx.fillText(`${what} (${Math.round(sample.dwell.f * 100)} %)`, vp.width / 2, vp.height - 8);
    }
  }
}
