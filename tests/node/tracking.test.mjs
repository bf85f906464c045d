// track() and planner.track() (docs/js-api.md#trackjsontext-overrides-options): the plan driven by the simulated
// 4WIS robot, exactly as `quadsteer track FILE --out` records it — the same run, sample for sample and number for
// number, from the same seed (both builds compute the disturbances with the same generator and the core's portable
// arithmetic). Also: a seed gives one run and another seed another, no noise gives no steering offsets, bad options
// throw an Error naming the option's path, and a Planner tracks what track() tracks.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { assertClose, qs, readText, runCli, smallScenario, tmpDir } from './helpers.mjs';

/** The paper's scenarios (Env1 and Env2, three each). */
const PAPER = ['env1-s1', 'env1-s2', 'env1-s3', 'env2-s1', 'env2-s2', 'env2-s3'].map((n) => `scenarios/${n}.json`);

/** A run without its wall time (metrics.time_ms, a measurement), for comparisons. */
function withoutTime(tracking) {
  const { time_ms, ...metrics } = tracking.metrics;
  assert.equal(typeof time_ms, 'number');
  return { ...tracking, metrics };
}

let outCount = 0;
/** `quadsteer track FILE --out tmp.json [extra…]`: the exit status and the parsed result. */
function nativeTrack(file, extra = []) {
  const out = path.join(tmpDir, `track-${++outCount}.json`);
  const run = runCli(['track', file, '--out', out, ...extra]);
  // 0: tracked; 1: the plan or the tracking failed (the outputs are written all the same); 2: bad input
  assert.ok(run.status === 0 || run.status === 1, `native track ${file} exited ${run.status}: ${run.stderr}`);
  return { status: run.status, result: JSON.parse(fs.readFileSync(out, 'utf8')) };
}

const track = (file, options = {}) => qs.track(readText(file), undefined, { file, ...options });

test('track() is plan() of the scenario plus the run: {options, disturbances, steer_offsets_deg, steer_time_constants, sample_period, metrics, samples}', () => {
  const file = PAPER[0];
  const r = track(file);
  assert.equal(r.success, true);
  const plan = qs.plan(readText(file), undefined, { file });
  assertClose(r, plan, { tol: 0, ignore: ['time_ms', 'tracking', 'waypointArray', 'warnings'] });
  assert.ok(r.waypointArray instanceof Float64Array && r.waypointArray.length === 3 * r.waypoints.length);
  assert.deepEqual(Object.keys(r.tracking).sort(),
    ['disturbances', 'metrics', 'options', 'sample_period', 'samples', 'steer_offsets_deg', 'steer_time_constants']);
  const { tracking } = r;
  assert.deepEqual({ seed: tracking.options.seed, noise: tracking.options.noise }, { seed: 1, noise: 'default' }, 'the defaults');
  assert.equal(tracking.metrics.planned_time, r.trajectory.metrics.execution_time, 'the trajectory tracked is the result\'s');
  assert.ok(tracking.samples.length > 10);
  assert.equal(tracking.samples[0].t, 0);
  for (const s of tracking.samples) {
    assert.ok(qs.modeNames.includes(s.mode));
    assert.equal(s.wheels_commanded.length, 4);
    assert.equal(s.wheels_actual.length, 4);
  }
  const last = tracking.samples[tracking.samples.length - 1];
  assert.ok(last.t > tracking.metrics.planned_time - tracking.sample_period, `the run lasts the planned time (${last.t} s)`);
  assert.ok(last.t <= tracking.metrics.completion_time + 1e-9, 'and ends when the robot came to rest');
});

test('the same seed gives the same run; another seed another run', () => {
  const file = PAPER[3];
  const a = track(file, { seed: 7 }), b = track(file, { seed: 7 });
  assert.deepEqual(withoutTime(b.tracking), withoutTime(a.tracking), 'seed 7 twice');
  assert.equal(a.tracking.options.seed, 7);
  const c = track(file, { seed: 8 });
  assert.notDeepEqual(c.tracking.steer_offsets_deg, a.tracking.steer_offsets_deg, 'seed 8 draws other steering offsets');
  assert.notDeepEqual(c.tracking.samples, a.tracking.samples, 'and drives otherwise');
  // the plan does not depend on the seed
  assert.deepEqual(c.waypoints, a.waypoints);
});

test('noise "none": no steering offsets, no disturbance at all; the seed does not matter', () => {
  const file = PAPER[4];
  const a = track(file, { noise: 'none', seed: 1 }), b = track(file, { noise: 'none', seed: 99 });
  assert.deepEqual(a.tracking.steer_offsets_deg, [0, 0, 0, 0]);
  const { correlation_time, ...sizes } = a.tracking.disturbances;
  assert.ok(correlation_time > 0);
  assert.deepEqual(Object.values(sizes), Object.values(sizes).map(() => 0), JSON.stringify(sizes));
  assert.deepEqual(withoutTime({ ...b.tracking, options: a.tracking.options }), withoutTime(a.tracking), 'seed 99 = seed 1 without noise');
  const high = track(file, { noise: 'high' });
  assert.ok(high.tracking.disturbances.steer_offset > track(file).tracking.disturbances.steer_offset, 'high is more than default');
});

