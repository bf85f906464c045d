// The goal region, the Planner panel and the results card of the browser demo (docs/web.md), as a person uses
// them: tick "any heading" and give a position tolerance, then a heading tolerance, and check what the page sent,
// where the path ends and what the map shows; refuse out-of-range planner values at their field; read the cost
// split, the first path and what stopped each search in the comparison card — with no console errors.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, openSuite, replanAfter, root, shot, typeValue, waitForPlan } from './helpers.mjs';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
  await page.goto(`${server.url}#preset=env1-s1`);
  await waitForPlan(page);
});

after(() => closeSuite({ server, browser }));

const gen = () => page.evaluate(() => window.quadsteerDemo.gen);

const edited = (action) => replanAfter(page, action);
const type = (selector, value) => typeValue(page, selector, value);

/** The scenario texts the page sent for the plans on screen (the worker requests), parsed. */
const sent = () => page.evaluate(() => {
  const { plans } = window.quadsteerDemo;
  return { multi: JSON.parse(plans.multi.job.args[0].text), baseline: JSON.parse(plans.baseline.job.args[0].text) };
});

const fieldMessage = (selector) => page.$eval(selector, (i) => i.closest('.field').querySelector('.msg').textContent);

/**
 * The share of points on the lower half of a circle (CSS px around the goal on the main map's scene layer; the
 * upper half has the goal's label and, for θ = 90°, its arrow) drawn in the goal's orange — the region's dashed
 * outline — told apart from the red of lateral paths and the white of the map.
 */
const orangeOnCircle = (radiusPx) => page.evaluate((r) => {
  const view = window.quadsteerDemo.views.main, g = view.drawn.goal, dpr = view.vp.dpr;
  const ctx = view.layer.getContext('2d');
  let hits = 0;
  const n = 120;
  for (let i = 0; i < n; i++) {
    const a = (Math.PI * (i + 0.5)) / n; // screen y points down: 0 … π is below the goal
    const [R, G, B] = ctx.getImageData(Math.round((g.x + r * Math.cos(a)) * dpr), Math.round((g.y + r * Math.sin(a)) * dpr), 1, 1).data;
    if (R > 120 && G / R > 0.3 && G / R < 0.75 && B < G) hits++;
  }
  return hits / n;
}, radiusPx);

/** The region as the renderer last drew it (views.main.drawn, set by drawPoses), once it matches `want`. */
async function drawnRegion(want) {
  await page.waitForFunction((w) => {
    const d = window.quadsteerDemo.views.main.drawn;
    return d && d.goal && Object.entries(w).every(([k, v]) => (k === 'goalMarker' ? d.goalMarker === v : d.goal[k] === v));
  }, want);
  return page.evaluate(() => window.quadsteerDemo.views.main.drawn);
}

const presetText = (name) => fs.readFileSync(path.join(root, 'web', 'scenarios', `${name}.json`), 'utf8');

