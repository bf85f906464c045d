// createPlanner(): a Planner keeps its world between plans (docs/js-api.md#createplannerjsontext-overrides-options).
// Its results are plan()'s, number for number: converted here to plan()'s shape (waypoint objects instead of the
// typed arrays), every result must equal plan()'s of the same scenario — with the request's start and goal written
// into the scenario — key for key and in the same key order, except the wall times. Also: the world is built once
// (memoryStats().worldBuilds), dispose(), bad requests, and no memory growth over many plans and planners.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { test } from 'node:test';

import { qs, readText, root, scenarioFiles, smallScenario } from './helpers.mjs';

// ---- plan()'s shape from a Planner result -------------------------------------------------------------------

const wheelsAt = (angle, speed, i) =>
  [0, 1, 2, 3].map((k) => ({ angle: angle[4 * i + k], speed: speed[4 * i + k] }));

function waypointObjects(w) {
  const out = [];
  for (let i = 0; i < w.count; i++) {
    out.push({ direction: w.direction[i], mode: qs.modeNames[w.mode[i]], s: w.s[i], steer: w.steer[i],
      theta: w.pose[3 * i + 2], wheels: wheelsAt(w.wheelAngle, w.wheelSpeed, i), x: w.pose[3 * i], y: w.pose[3 * i + 1] });
  }
  return out;
}

function sampleObjects(x) {
  const out = [];
  for (let i = 0; i < x.count; i++) {
    const wheels = [0, 1, 2, 3].map((k) => ({ angle: x.wheelAngle[4 * i + k], rate: x.wheelRate[4 * i + k],
      speed: x.wheelSpeed[4 * i + k] }));
    out.push({ a: x.a[i], direction: x.direction[i], mode: qs.modeNames[x.mode[i]], omega: x.omega[i],
      phase: qs.phaseNames[x.phase[i]], s: x.s[i], segment: x.segment[i], t: x.t[i], theta: x.pose[3 * i + 2],
      v: x.v[i], vx: x.vx[i], vy: x.vy[i], wheels, x: x.pose[3 * i], y: x.pose[3 * i + 1] });
  }
  return out;
}

function traceObjects(t) {
  const out = [];
  for (let i = 0; i < t.count; i++) {
    out.push({ mode: qs.modeNames[t.mode[i]], parent: t.parent[i], theta: t.pose[3 * i + 2], x: t.pose[3 * i],
      y: t.pose[3 * i + 1] });
  }
  return out;
}

function generatedObjects(t) {
  const out = [];
  for (let i = 0; i < t.count; i++) {
    out.push({ by: t.by[i], expanded: t.expanded[i], left: t.left[i], mode: qs.modeNames[t.mode[i]],
      theta: t.pose[3 * i + 2], x: t.pose[3 * i], y: t.pose[3 * i + 1] });
  }
  return out;
}

/** The Planner result as plan() returns it (same keys in the same order). */
function planShape(r) {
  const out = {};
  for (const [key, value] of Object.entries(r)) {
    if (key === 'warnings') continue;
    if (key === 'waypoints') out.waypoints = waypointObjects(value);
    else if (key === 'trace') out.trace = traceObjects(value);
    else if (key === 'trace_generated') out.trace_generated = generatedObjects(value);
    else if (key === 'trajectory') out.trajectory = { ...value, samples: sampleObjects(value.samples) };
    else out[key] = value;
  }
  out.waypointArray = r.waypoints.pose;
  out.warnings = r.warnings;
  return out;
}

/** Wall times are measurements, not results: the one thing allowed to differ. */
function withoutTimes(r) {
  const c = structuredClone(r);
  delete c.metrics.time_ms;
  if (c.refinement) delete c.refinement.time_ms;
  if (c.trajectory) delete c.trajectory.metrics.time_ms;
  return c;
}

