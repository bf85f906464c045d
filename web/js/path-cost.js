// Where each point of a drawn path lies among the path's segments (result.segments, docs/result-format.md) and what
// the path has cost up to it. The result carries each segment's cost, not a running cost, so the running cost is
// the cost model's own sum (docs/planner.md#cost, core/src/kinematics/cost.cpp) taken over the waypoints: per metre
// between two waypoints, with the first one's input, Δs (length), C_reverse·Δs/Δs₀ in Ackermann reverse,
// C_steer·|φ|·Δs/Δs₀ in ackermann and lateral (Δs₀ = v_ref·Δt, one search step); at a waypoint whose input differs
// from the one before in the same mode, C_steer-change·|Δφ| (parallel: the wrapped change of its travel direction,
// which also charges a parallel arc's course turn); at the first waypoint of a segment, its switch and cusp terms
// (the segment's own `switch` and `direction_change`). At each segment's end this equals the sum of the segments'
// costs so far (tests/node/path-cost.test.mjs checks it on every preset). A trajectory sample is placed on the path
// at the same fraction of its segment as driven (of the distance, or for a spin of the time).
import { costWeights, robotSymbols } from './paper-symbols.js';

const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));
const same = (w, seg) => seg && seg.mode === w.mode && seg.direction === w.direction;

/**
 * The path segment of each waypoint (an index into result.segments). A mode switch or a cusp begins a new
 * segment at its second waypoint; the resting waypoint before a switch at the start belongs to the segment the
 * switch begins; a segment of length 0 that no waypoint shows (two switches in a row) is stepped over.
 */
export function waypointSegments(waypoints, segments) {
  const out = new Int32Array(waypoints.length);
  let j = 0;
  for (let k = 1; k < waypoints.length; k++) {
    const a = waypoints[k - 1], w = waypoints[k];
    if (a.mode !== w.mode || a.direction !== w.direction) {
      const from = same(a, segments[j]) ? j + 1 : j;
      let n = from;
      while (n < segments.length && !same(w, segments[n])) n++;
      if (n >= segments.length) { n = from; while (n < segments.length && segments[n].mode !== w.mode) n++; } // a final switch in place says +1
      if (n < segments.length) j = n;
    }
    out[k] = j;
  }
  return out;
}

/**
 * The path segment of each trajectory segment: the trajectory cuts the path at every switch and cusp (and also
 * where a parallel course turns by more than 90° or a spin changes its sense, within one path segment).
 */
export function trajectorySegments(trajectory, segments) {
  const T = trajectory.segments, out = new Int32Array(T.length);
  let j = -1;
  T.forEach((t, i) => {
    const prev = T[i - 1];
    if (i === 0 || t.switches > 0 || t.mode !== prev.mode || t.direction !== prev.direction) j += Math.max(1, t.switches);
    out[i] = Math.min(j, segments.length - 1);
  });
  return out;
}

/**
 * The cost so far at every waypoint (see the head of this file; the last is the path's cost), each waypoint's
 * segment, and what the sum charged to each segment (the travel between two waypoints to the first one's segment,
 * a change of input, a switch and a cusp to the segment they begin): each equals the segment's `cost`.
 */
export function waypointCosts(result, doc) {
  const W = result.waypoints, S = result.segments || [];
  const seg = waypointSegments(W, S);
  const w = costWeights(doc), ds = robotSymbols(doc).ds;
  const out = new Float64Array(W.length), bySegment = new Float64Array(S.length);
  let cost = 0;
  const charge = (j, c) => { cost += c; if (j < S.length) bySegment[j] += c; };
  for (let k = 0; k < W.length; k++) {
    if (k > 0) {
      const a = W[k - 1], b = W[k], step = b.s - a.s;
      let travel = step;
      if (a.mode === 'ackermann' && a.direction < 0) travel += (w.reverse * step) / ds;
      if (a.mode === 'ackermann' || a.mode === 'lateral') travel += (w.steer * Math.abs(a.steer) * step) / ds;
      charge(seg[k - 1], travel);
      if (a.mode === b.mode && (a.mode === 'ackermann' || a.mode === 'lateral')) charge(seg[k], w.steer_change * Math.abs(b.steer - a.steer));
      if (a.mode === b.mode && a.mode === 'parallel') charge(seg[k], w.steer_change * Math.abs(wrap(b.steer - a.steer)));
    }
    if (k === 0 || seg[k] !== seg[k - 1]) {
      // the segments this waypoint begins (an empty one that no waypoint shows too): their switch and cusp
      for (let j = k === 0 ? 0 : seg[k - 1] + 1; j <= seg[k]; j++) {
        const t = (S[j] && S[j].cost_terms) || {};
        charge(j, (t.switch || 0) + (t.direction_change || 0));
      }
    }
    out[k] = cost;
  }
  return { costs: out, segments: seg, bySegment };
}

