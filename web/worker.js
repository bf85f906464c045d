// The only place the page reaches the planner: a classic Web Worker holding one instance of the WebAssembly module
// (web/wasm/quadsteer.{js,wasm}, docs/js-api.md). Message protocol (docs/web.md#worker-protocol):
//   worker → page, once: {type: 'ready', version} or {type: 'fatal', message}
//   page → worker:       {id, op, args: [...]}
//   worker → page:       {id, ok: true, result, ms, world?} | {id, ok: false, error: {message}}
// ops: version · validate(text) · plan({text, overrides, trace}) · track({text, overrides, tracking, raw})
//      · curve(mode, from, to, robotText) · wheelStates(mode, v, phi, robotText)
// plan validates first and answers {invalid: true, errors, warnings} for a scenario with errors (no throw), so
// the page can put each message next to its field. It keeps one Planner (createPlanner) per world — the scenario
// without its start and goal, plus the overrides — and while only the start or the goal changes (dragging them)
// plans in that world again (world: 'reused' in the answer; 'built' after a new world). Its result is given the
// shape of plan()'s, which the page draws (waypoint objects, waypointArray). track re-plans a scenario the page has
// planned, in that world, and drives it with the simulated robot (planner.track): {success, reason, tracking}. The
// worker answers one request at a time, in order. Cancelling: on a cross-origin isolated page the first message is
// {type: 'cancel-flag', flag} (an Int32Array over a SharedArrayBuffer); every request whose id is at most the
// flag's value is cancelled — plan and track poll it through the planner's cancel check, and one not yet started
// is not started — and answers {id, ok: false, cancelled: true, error: {message: 'cancelled'}}. Without the flag
// a long plan is cancelled by terminating the worker (worker-client.js starts a fresh one).
'use strict';
importScripts('wasm/quadsteer.js');

const modulePromise = createQuadsteer({ locateFile: (f) => 'wasm/' + f });

// ---- plans in a kept world ----------------------------------------------------------------------------------

/** The Planner of the last world planned in: {key, planner}. */
let kept = null;

/** The shared cancel flag (null: none) and the id of the request running now. */
let cancelFlag = null, runningId = 0;
const cancelled = (id) => cancelFlag !== null && Atomics.load(cancelFlag, 0) >= id;
/** The planner's cancel check for the request running now (undefined without the flag: never cancelled). */
function cancelCheck() {
  if (cancelFlag === null) return undefined;
  const id = runningId;
  return () => cancelled(id);
}
class Cancelled extends Error {}

/** An answer with more in the message than the result: {id, ok, result, ms, ...extra}. */
class Answer {
  constructor(result, extra) { this.result = result; this.extra = extra; }
}

/** What a Planner is built from: everything but the start and the goal, and the overrides. */
function worldKey(doc, overrides) {
  const { start, goal, ...world } = doc;
  return JSON.stringify(world) + '\n' + JSON.stringify(overrides === undefined ? null : overrides);
}

/**
 * A Planner result in the shape of plan()'s (docs/js-api.md): the page reads waypoint and sample objects. The search's
 * nodes, tens of thousands with the search tree on, stay columns (web/js/search-nodes.js).
 */
function planShape(qs, r) {
  const modes = qs.modeNames, phases = qs.phaseNames;
  const out = {};
  for (const key of Object.keys(r)) {
    const value = r[key];
    if (key === 'warnings') continue;
    if (key === 'waypoints') {
      const { count, pose, mode, direction, steer, s, wheelAngle, wheelSpeed } = value;
      const waypoints = new Array(count);
      for (let i = 0; i < count; i++) {
        const wheels = new Array(4);
        for (let k = 0; k < 4; k++) wheels[k] = { angle: wheelAngle[4 * i + k], speed: wheelSpeed[4 * i + k] };
        waypoints[i] = { direction: direction[i], mode: modes[mode[i]], s: s[i], steer: steer[i], theta: pose[3 * i + 2],
          wheels, x: pose[3 * i], y: pose[3 * i + 1] };
      }
      out.waypoints = waypoints;
    } else if (key === 'trace' || key === 'trace_generated') {
      out[key] = { ...value, modes }; // moved to the page as they are: columns (web/js/search-nodes.js)
    } else if (key === 'trajectory') {
      const x = value.samples;
      const samples = new Array(x.count);
      for (let i = 0; i < x.count; i++) {
        const wheels = new Array(4);
        for (let k = 0; k < 4; k++) {
          wheels[k] = { angle: x.wheelAngle[4 * i + k], rate: x.wheelRate[4 * i + k], speed: x.wheelSpeed[4 * i + k] };
        }
        samples[i] = { a: x.a[i], direction: x.direction[i], mode: modes[x.mode[i]], omega: x.omega[i],
          phase: phases[x.phase[i]], s: x.s[i], segment: x.segment[i], t: x.t[i], theta: x.pose[3 * i + 2], v: x.v[i],
          vx: x.vx[i], vy: x.vy[i], wheels, x: x.pose[3 * i], y: x.pose[3 * i + 1] };
      }
      out.trajectory = { ...value, samples };
    } else {
      out[key] = value;
    }
  }
  out.waypointArray = r.waypoints.pose;  // plan()'s: the poses, stride 3 (a copy of its own: transferable)
  out.warnings = r.warnings;
  return out;
}