test('a goal with any heading and a position tolerance: sent as theta null, the path ends within it, drawn', async () => {
  const start = await waitForPlan(page);
  const goal = JSON.parse(start.scenario).goal;
  assert.equal(typeof goal.theta, 'number', 'the preset has an exact goal');
  assert.equal(await page.isChecked('#f-goal-any_heading'), false);
  assert.equal(await page.isDisabled('#f-goal-theta'), false);
  const r0 = (await drawnRegion({ xy: 0, goalMarker: 'robot' })).goal;
  // what the goal's orange covers where the region's outline will be, before there is one
  const xyPx = 0.8 * (await page.evaluate(() => window.quadsteerDemo.views.main.vp.scale));
  const orangeBefore = await orangeOnCircle(xyPx);
  assert.equal(r0.sector, null);
  // the heading handle at the tip of the goal's arrow: hovering it offers turning
  const handleAt = await page.evaluate(() => {
    const app = window.quadsteerDemo, view = app.views.main, g = app.state.doc.goal;
    const len = Math.max(1.0 * 0.9, view.vp.px(34));
    const [sx, sy] = view.vp.toScreen(g.x + len * Math.cos(g.theta), g.y + len * Math.sin(g.theta));
    const r = view.canvas.getBoundingClientRect();
    return { x: r.left + sx, y: r.top + sy };
  });
  await page.mouse.move(handleAt.x, handleAt.y);
  await page.waitForFunction(() => document.querySelector('#map').dataset.hover === 'rotate');

  await edited(() => page.check('#f-goal-any_heading'));
  assert.equal(await page.isDisabled('#f-goal-theta'), true, 'θ is disabled with any heading');
  assert.equal(await page.isDisabled('#f-goal-tolerance-theta_deg'), true, 'so is the heading tolerance');
  const plan = await edited(() => type('#f-goal-tolerance-xy', '0.8'));
  assert.equal(plan.success, true, plan.reason);

  // the request: theta null and the tolerance, for both planners
  const { multi, baseline } = await sent();
  assert.equal(multi.goal.theta, null);
  assert.deepEqual(multi.goal.tolerance, { xy: 0.8 });
  assert.equal(baseline.goal.theta, null);
  assert.deepEqual(baseline.goal.tolerance, { xy: 0.8 });
  // the path ends within 0.8 m of the goal position (any heading), as the module plans the same text
  const [ex, ey] = plan.waypoints.at(-1);
  const dist = Math.hypot(ex - goal.x, ey - goal.y);
  assert.ok(dist <= 0.8 + 1e-6, `the path ends ${dist} m from the goal`);
  const reference = qs.plan(JSON.stringify(multi));
  assert.equal(reference.success, true);
  assert.ok(Math.abs(reference.metrics.cost - plan.metrics.cost) <= 1e-9, `page ${plan.metrics.cost} vs module ${reference.metrics.cost}`);

  // drawn: the dashed circle of 0.8 m, and a ring instead of a robot with a heading arrow (no heading handle)
  const drawn = await drawnRegion({ xy: 0.8, goalMarker: 'ring', any: true });
  assert.ok(Math.abs(drawn.goal.xyPx - xyPx) < 1e-6);
  const orangeAfter = await orangeOnCircle(xyPx);
  console.log(`# region outline: ${orangeBefore} → ${orangeAfter}`);
  assert.ok(orangeAfter >= 0.3 && orangeBefore <= 0.1,
    `the region's outline is on the map: ${orangeAfter} of the circle is orange (${orangeBefore} before)`);
  // the goal's heading handle is gone: hovering where it was offers no turning (the editor marks the canvas)
  await page.mouse.move(handleAt.x - 60, handleAt.y - 60); // off it first: the editor tracks hover on pointer moves
  await page.mouse.move(handleAt.x, handleAt.y, { steps: 3 });
  assert.notEqual(await page.$eval('#map', (c) => c.dataset.hover), 'rotate', 'no heading handle with any heading');
  assert.match(await page.$eval('#f-goal-theta', (i) => i.placeholder), /any/);
  await shot(page, '10-goal-any-heading-tolerance');
});

test('a goal region survives the URL and the JSON export, and shows in the panel when loaded', async () => {
  await waitForPlan(page);
  await page.waitForFunction(() => location.hash.startsWith('#v1.'));
  const scenario = await page.evaluate(() => window.quadsteerDemo.state.toText());
  const second = await browser.context.newPage();
  await second.goto(page.url());
  const plan = await waitForPlan(second);
  assert.equal(plan.scenario, scenario, 'the link reproduces the scenario');
  assert.equal(await second.isChecked('#f-goal-any_heading'), true);
  assert.equal(await second.inputValue('#f-goal-tolerance-xy'), '0.8');
  assert.equal(await second.isDisabled('#f-goal-theta'), true);
  // a scenario with no theta at all (and a tolerance), given as a link, shows the same way
  const doc = JSON.parse(presetText('env2-s1'));
  delete doc.goal.theta;
  doc.goal.tolerance = { xy: 0.25 };
  await second.close();
  const third = await browser.context.newPage();
  await third.goto(`${server.url}#json=${encodeURIComponent(JSON.stringify(doc))}`);
  const loaded = await waitForPlan(third);
  assert.equal(loaded.success, true, loaded.reason);
  assert.equal(await third.isChecked('#f-goal-any_heading'), true);
  assert.equal(await third.inputValue('#f-goal-tolerance-xy'), '0.25');
  assert.equal(JSON.parse(loaded.scenario).goal.theta, null, 'an absent theta is kept as null');
  await third.close();

  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export')]);
  const exported = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
  assert.equal(exported.goal.theta, null);
  assert.deepEqual(exported.goal.tolerance, { xy: 0.8 });
  assert.equal(qs.validateScenario(JSON.stringify(exported)).ok, true);
});

