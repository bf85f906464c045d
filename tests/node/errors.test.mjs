// Bad input throws a JS Error whose message is what the CLI prints after "error: "; a plan that simply fails is a
// result with success false; after either, the module plans as before.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { cliErrorMessage, nativePlan, qs, runCli, smallScenario, writeScenario } from './helpers.mjs';

const small = JSON.parse(smallScenario);
const variant = (change) => {
  const s = structuredClone(small);
  change(s);
  return JSON.stringify(s, null, 2);
};

/** Scenario texts the parser rejects, with what each message must say. */
const BAD_INPUT = {
  'malformed JSON': ['{"map": {"width": 4,, "height": 3}}', /invalid JSON at line 1, column 21/],
  'truncated JSON': ['{"map": ', /invalid JSON at line 1, column 9: .*unexpected end of input/],
  'unknown start mode': [variant((s) => (s.start.mode = 'sideways')), /start\.mode: .*sideways/],
  'unknown planner mode': [variant((s) => (s.planner = { modes: ['ackermann', 'hover'] })), /planner\.modes\[1\]/],
  'a number too large for a double (JSON has no NaN)': [
    variant((s) => (s.start.x = 'BIG')).replace('"BIG"', '1e999'),
    /start\.x: must be a finite number, got a number too large for a double \(1e999\)/,
  ],
  '"NaN" as a string': [variant((s) => (s.goal.theta = 'NaN')), /goal\.theta: must be a number, got the string "NaN"/],
  'not an object': ['[1, 2]', /a scenario must be a JSON object, got an array/],
};

function assertStillPlans() {
  const r = qs.plan(smallScenario);
  assert.equal(r.success, true, 'a good plan right after the error succeeds');
  assert.equal(r.waypointArray.length, 3 * r.waypoints.length);
}

for (const [name, [text, pattern]] of Object.entries(BAD_INPUT)) {
  test(`${name}: Error with the CLI's message, then the module still plans`, () => {
    // As the CLI prints it, for the same text in a file of the same name.
    const file = writeScenario(text);
    const native = runCli(['plan', file]);
    assert.equal(native.status, 2, `CLI exit status (stderr: ${native.stderr})`);
    const expected = cliErrorMessage(native.stderr);
    assert.match(expected, pattern);
    assert.throws(() => qs.plan(text, undefined, { file }), (e) => e instanceof Error && e.message === expected);

    // In memory, the text is labelled "scenario".
    assert.throws(
      () => qs.plan(text),
      (e) => e instanceof Error && e.message === expected.replaceAll(`${file}: `, 'scenario: '),
    );
    // planWithTrace and validateScenario read the text the same way; validateScenario reports instead of throwing.
    assert.throws(() => qs.planWithTrace(text), (e) => e instanceof Error && e.message.startsWith('scenario: '));
    const report = qs.validateScenario(text);
    assert.equal(report.ok, false);
    assert.equal(
      report.errors.map((i) => [i.file, i.path, i.message].filter(Boolean).join(': ')).join('\n'),
      expected.replaceAll(`${file}: `, 'scenario: '),
    );
    assertStillPlans();
  });
}

test('a start inside an obstacle is a failed plan, not an error (as quadsteer plan --out)', () => {
  const text = variant((s) => {
    s.map.obstacles.push({ type: 'rect', x: 0.5, y: 1.0, w: 1.0, h: 1.0 });
  });
  const file = writeScenario(text);
  const native = nativePlan(file);
  assert.equal(native.status, 3);
  const r = qs.plan(text, undefined, { file });
  assert.equal(r.success, false);
  assert.equal(r.reason, 'start_in_collision');
  assert.equal(native.result.reason, 'start_in_collision');
  assert.deepEqual(r.waypoints, []);
  assert.equal(r.waypointArray.length, 0);
  assertStillPlans();
});

