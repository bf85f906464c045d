// The browser demo end to end (docs/web.md), as a person uses it: pick the paper's Env1-S1, plan, compare with
// the module's own answer, watch the animation, draw an obstacle across the path, put the goal into a wall,
// refuse a bad parameter, and look at the teaching tabs — with no console errors or unhandled rejections.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, dragOnMap, footprintMeetsBox, openSuite, root, shot, shotDir, waitForPlan } from './helpers.mjs';

const PRESET = 'env1-s1';
const presetText = fs.readFileSync(path.join(root, 'scenarios', `${PRESET}.json`), 'utf8');
const ROBOT = { length: 1.0, width: 0.62 };

let server, browser, page, qs;
const perf = {};

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
});

after(async () => {
  await closeSuite({ server, browser });
  fs.writeFileSync(path.join(shotDir, 'perf.json'), JSON.stringify(perf, null, 2) + '\n');
  console.log(`# performance (headless Chromium): ${JSON.stringify(perf)}`);
});

test('the page loads, offers every generated preset, and plans Env1-S1 as the module does', async () => {
  await page.goto(`${server.url}#preset=demo-corridor`);
  await waitForPlan(page);
  const offered = await page.$$eval('#preset option', (os) => os.map((o) => o.value).filter(Boolean));
  const index = JSON.parse(fs.readFileSync(path.join(root, 'web', 'scenarios', 'index.json'), 'utf8'));
  assert.deepEqual(offered.sort(), index.presets.map((p) => p.name).sort());
  assert.ok(offered.includes(PRESET), `${PRESET} is offered`);

  const before = await page.evaluate(() => window.quadsteerDemo.gen);
  await page.selectOption('#preset', PRESET);
  const plan = await waitForPlan(page, before);
  assert.equal(plan.success, true, `multi-modal plan: ${plan.reason}`);

  // the metrics table shows a successful multi-modal plan whose cost is the module's for the same file
  const expected = qs.plan(presetText);
  assert.equal(expected.success, true);
  const row = await page.$eval('#metrics tr[data-planner="multi"]', (tr) => ({
    success: tr.dataset.success, cost: Number(tr.querySelector('td[data-key="cost"]').dataset.value),
    costText: tr.querySelector('td[data-key="cost"]').textContent, switches: Number(tr.querySelector('td[data-key="switches"]').textContent),
  }));
  assert.equal(row.success, 'true');
  assert.ok(Math.abs(row.cost - expected.metrics.cost) <= 1e-9, `page cost ${row.cost} vs module ${expected.metrics.cost}`);
  assert.equal(row.costText, expected.metrics.cost.toFixed(2));
  assert.ok(row.switches >= 1, 'a multi-modal plan: it switches modes');
  assert.equal(plan.waypoints.length, expected.waypoints.length);

  // the baseline row (modes ["ackermann"]) matches the module's baseline too
  const base = qs.plan(presetText, { modes: ['ackermann'] });
  const baseCost = await page.$eval('#metrics tr[data-planner="baseline"] td[data-key="cost"]', (td) => Number(td.dataset.value));
  assert.ok(Math.abs(baseCost - base.metrics.cost) <= 1e-9, `baseline cost ${baseCost} vs ${base.metrics.cost}`);
  await page.waitForTimeout(300);
  await shot(page, '01-env1-s1-planned');
});

