// The page's interactions as a person meets them in a 1400 × 900 window (docs/web.md): the time scrubber (drag,
// track click, its own keys), results kept to the world they were planned for (no old path on a new map), the
// shortcuts leaving a focused control's keys to it, messages that go when they no longer apply, and the URL hash of
// a preset (named while unchanged; an unknown one said so on the page). Every step waits for what it asserts.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, openSuite, replanAfter, root, shot, typeValue, waitForPlan } from './helpers.mjs';

const VIEWPORT = { width: 1400, height: 900 };
const PRESETS = JSON.parse(fs.readFileSync(path.join(root, 'web', 'scenarios', 'index.json'), 'utf8')).presets.map((p) => p.name);
// the baseline of demo-sideways plans for seconds on its own; on a loaded two-core machine far longer
const SLOW_PLAN_MS = 120000;

let server, browser, page;

before(async () => {
  ({ server, browser, page } = await openSuite({ withModule: false }));
  await page.setViewportSize(VIEWPORT);
});

after(() => closeSuite({ server, browser }));

const gen = (p = page) => p.evaluate(() => window.quadsteerDemo.gen);
const fieldMessage = (selector) => page.$eval(selector, (i) => i.closest('.field').querySelector('.msg').textContent);
const player = () => page.evaluate(() => {
  const app = window.quadsteerDemo;
  return { t: app.t, playing: app.player.playing, duration: app.player.duration, speed: app.player.speed,
    value: Number(document.querySelector('#scrubber').value), time: document.querySelector('#time').textContent };
});

/** Waits until the player stands paused at a time in [lo, hi]; returns the player's state. */
async function pausedAt(lo, hi, what) {
  await page.waitForFunction(([lo, hi]) => {
    const app = window.quadsteerDemo;
    return !app.player.playing && app.t >= lo && app.t <= hi;
  }, [lo, hi], { timeout: 10000 }).catch(async (e) => {
    throw new Error(`${what}: the player is at ${JSON.stringify(await player())}, not paused in [${lo}, ${hi}] (${e.message})`);
  });
  return player();
}
const near = (t, tol) => [t - tol, t + tol];

/** Screen x of the scrubber's thumb centre at time t (the thumb travels the track less its own width). */
async function scrubberX(t) {
  const { box, max, thumb } = await page.$eval('#scrubber', (s) => {
    const r = s.getBoundingClientRect();
    return { box: { x: r.left, y: r.top, width: r.width, height: r.height }, max: Number(s.max), thumb: 16 };
  });
  return { x: box.x + thumb / 2 + (box.width - thumb) * (t / max), y: box.y + box.height / 2, box };
}

