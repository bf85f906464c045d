// What the two timelines (trajectory-timeline.js: the planner's drivable trajectory; path-timeline.js: the
// geometric path at v_ref, the fallback when a result has no trajectory) share: angle arithmetic, the search for
// the sample before a time, and the shape they both answer with.
//
// A timeline is {kind: 'trajectory' | 'path', duration [s], bands: [{mode, t0, t1}], dwells: [{t0, t1, phase:
// 'switch' | 'steer', from, to}] (the robot at rest: switching mode, or turning its wheels without a switch),
// limits: {v_max, a_max, max_steer_rate} | null, times: Float64Array, sampleAt(t)}. sampleAt(t) returns a sample
// {t, x, y, theta, mode, direction, phase: 'drive' | 'switch' | 'steer', s, v, a, vx, vy, omega, wheels: 4 ×
// {angle, rate, speed}, switching: {from, to, f} | null, index, count, ...}; a value the source does not give
// (rates and acceleration of a path) is null.

const TWO_PI = 2 * Math.PI;

/** The shortest signed angle from a to b, in [−π, π]. */
export function angleDiff(a, b) {
  let d = (b - a) % TWO_PI;
  if (d > Math.PI) d -= TWO_PI;
  if (d < -Math.PI) d += TWO_PI;
  return d;
}

/** An angle in (−π, π], as the planner reports wheel angles. */
export function wrapAngle(a) {
  const w = a - TWO_PI * Math.floor((a + Math.PI) / TWO_PI);
  return w === -Math.PI ? Math.PI : w;
}

/**
 * How far a wheel turned from angle a to angle b in dt seconds, given its rates at both ends: the short way, unless
 * the rates say it turned further (a sample period long enough for more than half a turn between samples).
 */
export function wheelTurn(a, b, rateA, rateB, dt) {
  const d = angleDiff(a, b);
  const expected = ((rateA + rateB) / 2) * dt;
  return d + TWO_PI * Math.round((expected - d) / TWO_PI);
}

/** The index k with times[k] ≤ t < times[k + 1] (clamped to the ends). */
export function indexAt(times, t) {
  let lo = 0, hi = times.length - 1;
  if (hi <= 0 || t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/** The fraction of the way from times[k] to times[k + 1] that t is, in [0, 1]. */
export function fractionAt(times, k, t) {
  const span = k + 1 < times.length ? times[k + 1] - times[k] : 0;
  return span > 0 ? Math.min(1, Math.max(0, (t - times[k]) / span)) : 0;
}

export const lerp = (a, b, f) => a + (b - a) * f;

/**
 * The speed the limits v_max and a_max bound: the centre's signed speed v, and in spin (where v is 0) the wheels'
 * rim speed, signed as the yaw rate.
 */
export function drivenSpeed(sample) {
  if (sample.mode !== 'spin') return sample.v;
  const rim = Math.max(...sample.wheels.map((w) => Math.abs(w.speed)));
  return (sample.omega || 0) < 0 ? -rim : rim;
}
