// The TypeScript declarations of the package (packages/quadsteer/index.d.ts) against what the module really
// returns. Real calls (every preset planned, failures of every kind the planner can be made to give, traces,
// validation, curves, wheel states, benchmark, export, memory) are turned into a generated .ts file in which each
// output is a fresh object literal `satisfies` its declared type: TypeScript's excess-property check on fresh
// literals rejects a key the type lacks, and `satisfies` rejects a missing required key or a wrong value type, at
// every depth. So the declarations must match the outputs key for key. tsc --noEmit --strict (the root
// devDependency `typescript`) then checks that file, the module members the docs list, and a hand-written usage
// example; finally the same samples must FAIL against two deliberately broken copies of the declarations.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { before, test } from 'node:test';

import { qs, readText, root, scenarioFiles, smallScenario, tmpDir } from './helpers.mjs';

const declarations = path.join(root, 'packages', 'quadsteer', 'index.d.ts');
const tsc = path.join(root, 'node_modules', '.bin', 'tsc');
const work = fs.mkdtempSync(path.join(tmpDir, 'types-'));

// ---- real outputs ----------------------------------------------------------------------------------------

/** {name, type: the declared type in TypeScript (`Q.` = the declarations), value: the real output} */
const samples = [];
const sample = (name, type, value) => samples.push({ name, type, value });

const scenario = (extra) => JSON.stringify({ ...JSON.parse(smallScenario), ...extra });
/** 6 m × 3 m with a post in the middle, for start and goal in collision. */
const post = (extra) => JSON.stringify({
  name: 'post',
  map: { width: 6, height: 3, obstacles: [{ type: 'circle', x: 4, y: 1.5, r: 0.3 }] },
  start: { x: 1.5, y: 1.5, theta: 0 },
  goal: { x: 4.5, y: 1.5, theta: 0 },
  ...extra,
});
const walled = JSON.stringify({
  name: 'walled',
  map: { width: 6, height: 4, resolution: 0.1, obstacles: [
    { type: 'rect', x: 3.4, y: 1.0, w: 2.2, h: 0.2 }, { type: 'rect', x: 3.4, y: 2.8, w: 2.2, h: 0.2 },
    { type: 'rect', x: 3.4, y: 1.0, w: 0.2, h: 2.0 }, { type: 'rect', x: 5.4, y: 1.0, w: 0.2, h: 2.0 }] },
  start: { x: 1, y: 2, theta: 0 },
  goal: { x: 4.5, y: 2, theta: 0 },
});