/** Equal number for number (Object.is: −0 ≠ 0) and key for key, in the same key order. */
function assertSameResult(actual, expected, where) {
  const a = withoutTimes(planShape(actual)), e = withoutTimes(expected);
  assert.deepStrictEqual(a, e, where);
  assert.equal(JSON.stringify(a), JSON.stringify(e), `${where}: the same keys in the same order`);
}

const withoutTrajectory = (r) => {
  const c = { ...r };
  delete c.trajectory;
  return c;
};

/** The scenario text with the request's sections written in (what plan() is compared with). */
function moved(text, { start, goal }) {
  const doc = JSON.parse(text);
  if (start) doc.start = start;
  if (goal) doc.goal = goal;
  return JSON.stringify(doc);
}

// ---- bit-identical to plan() ----------------------------------------------------------------------------------

test('every scenario: planner.plan() gives plan()\'s result, number for number (the trajectory on request)', () => {
  for (const file of scenarioFiles) {
    const text = readText(file);
    const expected = qs.plan(text, undefined, { file });
    const planner = qs.createPlanner(text, undefined, { file });
    try {
      assert.equal(expected.trajectory !== undefined, expected.success, `${file}: plan() computes the trajectory`);
      assertSameResult(planner.plan({ trajectory: true }), expected, `${file} with the trajectory`);
      // the default request: the scenario's start and goal, no trajectory; planning again changes nothing
      assertSameResult(planner.plan(), withoutTrajectory(expected), `${file} by default`);
      assertSameResult(planner.plan({}), withoutTrajectory(expected), `${file}, {}`);
      assertSameResult(planner.plan({ trajectory: false, trace: false }), withoutTrajectory(expected), `${file}, again`);
    } finally {
      planner.dispose();
    }
  }
});

test('planner.clearance: the Planner plans in the grown world as plan() does, and falls back where the ends lack it', () => {
  // env2-s2 and demo-corridor keep 10 cm; no path keeps 1 m and 30 cm there (the start, the goal or a door lacks
  // it): those plans are made with the true footprint (metrics.clearance 0)
  for (const [file, clearance, kept] of [['scenarios/env2-s2.json', 0.1, true], ['scenarios/demo-corridor.json', 0.1, true],
    ['scenarios/env2-s2.json', 1, false], ['scenarios/demo-corridor.json', 0.3, false]]) {
    const text = readText(file);
    const expected = qs.plan(text, { clearance }, { file });
    assert.equal(expected.metrics.clearance, kept ? clearance : 0, `${file}, clearance ${clearance}: plan()'s metrics.clearance`);
    const planner = qs.createPlanner(text, { clearance }, { file });
    try {
      assertSameResult(planner.plan({ trajectory: true }), expected, `${file} with clearance ${clearance}`);
    } finally {
      planner.dispose();
    }
  }
});

test('trace: true gives planWithTrace()\'s trace, as typed arrays', () => {
  for (const file of ['scenarios/env2-s2.json', 'scenarios/demo-corridor.json']) {
    const text = readText(file);
    const planner = qs.createPlanner(text, { trace_limit: 3000 }, { file });
    const r = planner.plan({ trace: true, trajectory: true });
    assert.ok(r.trace.count > 0 && r.trace.count <= 3000);
    assert.ok(r.trace.parent instanceof Int32Array && r.trace.pose instanceof Float64Array);
    assert.ok(r.trace_generated.count >= r.trace.count && r.trace_generated.left instanceof Int32Array);
    assertSameResult(r, qs.planWithTrace(text, { trace_limit: 3000 }, { file }), `${file} traced`);
    assert.equal(planner.plan().trace, undefined, 'no trace unless asked');
    planner.dispose();
  }
});

