// The fallback timeline, for a result without a trajectory ("trajectory": {"enabled": false}): the geometric path
// driven at constant v_ref, each waypoint at t = s / v_ref plus one pause per mode switch before it, during which
// the robot stands still and the wheels turn from the old mode's angles to the new one's (interpolated between the
// two switch waypoints, which share their pose; docs/result-format.md). No accelerations and no wheel rates: the
// path has none (its steer steps are instantaneous).
import { robotOf } from './robot-draw.js';
import { angleDiff, fractionAt, indexAt } from './timeline.js';

/** The pause shown at a switch: the robot's t_switch, at least a quarter second so it is visible. */
export function switchPause(robot) { return Math.max(robot.t_switch, 0.25); }

export function pathTimeline(waypoints, doc) {
  const robot = robotOf(doc);
  const n = waypoints.length;
  const times = new Float64Array(n);
  const dwells = [];
  const pause = switchPause(robot);
  for (let k = 1; k < n; k++) {
    const a = waypoints[k - 1], b = waypoints[k];
    if (a.mode !== b.mode) {
      times[k] = times[k - 1] + pause;
      dwells.push({ t0: times[k - 1], t1: times[k], phase: 'switch', from: a.mode, to: b.mode });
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

  /** The robot at time t; the wheels hold each waypoint's input (the input of the motion that continues from it). */
  function sampleAt(t) {
    const k = indexAt(times, t);
    const a = waypoints[k];
    const b = waypoints[Math.min(k + 1, n - 1)];
    const f = fractionAt(times, k, t);
    const common = { t, index: k, count: n, steer: b.steer, a: null, vx: null, vy: null, omega: null };
    if (b !== a && a.mode !== b.mode) {
      const wheels = a.wheels.map((w, i) => ({ angle: w.angle + angleDiff(w.angle, b.wheels[i].angle) * f, rate: null, speed: 0 }));
      const switching = { from: a.mode, to: b.mode, f };
      return { ...common, x: a.x, y: a.y, theta: a.theta, mode: b.mode, direction: b.direction, phase: 'switch', s: a.s, v: 0,
        wheels, switching, dwell: { phase: 'switch', ...switching } };
    }
    const end = k === n - 1 && n > 1;
    return {
      ...common,
      x: a.x + (b.x - a.x) * f, y: a.y + (b.y - a.y) * f, theta: a.theta + angleDiff(a.theta, b.theta) * f,
      mode: a.mode, direction: a.direction, steer: a.steer, phase: 'drive', s: a.s + (b.s - a.s) * f,
      v: end || a.mode === 'spin' ? 0 : a.direction * robot.v_ref,
      wheels: a.wheels.map((w) => ({ angle: w.angle, rate: null, speed: end ? 0 : w.speed })),
      switching: null, dwell: null,
    };
  }

  return { kind: 'path', duration: n ? times[n - 1] : 0, times, waypoints, dwells, bands, limits: null, sampleAt };
}