function collectSamples() {
  sample('version()', 'string', qs.version());
  // Every preset: successes with trajectories (switches, dwells, spin's null curvature limit, smoothing states).
  for (const file of scenarioFiles) sample(`plan(${file})`, 'Q.PlanResult', qs.plan(readText(file), undefined, { file }));
  for (const file of ['scenarios/demo-corridor.json', 'scenarios/env2-s2.json']) {
    sample(`planWithTrace(${file})`, 'Q.TracedPlanResult', qs.planWithTrace(readText(file), { trace_limit: 300 }, { file }));
  }
  // Failures of every kind the planner can be made to give, and the optional keys' absence.
  const failures = {
    goal_in_collision: [post({ goal: { x: 4, y: 1.5, theta: 0 } })],
    start_in_collision: [post({ start: { x: 4, y: 1.5, theta: 0 } })],
    out_of_map: [scenario({ start: { x: 0, y: 1.5, theta: 0 } })],
    no_path: [walled],
    budget_exhausted: [readText('scenarios/env1-s1.json'), { max_expansions: 2 }],
    'budget_exhausted (set-up, message)': [readText('scenarios/demo-rosmap.json'), { time_limit_ms: 1 }, { file: 'scenarios/demo-rosmap.json' }],
  };
  for (const [reason, args] of Object.entries(failures)) {
    const result = qs.plan(...args);
    assert.equal(result.reason, reason.split(' ')[0], `the ${reason} case`);
    sample(`plan(): ${reason}`, 'Q.PlanResult', result);
    sample(`planWithTrace(): ${reason}`, 'Q.TracedPlanResult', qs.planWithTrace(...args));
  }
  sample('plan(): one mode (no single_mode search), warnings', 'Q.PlanResult',
    qs.plan(smallScenario, { modes: ['ackermann'], parallel_heading_tolerance_deg: 5 }));
  sample('plan(): trajectory disabled', 'Q.PlanResult', qs.plan(scenario({ trajectory: { enabled: false } })));
  sample('planWithTrace(): trace_limit 0', 'Q.TracedPlanResult', qs.planWithTrace(smallScenario, { trace_limit: 0 }));
  // track(): runs with and without noise, of the raw path, a run whose modes include spin, and a plan without a run
  sample('track(env2-s2)', 'Q.TrackResult', qs.track(readText('scenarios/env2-s2.json'), undefined, { file: 'scenarios/env2-s2.json' }));
  sample('track(demo-spin, high)', 'Q.TrackResult',
    qs.track(readText('scenarios/demo-spin.json'), undefined, { file: 'scenarios/demo-spin.json', noise: 'high', seed: 3 }));
  sample('track(): noise none, raw, options', 'Q.TrackResult',
    qs.track(smallScenario, { modes: ['ackermann'] }, { noise: 'none', raw: true, rate: 50, gains: { lateral: 20 } }));
  const failedTrack = qs.track(post({ goal: { x: 4, y: 1.5, theta: 0 } }));
  assert.equal('tracking' in failedTrack, false);
  sample('track(): goal_in_collision', 'Q.TrackResult', failedTrack);

  sample('validateScenario(): errors', 'Q.ValidationReport', qs.validateScenario('{"map": 3}'));
  sample('validateScenario(): warnings', 'Q.ValidationReport',
    qs.validateScenario(scenario({ planner: { theta_bin: 72 } }), { file: 'x.json' }));
  sample('validateScenario(): ok', 'Q.ValidationReport', qs.validateScenario(smallScenario));

  const poses = [[[0, 0, 0], [2, 1, 0.5]], [[1, 2, 0.3], { x: 1, y: 0.5, theta: 0.3 }], [[0, 0, 0.4], [0, 0, -2.5]]];
  for (const [from, to] of poses) {
    for (const options of [undefined, { choice: 'cheapest' }]) {
      sample(`curve('all', ${JSON.stringify([from, to, options])})`, 'Q.AllCurves', qs.curve('all', from, to, undefined, options));
    }
    for (const mode of ['ackermann', 'lateral', 'parallel', 'spin']) {
      sample(`curve('${mode}', ${JSON.stringify([from, to])})`, `Q.Curve<'${mode}'>`, qs.curve(mode, from, to));
    }
  }
  sample('curve(…, scenarioJson)', 'Q.AllCurves', qs.curve('all', [0, 0, 0], [2, 1, 0.5], readText(scenarioFiles[0])));
  for (const mode of ['ackermann', 'lateral', 'parallel', 'spin']) {
    sample(`wheelStates('${mode}')`, 'Q.WheelStates', qs.wheelStates(mode, 1, 0.3));
  }
  sample('wheelStates(…, scenarioJson)', 'Q.WheelStates', qs.wheelStates('lateral', -0.5, 0.2, smallScenario));
  sample('benchmarkPlan()', 'Q.BenchmarkResult', qs.benchmarkPlan(smallScenario, 3));
  sample('benchmarkPlan(): failure', 'Q.BenchmarkResult', qs.benchmarkPlan(walled, 1, { modes: ['ackermann'] }));
  sample('exportScenario()', 'string',
    qs.exportScenario(readText('scenarios/demo-rosmap.json'), { file: 'scenarios/demo-rosmap.json' }));
  sample('modeNames', "Q.Quadsteer['modeNames']", qs.modeNames);
  sample('phaseNames', "Q.Quadsteer['phaseNames']", qs.phaseNames);

  // createPlanner(): the planner's facts (its own properties) and its results, successes and failures.
  const corridor = 'scenarios/demo-corridor.json';
  const planner = qs.createPlanner(readText(corridor), { trace_limit: 200, parallel_heading_tolerance_deg: 5 }, { file: corridor });
  try {
    sample('createPlanner(): facts', 'Q.PlannerFacts', { ...planner });
    const { x, y } = planner.goal;
    const requests = {
      'the scenario as it is': undefined,
      'trace and trajectory': { trace: true, trajectory: true },
      'no trace, no trajectory': { trace: false, trajectory: false, start: null, goal: undefined },
      'a goal region': { goal: { x, y, theta: null, tolerance: { xy: 0.3 } }, trajectory: true },
      'another start': { start: { x: planner.start.x, y: planner.start.y, theta: 0.5, mode: 'lateral' } },
      'goal outside the map': { goal: { x: 1e6, y, theta: 0 } },
      'goal in collision (trace)': { goal: { x: 4, y: 3.3, theta: 0 }, trace: true },
      'warnings of the request': { start: { ...planner.start, theta: 7 } },
    };
    sample('planner.track()', 'Q.PlannerTrackResult', planner.track());
    sample('planner.track(): options, raw, moved goal', 'Q.PlannerTrackResult',
      planner.track({ goal: { x: planner.goal.x, y: planner.goal.y, theta: null, tolerance: { xy: 0.3 } }, raw: true,
        tracking: { seed: 9, noise: 'none' } }));
    sample('planner.track(): out of the map', 'Q.PlannerTrackResult', planner.track({ goal: { x: 1e6, y: planner.goal.y, theta: 0 } }));
    for (const [what, request] of Object.entries(requests)) {
      const result = planner.plan(request);
      const reason = /outside the map/.test(what) ? 'out_of_map' : /collision/.test(what) ? 'goal_in_collision' : 'none';
      assert.equal(result.reason, reason, `planner.plan(): ${what}`);
      sample(`planner.plan(): ${what}`, 'Q.PlannerResult', result);
    }
  } finally {
    planner.dispose();
  }
  const region = qs.createPlanner(scenario({ goal: { x: 2.5, y: 1.5, theta: null, tolerance: { xy: 0.2 }, mode: 'ackermann' } }));
  sample('createPlanner(): facts of a goal region', 'Q.PlannerFacts', { ...region });
  region.dispose();
  const budget = qs.createPlanner(readText('scenarios/env1-s1.json'), { max_expansions: 2 });
  sample('planner.plan(): budget_exhausted', 'Q.PlannerResult', budget.plan({ trace: true }));
  budget.dispose();

  sample('memoryStats()', 'Q.MemoryStats', qs.memoryStats());
}

