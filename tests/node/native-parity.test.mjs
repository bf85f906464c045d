// The WebAssembly module plans every scenario exactly as the native CLI does: `plan()` returns the object of
// `quadsteer plan FILE --out`, number for number (the builds share -ffp-contract=off and the core's portable
// trigonometry, so the same input gives the same bits), and `planWithTrace()` that of `--trace`. The native results
// are produced here, in this run.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { assertClose, nativePlan, qs, readText, scenarioFiles } from './helpers.mjs';

/** The JS-only extras of plan(); everything else is the CLI's result object. */
const JS_EXTRAS = ['waypointArray', 'warnings'];

function assertSameResult(wasm, native) {
  assert.equal(wasm.success, native.success, 'success');
  assert.equal(wasm.reason, native.reason, 'reason');
  assert.equal(wasm.metrics.expansions, native.metrics.expansions, 'expansions');
  assert.deepEqual(
    wasm.segments.map((s) => [s.mode, s.direction]),
    native.segments.map((s) => [s.mode, s.direction]),
    'segment list',
  );
  // Everything else, field by field and exactly (time_ms is a measurement, not a result).
  assertClose(wasm, native, { tol: 0, ignore: ['time_ms', ...JS_EXTRAS] });
}

function assertWaypointArray(result) {
  const a = result.waypointArray;
  assert.ok(a instanceof Float64Array, 'waypointArray is a Float64Array');
  assert.equal(a.length, 3 * result.waypoints.length, 'waypointArray: 3 numbers per waypoint');
  result.waypoints.forEach((w, i) => {
    assert.equal(a[3 * i], w.x);
    assert.equal(a[3 * i + 1], w.y);
    assert.equal(a[3 * i + 2], w.theta);
  });
}

assert.ok(scenarioFiles.length > 0, 'no scenarios found');

for (const file of scenarioFiles) {
  test(`plan(${file}) equals quadsteer plan --out`, () => {
    const native = nativePlan(file);
    const wasm = qs.plan(readText(file), undefined, { file });
    assert.equal(native.status, wasm.success ? 0 : 3, 'native exit status agrees with success');
    assertSameResult(wasm, native.result);
    assert.equal('trace' in wasm, false, 'plan() records no trace');
    assertWaypointArray(wasm);
    assert.ok(Array.isArray(wasm.warnings));
  });

  test(`planWithTrace(${file}) equals quadsteer plan --trace --out`, () => {
    const native = nativePlan(file, ['--trace']).result;
    const wasm = qs.planWithTrace(readText(file), undefined, { file });
    assert.ok(Array.isArray(wasm.trace) && wasm.trace.length > 0, 'trace recorded');
    assert.equal(wasm.trace.length, native.trace.length, 'trace length');
    assert.ok(wasm.trace_generated.length > wasm.trace.length, 'generated nodes recorded beside the expanded ones');
    assert.ok(wasm.trace_connections.length > 0, 'the terminal connections recorded');
    assertSameResult(wasm, native);
  });
}

test('overrides are the CLI options: {modes: ["ackermann"]} = --modes ackermann, heuristic = --heuristic', () => {
  const file = scenarioFiles[0];
  const cases = [
    [{ modes: ['ackermann'] }, ['--modes', 'ackermann']],
    [{ heuristic: 'admissible', mode_selection: 'all' }, ['--heuristic', 'admissible', '--mode-selection', 'all']],
  ];
  for (const [overrides, args] of cases) {
    const native = nativePlan(file, args).result;
    const wasm = qs.plan(readText(file), overrides, { file });
    assertSameResult(wasm, native);
  }
});

/** Deterministic pseudo-random numbers in [0, 1) (mulberry32): the same problems on every run. */
function randomSource(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A 12 m × 8 m room with a few random boxes, start and goal at random poses and modes: nobody tuned these. */
function randomScenario(seed) {
  const r = randomSource(seed);
  const between = (lo, hi) => lo + (hi - lo) * r();
  const modes = ['ackermann', 'lateral', 'parallel', 'spin'];
  const obstacles = Array.from({ length: 2 + Math.floor(r() * 5) }, () => ({
    type: 'rect', x: between(3, 9), y: between(0, 7), w: between(0.2, 1.5), h: between(0.2, 2),
  }));
  return JSON.stringify({
    name: `random-${seed}`,
    map: { width: 12, height: 8, resolution: 0.05, obstacles },
    start: { x: between(0.8, 2.2), y: between(1, 7), theta: between(-Math.PI, Math.PI), mode: modes[Math.floor(r() * 4)] },
    goal: { x: between(9.8, 11.2), y: between(1, 7), theta: between(-Math.PI, Math.PI) },
    planner: { modes, max_expansions: 20000, time_limit_ms: 60000 },
  });
}

test('random problems: the module and the CLI give the same bits (12 seeded rooms, all four modes)', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'qs-parity-'));
  let planned = 0;
  for (let seed = 1; seed <= 12; ++seed) {
    const file = path.join(dir, `random-${seed}.json`);
    const text = randomScenario(seed);
    fs.writeFileSync(file, text);
    const native = nativePlan(file).result;
    const wasm = qs.plan(text, undefined, { file });
    assertSameResult(wasm, native);
    if (native.success) ++planned;
  }
  fs.rmSync(dir, { recursive: true, force: true });
  assert.ok(planned >= 6, `most random rooms have a path (${planned} of 12)`);
});