test('the animation advances and the wheel angles shown change; keys pause and step', async () => {
  await page.selectOption('#speed', '2');
  // from the start, playing: the wheels turn at every mode switch (the path has one, asserted above) and in
  // every curve, so the angles shown change as it plays — waited for, not slept on. What is asserted is what the
  // page showed when the wait ended (read in the same frame): read again later, on a loaded machine the robot may
  // have driven on to where its wheels stand straight again (0.0° each, as at the start).
  const start = await page.evaluate(() => {
    const app = window.quadsteerDemo;
    app.player.seek(0);
    app.player.play();
    return { t: app.t, wheels: [...document.querySelectorAll('#wheel-table td.wheel-angle')].map((td) => td.textContent).join(' ') };
  });
  assert.match(start.wheels, /^(\S+° ){3}\S+°$/, `four wheel angles are shown: ${start.wheels}`);
  const moved = await (await page.waitForFunction((start) => {
    const t = window.quadsteerDemo.t;
    const wheels = [...document.querySelectorAll('#wheel-table td.wheel-angle')].map((td) => td.textContent).join(' ');
    return t > start.t && wheels !== start.wheels && { t, wheels };
  }, start)).jsonValue();
  assert.ok(moved.t > start.t, `time advances (${start.t} → ${moved.t})`);
  assert.notEqual(moved.wheels, start.wheels, 'the wheel angles shown change');
  await shot(page, '02-animating');

  // Space pauses; → steps 0.1 s; the scrubber follows. Played from the start again first: however long the above
  // took on a busy machine, the animation is still running when Space is pressed (at its end Space would start it).
  await page.evaluate(() => { const p = window.quadsteerDemo.player; p.seek(0); p.play(); });
  await page.focus('#map');
  await page.keyboard.press('Space');
  const paused = await page.evaluate(() => ({ playing: window.quadsteerDemo.player.playing, t: window.quadsteerDemo.t }));
  assert.equal(paused.playing, false);
  // From a known instant (where the pause landed depends on the machine's speed, and at the end there is no step).
  await page.evaluate(() => window.quadsteerDemo.player.seek(1.0));
  await page.keyboard.press('ArrowRight');
  const stepped = await page.evaluate(() => ({ t: window.quadsteerDemo.t, playing: window.quadsteerDemo.player.playing }));
  assert.ok(Math.abs(stepped.t - 1.1) < 1e-6, `ArrowRight steps 0.1 s (1.0 → ${stepped.t})`);
  assert.equal(stepped.playing, false, 'and stays paused');
  await page.keyboard.press('Home');
  assert.equal(await page.evaluate(() => window.quadsteerDemo.t), 0);
});

test('the path downloads as CSV with the documented columns, equal to the module\'s waypoints', async () => {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-csv')]);
  const text = fs.readFileSync(await download.path(), 'utf8');
  const lines = text.trimEnd().split('\n');
  assert.equal(lines[0], 's,x,y,theta,mode,direction,steer,fl_angle,fl_speed,fr_angle,fr_speed,rl_angle,rl_speed,rr_angle,rr_speed');
  const expected = qs.plan(presetText);
  assert.equal(lines.length - 1, expected.waypoints.length);
  const mid = Math.floor(expected.waypoints.length / 2);
  const cols = lines[1 + mid].split(',');
  const w = expected.waypoints[mid];
  assert.equal(Number(cols[0]), w.s);
  assert.equal(Number(cols[1]), w.x);
  assert.equal(cols[4], w.mode);
  assert.equal(Number(cols[7]), w.wheels[0].angle);
});

test('an obstacle drawn across the path makes it re-plan around it', async () => {
  const before = await waitForPlan(page);
  // where the path runs east along row 0 (the corridor between the walls at y = 0.2 and 2.2), a block from the
  // wall nearer to the path out past the path's centre line: the other side stays open
  const along = before.waypoints.filter(([x, y]) => x > 13 && x < 15 && y < 2.2);
  assert.ok(along.length > 0, 'the Env1-S1 path runs along row 0 between x = 13 and 15');
  const yPath = along[Math.floor(along.length / 2)][1];
  const snap = (v) => Math.round(v * 20) / 20;
  const box = yPath > 1.2 ? { x0: 13.7, y0: snap(yPath - 0.05), x1: 14.3, y1: 2.2 } : { x0: 13.7, y0: 0.2, x1: 14.3, y1: snap(yPath + 0.05) };
  assert.ok(before.waypoints.some(([x, y, theta]) => footprintMeetsBox({ x, y, theta }, ROBOT, box)), 'the block is across the old path');
  await page.click('.tools button[data-tool="rect"]');
  const editAt = Date.now();
  await dragOnMap(page, [box.x0, box.y0], [box.x1, box.y1]);
  const plan = await waitForPlan(page, before.gen);
  perf.replanAfterObstacleMs = await page.evaluate(() => window.quadsteerDemo.perf.replans.at(-1));
  perf.replanWallMs = Date.now() - editAt;
  assert.equal(plan.success, true, plan.reason);
  const obstacles = JSON.parse(plan.scenario).map.obstacles;
  const drawn = obstacles[obstacles.length - 1];
  assert.deepEqual(drawn, { type: 'rect', x: box.x0, y: box.y0, w: +(box.x1 - box.x0).toFixed(4), h: +(box.y1 - box.y0).toFixed(4) });
  assert.notDeepEqual(plan.waypoints, before.waypoints, 'the path changed');
  for (const [x, y, theta] of plan.waypoints) assert.ok(!footprintMeetsBox({ x, y, theta }, ROBOT, box), `waypoint (${x}, ${y}) clear of the block`);
  // and the planner agrees on the edited scenario, as the module plans it in Node
  const reference = qs.plan(plan.scenario);
  assert.equal(reference.success, true);
  assert.ok(Math.abs(reference.metrics.cost - plan.metrics.cost) <= 1e-9);
  await page.click('.tools button[data-tool="move"]');
  await page.waitForTimeout(200);
  await shot(page, '03-replanned-around-obstacle');
});

