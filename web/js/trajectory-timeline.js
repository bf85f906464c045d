// The planner's trajectory (result.trajectory, docs/web.md "Timing of the animation") as the animation's timeline:
// its own time in seconds, from t = 0 to execution_time. Between two neighbouring samples the pose, the speeds and
// the wheel angles and rates are interpolated linearly (angles the short way: timeline.js wheelTurn); the samples stand at every phase
// boundary, so at rest (a dwell: switching mode, or turning the wheels without a switch) both ends have the same
// pose and zero speed, and the robot stands still without a special case.
import { MODE_COLORS } from './config.js';
import { angleDiff, fractionAt, indexAt, lerp, wheelTurn, wrapAngle } from './timeline.js';

/** The dwells: each run of at-rest samples (phase switch or steer) as {t0, t1, phase, from, to, segment}. */
function dwellsOf(samples, segments) {
  const dwells = [];
  for (let i = 0; i < samples.length; i++) {
    if (samples[i].phase === 'drive') continue;
    let j = i;
    while (j + 1 < samples.length && samples[j + 1].phase === samples[i].phase && samples[j + 1].segment === samples[i].segment) j++;
    // The departure's sample ends the dwell: labelled drive when it has not moved yet (v = 0), else the last
    // at-rest sample is the departure itself (the boundary sample takes the phase it ends, as in raw steer stops).
    const next = samples[j + 1];
    const end = next && next.v === 0 && next.x === samples[j].x && next.y === samples[j].y ? j + 1 : j;
    const seg = segments[samples[i].segment] || {};
    const switching = samples[i].phase === 'switch';
    dwells.push({ t0: samples[i].t, t1: samples[end].t, first: i, last: end, phase: samples[i].phase, segment: samples[i].segment,
      from: switching ? seg.mode_before : samples[i].mode, to: samples[i].mode });
    i = j;
  }
  return dwells;
}

/** The mode bands: each segment from the start of its dwell to its end, neighbours of one mode merged. */
function bandsOf(segments) {
  const bands = [];
  for (const seg of segments) {
    const last = bands[bands.length - 1];
    if (last && last.mode === seg.mode) last.t1 = seg.end_time;
    else bands.push({ mode: seg.mode, t0: seg.start_time, t1: seg.end_time });
  }
  return bands;
}

/** The switch and cusp markers of the path drawn from the samples: where each segment starts. */
export function trajectoryMarkers(trajectory) {
  const out = [];
  trajectory.segments.forEach((seg, i) => {
    const prev = trajectory.segments[i - 1];
    if (seg.switches > 0) out.push({ kind: 'switch', x: seg.start.x, y: seg.start.y, color: MODE_COLORS[seg.mode] });
    else if (prev && prev.direction !== seg.direction && !seg.in_place) out.push({ kind: 'cusp', x: seg.start.x, y: seg.start.y, color: MODE_COLORS[seg.mode] });
  });
  return out;
}

export function trajectoryTimeline(trajectory) {
  const { samples, segments } = trajectory;
  const n = samples.length;
  const times = Float64Array.from(samples, (s) => s.t);
  const dwells = dwellsOf(samples, segments);
  // which dwell holds the interval from sample k to k + 1 (−1: driving)
  const dwellOf = new Int32Array(n).fill(-1);
  dwells.forEach((d, i) => { for (let k = d.first; k < d.last; k++) dwellOf[k] = i; });
  const duration = n ? times[n - 1] : 0;

  function sampleAt(t) {
    const k = indexAt(times, t);
    const A = samples[k], B = samples[Math.min(k + 1, n - 1)];
    const f = fractionAt(times, k, t);
    const dt = times[Math.min(k + 1, n - 1)] - times[k];
    // at the very end the robot is where the last interval left it (a final switch in place: still switching)
    const d = dwells[dwellOf[k === n - 1 && k > 0 ? k - 1 : k]] || null;
    const phase = d ? d.phase : 'drive';
    const wheels = A.wheels.map((w, i) => {
      const b = B.wheels[i];
      return { angle: wrapAngle(w.angle + wheelTurn(w.angle, b.angle, w.rate, b.rate, dt) * f), rate: lerp(w.rate, b.rate, f),
        speed: lerp(w.speed, b.speed, f) };
    });
    const progress = d && d.t1 > d.t0 ? Math.min(1, Math.max(0, (t - d.t0) / (d.t1 - d.t0))) : 1;
    return {
      t, x: lerp(A.x, B.x, f), y: lerp(A.y, B.y, f), theta: A.theta + angleDiff(A.theta, B.theta) * f,
      mode: A.mode, direction: A.direction, phase, segment: A.segment, s: lerp(A.s, B.s, f),
      v: lerp(A.v, B.v, f), a: lerp(A.a, B.a, f), vx: lerp(A.vx, B.vx, f), vy: lerp(A.vy, B.vy, f), omega: lerp(A.omega, B.omega, f),
      wheels,
      dwell: d ? { phase: d.phase, from: d.from, to: d.to, f: progress } : null,
      switching: d && d.phase === 'switch' ? { from: d.from, to: d.to, f: progress } : null,
      index: k, count: n,
    };
  }

  return { kind: 'trajectory', duration, times, samples, segments, dwells, bands: bandsOf(segments),
    limits: trajectory.limits, metrics: trajectory.metrics, sampleAt };
}