test('bad overrides: Error naming the key, labelled "overrides"', () => {
  const cases = [
    [{ modes: ['ackermann', 'hover'] }, /^overrides: modes\[1\]: .*hover/],
    [{ heuristic_weight: NaN }, /^overrides: heuristic_weight: must be a finite number/],
    [{ heuristic_weight: '2' }, /^overrides: heuristic_weight: must be a number, got the string "2"/],
    [{ theta_bins: 0 }, /^overrides: theta_bins: /],
    // The start mode must stay enabled: a consistency problem of the scenario as planned.
    [{ modes: ['lateral'] }, /^scenario: start\.mode: /],
    [[1, 2], /^overrides: /],
    [(() => { const o = {}; o.self = o; return o; })(), /^overrides: self\.self.*: nested too deeply/],
  ];
  for (const [overrides, pattern] of cases) {
    assert.throws(() => qs.plan(smallScenario, overrides), (e) => e instanceof Error && pattern.test(e.message),
                  String(pattern));
    assertStillPlans();
  }
  // An unknown key throws, as in a scenario's "planner" section, with the key it was probably meant to be.
  assert.throws(() => qs.plan(smallScenario, { no_such_key: 1 }), { message: 'overrides: no_such_key: unknown key' });
  assert.throws(() => qs.plan(smallScenario, { theta_bin: 36 }),
    { message: 'overrides: theta_bin: unknown key; did you mean "theta_bins"?' });
  assertStillPlans();
});

test('bad arguments of curve() and wheelStates(): Error naming the argument', () => {
  const cases = [
    [
      () => qs.curve('hover', [0, 0, 0], [1, 0, 0]),
      "mode: unknown mode 'hover' (ackermann, lateral, parallel, spin or all)",
    ],
    [() => qs.curve('lateral', [0, 0, 0], { x: 1, y: 0, theta: NaN }), 'to.theta: must be a finite number, got NaN'],
    [() => qs.curve('lateral', [0, 0], [1, 0, 0]), 'from: must be [x, y, theta], got an array of 2 values'],
    [() => qs.curve('all', '0,0,0', [1, 0, 0]), 'from: must be {x, y, theta} or [x, y, theta], got the string "0,0,0"'],
    [() => qs.curve('all', undefined, [1, 0, 0]), 'from: must be {x, y, theta} or [x, y, theta], got undefined'],
    [() => qs.curve('all', [0, 0, 0], [1, 0, 0], '{"map"'), /^scenario: invalid JSON at line 1/],
    [() => qs.wheelStates('all', 1, 0), "mode: unknown mode 'all' (ackermann, lateral, parallel or spin)"],
    [() => qs.wheelStates('ackermann', NaN, 0), 'v: must be a finite number, got NaN'],
    [() => qs.wheelStates('ackermann', 1, Infinity), 'phi: must be a finite number, got Infinity'],
    [() => qs.plan(42), 'jsonText: must be a string (JSON text), got 42'],
    [() => qs.plan(smallScenario, undefined, { file: 7 }), 'options.file: must be a non-empty string, got 7'],
    [() => qs.validateScenario({}), 'jsonText: must be a string (JSON text), got an object'],
  ];
  for (const [call, message] of cases) {
    const matches = (text) => (message instanceof RegExp ? message.test(text) : text === message);
    assert.throws(call, (e) => e instanceof Error && matches(e.message), String(message));
    assertStillPlans();
  }
});

test('validateScenario() never throws for bad content and reports warnings of a good scenario', () => {
  const report = qs.validateScenario(variant((s) => (s.planner = { ...(s.planner || {}), steer_samples: 4 })));
  assert.equal(report.ok, true);
  assert.deepEqual(report.errors, []);
  assert.equal(report.warnings.length, 1);
  assert.equal(report.warnings[0].file, 'scenario');
  assert.match(`${report.warnings[0].path} ${report.warnings[0].message}`, /steer_samples.*even/);
  // An unknown key is an error, with the key it was probably meant to be.
  const typo = qs.validateScenario(variant((s) => (s.goal.thetta = 1)));
  assert.equal(typo.ok, false);
  assert.deepEqual(typo.errors.map((e) => `${e.path}: ${e.message}`), ['goal.thetta: unknown key; did you mean "theta"?']);
  for (const text of ['', 'null', '{', '{"map": 3}', '"text"']) {
    const r = qs.validateScenario(text);
    assert.equal(r.ok, false, text);
    assert.ok(r.errors.length > 0);
    assert.ok(r.errors.every((i) => typeof i.message === 'string' && typeof i.path === 'string'));
  }
});