test('a request moves the start and the goal: plan() of the scenario with those sections', () => {
  // Env1-S1/S2/S3 (and Env2's) share their map, robot and planner: one world plans the three problems.
  for (const family of [['env1-s1', 'env1-s2', 'env1-s3'], ['env2-s1', 'env2-s2', 'env2-s3']]) {
    const first = readText(`scenarios/${family[0]}.json`);
    const planner = qs.createPlanner(first);
    const builds = qs.memoryStats().worldBuilds;
    for (const name of family.slice(1)) {
      const other = JSON.parse(readText(`scenarios/${name}.json`));
      const expected = qs.plan(JSON.stringify({ ...other, name: JSON.parse(first).name }));
      assertSameResult(planner.plan({ start: other.start, goal: other.goal, trajectory: true }), expected,
        `${name}'s problem in ${family[0]}'s world`);
    }
    // the sections as a scenario file may write them: region goals, modes, a start without mode (ackermann)
    const doc = JSON.parse(first);
    const requests = [
      { goal: { x: doc.goal.x, y: doc.goal.y } },  // any heading
      { goal: { x: doc.goal.x, y: doc.goal.y, theta: null, tolerance: { xy: 0.5 } } },
      { goal: { ...doc.goal, tolerance: { xy: 0.3, theta_deg: 20 } } },
      { goal: { ...doc.goal, mode: 'lateral' } },
      { start: { x: doc.start.x, y: doc.start.y, theta: doc.start.theta } },
      { start: { ...doc.start, mode: 'parallel' } },
      { start: doc.goal.theta === undefined ? undefined : { ...doc.goal, mode: 'ackermann' }, goal: { ...doc.start, mode: undefined } },
    ];
    for (const request of requests) {
      const expected = qs.plan(moved(first, request));
      // qs.plan(text) has a build of its own: count before, compare after
      const r = planner.plan({ ...request, trajectory: true });
      assertSameResult(r, expected, `${family[0]} ${JSON.stringify(request)}`);
    }
    assert.equal(qs.memoryStats().worldBuilds, builds + 2 + requests.length, 'one build per plan() call, none for the Planner');
    planner.dispose();
  }
});

test('the start and goal checks give failed results, as plan(): in collision, footprint off the map, outside it', () => {
  const room = JSON.stringify({
    name: 'room',
    map: { width: 4, height: 3, resolution: 0.05, obstacles: [{ type: 'circle', x: 3.0, y: 2.0, r: 0.3 }] },
    start: { x: 1.0, y: 1.0, theta: 0 },
    goal: { x: 2.5, y: 1.0, theta: 0 },
  });
  const doc = JSON.parse(room);
  const planner = qs.createPlanner(room);
  const cases = [
    [{ goal: { x: 3.0, y: 2.0, theta: 0 } }, 'goal_in_collision'],  // on the obstacle
    [{ start: { x: 3.0, y: 2.0, theta: 0 } }, 'start_in_collision'],
    [{ start: { x: 0.1, y: 1.5, theta: 0 } }, 'out_of_map'],          // the position inside, the footprint not
    [{ goal: { x: 3.95, y: 0.05, theta: 0.7 } }, 'out_of_map'],
  ];
  for (const [request, reason] of cases) {
    const r = planner.plan(request);
    assert.equal(r.reason, reason, JSON.stringify(request));
    assertSameResult(r, withoutTrajectory(qs.plan(moved(room, request))), JSON.stringify(request));
  }
  // a position outside the map, which a scenario file may not have, is not an error for a request: the result is
  // the one of a footprint off the map (a goal region centred outside it too: the search is not built for that)
  const offMap = withoutTrajectory(qs.plan(moved(room, cases[2][0])));
  for (const request of [{ start: { x: -1, y: 1.5, theta: 0 } }, { goal: { x: 2.5, y: 9, theta: 0 } },
    { goal: { x: 5, y: 1.5, tolerance: { xy: 2 } } }]) {
    assert.throws(() => qs.plan(moved(room, request)), /outside the map/);
    const r = planner.plan(request);
    assert.equal(r.reason, 'out_of_map', JSON.stringify(request));
    assert.equal(r.searches, undefined, 'nothing searched');
    assertSameResult(r, offMap, JSON.stringify(request));
  }
  assert.equal(planner.plan({ goal: doc.goal }).success, true, 'and the Planner plans on');
  planner.dispose();
});