// ---- generated TypeScript --------------------------------------------------------------------------------

/**
 * A value's type-relevant features: integers from −2 to 2 (literal types such as direction ±1) and strings stay,
 * other numbers become "n". Long arrays keep one element per distinct signature (plus the first and the last), so
 * every variant (each mode, phase, direction, null limit, …) reaches tsc without thousands of samples.
 */
function signature(value) {
  return JSON.stringify(value, (_, v) => (typeof v === 'number' && !(Number.isInteger(v) && Math.abs(v) <= 2) ? 'n' : v));
}
function representatives(array) {
  if (array.length <= 8) return array;
  const seen = new Set();
  return array.filter((v, i) => {
    const s = signature(v);
    const keep = i === 0 || i === array.length - 1 || !seen.has(s);
    seen.add(s);
    return keep;
  });
}

/** The value as a TypeScript expression, one key per line, indented by depth. */
function literal(value, at) {
  const indent = '  '.repeat(at.split(/[.[]/).length);
  if (value === null) return 'null';
  if (value === undefined) return 'undefined';
  switch (typeof value) {
    case 'boolean': return String(value);
    case 'string': return JSON.stringify(value);
    case 'number':
      assert.ok(Number.isFinite(value), `${at}: ${value} is not finite (results hold finite numbers only)`);
      return Object.is(value, -0) ? '-0' : String(value);
    case 'object': break;
    default: assert.fail(`${at}: a ${typeof value} in a result`);
  }
  if (ArrayBuffer.isView(value)) {
    // The elements' values do not matter to the type: a few stand for all.
    return `new ${value.constructor.name}([${Array.from(value.slice(0, 6)).join(', ')}])`;
  }
  if (Array.isArray(value)) {
    if (value.every((v) => v === null || typeof v !== 'object')) {
      return `[${value.map((v, i) => literal(v, `${at}[${i}]`)).join(', ')}]`;
    }
    const parts = representatives(value).map((v) => literal(v, `${at}[${value.indexOf(v)}]`));
    return `[\n${parts.map((p) => `${indent}  ${p}`).join(',\n')}\n${indent}]`;
  }
  assert.equal(Object.getPrototypeOf(value), Object.prototype, `${at}: a plain object expected`);
  const entries = Object.entries(value).map(
    ([k, v]) => `${indent}  ${/^[A-Za-z_$][\w$]*$/.test(k) ? k : JSON.stringify(k)}: ${literal(v, `${at}.${k}`)}`,
  );
  return `{\n${entries.join(',\n')}\n${indent}}`;
}

/** samples.ts: `export const s0 = <literal> satisfies <type>;` per sample, and a map of lines to sample paths. */
function samplesSource() {
  const header = ["import type * as Q from 'quadsteer';", ''];
  const out = [...header];
  const origin = header.map(() => '');
  samples.forEach(({ name, type, value }, i) => {
    const text = `// ${name}\nexport const s${i} = ${literal(value, 'result')} satisfies ${type};\n`;
    // Attribute every line of the literal to the sample and, by its key, to a path inside it.
    const stack = [];
    for (const line of text.split('\n')) {
      const m = /^\s*(?:"([^"]+)"|([A-Za-z_$][\w$]*)):/.exec(line);
      const key = m?.[1] ?? m?.[2];
      const depth = line.search(/\S/) / 2 - 1;
      if (key !== undefined) { stack.length = Math.max(depth, 0); stack[depth] = key; }
      if (!line.startsWith(' ')) stack.length = 0;  // the sample's first and last lines: the whole sample
      out.push(line);
      origin.push(`${name}${stack.length ? ': ' + stack.filter(Boolean).join('.') : ''}`);
    }
  });
  return { text: out.join('\n'), origin };
}