test('the time scrubber moves the time when paused: dragging its thumb, clicking its track, its own keys', async () => {
  await page.goto(`${server.url}#preset=env1-s1`);
  await waitForPlan(page);
  if ((await player()).playing) await page.click('#btn-play');
  const start = await pausedAt(0, Infinity, 'paused by the play button');
  const D = start.duration;
  assert.ok(D > 10, `env1-s1 takes ${D} s`);

  // a click on the track, at 70 % of its length: the time jumps there and stays paused
  const at70 = await scrubberX(0.7 * D);
  await page.mouse.click(at70.x, at70.y);
  const clicked = await pausedAt(...near(0.7 * D, 0.05 * D), 'after a click on the track at 70 %');
  assert.equal(clicked.value, clicked.t, 'the scrubber shows the time');
  assert.equal(clicked.time, `${clicked.t.toFixed(2)} / ${D.toFixed(2)} s`);

  // a drag of the thumb from there to 25 %: the time follows while dragging, and stays where it was let go
  const from = await scrubberX(clicked.t), to = await scrubberX(0.25 * D);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2, from.y, { steps: 4 });
  const mid = await pausedAt(...near(0.475 * D, 0.05 * D), 'half way through the drag');
  assert.ok(mid.t < clicked.t, `the time follows the thumb (${clicked.t} → ${mid.t})`);
  await page.mouse.move(to.x, to.y, { steps: 4 });
  await page.mouse.up();
  const dragged = await pausedAt(...near(0.25 * D, 0.05 * D), 'after dragging the thumb to 25 %');
  assert.equal(dragged.value, dragged.t);

  // the focused slider's own keys: PageUp/PageDown a tenth of the range, the arrows a hundredth, Home/End the ends
  await page.focus('#scrubber');
  const speed = dragged.speed;
  let t = dragged.t;
  for (const [key, step] of [['PageUp', 0.1], ['PageDown', -0.1], ['ArrowRight', 0.01], ['ArrowUp', 0.01],
    ['ArrowLeft', -0.01], ['ArrowDown', -0.01], ['PageUp', 0.1]]) {
    const want = t + step * D;
    await page.keyboard.press(key);
    const now = await pausedAt(...near(want, 1e-6 * D), `${key} on the focused scrubber`);
    assert.equal(now.value, now.t, key);
    t = now.t;
  }
  assert.equal((await player()).speed, speed, 'ArrowUp/ArrowDown on the scrubber move the time, not the speed');
  await page.keyboard.press('End');
  assert.equal((await pausedAt(D, D, 'End on the scrubber')).t, D);
  await page.keyboard.press('Home');
  assert.equal((await pausedAt(0, 0, 'Home on the scrubber')).t, 0);
  await shot(page, '30-scrubber');
});

test('results planned for another world are never drawn: env2-s3 → demo-sideways draws no old path, trace or robot', async () => {
  await replanAfter(page, () => page.check('#show-trace')); // the search tree too
  const g0 = await gen();
  await page.selectOption('#preset', 'env2-s3');
  const old = await waitForPlan(page, g0, SLOW_PLAN_MS);
  assert.equal(old.success, true, old.reason);
  assert.ok(await page.evaluate(() => window.quadsteerDemo.plans.multi.result.trace.count > 0), 'env2-s3 has its search tree');
  // from now on, every scene a map builds is written down: what it draws and for which scenario
  await page.evaluate(() => {
    const app = window.quadsteerDemo;
    app.sceneLog = [];
    for (const [name, view] of Object.entries(app.views)) {
      const build = view.getScene;
      view.getScene = () => {
        const s = build();
        if (s && s.doc) {
          app.sceneLog.push({ view: name, scenario: s.doc.name, start: [s.doc.start.x, s.doc.start.y],
            paths: s.paths.map((p) => ({ planner: p.planner, role: p.role, first: [p.points[0].x, p.points[0].y] })),
            trace: s.trace && s.trace.count ? [s.trace.pose[0], s.trace.pose[1]] : null,
            robot: s.robot ? [s.robot.pose.x, s.robot.pose.y] : null });
        }
        return s;
      };
    }
  });
  const g = await gen();
  await page.selectOption('#preset', 'demo-sideways');
  const plan = await waitForPlan(page, g, SLOW_PLAN_MS);
  assert.equal(plan.success, true, plan.reason);
  // sideways parking needs the lateral mode: the Ackermann-only baseline finds no path (no_path after seconds of
  // search, or budget_exhausted when the plan's time limit comes first on a busy machine)
  const baseline = await page.evaluate(() => window.quadsteerDemo.rows.baseline.result);
  assert.equal(baseline.success, false, 'the baseline has no path for demo-sideways');
  const log = await page.evaluate(() => window.quadsteerDemo.sceneLog);
  await shot(page, '31-new-map-own-paths');

  const oldStart = JSON.parse(old.scenario).start, newStart = JSON.parse(plan.scenario).start;
  assert.ok(Math.hypot(oldStart.x - newStart.x, oldStart.y - newStart.y) > 1, 'the two presets start far apart');
  assert.ok(log.some((e) => e.start[0] === newStart.x && e.start[1] === newStart.y), 'scenes of the new map were built');
  const at = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-6;
  for (const e of log) {
    // every path, trajectory and trace drawn starts where this scenario's robot starts: it was planned for it
    for (const p of e.paths) assert.ok(at(p.first, e.start), `${e.view}: the ${p.planner} ${p.role} drawn from (${p.first}) on ${e.scenario}, which starts at (${e.start})`);
    if (e.trace) assert.ok(at(e.trace, e.start), `${e.view}: a search tree from (${e.trace}) on ${e.scenario}`);
    // and a robot is only driven along a path drawn with it
    if (e.robot) assert.ok(e.paths.length > 0, `${e.view}: a robot at (${e.robot}) on ${e.scenario} with no path of its own`);
  }
  const onNew = log.filter((e) => e.view === 'main' && at(e.start, [newStart.x, newStart.y]));
  assert.ok(onNew.every((e) => !e.paths.some((p) => p.planner === 'baseline')), 'no baseline path on the new map: it has none');
  const last = onNew.at(-1);
  assert.deepEqual(last.paths.map((p) => p.planner), ['multi'], 'in the end the new map\'s multi-modal path');
  assert.ok(last.trace && last.robot, 'with its search tree and its robot');
  await page.uncheck('#show-trace');
  await waitForPlan(page, plan.gen, SLOW_PLAN_MS);
});

