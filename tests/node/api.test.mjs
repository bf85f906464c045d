// The rest of the JS API against the CLI: version(), curve() = `quadsteer curve --json`, wheelStates(), traces.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { assertClose, nativePlan, qs, readText, runCli, scenarioFiles, smallScenario } from './helpers.mjs';

test('version() is the CLI version', () => {
  const native = runCli(['--version']);
  assert.equal(native.status, 0);
  assert.equal(native.stdout.trim(), `quadsteer ${qs.version()}`);
});

const POSES = [
  [[0, 0, 0], [2, 1, 0.5]],
  [[1, 2, 0.3], [1, 0.5, 0.3]],
  [[0, 0, 0.4], [0, 0, -2.5]],
];

test('curve(mode | "all", from, to) = quadsteer curve --json', () => {
  for (const [from, to] of POSES) {
    for (const mode of ['all', 'ackermann', 'lateral', 'parallel', 'spin']) {
      const native = runCli(['curve', '--json', '--mode', mode, '--from', from.join(','), '--to', to.join(',')]);
      assert.equal(native.status, 0, native.stderr);
      const wasm = qs.curve(mode, from, to);
      assertClose(wasm, JSON.parse(native.stdout), { where: `curve ${mode} ${from} → ${to}` });
      assert.equal(Array.isArray(wasm), mode === 'all');
      // {x, y, theta} poses are the same as [x, y, theta].
      const obj = ([x, y, theta]) => ({ x, y, theta });
      assert.deepEqual(qs.curve(mode, obj(from), obj(to)), wasm);
    }
  }
});

test('curve(…, scenarioJson) uses that robot and weights, as quadsteer curve --scenario', () => {
  const file = scenarioFiles[0];
  const [from, to] = POSES[0];
  const native = runCli(['curve', '--json', '--scenario', file, '--from', from.join(','), '--to', to.join(',')]);
  assert.equal(native.status, 0, native.stderr);
  assertClose(qs.curve('all', from, to, readText(file)), JSON.parse(native.stdout));
});

test('wheelStates(mode, v, phi) gives the four wheels FL, FR, RL, RR', () => {
  const straight = qs.wheelStates('ackermann', 1.5, 0);
  assert.equal(straight.length, 4);
  for (const w of straight) assertClose(w, { angle: 0, speed: 1.5 }, { tol: 0 });

  // Turning left: the front wheels steer left, the rear ones (counter-steered) right; the outer (right) wheels
  // roll faster.
  const [fl, fr, rl, rr] = qs.wheelStates('ackermann', 1, 0.3);
  assert.ok(fl.angle > 0 && fr.angle > 0 && rl.angle < 0 && rr.angle < 0);
  assert.ok(fr.speed > fl.speed && rr.speed > rl.speed);

  // Parallel: every wheel at the travel direction with the same speed.
  for (const w of qs.wheelStates('parallel', 0.8, 0.7)) assertClose(w, { angle: 0.7, speed: 0.8 }, { tol: 1e-15 });

  // The robot comes from a scenario when given: a wider track changes the lateral mode's wheel angles.
  const wide = JSON.parse(smallScenario);
  wide.robot = { track: 0.6, width: 0.7 };
  assert.notDeepEqual(qs.wheelStates('lateral', 1, 0.3, JSON.stringify(wide)), qs.wheelStates('lateral', 1, 0.3));
});

test('planWithTrace(): nodes {x, y, theta, mode, parent}, at most planner.trace_limit of them', () => {
  const file = scenarioFiles[0];
  const full = qs.planWithTrace(readText(file), undefined, { file });
  assert.ok(full.trace.length > 0);
  full.trace.forEach((n, i) => {
    assert.deepEqual(Object.keys(n).sort(), ['mode', 'parent', 'theta', 'x', 'y']);
    assert.ok(n.parent < i, 'parents come first');
  });
  assert.equal(full.trace[0].parent, -1);
  const capped = qs.planWithTrace(readText(file), { trace_limit: 3 }, { file });
  assert.equal(capped.trace.length, Math.min(3, full.trace.length));
  assert.equal(capped.metrics.expansions, full.metrics.expansions, 'the cap limits recording, not the search');
});

test('results are plain JS values (no embind objects)', () => {
  const r = qs.plan(smallScenario);
  assert.equal(Object.getPrototypeOf(r), Object.prototype);
  assert.deepEqual(structuredClone(r.waypoints), r.waypoints, 'structured-cloneable, as posted from a worker');
  assert.deepEqual(structuredClone(r.trajectory), r.trajectory);
  assert.deepEqual(Object.keys(r).sort(), [
    'format_version', 'label', 'metrics', 'modes', 'reason', 'refinement', 'scenario', 'searches', 'segments',
    'success', 'trajectory', 'warnings', 'waypointArray', 'waypoints',
  ]);
  assert.equal(r.label, 'multi-modal');
  assert.deepEqual(Object.keys(r.refinement).sort(), [
    'cost_after', 'cost_before', 'curves_checked', 'drive_time_after', 'drive_time_before', 'passes', 'replaced',
    'reversals_after', 'reversals_before', 'stopped_by', 'switches_after', 'switches_before', 'time_ms',
  ]);
  assert.ok(r.refinement.cost_after <= r.refinement.cost_before);
  assert.equal(r.refinement.cost_after, r.metrics.cost);
});