test('a heading tolerance: drawn as a sector, the path ends within it; out-of-range values are refused', async () => {
  const before = await waitForPlan(page);
  const goalBefore = JSON.parse(before.scenario).goal;
  // unticking brings the heading back as it was
  await edited(() => page.uncheck('#f-goal-any_heading'));
  const preset = JSON.parse(presetText('env1-s1'));
  assert.equal(await page.evaluate(() => window.quadsteerDemo.state.doc.goal.theta), preset.goal.theta);
  assert.equal(await page.isDisabled('#f-goal-tolerance-theta_deg'), false);

  // refused locally, at the field, and never sent
  const g0 = await gen();
  await type('#f-goal-tolerance-theta_deg', '190');
  assert.match(await fieldMessage('#f-goal-tolerance-theta_deg'), /must be ≤ 180/);
  await type('#f-goal-tolerance-xy', '-1');
  assert.match(await fieldMessage('#f-goal-tolerance-xy'), /must be ≥ 0/);
  assert.deepEqual(await page.evaluate(() => window.quadsteerDemo.state.doc.goal.tolerance), goalBefore.tolerance, 'not applied');
  assert.equal(await gen(), g0, 'no re-plan for refused values');

  await edited(() => type('#f-goal-tolerance-xy', '0.3'));
  const plan = await edited(() => type('#f-goal-tolerance-theta_deg', '30'));
  assert.equal(plan.success, true, plan.reason);
  const { multi } = await sent();
  assert.deepEqual(multi.goal.tolerance, { xy: 0.3, theta_deg: 30 });
  assert.equal(multi.goal.theta, preset.goal.theta);
  const [ex, ey, eth] = plan.waypoints.at(-1);
  const dTheta = Math.abs(Math.atan2(Math.sin(eth - preset.goal.theta), Math.cos(eth - preset.goal.theta)));
  assert.ok(Math.hypot(ex - preset.goal.x, ey - preset.goal.y) <= 0.3 + 1e-6, 'within 0.3 m');
  assert.ok(dTheta <= (30 * Math.PI) / 180 + 1e-6, `within 30° of the goal heading (${(dTheta * 180) / Math.PI}°)`);
  const drawn = await drawnRegion({ xy: 0.3, goalMarker: 'robot' });
  assert.ok(drawn.goal.sector, 'the accepted headings are drawn');
  assert.ok(Math.abs(drawn.goal.sector[1] - drawn.goal.sector[0] - (60 * Math.PI) / 180) < 1e-9, 'a sector of ±30°');
  assert.equal(await page.$eval('#f-goal-tolerance-theta_deg', (i) => i.closest('.field').querySelector('.msg').textContent), '');
  await shot(page, '11-goal-heading-tolerance');

  // back to the defaults: the exact goal, and the text the preset came with
  await edited(() => type('#f-goal-tolerance-xy', '0'));
  const exact = await edited(() => type('#f-goal-tolerance-theta_deg', '0'));
  assert.equal(JSON.parse(exact.scenario).goal.tolerance, undefined, 'no tolerance key for an exact goal');
  assert.deepEqual(JSON.parse(exact.scenario).goal, preset.goal);
  await drawnRegion({ xy: 0, goalMarker: 'robot', sector: null });
});

