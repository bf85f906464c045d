// The WebAssembly module plans every scenario exactly as the native CLI does: `plan()` returns the object of
// `quadsteer plan FILE --out` (numbers within 1e-9: the builds share -ffp-contract=off but not their libm), and
// `planWithTrace()` that of `--trace`. The native results are produced here, in this run.
import assert from 'node:assert/strict';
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
  // Everything else, field by field (time_ms is a measurement, not a result).
  assertClose(wasm, native, { ignore: ['time_ms', ...JS_EXTRAS] });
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