test('curve(…, scenarioJson, {choice: "cheapest"}) = quadsteer curve --cheapest; bad options throw', () => {
  const [from, to] = [[0, 0, 0], [0, 1.5, 0]];
  const native = runCli(['curve', '--json', '--cheapest', '--mode', 'all', '--from', from.join(','), '--to', to.join(',')]);
  assert.equal(native.status, 0, native.stderr);
  const cheapest = qs.curve('all', from, to, undefined, { choice: 'cheapest' });
  assertClose(cheapest, JSON.parse(native.stdout), { where: 'curve --cheapest' });
  const shortest = qs.curve('ackermann', from, to, undefined, { choice: 'shortest' });
  assert.ok(cheapest[0].cost < shortest.cost && cheapest[0].length > shortest.length);
  assert.throws(() => qs.curve('all', from, to, undefined, { choice: 'fastest' }),
    (e) => e instanceof Error && /^options\.choice: /.test(e.message));
  assert.throws(() => qs.curve('all', from, to, undefined, 'cheapest'), (e) => e instanceof Error && /^options: /.test(e.message));
});

test('a goal region and a goal without a heading: the path ends inside, and the result explains the search', () => {
  const doc = JSON.parse(smallScenario);
  doc.goal = { x: doc.goal.x, y: doc.goal.y, theta: null, tolerance: { xy: 0.3 } };
  const r = qs.plan(JSON.stringify(doc));
  assert.equal(r.success, true);
  const end = r.waypoints.at(-1);
  assert.ok(Math.hypot(end.x - doc.goal.x, end.y - doc.goal.y) <= 0.3 + 1e-6);
  const t = r.metrics.cost_terms;
  assert.equal(t.length + t.reverse + t.steer + t.steer_change + t.direction_change + t.switch, r.metrics.cost);
  assert.ok(r.metrics.first_solution.cost >= r.metrics.cost);
  assert.deepEqual(r.searches.main.modes, ['ackermann', 'lateral', 'parallel']);
  assert.deepEqual(r.searches.single_mode.modes, ['ackermann']);
  assert.equal(JSON.parse(qs.exportScenario(JSON.stringify(doc))).goal.theta, null);
});

test('the Release module stays under 1 MiB', async () => {
  const { statSync } = await import('node:fs');
  const { join } = await import('node:path');
  const { root } = await import('./helpers.mjs');
  const size = statSync(join(process.env.QUADSTEER_WASM_DIR || join(root, 'web', 'wasm'), 'quadsteer.wasm')).size;
  assert.ok(size < 1 << 20, `quadsteer.wasm is ${size} bytes`);
});

test('exportScenario() embeds a ROS map image as map.raster and plans exactly like the original', () => {
  const file = 'scenarios/demo-rosmap.json';
  const text = readText(file);
  const exported = qs.exportScenario(text, { file });
  const doc = JSON.parse(exported);
  assert.equal(doc.map.image, undefined);
  assert.ok(doc.map.raster && doc.map.raster.cols > 0 && doc.map.raster.rows > 0, 'map.raster embedded');
  assert.equal(qs.validateScenario(exported).ok, true);
  const original = qs.plan(text, undefined, { file });
  const fromExport = qs.plan(exported);
  assert.equal(original.success, true);
  assert.equal(fromExport.expansions ?? fromExport.metrics.expansions, original.metrics.expansions);
  assertClose(fromExport.metrics.cost, original.metrics.cost, { where: 'cost' });
  assertClose(fromExport.metrics.length, original.metrics.length, { where: 'length' });
  assert.throws(() => qs.exportScenario('{"map": 3}'), (e) => e instanceof Error && /map/.test(e.message));
});

test('benchmarkPlan(jsonText, repeat): the timing loop of quadsteer bench, on the module', () => {
  const file = 'scenarios/env2-s2.json';
  const text = readText(file);
  const timed = qs.benchmarkPlan(text, 6, undefined, { file });
  const planned = qs.plan(text, undefined, { file });
  const native = JSON.parse(runCli(['bench', '--json', '--repeat', '1', file]).stdout).scenarios[0].multimodal;
  assert.equal(timed.success, true);
  assert.equal(timed.reason, 'none');
  assert.equal(timed.expansions, planned.metrics.expansions);
  assert.equal(timed.expansions, native.expansions);
  assert.equal(timed.times_ms.length, 6);
  for (const t of timed.times_ms) assert.ok(Number.isFinite(t) && t > 0, `time ${t}`);
  const sorted = [...timed.times_ms].sort((a, b) => a - b);
  assert.equal(timed.median_ms, (sorted[2] + sorted[3]) / 2);
  // Overrides apply as in plan(): the Ackermann-only baseline expands as the CLI's baseline does.
  const baseline = qs.benchmarkPlan(text, 1, { modes: ['ackermann'] }, { file });
  assert.equal(baseline.expansions, JSON.parse(runCli(['bench', '--json', '--repeat', '1', file]).stdout)
    .scenarios[0].baseline.expansions);
  for (const bad of [0, 1.5, -3, NaN, '5', 100001]) {
    assert.throws(() => qs.benchmarkPlan(text, bad), (e) => e instanceof Error && /^repeat: /.test(e.message),
      `repeat ${String(bad)}`);
  }
  assert.throws(() => qs.benchmarkPlan('{', 2), (e) => e instanceof Error && /^scenario: /.test(e.message));
  assert.equal(qs.benchmarkPlan(text, 1).success, true);  // usable after the errors
});