// ---- the kept world ----------------------------------------------------------------------------------------

test('the world is built once per Planner: memoryStats().worldBuilds and livePlanners', () => {
  const before = qs.memoryStats();
  const planner = qs.createPlanner(smallScenario);
  assert.equal(qs.memoryStats().worldBuilds, before.worldBuilds + 1);
  assert.equal(qs.memoryStats().livePlanners, before.livePlanners + 1);
  for (let i = 0; i < 20; i++) {
    const r = planner.plan({ goal: { x: 2.5, y: 1.0 + 0.05 * i, theta: 0 }, trajectory: i % 2 === 0, trace: i % 3 === 0 });
    assert.equal(r.success, true, r.reason);
  }
  assert.equal(qs.memoryStats().worldBuilds, before.worldBuilds + 1, '20 plans, no other world');
  qs.plan(smallScenario);
  assert.equal(qs.memoryStats().worldBuilds, before.worldBuilds + 2, 'plan() builds its own');
  planner.dispose();
  assert.equal(qs.memoryStats().livePlanners, before.livePlanners);
});

test('the Planner\'s facts: scenario name, modes, map bounds, start and goal as the scenario file has them', () => {
  const file = 'scenarios/demo-sideways.json';
  const text = readText(file);
  const exported = JSON.parse(qs.exportScenario(text, { file }));
  const planner = qs.createPlanner(text, { modes: ['ackermann', 'lateral'] }, { file });
  assert.equal(planner.scenario, exported.name);
  assert.deepEqual(planner.modes, ['ackermann', 'lateral']);
  assert.deepEqual(planner.map, { height: exported.map.height, origin: [0, 0], resolution: exported.map.resolution,
    width: exported.map.width });
  assert.deepEqual(planner.start, exported.start);
  assert.deepEqual(planner.goal, exported.goal);
  assert.deepEqual(planner.warnings, []);
  assert.ok(Object.isFrozen(planner.map) && Object.isFrozen(planner.start), 'read-only');
  assert.equal(planner.plan({ start: planner.start, goal: planner.goal }).metrics.expansions,
    planner.plan().metrics.expansions, 'start and goal are requests as they stand');
  const region = qs.createPlanner(moved(smallScenario, { goal: { x: 2.5, y: 1.5, theta: null, tolerance: { xy: 0.2 } } }));
  assert.deepEqual(region.goal, { theta: null, tolerance: { xy: 0.2 }, x: 2.5, y: 1.5 });
  region.dispose();
  planner.dispose();
  assert.equal(planner.scenario, exported.name, 'still readable after dispose()');
});

test('mode indexes: modeNames and phaseNames', () => {
  assert.deepEqual(qs.modeNames, ['ackermann', 'lateral', 'parallel', 'spin']);
  assert.deepEqual(qs.phaseNames, ['drive', 'switch', 'steer']);
  assert.ok(Object.isFrozen(qs.modeNames) && Object.isFrozen(qs.phaseNames));
  // demo-spin's searched path (refined, it spins at the start and translates: no steering at rest)
  const planner = qs.createPlanner(readText('scenarios/demo-spin.json'), { refine: false });
  const r = planner.plan({ trajectory: true });
  assert.ok(new Set(r.waypoints.mode).has(3), 'demo-spin spins: index 3');
  assert.ok(new Set(r.trajectory.samples.phase).size === 3, 'drive, switch and steer phases');
  planner.dispose();
});

