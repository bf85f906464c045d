// Re-planning as a person meets it while editing (docs/web.md, "While re-planning"): the last path stays on the map,
// faded, with its numbers greyed, until the new one arrives — a path is drawn in at least 95 % of the frames of a
// 2 s drag of the goal on every preset; a superseded plan is stopped in place (the cancel flag the planner polls),
// never by restarting the worker; releasing the mouse does not plan the same pose again; the baseline waits for the
// multi-modal plan to start; a drag stops at the map's edge; Cancel offers Re-plan and clears the old banner; and
// unticking the start's mode offers to move the start to another mode.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, loadFresh, mapPoint, openSuite, replanAfter, root, shot, waitForPlan } from './helpers.mjs';

const VIEWPORT = { width: 1400, height: 900 };
const INDEX = JSON.parse(fs.readFileSync(path.join(root, 'web', 'scenarios', 'index.json'), 'utf8')).presets;
const SLOW_PLAN_MS = 120000;
const DRAG_MS = 2000;

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
  await page.setViewportSize(VIEWPORT);
  await loadFresh(page, server.url, '', SLOW_PLAN_MS);
});

after(() => closeSuite({ server, browser }));

const gen = () => page.evaluate(() => window.quadsteerDemo.gen);

async function choosePreset(name) {
  const g = await gen();
  await page.selectOption('#preset', name);
  return waitForPlan(page, g, SLOW_PLAN_MS);
}

/**
 * A drag of the goal of `length` metres along which the planner finds a path (checked with the module at the
 * middle and the end): the frames of the drag should show a path, and one that would not exist there is not what
 * is measured. Returns {from, to} in world coordinates, or null when no direction has paths.
 */
function dragWithPaths(file, length) {
  const doc = JSON.parse(fs.readFileSync(path.join(root, 'web', 'scenarios', file), 'utf8'));
  const planner = qs.createPlanner(JSON.stringify(doc));
  try {
    const g = doc.goal;
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const at = (f) => ({ ...g, x: g.x + dx * length * f, y: g.y + dy * length * f });
      if ([0.5, 1].every((f) => planner.plan({ goal: at(f) }).success)) return { from: [g.x, g.y], to: [at(1).x, at(1).y] };
    }
    return null;
  } finally {
    planner.dispose();
  }
}

/** Drags the goal from → to over DRAG_MS, a move every 16 ms, counting per animation frame whether a multi-modal
 *  path is drawn on the map. Returns {frames, withPath, starts: worker starts during the drag}. */