test('a goal inside an obstacle gives a clear message; undo brings the plan back', async () => {
  const before = await waitForPlan(page);
  const goal = JSON.parse(before.scenario).goal;
  await page.click('.tools button[data-tool="rect"]');
  await dragOnMap(page, [goal.x - 0.4, goal.y - 0.4], [goal.x + 0.4, goal.y + 0.4]);
  const plan = await waitForPlan(page, before.gen);
  assert.equal(plan.success, false);
  assert.equal(plan.reason, 'goal_in_collision');
  const message = await page.$eval('#message', (m) => ({ reason: m.dataset.reason, text: m.textContent }));
  assert.equal(message.reason, 'goal_in_collision');
  assert.match(message.text, /goal pose collides with an obstacle/);
  assert.equal(await page.$eval('#banner', (b) => b.hidden), false);
  assert.match(await page.$eval('#metrics tr[data-planner="multi"]', (tr) => tr.textContent), /goal blocked/);
  await shot(page, '04-goal-in-collision');
  await page.click('.tools button[data-tool="move"]');
  await page.focus('#map');
  await page.keyboard.press('Control+z');
  const back = await waitForPlan(page, plan.gen);
  assert.equal(back.success, true);
  assert.equal(await page.$eval('#banner', (b) => b.hidden), true);
});

test('bad parameter values are refused at the field with a message', async () => {
  await page.click('.panel summary:has-text("Robot")');
  const field = '#f-robot-max_steer_deg';
  await page.fill(field, '95');
  await page.press(field, 'Enter');
  assert.match(await page.$eval(field, (i) => i.closest('.field').querySelector('.msg').textContent), /must be < 90/);
  assert.equal(await page.evaluate(() => window.quadsteerDemo.state.doc.robot.max_steer_deg), undefined, 'not applied');
  await page.fill(field, '30');
  await page.press(field, 'Enter');
  // a value the module's validateScenario refuses: a map narrower than where the start stands
  const gen = await page.evaluate(() => window.quadsteerDemo.gen);
  await page.fill('#f-map-width', '5');
  await page.press('#f-map-width', 'Enter');
  await page.waitForFunction(() => document.querySelector('#f-map-width').closest('.field').querySelector('.msg').textContent !== '');
  const msg = await page.$eval('#f-map-width', (i) => i.closest('.field').querySelector('.msg').textContent);
  assert.match(msg, /refused: .*start\.x: .*outside the map/);
  assert.equal(await page.evaluate(() => window.quadsteerDemo.state.doc.map.width), 20);
  assert.equal(await page.$eval('#f-map-width', (i) => i.value), '20', 'the field shows the value in force');
  assert.equal(await page.evaluate(() => window.quadsteerDemo.gen), gen, 'no re-plan for a refused value ' + await page.evaluate(() => window.quadsteerDemo.changeLog.join(' ')));
  await page.click('.panel summary:has-text("Robot")');
});

