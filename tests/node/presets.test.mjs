// The demo's presets (every scenarios/*.json) give every student the teacher's numbers: no plan of a preset is
// decided by the wall clock (a search stopped by time_limit_ms depends on the machine's speed), the same plan twice
// is the same, and each preset shows what its description says — every "(MODE mode)" it names is used by the
// multi-modal path. A demo preset must name at least one.
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import { qs, readText, scenarioFiles } from './helpers.mjs';

const MODE_NAMED = /\((ackermann|lateral|parallel|spin) mode\)/g;

function plan(file, overrides) {
  return qs.plan(readText(file), overrides, { file });
}

/** Which budget ended each search of a plan, and how many nodes it expanded: the plan's fingerprint. */
function budgets(result) {
  return Object.entries(result.searches || {}).map(([k, s]) => `${k}:${s.stopped_by}:${s.expansions}`).join(' ');
}

for (const file of scenarioFiles) {
  const name = path.basename(file, '.json');
  test(`${name}: no search is stopped by the clock, and the plan repeats exactly`, () => {
    for (const overrides of [undefined, { modes: ['ackermann'] }]) {
      const first = plan(file, overrides);
      for (const [key, s] of Object.entries(first.searches || {}))
        assert.notEqual(s.stopped_by, 'time', `${name} ${overrides ? 'baseline' : 'multi-modal'}: the ${key} search hit the time limit`);
      const again = plan(file, overrides);
      assert.equal(budgets(again), budgets(first));
      assert.equal(again.success, first.success);
      if (first.success) assert.equal(again.metrics.cost, first.metrics.cost);
    }
  });

  test(`${name}: the multi-modal path uses every mode its description names`, () => {
    const description = JSON.parse(readText(file)).description || '';
    const named = [...description.matchAll(MODE_NAMED)].map((m) => m[1]);
    if (name.startsWith('demo-')) assert.ok(named.length > 0, `${name}: a demo names the modes it shows, as "(parallel mode)"`);
    const result = plan(file);
    assert.ok(result.success, `${name}: ${result.reason}`);
    const used = new Set(result.segments.map((s) => s.mode));
    for (const mode of named) assert.ok(used.has(mode), `${name} promises ${mode}; the path uses ${[...used].join(', ')}`);
  });
}