test('every robot and planner key of the module has a field with the module\'s default, and no other', async () => {
  // the module's defaults: exportScenario writes every robot and planner key (degrees for *_deg)
  const exported = JSON.parse(qs.exportScenario(JSON.stringify({ map: { width: 10, height: 5 },
    start: { x: 1, y: 1, theta: 0 }, goal: { x: 9, y: 4, theta: 0 } })));
  const page_ = await page.evaluate(() => import('./js/config.js').then((m) => ({
    robot: m.ROBOT_FIELDS.map((f) => [f.key, f.def]),
    planner: [...m.WEIGHT_FIELDS, ...m.PLANNER_FIELDS].map((f) => [f.key, f.def]),
  })));
  for (const section of ['robot', 'planner']) {
    const module = Object.entries(exported[section]).filter(([k]) => k !== 'modes'); // modes: the checkboxes
    assert.deepEqual(page_[section].map(([k]) => k).sort(), module.map(([k]) => k).sort(), `${section}: the same keys`);
    for (const [key, def] of page_[section]) assert.equal(def, exported[section][key], `${section}.${key}: default`);
  }
  // and the fields show them where the scenario leaves the key out (env1-s1 sets only the modes); the objective's
  // control (Minimise: cost | driving time) stands beside the motion modes, not in the Planner panel
  const shown = await page.$$eval('#fields-planner .field, #fields-weights .field', (rows) => rows.map((r) => {
    const i = r.querySelector('input, select');
    return [i.dataset.path.replace('planner.', ''), i.type === 'checkbox' ? i.checked : i.value];
  }));
  assert.ok(!shown.some(([key]) => key === 'objective'), 'the objective is not in the Planner panel');
  shown.push(await page.$eval('#fields-objective input:checked', (i) => [i.dataset.path.replace('planner.', ''), i.value]));
  assert.equal(await page.$$eval('#fields-objective input[type=radio]', (rs) => rs.length), 2, 'one choice per objective');
  assert.equal(shown.length, page_.planner.length, 'a field for every planner and weight key');
  for (const [key, value] of shown) {
    const def = exported.planner[key];
    assert.equal(typeof def === 'boolean' || typeof def === 'string' ? value : Number(value), def, `${key} shows its default`);
  }
});

test('the Planner panel: new settings with their defaults, out-of-range values refused, the retired one gone', async () => {
  await waitForPlan(page);
  await page.click('.panel summary:has-text("Planner")');
  assert.equal(await page.$$eval('#f-planner-parallel_heading_tolerance_deg', (e) => e.length), 0, 'no parallel heading tolerance field');
  // the choices offered are the module's: each is accepted, and an unknown one is not
  const accepts = (planner) => qs.validateScenario(JSON.stringify({ map: { width: 10, height: 5 },
    start: { x: 1, y: 1, theta: 0 }, goal: { x: 9, y: 4, theta: 0 }, planner })).ok;
  const heuristics = await page.$$eval('#f-planner-heuristic option', (os) => os.map((o) => o.value));
  assert.deepEqual(heuristics, ['paper', 'cost', 'admissible']);
  const selections = await page.$$eval('#f-planner-mode_selection option', (os) => os.map((o) => o.value));
  assert.deepEqual(selections.sort(), ['all', 'heuristic']);
  for (const h of heuristics) assert.ok(accepts({ heuristic: h }), h);
  for (const m of selections) assert.ok(accepts({ mode_selection: m }), m);
  assert.equal(accepts({ heuristic: 'greedy' }), false);
  assert.equal(await page.$eval('#f-planner-single_mode_search', (i) => i.type), 'checkbox');
  const { multi } = await sent();
  assert.equal(multi.planner.parallel_heading_tolerance_deg, undefined);

  // out of range: the message stands next to the field, nothing is applied or sent
  const g0 = await gen();
  for (const [key, value, message] of [['improvement_ratio', '-1', /must be ≥ 0/], ['connection_curves', '5', /must be ≤ 4/],
    ['connection_curves', '2.5', /integer/], ['heuristic_weight_max', '0.5', /must be ≥ 1/], ['improvement_min_expansions', '-3', /must be ≥ 0/]]) {
    await type(`#f-planner-${key}`, value);
    assert.match(await fieldMessage(`#f-planner-${key}`), message, key);
    assert.equal(await page.evaluate((k) => window.quadsteerDemo.state.doc.planner[k], key), undefined, `${key} not applied`);
    await type(`#f-planner-${key}`, ''); // back to the default: nothing changes, the message goes
  }
  assert.equal(await gen(), g0, 'no re-plan for refused values');
  assert.equal((await sent()).multi.planner.improvement_ratio, undefined, 'the refused value was not sent');

  // a valid change is sent, and the plan reports what it did: the single-mode search off → one search
  const off = await edited(() => page.uncheck('#f-planner-single_mode_search'));
  assert.equal(off.success, true);
  assert.equal((await sent()).multi.planner.single_mode_search, false);
  assert.deepEqual(await page.evaluate(() => Object.keys(window.quadsteerDemo.plans.multi.result.searches)), ['main']);
  const on = await edited(() => page.check('#f-planner-single_mode_search'));
  assert.equal(on.success, true);
  assert.equal((await sent()).multi.planner.single_mode_search, undefined, 'back at the default: the key is left out');
  // the first path only: improvement ratio 0 and min 0 stop the search at its first path
  const first = await edited(() => type('#f-planner-improvement_ratio', '0'));
  assert.equal(first.success, true);
  assert.equal((await sent()).multi.planner.improvement_ratio, 0);
  await page.click('.panel summary:has-text("Planner")');
});