test('compare side by side, the search tree, and the teaching tabs draw', async () => {
  const before = await waitForPlan(page);
  await page.check('#show-trace');
  await waitForPlan(page, before.gen);
  assert.ok(await page.evaluate(() => (window.quadsteerDemo.plans.multi.result.trace || { count: 0 }).count > 0));
  await page.selectOption('#compare', 'side');
  await page.waitForTimeout(400);
  await shot(page, '05-side-by-side-with-search-tree');
  await page.selectOption('#compare', 'overlay');
  await page.uncheck('#show-trace');

  await page.click('[data-tab="kinematics"]');
  await page.check('input[name=kin-mode][value=ackermann]');
  await page.waitForSelector('#kin-readout td[data-wheel="0"]');
  const a0 = await page.$$eval('#kin-readout td[data-wheel]', (tds) => tds.map((td) => Number(td.dataset.angle)));
  // drag the steering input: the four wheels take their own, different angles (the WASM wheelStates)
  await page.$eval('#kin-phi', (s) => { s.value = '-25'; s.dispatchEvent(new Event('input')); });
  await page.waitForFunction((prev) => {
    const a = [...document.querySelectorAll('#kin-readout td[data-wheel]')].map((td) => Number(td.dataset.angle));
    return a.length === 4 && a.some((v, i) => Math.abs(v - prev[i]) > 1e-6);
  }, a0);
  const a1 = await page.$$eval('#kin-readout td[data-wheel]', (tds) => tds.map((td) => Number(td.dataset.angle)));
  const expected = qs.wheelStates('ackermann', 1, -25 * Math.PI / 180);
  a1.forEach((a, i) => assert.ok(Math.abs(a - expected[i].angle) < 1e-12, `wheel ${i}: ${a} vs ${expected[i].angle}`));
  assert.ok(Math.abs(a1[0] - a1[1]) > 0.01, 'inner and outer wheels steer differently');
  await shot(page, '06-kinematics');

  await page.click('[data-tab="curves"]');
  await page.waitForSelector('#curve-table tr[data-mode="parallel"]');
  const words = await page.$$eval('#curve-table tbody tr', (trs) => trs.map((tr) => tr.dataset.mode));
  assert.deepEqual(words, ['ackermann', 'lateral', 'parallel', 'spin']);
  await shot(page, '07-curves');

  await page.click('[data-tab="primitives"]');
  await page.$eval('#prim-depth', (s) => { s.value = '2'; s.dispatchEvent(new Event('input')); });
  await page.waitForTimeout(200);
  await shot(page, '08-primitives');
  await page.click('[data-tab="plan"]');
});

test('the URL hash reproduces the page state', async () => {
  const before = await waitForPlan(page);
  await page.waitForFunction(() => location.hash.startsWith('#v1.'));
  const url = await page.url();
  const second = await browser.context.newPage();
  await second.goto(url);
  const plan = await waitForPlan(second);
  assert.equal(plan.scenario, before.scenario);
  assert.equal(plan.metrics.cost, before.metrics.cost);
  await second.close();
});

test('performance: load to first drawn plan of Env1-S1, and re-plan after an edit', async () => {
  const fresh = await browser.context.newPage();
  await fresh.goto(`${server.url}#preset=${PRESET}`);
  await waitForPlan(fresh);
  perf.firstPlanDrawnMs = await fresh.evaluate(() => window.quadsteerDemo.perf.firstPlanDrawnMs);
  // a typed edit of the goal's heading: time from the edit to the re-planned path on screen
  const gen = await fresh.evaluate(() => window.quadsteerDemo.gen);
  await fresh.fill('#f-goal-theta', '89');
  await fresh.press('#f-goal-theta', 'Enter');
  await waitForPlan(fresh, gen);
  perf.replanAfterFieldEdit = await fresh.evaluate(() => window.quadsteerDemo.perf.replans.at(-1));
  await fresh.close();
  assert.ok(perf.firstPlanDrawnMs > 0);
});

test('the ROS-map preset, embedded as map.raster, plans in the page as the module plans it', async () => {
  const before = await page.evaluate(() => window.quadsteerDemo.gen);
  await page.selectOption('#preset', 'demo-rosmap');
  const plan = await waitForPlan(page, before);
  assert.equal(plan.success, true, `demo-rosmap: ${plan.reason}`);
  const text = fs.readFileSync(path.join(root, 'web', 'scenarios', 'demo-rosmap.json'), 'utf8');
  assert.ok(JSON.parse(text).map.raster, 'the preset carries its map as map.raster');
  const expected = qs.plan(text);
  assert.ok(Math.abs(plan.metrics.cost - expected.metrics.cost) <= 1e-9, `page ${plan.metrics.cost} vs module ${expected.metrics.cost}`);
  // a new scenario clears every field's message: earlier refusals were about the previous one
  const messages = await page.$$eval('.msg', (ms) => ms.map((m) => m.textContent).filter(Boolean));
  assert.deepEqual(messages, []);
  await shot(page, '09-rosmap-preset');
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
