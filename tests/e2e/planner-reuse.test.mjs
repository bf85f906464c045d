// The worker keeps its world while only the start or the goal changes (docs/web.md#worker-protocol): dragging the
// goal re-plans with the kept Planner (the worker answers world: 'reused'), and the page shows exactly what a fresh
// plan of the moved scenario gives — the whole result, compared with the module's plan() in Node — for both
// planners, with the search tree, and after undo. Every step waits for what it asserts.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, dragOnMap, openSuite, root, shot, waitForPlan } from './helpers.mjs';

const PRESET = 'env1-s1';
const presetText = fs.readFileSync(path.join(root, 'web', 'scenarios', `${PRESET}.json`), 'utf8');

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
});

after(() => closeSuite({ server, browser }));

/** A result as text, the wall times left out: equal text, equal result (key order included). */
function resultText(r) {
  const c = structuredClone(r);
  delete c.metrics.time_ms;
  if (c.refinement) delete c.refinement.time_ms;
  if (c.trajectory) delete c.trajectory.metrics.time_ms;
  c.waypointArray = Array.from(c.waypointArray);
  return JSON.stringify(c);
}

/** What the page holds for each planner, and whether its worker built a world for it or reused the kept one. */
const shown = () => page.evaluate(async () => {
  const app = window.quadsteerDemo;
  const { nodeObjects } = await import('./js/search-nodes.js');
  const one = (p) => {
    const r = structuredClone(p.result);
    // the search's nodes are columns on the page (web/js/search-nodes.js): as planWithTrace() writes them
    for (const key of ['trace', 'trace_generated']) if (r[key]) r[key] = nodeObjects(r[key]);
    delete r.metrics.time_ms;
    if (r.refinement) delete r.refinement.time_ms;
    if (r.trajectory) delete r.trajectory.metrics.time_ms;
    r.waypointArray = Array.from(r.waypointArray);
    return { world: p.world, text: JSON.stringify(r) };
  };
  return { multi: one(app.plans.multi), baseline: one(app.plans.baseline), scenario: app.state.toText() };
});

/** main.js's baseline: the same scenario planned with ackermann alone. */
function baselineText(text) {
  const d = JSON.parse(text);
  d.planner = { ...(d.planner || {}), modes: ['ackermann'] };
  d.start = { ...d.start, mode: 'ackermann' };
  if (d.goal.mode) d.goal = { ...d.goal, mode: 'ackermann' };
  return JSON.stringify(d);
}

/** Both planners' results on the page equal the module's plan of the scenario the page shows. */
function assertShownIsFresh(now, what, trace = false) {
  const run = trace ? qs.planWithTrace : qs.plan;
  assert.equal(now.multi.text, resultText(run(now.scenario)), `${what}: the multi-modal result is a fresh plan's`);
  assert.equal(now.baseline.text, resultText(qs.plan(baselineText(now.scenario))), `${what}: the baseline's too`);
}

test('dragging the goal re-plans in the kept world, with the result of a fresh plan of the moved scenario', async () => {
  await page.goto(`${server.url}#preset=${PRESET}`);
  await waitForPlan(page);
  const first = await shown();
  assert.equal(first.multi.world, 'built', 'the first plan builds the world');
  assert.equal(first.baseline.world, 'built');
  assertShownIsFresh(first, 'the preset');

  // a goal a little further down that the planner can reach (found here, with the module)
  const goal = JSON.parse(presetText).goal;
  const target = [[0, -0.8], [-0.8, 0], [0, -1.5], [-1.5, 0]]
    .map(([dx, dy]) => [goal.x + dx, goal.y + dy])
    .find(([x, y]) => {
      const d = JSON.parse(presetText);
      d.goal = { ...d.goal, x, y };
      return qs.plan(JSON.stringify(d)).success;
    });
  assert.ok(target, 'a reachable goal near the preset\'s');
  await page.click('.tools button[data-tool="move"]');
  const g0 = await page.evaluate(() => window.quadsteerDemo.gen);
  await dragOnMap(page, [goal.x, goal.y], target);
  const plan = await waitForPlan(page, g0);
  assert.equal(plan.success, true, plan.reason);
  const moved = JSON.parse(plan.scenario).goal;
  assert.ok(Math.hypot(moved.x - target[0], moved.y - target[1]) < 0.2, `the goal is where it was dragged: ${JSON.stringify(moved)}`);
  const now = await shown();
  assert.equal(now.multi.world, 'reused', 'the multi-modal worker planned in its kept world');
  assert.equal(now.baseline.world, 'reused', 'so did the baseline\'s');
  assert.equal(now.scenario, plan.scenario);
  assertShownIsFresh(now, 'after the drag');
  const replans = await page.evaluate((g) => window.quadsteerDemo.perf.replans.filter((r) => r.gen > g).map((r) => r.world), g0);
  assert.ok(replans.length >= 1 && replans.every((w) => w === 'reused'), `every plan while dragging: ${replans}`);
  await shot(page, '60-planner-reuse-dragged-goal');

  // the search tree is a request option: the same world again, and planWithTrace's tree
  const g1 = plan.gen;
  await page.check('#show-trace');
  await waitForPlan(page, g1);
  const traced = await shown();
  assert.equal(traced.multi.world, 'reused');
  assertShownIsFresh(traced, 'with the search tree', true);
  assert.ok(JSON.parse(traced.multi.text).trace.length > 0);

  // undo puts the goal back: still the same world, and the preset's own result
  const g2 = await page.evaluate(() => window.quadsteerDemo.gen);
  await page.focus('#map');
  await page.keyboard.press('Control+z');
  const back = await waitForPlan(page, g2);
  assert.deepEqual(JSON.parse(back.scenario).goal, goal, 'the goal is back');
  const undone = await shown();
  assert.equal(undone.multi.world, 'reused');
  assertShownIsFresh(undone, 'after undo', true);
  await page.uncheck('#show-trace');
  assert.deepEqual(browser.problems, []);
});

test('a new world is built when the scenario changes: another preset', async () => {
  const before = await waitForPlan(page);
  const g0 = before.gen;
  // a new preset: another map
  await page.selectOption('#preset', 'env2-s2');
  const plan = await waitForPlan(page, g0);
  assert.equal(plan.success, true, plan.reason);
  const now = await shown();
  assert.equal(now.multi.world, 'built');
  assertShownIsFresh(now, 'env2-s2');
  assert.deepEqual(browser.problems, []);
});
