// The API returns plain values only: 1,000 consecutive plans (and a few hundred errors) leave the WebAssembly
// heap, the allocator's bytes in use and embind's value handles where they were after the first 10 plans.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { qs, smallScenario } from './helpers.mjs';

function snapshot() {
  const m = qs.memoryStats();
  const handles = qs.count_emval_handles();  // embind's live JS-value handles
  return { buffer: qs.HEAP8.buffer.byteLength, heapSize: m.heapSize, inUse: m.mallocInUse, handles };
}

function assertNoGrowth(after, before, what) {
  assert.equal(after.heapSize, after.buffer, 'memoryStats().heapSize is the memory buffer size');
  assert.ok(after.buffer <= before.buffer, `${what}: memory grew from ${before.buffer} to ${after.buffer} bytes`);
  assert.ok(after.inUse <= before.inUse, `${what}: malloc'd bytes in use grew from ${before.inUse} to ${after.inUse}`);
  assert.ok(after.handles <= before.handles, `${what}: embind handles grew from ${before.handles} to ${after.handles}`);
}

test('1,000 consecutive plans leave the heap no larger than after the first 10', () => {
  let result;
  for (let i = 0; i < 10; i++) result = qs.plan(smallScenario);
  assert.equal(result.success, true);
  const before = snapshot();
  for (let i = 10; i < 1000; i++) result = qs.plan(smallScenario);
  assert.equal(result.success, true);
  assertNoGrowth(snapshot(), before, 'after 1,000 plans');
});

test('errors and traced plans do not leak either', () => {
  const calls = [
    () => qs.plan('{"map": '),
    () => qs.plan(smallScenario, { modes: ['hover'] }),
    () => qs.curve('hover', [0, 0, 0], [1, 0, 0]),
    () => qs.wheelStates('ackermann', NaN, 0),
    () => qs.plan(42),
  ];
  const round = () => {
    for (const call of calls) assert.throws(call, Error);
    qs.planWithTrace(smallScenario);
    qs.curve('all', [0, 0, 0], [1, 0.5, 0.2]);
    qs.wheelStates('lateral', 1, 0.2);
    qs.validateScenario('{"map": 3}');
  };
  for (let i = 0; i < 10; i++) round();
  const before = snapshot();
  for (let i = 0; i < 200; i++) round();
  assertNoGrowth(snapshot(), before, 'after 200 rounds of errors');
});
