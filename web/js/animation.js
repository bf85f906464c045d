// Playback of a planned path in time: each waypoint gets a time t = s / v_ref plus one pause per mode switch
// before it, during which the robot stands still and the wheels turn from the old mode's angles to the new
// one's (interpolated between the two switch waypoints, which share their pose; docs/result-format.md).
import { robotOf } from './robot-draw.js';

/** The shortest signed angle from a to b. */
export function angleDiff(a, b) {
  let d = (b - a) % (2 * Math.PI);
  if (d > Math.PI) d -= 2 * Math.PI;
  if (d < -Math.PI) d += 2 * Math.PI;
  return d;
}

/** The pause shown at a switch: the robot's t_switch, at least a quarter second so it is visible. */
export function switchPause(robot) { return Math.max(robot.t_switch, 0.25); }

/** times[i] per waypoint, the switch pauses and the mode bands. */
export function buildTimeline(waypoints, doc) {
  const robot = robotOf(doc);
  const n = waypoints.length;
  const times = new Float64Array(n);
  const pauses = [];
  const pause = switchPause(robot);
  for (let k = 1; k < n; k++) {
    const a = waypoints[k - 1], b = waypoints[k];
    if (a.mode !== b.mode) {
      times[k] = times[k - 1] + pause;
      pauses.push({ k: k - 1, t0: times[k - 1], t1: times[k], from: a.mode, to: b.mode });
    } else {
      times[k] = times[k - 1] + Math.max(0, b.s - a.s) / robot.v_ref;
    }
  }
  const bands = [];
  for (let k = 0; k < n; k++) {
    const m = waypoints[k].mode;
    const last = bands[bands.length - 1];
    if (last && last.mode === m) last.t1 = times[k];
    else {
      if (last) last.t1 = times[k];
      bands.push({ mode: m, t0: times[k], t1: times[k] });
    }
  }
  return { times, pauses, bands, duration: n ? times[n - 1] : 0 };
}

/** The index k with times[k] ≤ t < times[k + 1] (clamped). */
export function indexAt(times, t) {
  let lo = 0, hi = times.length - 1;
  if (hi <= 0 || t <= 0) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/**
 * The robot at time t: pose (interpolated), mode, direction, steer, wheels (4 × {angle, speed}), k (the waypoint
 * before), switching ({from, to, f}) while re-orienting at a switch.
 */
export function sampleAt(waypoints, timeline, t) {
  const { times } = timeline;
  const k = indexAt(times, t);
  const a = waypoints[k];
  const b = waypoints[Math.min(k + 1, waypoints.length - 1)];
  const span = times[Math.min(k + 1, times.length - 1)] - times[k];
  const f = span > 0 ? Math.min(1, Math.max(0, (t - times[k]) / span)) : 0;
  if (b !== a && a.mode !== b.mode) {
    const wheels = a.wheels.map((w, i) => ({ angle: w.angle + angleDiff(w.angle, b.wheels[i].angle) * f, speed: 0 }));
    return { x: a.x, y: a.y, theta: a.theta, mode: f < 0.5 ? a.mode : b.mode, direction: b.direction, steer: b.steer,
      s: a.s, wheels, k, switching: { from: a.mode, to: b.mode, f } };
  }
  return {
    x: a.x + (b.x - a.x) * f,
    y: a.y + (b.y - a.y) * f,
    theta: a.theta + angleDiff(a.theta, b.theta) * f,
    mode: a.mode, direction: a.direction, steer: a.steer,
    s: a.s + (b.s - a.s) * f,
    wheels: k === waypoints.length - 1 && waypoints.length > 1 ? a.wheels.map((w) => ({ angle: w.angle, speed: 0 })) : a.wheels,
    k, switching: null,
  };
}

/** Play, pause, speed and seek over [0, duration]; calls onFrame(t) whenever t changes. */
export class Player {
  constructor(onFrame) {
    this.onFrame = onFrame;
    this.t = 0;
    this.duration = 0;
    this.speed = 1;
    this.playing = false;
    this.raf = 0;
    this.last = 0;
    this.tick = this.tick.bind(this);
  }

  setDuration(d) { this.duration = d; if (this.t > d) this.seek(d); }

  play() {
    if (this.duration <= 0) return;
    if (this.t >= this.duration) this.t = 0;
    this.playing = true;
    this.last = performance.now();
    cancelAnimationFrame(this.raf);
    this.raf = requestAnimationFrame(this.tick);
    this.onFrame(this.t);
  }

  pause() { this.playing = false; cancelAnimationFrame(this.raf); this.onFrame(this.t); }
  toggle() { if (this.playing) this.pause(); else this.play(); }

  seek(t) {
    this.t = Math.max(0, Math.min(this.duration, t));
    this.onFrame(this.t);
  }

  tick(now) {
    if (!this.playing) return;
    const dt = Math.min(0.1, (now - this.last) / 1000);
    this.last = now;
    this.t = Math.min(this.duration, this.t + dt * this.speed);
    if (this.t >= this.duration) this.playing = false;
    this.onFrame(this.t);
    if (this.playing) this.raf = requestAnimationFrame(this.tick);
  }
}