/** The buffers an answer moves to the page instead of copying: the waypoint poses and the search's node columns. */
function transferable(result) {
  const buffers = new Set();
  if (result && result.waypointArray) buffers.add(result.waypointArray.buffer);
  for (const nodes of [result && result.trace, result && result.trace_generated]) {
    if (!nodes) continue;
    for (const column of Object.values(nodes)) if (ArrayBuffer.isView(column)) buffers.add(column.buffer);
  }
  return [...buffers];
}

/**
 * The kept Planner of this world ({planner, world: 'built' | 'reused'}), building it (and dropping the one before)
 * when the key differs or `rebuild` says so.
 */
function plannerFor(qs, key, text, overrides, rebuild = false) {
  if (!rebuild && key !== null && kept && kept.key === key) return { planner: kept.planner, world: 'reused' };
  if (kept) {
    kept.planner.dispose();
    kept = null;
  }
  const planner = qs.createPlanner(text, overrides);  // throws as plan() does
  kept = { key, planner };
  return { planner, world: 'built' };
}

/**
 * Tracks the plan of a scenario the page has planned (so valid): planner.track in the kept world, the same plan
 * again and its trajectory driven by the simulated robot. Only the run goes back (the page has the plan).
 */
function track(qs, { text, overrides, tracking, raw }) {
  const doc = JSON.parse(text);
  const { planner, world } = plannerFor(qs, worldKey(doc, overrides), text, overrides);
  const r = planner.track({ start: doc.start, goal: doc.goal, tracking, raw: !!raw, cancel: cancelCheck() });
  if (r.reason === 'cancelled') throw new Cancelled();
  return new Answer({ success: r.success, reason: r.reason, tracking: r.tracking || null }, { world });
}

function plan(qs, { text, overrides, trace }) {
  let doc = null;
  try {
    doc = JSON.parse(text);
  } catch (e) {
    // the module's validation says where
  }
  const key = doc !== null && typeof doc === 'object' && !Array.isArray(doc) ? worldKey(doc, overrides) : null;
  const invalid = () => {
    const report = qs.validateScenario(text);
    return report.ok ? null : { invalid: true, errors: report.errors, warnings: report.warnings };
  };
  // as plan(): the trajectory unless the scenario turns it off
  const request = { trace: !!trace, trajectory: !(doc && doc.trajectory && doc.trajectory.enabled === false), cancel: cancelCheck() };
  const answer = (result, world) => {
    if (result.reason === 'cancelled') throw new Cancelled();
    return new Answer(planShape(qs, result), { world });
  };
  if (key !== null && kept && kept.key === key) {
    // The same world: only the start or the goal can have changed, and the Planner reads them as the scenario
    // reader does. A request it refuses, or one outside the map (an error in a scenario file, out_of_map for a
    // Planner), is validated as a whole scenario, so that the page shows the field's message as before.
    let result = null;
    try {
      result = kept.planner.plan({ ...request, start: doc.start, goal: doc.goal });
    } catch (e) {
      // reported below
    }
    if (result && result.reason !== 'out_of_map') return answer(result, 'reused');
    const refused = invalid();
    if (refused) return refused;
    if (result) return answer(result, 'reused');
  } else {
    const refused = invalid();
    if (refused) return refused;
  }
  const { planner } = plannerFor(qs, key, text, overrides, true);
  if (cancelled(runningId)) throw new Cancelled(); // cancelled while its world was built
  return answer(planner.plan(request), 'built');
}

const OPS = {
  version: (qs) => qs.version(),
  validate: (qs, text) => qs.validateScenario(text),
  plan,
  track,
  curve: (qs, mode, from, to, robotText) => (robotText ? qs.curve(mode, from, to, robotText) : qs.curve(mode, from, to)),
  wheelStates: (qs, mode, v, phi, robotText) =>
    robotText ? qs.wheelStates(mode, v, phi, robotText) : qs.wheelStates(mode, v, phi),
};

modulePromise.then(
  (qs) => postMessage({ type: 'ready', version: qs.version() }),
  (e) => postMessage({ type: 'fatal', message: String((e && e.message) || e) }),
);

self.onmessage = async (event) => {
  if (event.data.type === 'cancel-flag') { cancelFlag = event.data.flag; return; }
  const { id, op, args = [] } = event.data;
  let qs;
  try {
    qs = await modulePromise;
  } catch (e) {
    postMessage({ id, ok: false, error: { message: 'the planner module failed to load: ' + ((e && e.message) || e) } });
    return;
  }
  const fn = OPS[op];
  if (!fn) {
    postMessage({ id, ok: false, error: { message: `unknown op "${op}"` } });
    return;
  }
  const t0 = performance.now();
  runningId = id;
  try {
    if (cancelled(id)) throw new Cancelled(); // cancelled while it waited
    const answer = fn(qs, ...args);
    const { result, extra } = answer instanceof Answer ? answer : { result: answer, extra: {} };
    const ms = performance.now() - t0;
    const transfer = transferable(result);
    postMessage({ id, ok: true, result, ms, ...extra }, transfer);
  } catch (e) {
    if (e instanceof Cancelled) postMessage({ id, ok: false, cancelled: true, error: { message: 'cancelled' } });
    else postMessage({ id, ok: false, error: { message: String((e && e.message) || e) } });
  }
};