test('results are plain values: copies, not views of the module\'s memory, and postable', () => {
  const planner = qs.createPlanner(smallScenario);
  const r = planner.plan({ trajectory: true, trace: true });
  for (const array of [r.waypoints.pose, r.waypoints.mode, r.waypoints.direction, r.waypoints.wheelAngle,
    r.trajectory.samples.t, r.trajectory.samples.segment, r.trace.parent]) {
    assert.ok(ArrayBuffer.isView(array));
    assert.notEqual(array.buffer, qs.HEAP8.buffer, 'a copy');
    assert.equal(array.byteOffset, 0);
    assert.equal(array.buffer.byteLength, array.byteLength, 'its own buffer: transferable');
  }
  assert.equal(r.waypoints.pose.length, 3 * r.waypoints.count);
  assert.equal(r.waypoints.wheelSpeed.length, 4 * r.waypoints.count);
  assert.equal(r.trajectory.samples.wheelRate.length, 4 * r.trajectory.samples.count);
  assert.deepStrictEqual(structuredClone(r), r);
  planner.dispose();
  assert.equal(r.waypoints.count > 0 && r.waypoints.pose[0], 1.0, 'a result outlives its Planner');
});

// ---- dispose ----------------------------------------------------------------------------------------------

test('dispose(): plan() afterwards throws a clear Error; a second dispose() is harmless', () => {
  const planner = qs.createPlanner(smallScenario);
  assert.equal(planner.disposed, false);
  planner.plan();
  planner.dispose();
  assert.equal(planner.disposed, true);
  assert.throws(() => planner.plan(), {
    name: 'Error',
    message: 'planner.plan(): this Planner was disposed; create another with createPlanner()',
  });
  planner.dispose();
  planner.dispose();
  assert.throws(() => planner.plan({ goal: { x: 2, y: 1.5, theta: 0 } }), /disposed/);
  const other = qs.createPlanner(smallScenario);
  const { plan } = other;
  assert.throws(() => plan(), { message: 'planner.plan(): not called on a Planner (call it as planner.plan(…))' });
  other.dispose();
  assert.equal(qs.plan(smallScenario).success, true, 'the module is fine');
});

// ---- errors ---------------------------------------------------------------------------------------------

test('createPlanner() throws what plan() throws, with the same messages', () => {
  const bad = [
    ['{"map": '],
    [smallScenario, { modes: ['hover'] }],
    [smallScenario, { heuristic_weight: NaN }],
    [moved(smallScenario, { start: { x: 1, y: 1.5, theta: 0, mode: 'spin' } })],
    [42],
    [smallScenario, undefined, { file: '' }],
  ];
  for (const args of bad) {
    let expected;
    assert.throws(() => qs.plan(...args), (e) => { expected = e.message; return true; });
    assert.throws(() => qs.createPlanner(...args), (e) => e instanceof Error && e.message === expected,
      `createPlanner(${JSON.stringify(args).slice(0, 60)}) throws "${expected}"`);
  }
  assert.throws(() => qs.createPlanner(smallScenario, { heuristic_weight: NaN }),
    { message: 'overrides: heuristic_weight: must be a finite number, got NaN' });
  // warnings are kept and returned as plan() returns them
  const warned = moved(smallScenario, { start: { x: 1, y: 1.5, theta: 400 } });
  const planner = qs.createPlanner(warned, { steer_samples: 4 });
  const expected = qs.plan(warned, { steer_samples: 4 }).warnings;
  assert.equal(expected.length, 2);
  assert.deepEqual(planner.warnings, expected);
  assert.deepEqual(planner.plan().warnings, expected);
  // a request that replaces the start drops the start's warnings and adds its own, labelled "request"
  const own = planner.plan({ start: { x: 1, y: 1.5, theta: 500 } }).warnings;
  assert.equal(own.length, 2);
  assert.deepEqual(own[0], expected.find((w) => w.path !== 'start.theta'));
  assert.equal(own[1].file, 'request');
  assert.equal(own[1].path, 'start.theta');
  assert.match(own[1].message, /^500 is more than 2π/);
  // and an unknown key inside a section throws, as in a file
  assert.throws(() => planner.plan({ start: { x: 1, y: 1.5, theta: 0, size: 2 } }),
    { message: 'request: start.size: unknown key' });
  assert.deepEqual(planner.plan({ goal: { x: 2.5, y: 1.5, theta: 0 } }).warnings, expected, 'the goal\'s replaced');
  planner.dispose();
});