async function dragGoalCountingFrames(from, to) {
  const a = await mapPoint(page, ...from), b = await mapPoint(page, ...to);
  await page.evaluate(() => {
    const app = window.quadsteerDemo;
    app.frameLog = { frames: 0, withPath: 0, starts: app.workers.multi.starts, run: true };
    const tick = () => {
      const log = app.frameLog;
      if (!log.run) return;
      const drawn = app.views.main.drawn;
      log.frames++;
      if (drawn && drawn.paths.some((p) => p.planner === 'multi' && p.role === 'path')) log.withPath++;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  const t0 = Date.now();
  for (let f = 0; f <= 1; f = Math.min(1, (Date.now() - t0) / DRAG_MS)) {
    await page.mouse.move(a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f);
    if (f === 1) break;
    await page.waitForTimeout(16);
  }
  await page.mouse.up();
  return page.evaluate(() => {
    const app = window.quadsteerDemo, log = app.frameLog;
    log.run = false;
    return { frames: log.frames, withPath: log.withPath, starts: app.workers.multi.starts - log.starts };
  });
}

test('the page is cross-origin isolated, so a superseded plan can be stopped in place', async () => {
  const isolated = await page.evaluate(() => ({ coi: crossOriginIsolated, inPlace: window.quadsteerDemo.workers.multi.stopsInPlace }));
  assert.deepEqual(isolated, { coi: true, inPlace: true });
});

for (const { name, file } of INDEX) {
  test(`${name}: a path is drawn in at least 95 % of the frames of a 2 s drag of the goal, and no worker restarts`, async (t) => {
    const first = await choosePreset(name);
    assert.equal(first.success, true, `${name} plans: ${first.reason}`);
    const drag = dragWithPaths(file, 0.4);
    assert.ok(drag, `${name}: a direction to drag the goal 0.4 m along which paths exist`);
    const { frames, withPath, starts } = await dragGoalCountingFrames(drag.from, drag.to);
    t.diagnostic(`${name}: a path in ${withPath} of ${frames} frames`);
    assert.ok(frames >= 10, `${name}: ${frames} frames in a 2 s drag`);
    assert.ok(withPath / frames >= 0.95, `${name}: a path in ${withPath} of ${frames} frames (${(100 * withPath / frames).toFixed(1)} %)`);
    assert.equal(starts, 0, `${name}: the multi-modal worker was restarted ${starts} times during the drag`);
    const done = await waitForPlan(page, 0, SLOW_PLAN_MS);
    const goal = JSON.parse(done.scenario).goal;
    assert.ok(Math.hypot(goal.x - drag.to[0], goal.y - drag.to[1]) < 0.02, `${name}: the goal ends where the drag let go`);
    if (name === 'demo-spin') await shot(page, '60-after-drag-demo-spin');
  });
}

// An edit re-plans 150 ms later, so in the same turn of the page's event loop as the edit the scene shown is
// surely the one while re-planning: what it draws is read there, before any answer can come.
test('while re-planning the last path is drawn faded and its numbers greyed, and the new plan replaces both', async () => {
  await choosePreset('env1-s3');
  const g = await gen();
  const during = await page.evaluate(() => {
    const app = window.quadsteerDemo;
    app.state.edit((d) => { d.goal.x = Math.round((d.goal.x - 0.1) * 1e4) / 1e4; }, 'pose');
    return { paths: app.views.main.getScene().paths.filter((p) => p.planner === 'multi').map((p) => ({ role: p.role, stale: !!p.stale })),
      card: document.querySelector('#metrics').closest('.card').classList.contains('stale'),
      planningText: document.querySelector('#metrics').textContent.includes('planning') };
  });
  assert.ok(during.paths.some((p) => p.role === 'path' && p.stale), `the old path is drawn, stale: ${JSON.stringify(during.paths)}`);
  assert.equal(during.card, true, 'the numbers are greyed');
  assert.equal(during.planningText, false, 'the table keeps its numbers rather than saying planning…');
  await shot(page, '61-replanning-stale-path');
  await waitForPlan(page, g, SLOW_PLAN_MS);
  const doneState = await page.evaluate(() => ({
    paths: window.quadsteerDemo.views.main.drawn.paths.filter((p) => p.planner === 'multi').map((p) => p.stale),
    card: document.querySelector('#metrics').closest('.card').classList.contains('stale') }));
  assert.ok(doneState.paths.length && doneState.paths.every((s) => s === false), 'the new path is drawn, not faded');
  assert.equal(doneState.card, false);
});

test('a path of another map is never drawn faded: an obstacle drawn shows no old path while it plans', async () => {
  await choosePreset('env2-s2');
  const g = await gen();
  const during = await page.evaluate(() => {
    const app = window.quadsteerDemo;
    const before = app.views.main.getScene().paths.filter((p) => p.planner === 'multi').length;
    app.state.edit((d) => d.map.obstacles.push({ type: 'rect', x: 0.2, y: 0.2, w: 0.3, h: 0.3 }), 'obstacle');
    return { before, after: app.views.main.getScene().paths.filter((p) => p.planner === 'multi').length, card: document.querySelector('#metrics').closest('.card').classList.contains('stale') };
  });
  assert.ok(during.before > 0, 'env2-s2 had its path');
  assert.equal(during.after, 0, 'the path planned without the obstacle is not drawn on the map with it');
  assert.equal(during.card, false, 'nor its numbers');
  await waitForPlan(page, g, SLOW_PLAN_MS);
  await page.evaluate(() => window.quadsteerDemo.state.undo());
  await waitForPlan(page, 0, SLOW_PLAN_MS);
});

test('releasing a dragged goal does not plan the same pose again, nor restart the animation', async () => {
  await choosePreset('env2-s1');
  const goal = await page.evaluate(() => ({ ...window.quadsteerDemo.state.doc.goal }));
  const a = await mapPoint(page, goal.x, goal.y), b = await mapPoint(page, goal.x - 0.2, goal.y);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 6 });
  // the last move's plan is asked for and answered, the robot playing it, before the mouse lets go
  const g = await gen();
  await page.waitForFunction((g) => window.quadsteerDemo.gen > g, g).catch(() => {});
  const shown = await waitForPlan(page, 0, SLOW_PLAN_MS);
  await page.waitForFunction(() => window.quadsteerDemo.t > 0.3);
  await page.mouse.up();
  await page.waitForTimeout(600); // longer than the 150 ms an edit waits before it plans
  const after = await page.evaluate(() => ({ gen: window.quadsteerDemo.gen, t: window.quadsteerDemo.t,
    text: window.quadsteerDemo.state.toText(), planned: window.quadsteerDemo.plans.multi.job.args[0].text }));
  assert.equal(after.gen, shown.gen, 'no new plan after the release');
  assert.equal(after.planned, after.text, 'the plan shown is the one of the pose let go');
  assert.ok(after.t > 0.5, `the animation ran on (t = ${after.t})`);
});

test('a drag of the goal past the map\'s edge stops at the edge, and the scenario stays valid', async () => {
  await choosePreset('env2-s2');
  const { goal, map } = await page.evaluate(() => ({ goal: { ...window.quadsteerDemo.state.doc.goal }, map: window.quadsteerDemo.state.doc.map }));
  const [ox, oy] = map.origin || [0, 0];
  const a = await mapPoint(page, goal.x, goal.y), b = await mapPoint(page, ox + map.width + 5, goal.y);
  const g = await gen();
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 10 });
  await page.mouse.up();
  await page.waitForFunction((g) => window.quadsteerDemo.gen > g && window.quadsteerDemo.rows.multi.state !== 'pending', g, { timeout: SLOW_PLAN_MS });
  const now = await page.evaluate(() => ({ goal: window.quadsteerDemo.state.doc.goal, row: window.quadsteerDemo.rows.multi.state,
    reason: window.quadsteerDemo.rows.multi.result && window.quadsteerDemo.rows.multi.result.reason }));
  assert.equal(now.goal.x, ox + map.width, 'the goal stands at the right edge');
  assert.equal(now.goal.y, goal.y);
  assert.notEqual(now.row, 'invalid', 'the scenario is still valid');
  assert.equal(now.reason, 'out_of_map', 'the planner says the goal robot leaves the map (the footprint sticks out)');
  await page.evaluate(() => window.quadsteerDemo.state.undo());
  await waitForPlan(page, 0, SLOW_PLAN_MS);
});