test('plan() carries the trajectory: samples from rest at the start to rest at the goal, within the limits', () => {
  const result = qs.plan(smallScenario);
  assert.ok(result.success);
  const t = result.trajectory;
  assert.ok(t, 'trajectory present');
  const { samples, limits, metrics } = t;
  assert.equal(samples[0].t, 0);
  assert.equal(samples.at(-1).t, metrics.execution_time);
  // 1.5 m straight ahead from rest to rest at v_ref 1 m/s and a_max 2 m/s²: 1.5 s + 0.5 s.
  assert.ok(Math.abs(metrics.execution_time - 2.0) < 1e-9, `${metrics.execution_time}`);
  assert.equal(metrics.raw_execution_time, metrics.execution_time);
  const last = result.waypoints.at(-1);
  assert.ok(Math.hypot(samples.at(-1).x - last.x, samples.at(-1).y - last.y) < 1e-9);
  for (const s of samples) {
    assert.ok(Math.abs(s.v) <= limits.v_max + 1e-12);
    assert.equal(s.wheels.length, 4);
    for (const w of s.wheels) assert.ok(Math.abs(w.rate) <= limits.max_steer_rate * (1 + 1e-9));
  }
  assert.equal(t.segments.length, 1);
  assert.equal(t.segments[0].smoothing, 'not_needed');
});

test('trajectory options come from the scenario: enabled false leaves it out, bad values throw an Error naming the key', () => {
  const doc = JSON.parse(smallScenario);
  assert.equal('trajectory' in qs.plan(JSON.stringify({ ...doc, trajectory: { enabled: false } })), false);
  const slow = qs.plan(JSON.stringify({ ...doc, trajectory: { v_max: 0.5 } }));
  assert.ok(Math.abs(slow.trajectory.metrics.execution_time - (1.5 / 0.5 + 0.5 / 2)) < 1e-9);
  assert.throws(() => qs.plan(JSON.stringify({ ...doc, trajectory: { v_max: 100 } })),
    (e) => e instanceof Error && /trajectory\.v_max/.test(e.message));
  assert.throws(() => qs.plan(JSON.stringify({ ...doc, trajectory: { smooth: 'yes' } })),
    (e) => e instanceof Error && /trajectory\.smooth/.test(e.message));
  // The export keeps the section.
  const exported = JSON.parse(qs.exportScenario(JSON.stringify({ ...doc, trajectory: { sample_period: 0.02 } })));
  assert.equal(exported.trajectory.sample_period, 0.02);
  assert.equal(exported.trajectory.v_max, null);
});

test('plan(…, {objective: "time"}) = quadsteer plan --objective time: the driving time is minimised and reported', () => {
  const file = scenarioFiles.find((f) => f.endsWith('env2-s3.json'));
  const text = readText(file);
  const native = nativePlan(file, ['--objective', 'time']);
  assert.equal(native.status, 0, native.stderr);
  const cli = native.result;
  const timed = qs.plan(text, { objective: 'time' });
  const costed = qs.plan(text);
  assert.equal(timed.metrics.objective, 'time');
  assert.equal(costed.metrics.objective, 'cost');
  // Native = WASM, and the time is the raw trajectory's.
  assert.equal(timed.metrics.drive_time, cli.metrics.drive_time);
  assert.equal(timed.metrics.cost, cli.metrics.cost);
  assert.ok(Math.abs(timed.metrics.drive_time - timed.trajectory.metrics.raw_execution_time) < 1e-9);
  assert.ok(Math.abs(costed.metrics.drive_time - costed.trajectory.metrics.raw_execution_time) < 1e-9);
  // The gap is in seconds: the lower bound is at most the time, not the cost.
  assert.ok(timed.metrics.lower_bound <= timed.metrics.drive_time);
  // On env2-s3 the time objective's path drives faster than the cost objective's (docs/planner.md).
  assert.ok(timed.metrics.drive_time < costed.metrics.drive_time);
  const planner = qs.createPlanner(text, { objective: 'time' });
  try {
    assert.equal(planner.plan().metrics.drive_time, timed.metrics.drive_time);
  } finally {
    planner.dispose();
  }
  assert.throws(() => qs.plan(text, { objective: 'fast' }), /objective: must be "cost" or "time"/);
});