test('bad requests throw Errors naming the JSON path; the Planner stays usable', () => {
  const planner = qs.createPlanner(moved(smallScenario, {}), { modes: ['ackermann', 'lateral'] });
  const cases = [
    [{ goal: { x: NaN, y: 1.5, theta: 0 } }, 'request: goal.x: must be a finite number, got NaN'],
    [{ start: { x: 1, y: 1.5, theta: Infinity } }, 'request: start.theta: must be a finite number, got Infinity'],
    [{ goal: { x: '2', y: 1.5 } }, 'request: goal.x: must be a number, got the string "2"'],
    [{ goal: { y: 1.5 } }, 'request: goal.x: missing (required)'],
    [{ start: 5 }, 'request: start: must be an object, got the number 5'],
    [{ start: [1, 1.5, 0] }, 'request: start: must be an object, got an array'],
    [{ start: { x: 1, y: 1.5, theta: 0, mode: 'hover' } },
      'request: start.mode: unknown mode "hover" (expected one of ackermann, lateral, parallel, spin)'],
    [{ goal: { x: 2.5, y: 1.5, mode: 'spin' } }, 'request: goal.mode: "spin" is not enabled in planner.modes (ackermann, lateral)'],
    [{ goal: { x: 2.5, y: 1.5, tolerance: { xy: -1 } } }, 'request: goal.tolerance.xy: must be ≥ 0 and ≤ 1000000, got -1'],
    [{ start: { x: 2e9, y: 1.5, theta: 0 } }, 'request: start.x: must be ≥ -1000000000 and ≤ 1000000000, got 2000000000'],
    [{ goal: { x: 2.5, y: 1.5, theta: () => 0 } }, 'request: goal.theta: must be JSON data, got a function'],
    [{ trace: 'yes' }, 'request: trace: must be true or false, got the string "yes"'],
    [{ trajectory: 1 }, 'request: trajectory: must be true or false, got 1'],
    [{ gaol: { x: 2.5, y: 1.5 } }, 'request: gaol: unknown key (expected start, goal, trace, trajectory or cancel)'],
    ['{"goal": {}}', 'request: must be an object such as {start, goal}, got the string "{"goal": {}}"'],
    [[], 'request: must be an object such as {start, goal}, got an array'],
    [{ start: { x: NaN, y: 1, theta: 0 }, goal: { x: 1 }, trace: 0 },
      'request: trace: must be true or false, got 0\nrequest: start.x: must be a finite number, got NaN\n' +
      'request: goal.y: missing (required)'],
  ];
  for (const [request, message] of cases) {
    assert.throws(() => planner.plan(request), (e) => {
      assert.ok(e instanceof Error, 'a real Error');
      if (message instanceof RegExp) assert.match(e.message, message);
      else assert.equal(e.message, message);
      return true;
    }, JSON.stringify(request));
  }
  // null and undefined mean "left out", as for every optional argument of the module
  assert.equal(planner.plan({ start: null, goal: undefined, trace: undefined }).success, true);
  assert.equal(planner.plan({ trace: null, trajectory: null }).success, true);
  assert.equal(planner.plan(null).success, true);
  planner.dispose();
});

// ---- memory -------------------------------------------------------------------------------------------

function snapshot() {
  const m = qs.memoryStats();
  return { buffer: qs.HEAP8.buffer.byteLength, inUse: m.mallocInUse, handles: qs.count_emval_handles(), live: m.livePlanners };
}

function assertNoGrowth(after, before, what) {
  assert.ok(after.buffer <= before.buffer, `${what}: memory grew from ${before.buffer} to ${after.buffer} bytes`);
  assert.ok(after.inUse <= before.inUse, `${what}: malloc'd bytes in use grew from ${before.inUse} to ${after.inUse}`);
  assert.ok(after.handles <= before.handles, `${what}: embind handles grew from ${before.handles} to ${after.handles}`);
  assert.equal(after.live, before.live, `${what}: Planners alive`);
}

