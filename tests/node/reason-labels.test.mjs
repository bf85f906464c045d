// The page never shows the module's codes: every reason, stop cause and path source a plan's result can carry
// has words (web/js/config.js reasonLabel) without underscores, and the failure sentences (failureMessage) say
// "enable …" only when some mode is off, naming it, and never "every reachable pose was searched" when nothing
// was. The codes are read from the module's own sources (core/src: reason_name, stop_name, source_name) and its
// types (packages/quadsteer/index.d.ts), and produced by planning, so that a code added there fails here.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { qs, root } from './helpers.mjs';

const { failureMessage, reasonLabel, searched, stopWords } = await import(path.join(root, 'web', 'js', 'config.js'));

const read = (file) => fs.readFileSync(path.join(root, file), 'utf8');

/** The names a C++ name function returns (its string literals but the fallback "unknown"), in the function `name`. */
function cppNames(file, name) {
  const text = read(file);
  const start = text.indexOf(`std::string_view ${name}(`);
  assert.ok(start >= 0, `${file} has ${name}`);
  const body = text.slice(start, text.indexOf('\n}\n', start));
  return [...body.matchAll(/"([a-z_]+)"/g)].map((m) => m[1]).filter((n) => n !== 'unknown');
}

/** The string literals of a TypeScript union type `export type Name = | 'a' | 'b';`. */
function tsUnion(name) {
  const text = read('packages/quadsteer/index.d.ts');
  const start = text.indexOf(`export type ${name} =`);
  assert.ok(start >= 0, `index.d.ts has ${name}`);
  const body = text.slice(start, text.indexOf("';\n", start) + 1).replace(/\/\*\*[^]*?\*\//g, ''); // the comments left out
  return [...body.matchAll(/'([a-z_]+)'/g)].map((m) => m[1]);
}

const REASONS = cppNames('core/src/plan/planner.cpp', 'reason_name');
const STOPS = cppNames('core/src/search/search_report.cpp', 'stop_name');
const SOURCES = cppNames('core/src/plan/planner.cpp', 'source_name');

test('the codes read from the sources are the types\' codes', () => {
  assert.deepEqual([...REASONS].sort(), ['none', ...tsUnion('FailureReason')].sort());
  assert.deepEqual([...STOPS].sort(), [...tsUnion('StopCause')].sort());
  assert.deepEqual([...SOURCES].sort(), [...tsUnion('PathSource')].sort());
  assert.ok(REASONS.includes('goal_in_collision') && STOPS.includes('expansions') && SOURCES.includes('single_mode'));
});

test('every reason, stop cause and path source has words without underscores', () => {
  for (const code of [...REASONS, ...STOPS, ...SOURCES]) {
    const label = reasonLabel(code);
    assert.ok(label.length > 0, code);
    assert.doesNotMatch(label, /_/, `${code} → "${label}"`);
    assert.notEqual(label, code, `${code} has words of its own`);
  }
  assert.equal(reasonLabel('goal_in_collision'), 'goal blocked');
  assert.equal(reasonLabel('no_path'), 'no path exists');
  for (const code of STOPS) for (const converged of [true, false]) assert.doesNotMatch(stopWords(code, converged), /_/);
  // a code a newer module might add is still shown without underscores
  assert.equal(reasonLabel('some_new_reason'), 'some new reason');
});

const ALL = ['ackermann', 'lateral', 'parallel', 'spin'];
const rect = (x, y, w, h) => ({ type: 'rect', x, y, w, h });
/** 6 m × 4 m: a wall across x = 3 with a gap of `gap` m at y = 2 (0: closed). */
const wall = (gap, modes, planner = {}) => JSON.stringify({
  name: 'wall', map: { width: 6, height: 4, resolution: 0.05,
    obstacles: gap ? [rect(3, 0, 0.2, 2 - gap / 2), rect(3, 2 + gap / 2, 0.2, 2 - gap / 2)] : [rect(3, 0, 0.2, 4)] },
  start: { x: 1.2, y: 2, theta: 0 }, goal: { x: 4.8, y: 2, theta: 0 },
  planner: { modes, time_limit_ms: 20000, xy_resolution: 0.2, theta_bins: 16, ...planner },
});
const plan = (text) => qs.plan(text);

/** A plan for each reason the module can be made to give, with the modes it was planned with. */
function failures() {
  const open = JSON.parse(wall(0, ALL));
  return [
    ['start_in_collision', { ...open, start: { x: 3.1, y: 2, theta: 0 } }],
    ['goal_in_collision', { ...open, goal: { x: 3.1, y: 2, theta: 0 } }],
    ['out_of_map', { ...open, start: { x: 0.1, y: 2, theta: 0 } }],
    ['no_path', open], // the wall closes the map: seen before the first expansion
    ['no_path', JSON.parse(wall(0.55, ALL))], // a gap the robot cannot pass: every reachable pose searched
    ['budget_exhausted', JSON.parse(wall(0.55, ALL, { max_expansions: 50 }))],
  ].map(([reason, doc]) => ({ reason, doc, result: plan(JSON.stringify(doc)) }));
}
const FAILED = failures();

test('every code a plan returns has its words', () => {
  const results = [...FAILED.map((f) => f.result), plan(wall(1.6, ALL))];
  const seen = new Set();
  for (const r of results) {
    const codes = [r.reason, r.metrics.stopped_by, r.metrics.produced_by, ...Object.values(r.searches || {}).map((s) => s.stopped_by)].filter(Boolean);
    for (const code of codes) {
      assert.ok([...REASONS, ...STOPS, ...SOURCES].includes(code), `${code} is a known code`);
      assert.doesNotMatch(reasonLabel(code), /_/);
      seen.add(code);
    }
  }
  for (const reason of ['none', 'start_in_collision', 'goal_in_collision', 'out_of_map', 'no_path', 'budget_exhausted']) assert.ok(seen.has(reason), reason);
});

test('the failure sentences: no codes, "enable" only for modes that are off, and no search claimed when none ran', () => {
  for (const { reason, doc, result } of FAILED) {
    assert.equal(result.reason, reason, JSON.stringify(doc.planner));
    const all = failureMessage(result, doc.planner);
    assert.doesNotMatch(all, /_/, all);
    assert.doesNotMatch(all, /enable/i, `all four modes on: ${all}`);
    if (!searched(result)) assert.doesNotMatch(all, /every reachable pose was searched/i, `${reason} at ${result.metrics.expansions} expansions: ${all}`);
    else assert.ok(result.metrics.expansions > 0);
  }
  const zero = FAILED.find((f) => f.reason === 'no_path' && f.result.metrics.expansions === 0);
  const full = FAILED.find((f) => f.reason === 'no_path' && f.result.metrics.expansions > 0);
  assert.ok(zero && full, 'both kinds of no_path');
  assert.match(failureMessage(zero.result, zero.doc.planner), /before searching any pose/);
  assert.match(failureMessage(full.result, full.doc.planner), /every reachable pose was searched/);
  // the same searched problem with spin off: the sentence names it, and only it
  const threeModes = JSON.parse(wall(0.55, ['ackermann', 'lateral', 'parallel']));
  const three = plan(JSON.stringify(threeModes));
  assert.equal(three.reason, 'no_path');
  assert.match(failureMessage(three, threeModes.planner), /Or enable the mode that is off: spin\.$/);
  const two = JSON.parse(wall(0.55, ['ackermann', 'lateral'], { max_expansions: 50 }));
  assert.match(failureMessage(plan(JSON.stringify(two)), two.planner), /Or enable a mode that is off: parallel or spin\.$/);
  // the Hybrid A* baseline drives Ackermann alone by definition: no mode advice for it
  const base = plan(JSON.stringify({ ...threeModes, planner: { ...threeModes.planner, modes: ['ackermann'] } }));
  assert.equal(base.reason, 'no_path');
  assert.doesNotMatch(failureMessage(base, threeModes.planner), /enable/i);
});