test('keyboard shortcuts leave the keys of a focused checkbox, button or panel heading to it', async () => {
  await page.evaluate(() => window.quadsteerDemo.player.pause());
  const playing = () => page.evaluate(() => window.quadsteerDemo.player.playing);

  // Space on a checkbox ticks it; the animation stays paused
  await page.focus('#show-footprints');
  const ticked = await page.isChecked('#show-footprints');
  await page.keyboard.press('Space');
  await page.waitForFunction((was) => document.querySelector('#show-footprints').checked !== was, ticked);
  assert.equal(await playing(), false, 'Space on the checkbox did not start the animation');
  await page.keyboard.press('Space');
  await page.waitForFunction((was) => document.querySelector('#show-footprints').checked === was, ticked);

  // Space and Enter on a button press it
  await page.evaluate(() => {
    window.fitPresses = 0;
    document.querySelector('#btn-fit').addEventListener('click', () => window.fitPresses++);
  });
  await page.focus('#btn-fit');
  await page.keyboard.press('Space');
  await page.waitForFunction(() => window.fitPresses === 1);
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.fitPresses === 2);
  assert.equal(await playing(), false, 'Space on the button did not start the animation');

  // Space on a panel's heading opens it
  const robot = page.locator('.panel summary:has-text("Robot")');
  const open = () => robot.evaluate((s) => s.parentElement.open);
  const wasOpen = await open();
  await robot.focus();
  await page.keyboard.press('Space');
  await page.waitForFunction((was) => [...document.querySelectorAll('.panel summary')].find((s) => s.textContent.includes('Robot')).parentElement.open !== was, wasOpen);
  assert.equal(await playing(), false);
  await page.keyboard.press('Space');
  await page.waitForFunction((was) => [...document.querySelectorAll('.panel summary')].find((s) => s.textContent.includes('Robot')).parentElement.open === was, wasOpen);

  // keys the control does not use are still shortcuts: → steps the time from the checkbox; Space on the map plays
  await page.focus('#show-footprints');
  const t0 = await page.evaluate(() => { window.quadsteerDemo.player.seek(1); return window.quadsteerDemo.t; });
  await page.keyboard.press('ArrowRight');
  await pausedAt(...near(t0 + 0.1, 1e-9), '→ with the checkbox focused');
  await page.focus('#map');
  await page.keyboard.press('Space');
  await page.waitForFunction(() => window.quadsteerDemo.player.playing);
  await page.keyboard.press('Space');
  await page.waitForFunction(() => !window.quadsteerDemo.player.playing);
});

/** Imports a file through the Import… button's file chooser. */
async function importFile(name, text) {
  const file = path.join(root, 'build', 'e2e', name);
  fs.writeFileSync(file, text);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#btn-import')]);
  await chooser.setFiles(file);
}
const comparisonCard = () => page.$eval('#metrics', (t) => t.closest('.card').innerText);