test('the baseline starts only once the multi-modal plan has run a while in its worker, also after a restart', async () => {
  await choosePreset('env1-s3');
  const g0 = await gen();
  await page.evaluate(() => {
    const app = window.quadsteerDemo;
    window.savedCancelFlag = app.workers.multi.cancelFlag;
    app.workers.multi.cancelFlag = null; // as on a page that is not cross-origin isolated: cancel restarts
    app.workers.multi.cancel(); // a fresh worker, loading the module
    app.perf.planLog.length = 0;
    app.state.edit((d) => { d.goal.x = Math.round((d.goal.x - 0.1) * 1e4) / 1e4; }, 'pose');
  });
  const plan = await waitForPlan(page, g0, SLOW_PLAN_MS);
  const g = plan.gen;
  const log = await page.evaluate(() => window.quadsteerDemo.perf.planLog);
  const at = (kind, event) => (log.find((e) => e.kind === kind && e.event === event && e.gen === g) || {}).at;
  const multiStart = at('multi', 'start'), multiAnswer = at('multi', 'answer'), baseStart = at('baseline', 'start');
  assert.ok(multiStart !== undefined && baseStart !== undefined && multiAnswer !== undefined, JSON.stringify(log));
  assert.ok(baseStart >= Math.min(multiAnswer, multiStart + 300) - 5,
    `the baseline started ${(baseStart - multiStart).toFixed(0)} ms after the multi-modal plan did (answered after ${(multiAnswer - multiStart).toFixed(0)} ms)`);
  // the shared flag back, in a worker started with it
  await page.evaluate(() => { const w = window.quadsteerDemo.workers.multi; w.cancel(); w.cancelFlag = window.savedCancelFlag; w.cancel(); w.worker.terminate(); w.start(); });
  const g2 = await gen();
  await page.evaluate(() => window.quadsteerDemo.replan());
  await waitForPlan(page, g2, SLOW_PLAN_MS);
});