/** A value's own and inherited property names (up to Object.prototype), as a TypeScript union of literals. */
function memberUnion(value) {
  const names = new Set();
  for (let o = value; o && o !== Object.prototype && o !== Function.prototype; o = Object.getPrototypeOf(o)) {
    for (const k of Object.getOwnPropertyNames(o)) if (k !== 'constructor') names.add(k);
  }
  return [...names].map((n) => JSON.stringify(n)).join(' | ');
}

/**
 * members.ts: the functions docs/js-api.md documents are declared, every declared member of the module exists,
 * and a Planner's members are exactly the declared ones.
 */
function membersSource() {
  const docs = fs.readFileSync(path.join(root, 'docs', 'js-api.md'), 'utf8');
  const documented = [...docs.matchAll(/^## (\w+)\(/gm)].map((m) => m[1]);
  assert.ok(documented.includes('plan') && documented.length >= 9, `docs/js-api.md's function headings: ${documented}`);
  const present = Object.keys(qs).filter((k) => qs[k] !== undefined);
  const plannerObject = qs.createPlanner(smallScenario);
  plannerObject.dispose();
  const union = (names) => names.map((n) => JSON.stringify(n)).join(' | ');
  return [
    "import type { Quadsteer } from 'quadsteer';",
    `type Documented = ${union(documented)};`,
    `type Present = ${union(present)};`,
    '/** A documented function the declarations lack (must be never). */',
    'type Undeclared = Exclude<Documented, keyof Quadsteer>;',
    '/** A declared member the real module does not have (must be never). */',
    'type Missing = Exclude<keyof Quadsteer, Present>;',
    'export const undeclared: [Undeclared] extends [never] ? true : Undeclared = true;',
    'export const missing: [Missing] extends [never] ? true : Missing = true;',
    "import type { Planner } from 'quadsteer';",
    `type PlannerPresent = ${memberUnion(plannerObject)};`,
    'export const plannerUndeclared: [Exclude<PlannerPresent, keyof Planner>] extends [never] ? true : Exclude<PlannerPresent, keyof Planner> = true;',
    'export const plannerMissing: [Exclude<keyof Planner, PlannerPresent>] extends [never] ? true : Exclude<keyof Planner, PlannerPresent> = true;',
    '',
  ].join('\n');
}

/** usage.ts: what a user writes (README style) type-checks. */
const usageSource = `
import loadQuadsteer, { loadQuadsteer as named, type PlanResult, type Quadsteer } from 'quadsteer';

declare const console: { log(...values: unknown[]): void };
declare function readFileSync(file: string, encoding: 'utf8'): string;

export async function main(): Promise<number> {
  const qs: Quadsteer = await loadQuadsteer({ root: false });
  const other = await named({ wasmBinary: new Uint8Array(0) });
  const file = 'scenarios/demo-corridor.json';
  const text = readFileSync(file, 'utf8');
  try {
    const result: PlanResult = qs.plan(text, { modes: ['ackermann', 'lateral'], time_limit_ms: 500 }, { file });
    if (!result.success) {
      console.log('no path:', result.reason, result.message ?? '', result.metrics.expansions);
      return NaN;
    }
    const t = result.metrics.cost_terms;
    console.log(result.metrics.cost, t.length + t.reverse + t.steer + t.steer_change + t.direction_change + t.switch);
    console.log(result.metrics.first_solution.cost, result.metrics.produced_by, result.searches.main.lower_bound);
    const a: Float64Array = result.waypointArray;
    for (let i = 0; i + 2 < a.length; i += 3) console.log(a[i], a[i + 1], a[i + 2]);
    for (const w of result.waypoints) console.log(w.mode, w.wheels[3].angle);
    const execution: number | undefined = result.trajectory?.metrics.execution_time;
    const tracked = qs.track(text, { modes: ['ackermann'] }, { file, seed: 2, noise: 'high', raw: true, gains: { lateral: 20 } });
    if (tracked.success) {
      const m = tracked.tracking.metrics;
      console.log(m.overall.mean_lateral, m.per_mode.ackermann?.max_lateral, m.collision, tracked.trajectory.metrics.execution_time);
      for (const s of tracked.tracking.samples) console.log(s.t, s.lateral_error, s.wheels_actual[0], s.mode);
    }
    const traced = qs.planWithTrace(text, { trace_limit: 100 });
    for (const n of traced.trace ?? []) if (n.parent >= 0) console.log(n.x, n.mode);
    const [ackermann, , , spin] = qs.curve('all', [0, 0, 0], { x: 2, y: 1, theta: 0.5 });
    if (ackermann.exists) console.log(ackermann.word, ackermann.length, ackermann.waypoints.length);
    console.log(spin.mode, qs.curve('parallel', [0, 0, 0], [1, 0, 0], undefined, { choice: 'cheapest' }).exists);
    const [fl] = qs.wheelStates('ackermann', 1.0, 0.3);
    const report = qs.validateScenario('{"map": 3}');
    for (const e of report.errors) console.log([e.file, e.path, e.message].filter(Boolean).join(': '));
    const { times_ms, median_ms } = qs.benchmarkPlan(text, 20, null, { file });
    console.log(fl.speed, times_ms.length, median_ms, JSON.parse(qs.exportScenario(text)), qs.memoryStats().heapSize);
    console.log(other.version(), execution);
    const planner = qs.createPlanner(text, { trace_limit: 100 }, { file });
    try {
      const moved = planner.plan({ goal: { x: 3, y: 2, theta: null, tolerance: { xy: 0.2 } }, trace: true });
      if (moved.success) console.log(moved.metrics.first_solution.expansions, moved.trajectory?.samples.count);
      const { pose, count, mode } = moved.waypoints;
      for (let i = 0; i < count; i++) console.log(pose[3 * i], qs.modeNames[mode[i]]);
      console.log(planner.start.mode, planner.goal.theta ?? 'any heading', planner.map.origin[0], planner.disposed);
      // @ts-expect-error: the planner's facts are read-only
      planner.start.x = 1;
      const run = planner.track({ goal: { x: 3, y: 2 }, tracking: { seed: 4 }, raw: false });
      if (run.success) console.log(run.tracking.metrics.goal_position_error, run.trajectory.samples.count);
      // @ts-expect-error: the tracking options are exact
      planner.track({ tracking: { sead: 4 } });
      const { plan } = planner;
      // @ts-expect-error: plan() must be called on its Planner
      plan({});
    } finally {
      planner.dispose();
    }
    return result.metrics.cost;
  } catch (e) {
    if (e instanceof Error) console.log(e.message);
    throw e;
  }
}

declare const qs: Quadsteer;
// @ts-expect-error: 'hover' is not a mode
qs.wheelStates('hover', 1, 0);
// @ts-expect-error: a misspelt planner key is an error, not a silently ignored warning
qs.plan('{}', { time_limit: 500 });
// @ts-expect-error: a pose has three numbers
qs.curve('spin', [0, 0], [0, 0, 1]);
// @ts-expect-error: first_solution exists only on success
qs.plan('{}').metrics.first_solution;
// @ts-expect-error: 'loud' is no noise level
qs.track('{}', null, { noise: 'loud' });
// @ts-expect-error: a failed plan has no tracking run
qs.track('{}').tracking;
`;

/** Writes the sources and a tsconfig resolving 'quadsteer' to `dts`; returns tsc's exit status and output. */
function typeCheck(dir, dts, sources) {
  fs.mkdirSync(dir, { recursive: true });
  for (const [name, text] of Object.entries(sources)) fs.writeFileSync(path.join(dir, name), text);
  fs.writeFileSync(path.join(dir, 'tsconfig.json'), JSON.stringify({
    compilerOptions: {
      target: 'ES2022',
      lib: ['ES2022'],  // no DOM: the declarations must serve Node users as they are
      module: 'preserve',
      moduleResolution: 'bundler',
      types: [],
      strict: true,
      exactOptionalPropertyTypes: true,  // an optional result key is absent, never present as undefined
      noEmit: true,
      skipLibCheck: false,
      paths: { quadsteer: [dts] },
    },
    files: Object.keys(sources),
  }, null, 2));
  const r = spawnSync(tsc, ['-p', path.join(dir, 'tsconfig.json'), '--noEmit', '--strict', '--pretty', 'false'], {
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
  assert.ok(!r.error, `cannot run ${tsc} (npm install): ${r.error}`);
  return { status: r.status, output: `${r.stdout}${r.stderr}` };
}

/** tsc's errors, each samples.ts line named by its sample and key path. */
function explain(output, origin) {
  return output
    .split('\n')
    .filter(Boolean)
    .map((line) => {
      const m = /samples\.ts\((\d+),\d+\)/.exec(line);
      return m ? `${line}\n    (sample ${origin[Number(m[1]) - 1]})` : line;
    })
    .join('\n');
}

// ---- the tests -------------------------------------------------------------------------------------------

let generated, sources;
before(() => {
  collectSamples();
  generated = samplesSource();
  sources = { 'samples.ts': generated.text, 'members.ts': membersSource(), 'usage.ts': usageSource };
});

test('every real output matches its declared type key for key, and the usage example type-checks', () => {
  const { status, output } = typeCheck(path.join(work, 'real'), declarations, sources);
  assert.equal(status, 0, `tsc --noEmit --strict rejected the declarations:\n${explain(output, generated.origin)}`);
});

test('the check fails when the declarations lose a key or gain a required one', () => {
  const text = fs.readFileSync(declarations, 'utf8');
  const block = /export interface PlanMetricsBase \{[\s\S]*?\n\}/.exec(text)?.[0];
  assert.ok(block && /\n {2}converged: boolean;/.test(block), 'index.d.ts: interface PlanMetricsBase with converged');
  const broken = {
    'metrics without converged': [block.replace(/\n {2}converged: boolean;/, ''), /'converged' does not exist/],
    'metrics with a required bogus key': [block.replace(/\n\}$/, '\n  bogus_key: number;\n}'), /bogus_key/],
  };
  for (const [what, [replacement, expected]] of Object.entries(broken)) {
    const dir = path.join(work, what.replace(/\W+/g, '-'));
    fs.mkdirSync(dir, { recursive: true });
    const dts = path.join(dir, 'index.d.ts');
    fs.writeFileSync(dts, text.replace(block, replacement));
    const { status, output } = typeCheck(dir, dts, { 'samples.ts': generated.text });
    assert.notEqual(status, 0, `${what}: tsc accepted the samples`);
    assert.match(output, expected, `${what}: tsc's complaint`);
  }
});

test('waypointArray is the Float64Array the declarations promise, stride 3 over the waypoints', () => {
  for (const { name, value } of samples.filter((s) => /^Q\.(Traced)?PlanResult$/.test(s.type))) {
    assert.ok(value.waypointArray instanceof Float64Array, name);
    assert.equal(value.waypointArray.length, 3 * value.waypoints.length, name);
  }
});
