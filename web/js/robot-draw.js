// Draws the 4WIS robot: the body rectangle (2l × 2w), the four wheels at (±L/2, ±W/2) each at its own steering
// angle (relative to the body's +x, as the planner reports it), and optionally each wheel's speed arrow.
// Everything in world coordinates (the caller set viewport.worldTransform).

export const ROBOT_DEFAULTS = { length: 1.0, width: 0.62, wheelbase: 0.68, track: 0.52, max_steer_deg: 30,
  max_steer_rate_deg: 360, v_ref: 1.0, dt: 0.2, t_switch: 0.5, a_max: 2.0 };

export function robotOf(doc) { return { ...ROBOT_DEFAULTS, ...(doc && doc.robot) }; }

/** Wheel centres in the body frame, in the planner's order FL, FR, RL, RR (paper eq. 1). */
export function wheelOffsets(robot) {
  const L = robot.wheelbase / 2, W = robot.track / 2;
  return [[L, W], [L, -W], [-L, W], [-L, -W]];
}

/** The drawn wheel's length and width [m]. */
export function wheelSize(robot) {
  const wl = Math.min(0.22, robot.wheelbase * 0.3);
  return [wl, wl * 0.38];
}

/** The colour of a wheel's rim when the wheel stands outside the body (the collision footprint does not cover it). */
export const OUTSIDE_WHEEL = '#d97706';

/**
 * opts: color, fill (alpha of the body fill), wheels (4 × {angle, speed} or null), px (metres per CSS px),
 * arrows (speed arrows, metres per m/s), dashed, label. Each wheel is drawn where it is, also when a wheelbase or
 * track longer than the body puts it outside: then with an amber rim, as it is not inside the collision footprint.
 */
export function drawRobot(ctx, pose, robot, opts = {}) {
  const { color = '#1f77b4', fill = 0.18, wheels = null, px = 0.02, arrows = 0, dashed = false, lineWidth = 1.5 } = opts;
  const { x, y, theta } = pose;
  const hl = robot.length / 2, hw = robot.width / 2;
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(theta);
  // body
  ctx.beginPath();
  ctx.rect(-hl, -hw, 2 * hl, 2 * hw);
  if (fill > 0) {
    ctx.globalAlpha = fill;
    ctx.fillStyle = color;
    ctx.fill();
    ctx.globalAlpha = 1;
  }
  ctx.lineWidth = lineWidth * px;
  ctx.strokeStyle = color;
  if (dashed) ctx.setLineDash([4 * px, 3 * px]);
  ctx.stroke();
  ctx.setLineDash([]);
  // front marker: a chevron near the front edge
  const f = Math.min(hw, hl) * 0.45;
  ctx.beginPath();
  ctx.moveTo(hl - f * 1.1, f * 0.8);
  ctx.lineTo(hl - f * 0.25, 0);
  ctx.lineTo(hl - f * 1.1, -f * 0.8);
  ctx.stroke();
  if (wheels) {
    const offsets = wheelOffsets(robot);
    const [wl, ww] = wheelSize(robot);
    wheels.forEach((w, i) => {
      const [wx, wy] = offsets[i];
      ctx.save();
      ctx.translate(wx, wy);
      ctx.rotate(w.angle);
      ctx.fillStyle = '#222';
      ctx.beginPath();
      ctx.rect(-wl / 2, -ww / 2, wl, ww);
      ctx.fill();
      if (Math.abs(wx) > hl || Math.abs(wy) > hw) {
        ctx.strokeStyle = OUTSIDE_WHEEL;
        ctx.lineWidth = 2 * px;
        ctx.stroke();
      }
      // the axle direction tick makes the angle readable at small scales
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 1 * px;
      ctx.beginPath();
      ctx.moveTo(-wl / 2 + px, 0);
      ctx.lineTo(wl / 2 - px, 0);
      ctx.stroke();
      if (arrows && Math.abs(w.speed) > 1e-9) {
        const len = w.speed * arrows;
        arrow(ctx, 0, 0, len, 0, px, opts.arrowColor || '#e07b00', 2);
      }
      ctx.restore();
    });
  }
  ctx.restore();
}

/** An arrow from (x0, y0) to (x1, y1) in the current frame, with head size in CSS px. */
export function arrow(ctx, x0, y0, x1, y1, px, color, width = 1.5, head = 7) {
  const a = Math.atan2(y1 - y0, x1 - x0), h = head * px;
  ctx.save();
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = width * px;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - h * Math.cos(a - 0.45), y1 - h * Math.sin(a - 0.45));
  ctx.lineTo(x1 - h * Math.cos(a + 0.45), y1 - h * Math.sin(a + 0.45));
  ctx.closePath();
  ctx.fill();
  ctx.restore();
}

/** The round handle at the tip of a heading arrow: a white disc with a rim of `color`, radius in screen px. */
export function headingHandle(ctx, x, y, radiusPx, px, color) {
  ctx.beginPath();
  ctx.arc(x, y, radiusPx * px, 0, 2 * Math.PI);
  ctx.fillStyle = '#fff';
  ctx.fill();
  ctx.strokeStyle = color;
  ctx.lineWidth = 2 * px;
  ctx.stroke();
}