test('an import\'s messages go with the next import: invalid, not JSON, a map image, then a good file', async () => {
  await waitForPlan(page);
  const bad = { map: { width: -1, height: 10 }, start: { x: 1, y: 1, theta: 0 }, goal: { x: 2, y: 2, theta: 0 } };
  await importFile('import-invalid.json', JSON.stringify(bad));
  await page.waitForFunction(() => /Not imported/.test(document.querySelector('#metrics').closest('.card').innerText));
  assert.match(await comparisonCard(), /map\.width/, 'the invalid file\'s error is named');
  await shot(page, '32-import-refused');

  await importFile('import-not-json.json', 'this is not JSON');
  await page.waitForFunction(() => /not JSON/.test(document.querySelector('#metrics').closest('.card').innerText));
  assert.doesNotMatch(await comparisonCard(), /map\.width/, 'the earlier file\'s errors are gone');

  await importFile('import-image.json', JSON.stringify({ ...bad, map: { image: 'map.yaml' } }));
  await page.waitForFunction(() => /map image/.test(document.querySelector('#metrics').closest('.card').innerText));
  assert.doesNotMatch(await comparisonCard(), /not JSON/, 'the earlier file\'s message is gone');

  const g = await gen();
  await importFile('import-good.json', fs.readFileSync(path.join(root, 'web', 'scenarios', 'demo-corridor.json'), 'utf8'));
  const plan = await waitForPlan(page, g);
  assert.equal(plan.success, true, plan.reason);
  assert.equal(JSON.parse(plan.scenario).name, JSON.parse(fs.readFileSync(path.join(root, 'web', 'scenarios', 'demo-corridor.json'), 'utf8')).name);
  assert.doesNotMatch(await comparisonCard(), /Not imported|map image/, 'nothing is said about earlier files');
  await shot(page, '33-imported');
});

test('a refused field\'s message goes once the field shows a valid value again, and a late answer does not bring it back', async () => {
  await replanAfter(page, () => page.selectOption('#preset', 'env1-s1')); // 20 m wide, the start at x = 10.35
  await page.click('.panel summary:has-text("Robot")');
  const steer = '#f-robot-max_steer_deg';
  const inForce = await page.inputValue(steer);
  await typeValue(page, steer, '95');
  assert.match(await fieldMessage(steer), /must be < 90/);
  // another edit: the page shows every field's value in force again, the refused 95 is gone and so is its message
  const plan = await replanAfter(page, () => typeValue(page, '#f-goal-theta', '80'));
  assert.equal(plan.success, true, plan.reason);
  assert.equal(await page.inputValue(steer), inForce, 'the field shows the value in force');
  assert.equal(await fieldMessage(steer), '', 'no message about the 95 that is no longer there');
  await page.click('.panel summary:has-text("Robot")');

  // a value the module refuses, set back before the module has answered (the first check loads it): the late
  // "refused" answer is about a value no longer in the field, and says nothing
  await page.evaluate(() => {
    const tools = window.quadsteerDemo.workers.tools, call = tools.call;
    window.heldChecks = [];
    window.checksAnswered = 0;
    tools.call = function (op, ...args) {
      if (op !== 'validate') return call.call(this, op, ...args);
      return new Promise((resolve) => window.heldChecks.push(() => resolve(call.call(this, op, ...args).finally(() => window.checksAnswered++))));
    };
    window.releaseChecks = () => { tools.call = call; window.heldChecks.splice(0).forEach((go) => go()); };
  });
  const g0 = await gen();
  await typeValue(page, '#f-map-width', '5');
  await page.waitForFunction(() => window.heldChecks.length === 1);
  await typeValue(page, '#f-map-width', '20');
  assert.equal(await fieldMessage('#f-map-width'), '');
  await page.evaluate(() => window.releaseChecks());
  // counted as the answer settles, a microtask before the form reads it: by the next poll the form has
  await page.waitForFunction(() => window.checksAnswered === 1);
  assert.equal(await fieldMessage('#f-map-width'), '', 'the late answer did not mark the field');
  assert.equal(await page.inputValue('#f-map-width'), '20');
  assert.equal(await page.evaluate(() => window.quadsteerDemo.state.doc.map.width), 20);
  assert.equal(await gen(), g0, 'nothing applied, nothing re-planned');

  // the refusal itself still stands at the field (the value in force shown), as before
  await typeValue(page, '#f-map-width', '5');
  await page.waitForFunction(() => document.querySelector('#f-map-width').closest('.field').querySelector('.msg').textContent !== '');
  assert.match(await fieldMessage('#f-map-width'), /refused: .*outside the map/);
  assert.equal(await page.inputValue('#f-map-width'), '20');
  await typeValue(page, '#f-map-width', '20');
  assert.equal(await fieldMessage('#f-map-width'), '');
});