test('the comparison shows each plan\'s cost split (adding up to its cost), first path and what stopped it', async (t) => {
  const before = await gen();
  await page.selectOption('#preset', 'env1-s1');
  const plan = await waitForPlan(page, before);
  assert.equal(plan.success, true, plan.reason);
  const results = await page.evaluate(() => {
    const { plans } = window.quadsteerDemo;
    return { multi: plans.multi.result.metrics, baseline: plans.baseline.result.metrics };
  });
  const refinements = await page.evaluate(() => {
    const { plans } = window.quadsteerDemo;
    return { multi: plans.multi.result.refinement, baseline: plans.baseline.result.refinement };
  });
  const words = { improvement: 'improvement budget', gap: 'proof of the gap', expansions: 'expansion budget', time: 'time limit' };
  for (const key of ['baseline', 'multi']) {
    const m = results[key];
    const shown = await page.$$eval(`#cost-split tr.terms[data-planner="${key}"] td`, (tds) =>
      tds.map((td) => ({ term: td.dataset.term || td.dataset.key, text: td.textContent.trim(), value: Number(td.dataset.value) })));
    assert.deepEqual(shown.map((c) => c.term), ['length', 'reverse', 'steer', 'steer_change', 'direction_change', 'switch', 'cost']);
    const cost = shown.pop();
    assert.equal(cost.text, m.cost.toFixed(2));
    for (const c of shown) assert.match(c.text, /^\d+\.\d\d$/, `${key} ${c.term}: one number per cell (${c.text})`);
    // the terms shown add up to the cost shown (to the display's rounding), and the exact terms to the exact cost
    const sum = shown.reduce((a, c) => a + Number(c.text), 0);
    assert.ok(Math.abs(sum - Number(cost.text)) < 0.005 + 1e-9, `${key}: ${shown.map((c) => c.text).join(' + ')} = ${sum.toFixed(2)} vs ${cost.text}`);
    assert.ok(Math.abs(shown.reduce((a, c) => a + c.value, 0) - m.cost) < 1e-9);
    for (const c of shown) assert.equal(c.value, m.cost_terms[c.term]);

    // first path → final, each number in its own cell, and what stopped the search in words
    const cell = (k) => page.$eval(`#search-summary td[data-planner="${key}"][data-key="${k}"]`, (td) => td.textContent.trim());
    assert.equal(await cell('first_cost'), m.first_solution.cost.toFixed(2));
    assert.equal(await cell('first_expansions'), `at ${m.first_solution.expansions.toLocaleString('en-US')}`);
    assert.equal(await cell('cost'), `→ ${m.cost.toFixed(2)}`);
    assert.equal(await cell('expansions'), `after ${m.expansions.toLocaleString('en-US')}`);
    // what refinement did: the multi-modal plan's report in words, the baseline (one mode) never refined
    const f = refinements[key];
    assert.equal(f === undefined, key === 'baseline', `${key}: refinement report`);
    assert.equal(await cell('refinement'), !f ? 'not refined: one mode'
      : f.replaced > 0 ? `from ${f.cost_before.toFixed(2)}, ${f.replaced} ${f.replaced === 1 ? 'stretch' : 'stretches'} re-connected`
        : 'no cheaper curve found');
    if (f) assert.ok(f.cost_after === m.cost && f.cost_after <= f.cost_before, `${key}: refined ${f.cost_before} → ${f.cost_after}`);
    const expected = m.stopped_by === 'none' ? (m.converged ? 'no cheaper path left' : 'search complete') : words[m.stopped_by];
    assert.equal(await cell('stopped_by'), expected);
    // the proven gap: the module's lower bound and gap, consistent with the cost, in words under "Proved"
    assert.ok(m.lower_bound >= 0 && m.lower_bound <= m.cost, `${key}: lower bound ${m.lower_bound} against cost ${m.cost}`);
    assert.ok(Math.abs(m.gap - (m.cost - m.lower_bound) / m.cost) < 1e-12, `${key}: gap ${m.gap}`);
    const percent = 100 * m.gap;
    assert.equal(await cell('gap'), m.gap > 0 ? `within ${percent < 10 ? percent.toFixed(1) : percent.toFixed(0)} % of the best possible` : 'the best possible');
  }
  // adjacent numbers in the Table III rows keep apart (no "127,7745009.4")
  const gaps = await page.$$eval('#metrics tbody tr', (trs) => trs.flatMap((tr) => {
    const rects = [...tr.querySelectorAll('td[data-key]')].map((td) => {
      const range = document.createRange();
      range.selectNodeContents(td);
      return range.getBoundingClientRect();
    });
    return rects.slice(1).map((r, i) => r.left - rects[i].right);
  }));
  assert.ok(gaps.every((g) => g >= 4), `gaps between numbers: ${gaps.map((g) => g.toFixed(1)).join(' ')}`);
  assert.equal(await page.isHidden('#produced-by'), true, 'the multi-modal search produced the path');
  await shot(page, '12-comparison-cost-split');

  // a plan whose path came from the single-mode search says so: a sweep problem where the multi-modal search
  // finds nothing cheaper than the Ackermann-only path (SearchQuality.AMainSearchWithoutAPath… in C++)
  const singleText = fs.readFileSync(path.join(root, 'tests', 'data', 'sweep', 'sweep-1-25-field.json'), 'utf8');
  assert.equal(qs.plan(singleText).metrics.produced_by, 'single_mode', 'the module keeps the single-mode path');
  const single = JSON.parse(singleText);
  const g1 = await gen();
  await page.goto(`${server.url}#json=${encodeURIComponent(JSON.stringify(single))}`);
  const shown = await waitForPlan(page, g1);
  assert.equal(shown.success, true);
  assert.equal(await page.evaluate(() => window.quadsteerDemo.plans.multi.result.metrics.produced_by), 'single_mode');
  assert.equal(await page.isVisible('#produced-by'), true);
  assert.match(await page.textContent('#produced-by'), /the Ackermann-only search found the cheaper path/);
  await shot(page, '13-produced-by-single-mode');

  // refinement that lowered the cost: demo-rosmap's searched path re-connected, the module's report in words
  const g2 = await gen();
  await page.selectOption('#preset', 'demo-rosmap');
  const rosmap = await waitForPlan(page, g2);
  const rf = await page.evaluate(() => window.quadsteerDemo.plans.multi.result.refinement);
  assert.ok(rf.replaced > 0 && rf.cost_after < rf.cost_before, JSON.stringify(rf));
  assert.equal(rosmap.metrics.cost, rf.cost_after);
  assert.equal(await page.$eval('#search-summary td[data-planner="multi"][data-key="refinement"]', (td) => td.textContent.trim()),
    `from ${rf.cost_before.toFixed(2)}, ${rf.replaced} ${rf.replaced === 1 ? 'stretch' : 'stretches'} re-connected`);
});

test('a budget that runs out says which one, per search', async () => {
  const g0 = await gen();
  await page.selectOption('#preset', 'env1-s1');
  await waitForPlan(page, g0);
  await page.click('.panel summary:has-text("Planner")');
  const plan = await edited(() => type('#f-planner-max_expansions', '50'));
  assert.equal(plan.success, false);
  assert.equal(plan.reason, 'budget_exhausted');
  const message = await page.$eval('#message', (m) => ({ reason: m.dataset.reason, text: m.textContent }));
  assert.equal(message.reason, 'budget_exhausted');
  assert.match(message.text, /expansion budget: each search may expand 50 nodes/);
  assert.match(message.text, /the multi-modal search and the ackermann-only search both reached it/);
  assert.equal(await page.$eval('#search-summary td[data-planner="multi"][data-key="stopped_by"]', (td) => td.textContent), 'expansion budget');
  await edited(() => type('#f-planner-max_expansions', ''));
  await page.click('.panel summary:has-text("Planner")');
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