for (const file of PAPER) {
  test(`track(${file}, {seed: 1}) equals quadsteer track ${file} --seed 1 --out, sample for sample`, () => {
    const native = nativeTrack(file, ['--seed', '1']);
    const wasm = track(file, { seed: 1 });
    assert.ok(native.result.tracking, 'the CLI tracked the plan');
    assert.equal(native.status, wasm.tracking.metrics.success ? 0 : 1, 'exit status agrees with the run\'s success');
    assert.equal(wasm.tracking.samples.length, native.result.tracking.samples.length, 'samples');
    // every number, exactly: the samples, the metrics (but the wall time), options, disturbances and offsets
    assertClose(wasm.tracking, native.result.tracking, { tol: 0, ignore: ['time_ms'], where: 'tracking' });
    // and the plan around it is quadsteer track's
    assertClose(wasm, native.result, { tol: 0, ignore: ['time_ms', 'waypointArray', 'warnings'] });
  });
}

test('--noise high --seed 5, --raw and --options are track()\'s {noise, seed}, {raw: true} and its other keys', () => {
  const cases = [
    [PAPER[1], ['--noise', 'high', '--seed', '5'], { noise: 'high', seed: 5 }],
    [PAPER[4], ['--raw'], { raw: true }],
    [PAPER[5], ['--options', JSON.stringify({ rate: 200, sample_period: 0.1, gains: { lateral: 20 } }), '--noise', 'none'],
      { rate: 200, sample_period: 0.1, gains: { lateral: 20 }, noise: 'none' }],
  ];
  for (const [file, args, options] of cases) {
    const native = nativeTrack(file, args).result;
    const wasm = track(file, options);
    assertClose(wasm, native, { tol: 0, ignore: ['time_ms', 'waypointArray', 'warnings'], where: `${file} ${args.join(' ')}` });
  }
  const raw = track(PAPER[4], { raw: true }), smooth = track(PAPER[4]);
  assert.equal(raw.trajectory.metrics.smoothed_segments, 0, 'raw: nothing smoothed');
  assert.equal(raw.tracking.metrics.planned_time, smooth.trajectory.metrics.raw_execution_time);
});

test('a trajectory the scenario turns off is computed all the same: the robot drives it', () => {
  const text = JSON.stringify({ ...JSON.parse(smallScenario), trajectory: { enabled: false } });
  assert.equal('trajectory' in qs.plan(text), false);
  const r = qs.track(text);
  assert.ok(r.trajectory && r.tracking, 'track() computes the trajectory');
  assert.equal(r.tracking.metrics.success, true);
});

test('a plan that fails is a result without a run', () => {
  const text = JSON.stringify({ map: { width: 6, height: 3, obstacles: [{ type: 'circle', x: 4, y: 1.5, r: 0.3 }] },
    start: { x: 1.5, y: 1.5, theta: 0 }, goal: { x: 4, y: 1.5, theta: 0 } });
  const r = qs.track(text, undefined, { seed: 3 });
  assert.equal(r.success, false);
  assert.equal(r.reason, 'goal_in_collision');
  assert.equal('tracking' in r, false);
  assert.equal('trajectory' in r, false);
});

/** Bad tracking options: [the options, the message]; each message names the JSON path of its option. */
const BAD_OPTIONS = [
  [{ noise: 'loud' }, 'options.noise: must be "none", "default" or "high", got the string "loud"'],
  [{ seed: -1 }, /^options\.seed: must be a whole number from 0 to 9007199254740992 \(2\^53\), got the number -1$/],
  [{ seed: 1.5 }, /^options\.seed: must be a whole number .*, got the number 1\.5$/],
  [{ seed: '1' }, /^options\.seed: must be a whole number .*, got the string "1"$/],
  [{ seed: 2 ** 53 + 2 }, /^options\.seed: must be a whole number/],
  [{ rate: 5 }, /^options\.rate: must be .*10.*1000.*, got 5$/],
  [{ sample_period: NaN }, 'options.sample_period: must be a finite number, got NaN'],
  [{ gains: { lateral: -1 } }, /^options\.gains\.lateral: must be .*, got -1$/],
  [{ gains: 3 }, 'options.gains: must be an object, got the number 3'],
  [{ nosie: 'none' }, /^options\.nosie: unknown key/],
  [{ gains: { alongg: 1 } }, /^options\.gains\.alongg: unknown key/],
  [{ gains: { slow_misalignment: 0.5, stop_misalignment: 0.4 } }, 'options.gains.stop_misalignment: must be above slow_misalignment (0.5), got 0.4'],
  [{ push: { tim: 1 } }, /^options\.push\.tim: unknown key/],
  [{ raw: 'yes' }, 'options.raw: must be true or false, got the string "yes"'],
  [{ file: '' }, 'options.file: must be a non-empty string, got the string ""'],
  ['high', 'options: must be an object such as {seed: 2, noise: "high"}, got the string "high"'],
  [[1], 'options: must be an object such as {seed: 2, noise: "high"}, got an array'],
  [{ noise: 'loud', rate: 0 }, /^options\.noise: .*\noptions\.rate: /],
];