test('choosing a preset writes #preset=NAME; an unknown preset is said so on the page, with the presets there are', async () => {
  const fresh = await browser.context.newPage();
  await fresh.setViewportSize(VIEWPORT);
  await fresh.goto(`${server.url}#preset=env2-s3`);
  await waitForPlan(fresh, 0, SLOW_PLAN_MS);
  const g = await gen(fresh);
  await fresh.selectOption('#preset', 'demo-sideways');
  await waitForPlan(fresh, g, SLOW_PLAN_MS);
  await fresh.waitForFunction(() => location.hash !== '#preset=env2-s3');
  assert.equal(await fresh.evaluate(() => location.hash), '#preset=demo-sideways');
  // an edit after that: the whole state
  const g1 = await gen(fresh);
  await typeValue(fresh, '#f-goal-theta', '10');
  await waitForPlan(fresh, g1, SLOW_PLAN_MS);
  await fresh.waitForFunction(() => location.hash.startsWith('#v1.'));
  await fresh.close();

  const unknown = await browser.context.newPage();
  await unknown.setViewportSize(VIEWPORT);
  await unknown.goto(`${server.url}#preset=unknown`);
  const notice = unknown.getByRole('alert').filter({ hasText: 'does not exist' });
  await notice.waitFor({ state: 'visible', timeout: 15000 });
  const text = await notice.innerText();
  assert.match(text, /unknown/);
  for (const name of PRESETS) assert.ok(text.includes(name), `names the preset ${name}: ${text}`);
  const box = await notice.boundingBox();
  assert.ok(box && box.y >= 0 && box.y + box.height <= VIEWPORT.height && box.x + box.width <= VIEWPORT.width, `in view: ${JSON.stringify(box)}`);
  const shown = await waitForPlan(unknown);
  assert.equal(JSON.parse(shown.scenario).name, JSON.parse(fs.readFileSync(path.join(root, 'web', 'scenarios', 'env1-s1.json'), 'utf8')).name);
  assert.match(text, /env1-s1 instead/);
  await shot(unknown, '34-unknown-preset');
  // a preset link followed later: the scenario shown stays, and the page says why
  const before = await unknown.evaluate(() => window.quadsteerDemo.state.toText());
  await unknown.evaluate(() => { location.hash = '#preset=nope'; });
  await unknown.getByRole('alert').filter({ hasText: 'nope' }).waitFor({ state: 'visible' });
  assert.match(await unknown.getByRole('alert').filter({ hasText: 'nope' }).innerText(), /unchanged/);
  assert.equal(await unknown.evaluate(() => window.quadsteerDemo.state.toText()), before);
  // and choosing a preset: the message has gone
  const g2 = await gen(unknown);
  await unknown.selectOption('#preset', 'demo-corridor');
  await waitForPlan(unknown, g2);
  assert.equal(await unknown.getByRole('alert').filter({ hasText: 'does not exist' }).count(), 0);
  await unknown.waitForFunction(() => location.hash === '#preset=demo-corridor');
  await unknown.close();
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