const cache = new WeakMap();

/** Everything the probe needs of a result, computed once per result (and scenario weights). */
function profile(result, doc) {
  const key = JSON.stringify([costWeights(doc), robotSymbols(doc).ds]);
  const hit = cache.get(result);
  if (hit && hit.key === key) return hit;
  const { costs, segments: wseg } = waypointCosts(result, doc);
  const S = result.segments || [];
  const p = { key, costs, wseg, tseg: null, bySeg: [] };
  // per path segment: its waypoints' index range, and (with a trajectory) its samples' driven distance and times
  for (let j = 0; j < S.length; j++) p.bySeg.push({ k0: -1, k1: -1, s0: Infinity, s1: -Infinity, t0: Infinity, t1: -Infinity });
  wseg.forEach((j, k) => { const b = p.bySeg[j]; if (!b) return; if (b.k0 < 0) b.k0 = k; b.k1 = k; });
  const tr = result.trajectory;
  if (tr && tr.samples && tr.segments) {
    p.tseg = trajectorySegments(tr, S);
    tr.segments.forEach((t, i) => { const b = p.bySeg[p.tseg[i]]; if (b) { b.t0 = Math.min(b.t0, t.depart_time); b.t1 = Math.max(b.t1, t.end_time); } });
    for (const smp of tr.samples) {
      const b = p.bySeg[p.tseg[smp.segment]];
      if (b) { b.s0 = Math.min(b.s0, smp.s); b.s1 = Math.max(b.s1, smp.s); }
    }
  }
  cache.set(result, p);
  return p;
}

/** The path segment of every point of a drawn path: `source` 'trajectory' (the samples) or 'waypoints'. */
export function pointSegments(result, source, doc) {
  const p = profile(result, doc);
  if (source !== 'trajectory') return p.wseg;
  if (!p.sampleSeg) p.sampleSeg = Int32Array.from(result.trajectory.samples, (s) => p.tseg[s.segment]);
  return p.sampleSeg;
}

/** The cost so far at path arc length `s` within segment j: between its waypoints, linearly. */
function costAtS(result, p, j, s) {
  const b = p.bySeg[j], W = result.waypoints;
  if (!b || b.k0 < 0) return p.costs[W.length - 1];
  let k = b.k0;
  while (k < b.k1 && W[k + 1].s <= s) k++;
  if (k >= b.k1 || W[k + 1].s - W[k].s < 1e-12) return p.costs[k];
  const f = (s - W[k].s) / (W[k + 1].s - W[k].s);
  return p.costs[k] + (p.costs[k + 1] - p.costs[k]) * Math.min(1, Math.max(0, f));
}

/**
 * What a point of a drawn path shows: {mode, direction, segment (index into result.segments), segments (their
 * number), wheels (the four angles [rad], FL FR RL RR), s [m] (the point's own: the driven distance of a sample, the
 * arc length of a waypoint), cost (so far), t (a sample's time)}.
 */
export function pointReadout(result, doc, source, index) {
  const p = profile(result, doc), S = result.segments || [];
  if (source === 'trajectory') {
    const smp = result.trajectory.samples[index], j = p.tseg[smp.segment], b = p.bySeg[j];
    let f = 0;
    if (b && b.s1 - b.s0 > 1e-9) f = (smp.s - b.s0) / (b.s1 - b.s0);
    else if (b && b.t1 - b.t0 > 1e-9) f = (smp.t - b.t0) / (b.t1 - b.t0);
    f = Math.min(1, Math.max(0, f));
    const W = result.waypoints, s0 = b && b.k0 >= 0 ? W[b.k0].s : 0, len = S[j] ? S[j].length : 0;
    return { mode: smp.mode, direction: smp.direction, segment: j, segments: S.length, wheels: smp.wheels.map((w) => w.angle),
      s: smp.s, t: smp.t, cost: costAtS(result, p, j, s0 + f * len) };
  }
  const w = result.waypoints[index];
  return { mode: w.mode, direction: w.direction, segment: p.wseg[index], segments: S.length, wheels: w.wheels.map((x) => x.angle),
    s: w.s, t: null, cost: p.costs[index] };
}