test('bad options throw an Error naming the path of each bad option; the module tracks on', () => {
  for (const [options, message] of BAD_OPTIONS) {
    assert.throws(() => qs.track(smallScenario, undefined, options), (e) => {
      assert.ok(e instanceof Error, 'a real Error');
      if (message instanceof RegExp) assert.match(e.message, message, JSON.stringify(options));
      else assert.equal(e.message, message, JSON.stringify(options));
      return true;
    });
  }
  assert.throws(() => qs.track(42), { message: 'jsonText: must be a string (JSON text), got 42' });
  assert.throws(() => qs.track(smallScenario, { modes: ['hover'] }), { message: /^overrides: modes\[0\]: / });
  assert.equal(qs.track(smallScenario, undefined, { seed: 2 }).tracking.metrics.success, true, 'the module still tracks');
});

test('planner.track(request) is track() of the scenario with the request\'s start and goal, in the kept world', () => {
  const file = PAPER[0];
  const text = readText(file);
  const planner = qs.createPlanner(text, undefined, { file });
  try {
    const builds = qs.memoryStats().worldBuilds;
    const r = planner.track({ tracking: { seed: 4, noise: 'high' } });
    assert.equal(qs.memoryStats().worldBuilds, builds, 'no world built: the Planner\'s');
    const ref = qs.track(text, undefined, { file, seed: 4, noise: 'high' });
    assert.deepEqual(withoutTime(r.tracking), withoutTime(ref.tracking), 'the same run');
    assert.equal(r.metrics.cost, ref.metrics.cost);
    assert.equal(r.trajectory.metrics.execution_time, ref.trajectory.metrics.execution_time);
    assert.ok(r.trajectory.samples.t instanceof Float64Array, 'the trajectory as columns, as planner.plan() gives it');
    assert.equal(r.trajectory.samples.count, ref.trajectory.samples.length);

    // a moved goal: the scenario with that goal written into it
    const goal = { ...planner.goal, x: planner.goal.x - 0.5 };
    const moved = planner.track({ goal, raw: true, tracking: null });
    const movedRef = qs.track(JSON.stringify({ ...JSON.parse(text), goal }), undefined, { file, raw: true });
    assert.equal(moved.success, true);
    assert.deepEqual(withoutTime(moved.tracking), withoutTime(movedRef.tracking), 'the moved goal tracked as track() does');
    assert.deepEqual(planner.track().tracking.options, track(file).tracking.options, 'no request: the default options');

    // what planner.plan() answers for a request out of the map: no run
    const out = planner.track({ goal: { x: 1e6, y: 1, theta: 0 } });
    assert.equal(out.reason, 'out_of_map');
    assert.equal('tracking' in out, false);
  } finally {
    planner.dispose();
  }
});

test('planner.track(): bad requests throw with the request\'s paths; after dispose() it throws', () => {
  const planner = qs.createPlanner(smallScenario);
  const cases = [
    [{ tracking: { noise: 'x' } }, 'request: tracking.noise: must be "none", "default" or "high", got the string "x"'],
    [{ tracking: { seed: -2, rate: 'fast' } }, /^request: tracking\.seed: .*\nrequest: tracking\.rate: must be a number, got the string "fast"$/],
    [{ tracking: 5 }, 'request: tracking: must be an object, got the number 5'],
    [{ raw: 1 }, 'request: raw: must be true or false, got 1'],
    [{ trace: true }, 'request: trace: unknown key (expected start, goal, tracking, raw or cancel)'],
    [{ trajectory: true }, 'request: trajectory: unknown key (expected start, goal, tracking, raw or cancel)'],
    [{ goal: { x: NaN, y: 1, theta: 0 } }, 'request: goal.x: must be a finite number, got NaN'],
    ['x', 'request: must be an object such as {start, goal}, got the string "x"'],
  ];
  for (const [request, message] of cases) {
    assert.throws(() => planner.track(request), (e) => {
      assert.ok(e instanceof Error);
      if (message instanceof RegExp) assert.match(e.message, message);
      else assert.equal(e.message, message);
      return true;
    }, JSON.stringify(request));
  }
  assert.equal(planner.track({ tracking: { seed: 3 } }).tracking.metrics.success, true, 'the Planner tracks on');
  const { track: unbound } = planner;
  assert.throws(() => unbound({}), { message: 'planner.track(): not called on a Planner (call it as planner.track(…))' });
  planner.dispose();
  assert.throws(() => planner.track(), { message: 'planner.track(): this Planner was disposed; create another with createPlanner()' });
});