test('Cancel stops the plan in place, says to press Re-plan, which is there and plans, and the old banner goes', async () => {
  await choosePreset('env2-s2');
  // a failure first: its banner under the map
  await replanAfter(page, () => page.evaluate(() => window.quadsteerDemo.state.edit((d) => { d.planner = { ...(d.planner || {}), max_expansions: 2 }; }, 'param')));
  assert.equal(await page.isVisible('#banner'), true, 'the failure has its banner');
  await page.evaluate(() => window.quadsteerDemo.state.undo());
  await waitForPlan(page, 0, SLOW_PLAN_MS);
  // demo-sideways with Ackermann alone: no path, searched for seconds (its whole budget) — a plan Cancel surely meets
  await choosePreset('demo-sideways');
  const starts = await page.evaluate(() => window.quadsteerDemo.workers.multi.starts);
  // The click and the check that the multi-modal plan still runs happen in one turn of the page's event loop; a
  // plan whose answer was already on its way is tried again, each time after a failure whose banner stands.
  let outcome = '';
  for (let attempt = 0; attempt < 4 && outcome !== 'cancelled'; attempt++) {
    await replanAfter(page, () => page.evaluate(() => window.quadsteerDemo.state.edit((d) => {
      d.planner = { ...(d.planner || {}), modes: ['ackermann'], max_expansions: 2 };
    }, 'param')));
    assert.equal(await page.isVisible('#banner'), true, 'a failure banner stands');
    await page.evaluate(() => window.quadsteerDemo.state.edit((d) => { delete d.planner.max_expansions; }, 'param'));
    await page.waitForSelector('#btn-cancel:not([hidden])', { timeout: SLOW_PLAN_MS });
    const clicked = await page.evaluate(() => {
      if (window.quadsteerDemo.rows.multi.state !== 'pending') return false;
      document.querySelector('#btn-cancel').click();
      return true;
    });
    await page.waitForFunction(() => window.quadsteerDemo.rows.multi.state !== 'pending', null, { timeout: SLOW_PLAN_MS });
    outcome = clicked ? await page.evaluate(() => window.quadsteerDemo.rows.multi.state) : 'answered first';
  }
  assert.equal(outcome, 'cancelled', 'a Cancel met the running plan');
  const after = await page.evaluate(() => ({ message: document.querySelector('#message').textContent, banner: !document.querySelector('#banner').hidden,
    replan: !document.querySelector('#btn-replan').hidden, starts: window.quadsteerDemo.workers.multi.starts, status: document.querySelector('#plan-status').textContent }));
  await shot(page, '62-cancelled-replan');
  assert.match(after.message, /Re-plan/);
  assert.equal(after.replan, true, 'the Re-plan button the message names is shown');
  assert.equal(after.banner, false, 'the earlier failure\'s banner is gone');
  assert.equal(after.starts, starts, 'the worker was not restarted');
  const g = await gen();
  await page.click('#btn-replan');
  await page.waitForFunction((g) => window.quadsteerDemo.gen > g, g);
  const replanned = await page.evaluate(() => ({ row: window.quadsteerDemo.rows.multi.state, text: window.quadsteerDemo.state.toText(),
    sent: window.quadsteerDemo.perf.planLog.length }));
  assert.equal(await page.isVisible('#btn-replan'), false, 'Re-plan goes once it plans again');
  assert.equal(replanned.row, 'pending', 'the scenario shown is planned again');
  // and it is the scenario shown that was sent
  await page.waitForFunction(() => window.quadsteerDemo.rows.multi.state !== 'pending', null, { timeout: SLOW_PLAN_MS });
  assert.equal(await page.evaluate(() => window.quadsteerDemo.plans.multi && window.quadsteerDemo.plans.multi.job.args[0].text), replanned.text);
});

test('unticking the start\'s mode offers to start in another mode, as one undoable edit', async () => {
  await choosePreset('env1-s1');
  const before = await page.evaluate(() => window.quadsteerDemo.state.toText());
  await page.click('#mode-ackermann');
  const offer = await page.waitForSelector('#fields-modes .msg button.mode-offer');
  const text = await page.$eval('#fields-modes .msg', (m) => m.textContent);
  assert.match(text, /start is in ackermann/);
  assert.doesNotMatch(text, /refused|start\.mode|not enabled/, 'not the validator\'s wording');
  assert.equal(await page.isChecked('#mode-ackermann'), true, 'nothing changed yet');
  await shot(page, '63-mode-offer');
  const g = await gen();
  await offer.click();
  await waitForPlan(page, g, SLOW_PLAN_MS);
  const doc = await page.evaluate(() => window.quadsteerDemo.state.doc);
  assert.deepEqual(doc.planner.modes, ['lateral', 'parallel']);
  assert.equal(doc.start.mode, 'lateral');
  assert.equal(await page.isChecked('#mode-ackermann'), false);
  await page.evaluate(() => window.quadsteerDemo.state.undo());
  assert.equal(await page.evaluate(() => window.quadsteerDemo.state.toText()), before, 'one undo brings both back');
});