test('no memory growth: 200 createPlanner + plan + dispose cycles, and 200 plans of one Planner', () => {
  const cycle = (i) => {
    const planner = qs.createPlanner(smallScenario);
    assert.equal(planner.plan({ goal: { x: 2.5, y: 1.2 + 0.002 * i, theta: 0 }, trajectory: true, trace: i % 2 === 0 }).success, true);
    assert.throws(() => planner.plan({ goal: { x: NaN, y: 1, theta: 0 } }), /finite/);
    planner.dispose();
  };
  for (let i = 0; i < 10; i++) cycle(i);
  const before = snapshot();
  for (let i = 10; i < 210; i++) cycle(i);
  assertNoGrowth(snapshot(), before, 'after 200 Planners');

  const planner = qs.createPlanner(smallScenario);
  for (let i = 0; i < 10; i++) planner.plan({ trajectory: true });
  const kept = snapshot();
  for (let i = 0; i < 200; i++) {
    planner.plan({ start: { x: 1 + 0.001 * i, y: 1.5, theta: 0 }, trajectory: i % 2 === 0, trace: i % 5 === 0 });
  }
  assertNoGrowth(snapshot(), kept, 'after 200 plans of one Planner');
  planner.dispose();
  assert.ok(snapshot().inUse < kept.inUse, 'dispose() frees the world');
});

test('a Planner collected without dispose() is freed by the FinalizationRegistry', () => {
  // a child process: only there may the test call gc()
  const script = `
    const { loadQuadsteer } = require(${JSON.stringify(path.join(root, 'wasm', 'node.js'))});
    (async () => {
      const qs = await loadQuadsteer({ root: false });
      const scenario = ${JSON.stringify(smallScenario)};
      (() => { for (let i = 0; i < 5; i++) qs.createPlanner(scenario).plan(); })();
      const alive = qs.memoryStats().livePlanners;
      for (let i = 0; i < 100 && qs.memoryStats().livePlanners > 0; i++) {
        global.gc();
        await new Promise((resolve) => setImmediate(resolve));
      }
      console.log(JSON.stringify({ alive, after: qs.memoryStats().livePlanners }));
    })();`;
  const run = spawnSync(process.execPath, ['--expose-gc', '-e', script], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  assert.deepEqual(JSON.parse(run.stdout), { alive: 5, after: 0 });
});

test('cancel: a check that fires stops the plan as "cancelled" at once; one that never fires changes nothing', () => {
  const planner = qs.createPlanner(readText('scenarios/env1-s3.json'));
  try {
    const plain = planner.plan({});
    assert.equal(plain.success, true);
    let asked = 0;
    const never = planner.plan({ cancel: () => { asked++; return false; } });
    assert.equal(never.metrics.expansions, plain.metrics.expansions);
    assert.equal(never.metrics.cost, plain.metrics.cost);
    assert.deepEqual(Array.from(never.waypoints.pose), Array.from(plain.waypoints.pose));
    // asked every 16 expansions of each search, and between chunks of the heuristic's work
    assert.ok(asked >= plain.metrics.expansions / 16 - 2, `asked ${asked} times in ${plain.metrics.expansions} expansions`);
    for (const fireAt of [1, 5, Math.floor(asked / 2)]) {
      let n = 0;
      const r = planner.plan({ cancel: () => ++n >= fireAt });
      assert.equal(r.success, false);
      assert.equal(r.reason, 'cancelled');
      assert.equal(r.metrics.stopped_by, 'cancelled');
      assert.equal(n, fireAt, 'not asked again once it fired');
      assert.equal(r.waypoints.count, 0);
    }
    const tracked = planner.track({ cancel: () => true });
    assert.equal(tracked.reason, 'cancelled');
    assert.throws(() => planner.plan({ cancel: 1 }), /^Error: request: cancel: must be a function returning true to stop, got 1$/);
    assert.equal(planner.plan({ cancel: null }).metrics.expansions, plain.metrics.expansions, 'null: as left out');
  } finally {
    planner.dispose();
  }
});
