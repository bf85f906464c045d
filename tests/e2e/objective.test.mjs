// The objective on the page (docs/web.md, "Minimise: cost | driving time"): the control beside the motion modes sets
// planner.objective for both planners, switching it re-plans both, the Comparison card shows both planners' cost,
// driving time as planned and smoothed trajectory time with the winner under the objective marked, the search's
// figures in the objective's units, "Why this path won" leads with the time under the time objective, and after a
// switch the card says which path wins under each objective — for the scene shown only. The numbers are checked
// against the module's own plans of the texts the page sent (Node); every wait is on a condition (a plan of a newer
// generation, a changed element), never a fixed sleep.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, loadFresh, openSuite, plannedTexts, waitForBothPlans, shotDir } from './helpers.mjs';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
});

after(() => closeSuite({ server, browser }));

const fresh = (hash, timeout) => loadFresh(page, server.url, hash, timeout);
const gen = () => page.evaluate(() => window.quadsteerDemo.gen);

/** Both planners' answers to one request after `afterGen` (a new plan of each, never one planner's old answer),
 *  shown in the card (helpers.mjs waitForBothPlans); returns that generation. */
const bothPlanned = (afterGen) => waitForBothPlans(page, afterGen, { whyShown: true });

/** Does `action` (which changes the objective or the scene) and waits for both planners' new plans. */
async function replanned(action) {
  const g0 = await gen();
  await action();
  return bothPlanned(g0);
}

/** The page's results and the module's plans (in Node) of the very texts the page sent, for both planners. */
async function results() {
  const texts = await plannedTexts(page);
  const pageResults = await page.evaluate(() => {
    const { plans } = window.quadsteerDemo;
    const pick = (r) => ({ metrics: r.metrics, execution_time: r.trajectory && r.trajectory.metrics.execution_time,
      raw_execution_time: r.trajectory && r.trajectory.metrics.raw_execution_time, refinement: r.refinement });
    return { multi: pick(plans.multi.result), baseline: pick(plans.baseline.result) };
  });
  const node = { multi: qs.plan(texts.multi), baseline: qs.plan(texts.baseline) };
  return { texts, page: pageResults, node, sent: { multi: JSON.parse(texts.multi), baseline: JSON.parse(texts.baseline) } };
}

/** The cost-and-driving-time table, read back: per planner each cell's text and exact value, and its marks. */
const objectiveTable = () => page.$eval('#objective-summary', (t) => ({
  objective: t.dataset.objective, winner: t.dataset.winner, caption: t.querySelector('caption').textContent,
  minimised: [...t.querySelectorAll('thead th.objective')].map((th) => th.dataset.key),
  heads: Object.fromEntries([...t.querySelectorAll('thead th[data-key]')].map((th) => [th.dataset.key, th.textContent.replace(/\s+/g, ' ').trim()])),
  rows: Object.fromEntries([...t.querySelectorAll('tbody tr[data-planner]')].map((tr) => [tr.dataset.planner, {
    wins: tr.dataset.wins === 'true', badge: tr.querySelector('.wins') ? tr.querySelector('.wins').textContent : '',
    cells: Object.fromEntries([...tr.querySelectorAll('td[data-key]')].map((td) => [td.dataset.key,
      { text: td.textContent, value: Number(td.dataset.value), best: td.classList.contains('best') }])),
  }])),
}));

const why = () => page.$eval('#why-won', (p) => ({ kind: p.dataset.kind, objective: p.dataset.objective, delta: p.dataset.delta, text: p.textContent }));
const whyEach = () => page.$eval('#why-each', (ul) => ({ hidden: ul.hidden,
  lines: [...ul.querySelectorAll('li')].map((li) => ({ objective: li.dataset.objective, current: li.dataset.current === 'true', winner: li.dataset.winner, text: li.textContent })) }));
const checkedObjective = () => page.$eval('#fields-objective input:checked', (i) => i.value);

/** hundredths as shown (a value rounded to 2 decimals), and back to text */
const u = (v) => Math.round(Number(v.toFixed(2)) * 100);
const t2 = (h) => (h / 100).toFixed(2);

/** Checks the table's cells against a planner's results (the module's in Node, number for number). */
function checkTable(table, node, objective) {
  assert.equal(table.objective, objective);
  assert.deepEqual(table.minimised, [objective === 'time' ? 'drive_time' : 'cost'], 'the objective’s column is marked');
  assert.match(table.caption, new RegExp(`both planners minimise ${objective === 'time' ? 'driving time' : 'cost'}`));
  assert.match(table.heads.drive_time, /Drive \[s\] as planned/);
  assert.match(table.heads.execution_time, /Smoothed \[s\] trajectory/);
  for (const key of ['baseline', 'multi']) {
    const r = node[key], c = table.rows[key].cells;
    assert.equal(r.metrics.objective, objective, `${key}: the module planned for ${objective}`);
    assert.equal(c.cost.value, r.metrics.cost, `${key}: the module's cost`);
    assert.equal(c.cost.text, r.metrics.cost.toFixed(2));
    assert.equal(c.drive_time.value, r.metrics.drive_time, `${key}: the module's driving time as planned`);
    assert.equal(c.drive_time.text, r.metrics.drive_time.toFixed(2));
    assert.equal(c.execution_time.value, r.trajectory.metrics.execution_time, `${key}: the smoothed trajectory's time`);
    assert.equal(c.execution_time.text, r.trajectory.metrics.execution_time.toFixed(2));
    assert.ok(Math.abs(r.metrics.drive_time - r.trajectory.metrics.raw_execution_time) < 1e-9, `${key}: drive_time is the raw path's time`);
    assert.ok(r.trajectory.metrics.execution_time <= r.metrics.drive_time + 1e-9, `${key}: smoothing never takes longer`);
  }
  // the winner under the objective, by the values as shown; the better value of each column in bold
  const k = objective === 'time' ? 'drive_time' : 'cost';
  const [m, b] = [u(node.multi.metrics[k]), u(node.baseline.metrics[k])];
  const winner = m === b ? 'tie' : m < b ? 'multi' : 'baseline';
  assert.equal(table.winner, winner, `${objective}: the winner`);
  for (const key of ['baseline', 'multi']) {
    assert.equal(table.rows[key].wins, winner === key);
    assert.equal(table.rows[key].badge, winner === key ? 'wins' : '');
  }
  const value = { cost: (r) => r.metrics.cost, drive_time: (r) => r.metrics.drive_time, execution_time: (r) => r.trajectory.metrics.execution_time };
  for (const [col, f] of Object.entries(value)) {
    const [vm, vb] = [f(node.multi), f(node.baseline)];
    assert.equal(table.rows.multi.cells[col].best, vm < vb, `${col}: multi bold`);
    assert.equal(table.rows.baseline.cells[col].best, vb < vm, `${col}: baseline bold`);
  }
}

// what the first tests find on env1-s1, for the later ones
const seen = {};

test('the objective control stands beside the motion modes, is cost by default and explains both choices', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  await bothPlanned(0);
  const control = await page.evaluate(() => {
    const box = document.querySelector('#fields-objective');
    return {
      samePanel: box.closest('details') === document.querySelector('#fields-modes').closest('details'),
      panelOpen: box.closest('details').open, inPlanner: !!document.querySelector('#fields-planner [data-path="planner.objective"]'),
      legend: box.querySelector('legend').textContent,
      choices: [...box.querySelectorAll('label.segment')].map((l) => ({ text: l.textContent, value: l.querySelector('input').value, type: l.querySelector('input').type, tip: l.title })),
      checked: box.querySelector('input:checked').value, hint: box.querySelector('.objective-hint').textContent, tip: box.title,
    };
  });
  assert.ok(control.samePanel && control.panelOpen, 'with the motion modes, in an open panel');
  assert.equal(control.inPlanner, false, 'not in the Planner panel');
  assert.equal(control.legend, 'Minimise:');
  assert.deepEqual(control.choices.map((c) => [c.text, c.value, c.type]), [['cost', 'cost', 'radio'], ['driving time', 'time', 'radio']]);
  assert.match(control.choices[0].tip, /the paper’s weighted sum g\(n\), in metres/);
  assert.match(control.choices[1].tip, /drive the path as planned \[s\], stopping at every cusp, mode switch and change of steering input/);
  assert.equal(control.checked, 'cost');
  assert.equal(control.hint, control.choices[0].tip, 'the hint says what the chosen objective counts');
  await page.locator('#fields-objective').scrollIntoViewIfNeeded();
  assert.ok(await page.isVisible('.segment:has(#objective-time)'));

  // both planners' cost, driving time as planned and smoothed time: the module's, under the cost objective
  const r = await results();
  assert.equal(r.sent.multi.planner.objective, undefined, 'the default leaves the key out');
  assert.equal(r.sent.baseline.planner.objective, undefined);
  for (const key of ['multi', 'baseline']) assert.deepEqual(r.page[key].metrics, { ...r.node[key].metrics, time_ms: r.page[key].metrics.time_ms }, `${key}: the page's metrics are the module's`);
  const table = await objectiveTable();
  checkTable(table, r.node, 'cost');
  assert.equal(table.winner, 'multi', 'on env1-s1 the multi-modal path is cheaper');
  // the trajectory table's Planned column is the same driving time as planned
  const planned = await page.$$eval('#trajectory-summary td[data-key="raw_execution_time"]', (tds) => tds.map((td) => Number(td.dataset.value)));
  assert.deepEqual(planned, [r.node.baseline, r.node.multi].map((res) => res.trajectory.metrics.raw_execution_time));
  // the sentence: today's, about the cost; no line per objective yet (nothing switched)
  const w = await why();
  assert.equal(w.kind, 'cheaper');
  assert.equal(w.objective, 'cost');
  assert.ok(w.text.startsWith(`Multi-modal is ${t2(u(r.node.baseline.metrics.cost) - u(r.node.multi.metrics.cost))} cheaper (`), w.text);
  assert.equal((await whyEach()).hidden, true);
  // the search's figures are costs
  assert.equal(await page.$eval('#search-summary td[data-planner="multi"][data-key="first_cost"]', (td) => td.textContent), r.node.multi.metrics.first_solution.cost.toFixed(2));
  assert.match(await page.$eval('#search-summary td[data-planner="multi"][data-key="gap"]', (td) => td.title), /^no path can cost less than \d+\.\d\d,/);
  seen.cost = r.node;
});

test('“driving time” re-plans both planners with objective "time": the tables, the search and the sentence in seconds', async () => {
  const before = await page.evaluate(() => ({ gen: window.quadsteerDemo.gen, multi: window.quadsteerDemo.plans.multi.job.gen, baseline: window.quadsteerDemo.plans.baseline.job.gen }));
  const g = await replanned(() => page.click('.segment:has(#objective-time)'));
  assert.ok(g > before.multi && g > before.baseline, `both planners planned anew (generation ${g} after ${before.multi}/${before.baseline})`);
  assert.equal(await checkedObjective(), 'time');
  const r = await results();
  assert.equal(r.sent.multi.planner.objective, 'time', 'the multi-modal planner was asked for the time');
  assert.equal(r.sent.baseline.planner.objective, 'time', 'and so was the baseline');
  assert.deepEqual(r.sent.baseline.planner.modes, ['ackermann']);
  for (const key of ['multi', 'baseline']) {
    assert.equal(r.page[key].metrics.objective, 'time');
    assert.deepEqual(r.page[key].metrics, { ...r.node[key].metrics, time_ms: r.page[key].metrics.time_ms }, `${key}: the page's metrics are the module's`);
  }
  assert.match(await page.$eval('#objective-hint', (p) => p.textContent), /^driving time: how long the robot takes/);
  const table = await objectiveTable();
  checkTable(table, r.node, 'time');
  const M = r.node.multi.metrics, B = r.node.baseline.metrics;
  assert.ok(u(M.drive_time) < u(B.drive_time), 'on env1-s1 the multi-modal path is faster to drive as planned');

  // the search's figures in seconds: the objective's units
  const cell = (planner, key, what = 'textContent') => page.$eval(`#search-summary td[data-planner="${planner}"][data-key="${key}"]`, (td, w) => td[w], what);
  for (const [key, res] of [['multi', r.node.multi], ['baseline', r.node.baseline]]) {
    const m = res.metrics;
    assert.equal(await cell(key, 'first_cost'), `${m.first_solution.cost.toFixed(2)} s`, `${key}: the first path's driving time`);
    assert.equal(await cell(key, 'drive_time'), `→ ${m.drive_time.toFixed(2)} s`, `${key}: the final path's`);
    assert.ok(m.lower_bound <= m.drive_time + 1e-9 && Math.abs(m.gap - (m.drive_time - m.lower_bound) / m.drive_time) < 1e-12, `${key}: the gap is in seconds`);
    assert.equal(await cell(key, 'gap', 'title'), `no path can be driven (as planned) faster than ${m.lower_bound.toFixed(2)} s, within the search’s grid of cells and headings`);
    const percent = 100 * m.gap;
    assert.equal(await cell(key, 'gap'), m.gap > 0 ? `within ${percent < 10 ? percent.toFixed(1) : percent.toFixed(0)} % of the fastest possible` : 'the fastest possible');
  }
  const f = r.node.multi.refinement;
  assert.equal(await cell('multi', 'refinement'), f.replaced > 0 ? `from ${f.drive_time_before.toFixed(2)} s, ${f.replaced} ${f.replaced === 1 ? 'stretch' : 'stretches'} re-connected` : 'no faster curve found');
  assert.equal(await page.$$eval('#search-summary [data-key="cost"]', (tds) => tds.length), 0, 'no cost figures in the search table');

  // the sentence leads with the time: the difference in seconds as shown, then the cost, then the smoothed times
  const [tm, tb, cm, cb] = [u(M.drive_time), u(B.drive_time), u(M.cost), u(B.cost)];
  const costs = cm === cb ? `, at the same cost (${t2(cm)})` : cm < cb ? `, and costs ${t2(cb - cm)} less too (${t2(cm)} against ${t2(cb)})`
    : `, but costs ${t2(cm - cb)} more (${t2(cm)} against ${t2(cb)}): the time objective does not count the cost`;
  const [em, eb] = [u(r.node.multi.trajectory.metrics.execution_time), u(r.node.baseline.trajectory.metrics.execution_time)];
  const smoothed = em === eb ? ` Smoothed, as the robot drives them here, both take ${t2(em)} s.` : ` Smoothed, as the robot drives them here: ${t2(em)} s against ${t2(eb)} s.`;
  const w = await why();
  assert.equal(w.kind, 'faster');
  assert.equal(w.objective, 'time');
  assert.equal(Number(w.delta), tb - tm, 'the difference in hundredths of a second');
  assert.equal(w.text, `Multi-modal is ${t2(tb - tm)} s faster to drive as planned (${t2(tm)} s against ${t2(tb)} s for Hybrid A*)${costs}.${smoothed}`);
  console.log(`# time objective, env1-s1: ${w.text}`);
  // the dialog says the same, and that its tables are costs the objective does not count
  await page.click('#btn-why');
  await page.waitForFunction(() => document.querySelector('#why-dialog').open);
  assert.equal(await page.$eval('#why-dialog .why-sentence', (p) => p.textContent), w.text);
  assert.match(await page.$eval('#why-dialog .objective-note', (p) => p.textContent), /minimised the driving time as planned; the tables below are their paths’ costs/);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('#why-dialog').open);

  // the cost objective's result of this scene is kept: one line per objective under the sentence
  const each = await whyEach();
  assert.equal(each.hidden, false);
  assert.deepEqual(each.lines.map((l) => [l.objective, l.current]), [['cost', false], ['time', true]]);
  const C = seen.cost;
  const [ctm, ctb, ccm, ccb] = [u(C.multi.metrics.drive_time), u(C.baseline.metrics.drive_time), u(C.multi.metrics.cost), u(C.baseline.metrics.cost)];
  assert.equal(each.lines[0].text, `Minimising cost: multi-modal wins, ${t2(ccb - ccm)} cheaper (${t2(ccm)} against ${t2(ccb)}); as planned it drives in ${t2(ctm)} s against ${t2(ctb)} s.`);
  assert.equal(each.lines[1].text, `Minimising driving time: multi-modal wins, ${t2(tb - tm)} s faster (${t2(tm)} s against ${t2(tb)} s); it costs ${t2(cm)} against ${t2(cb)}.`);
  seen.time = r.node;
  seen.timeSentence = w.text;
});

test('the objective is saved with the scenario: Export JSON, the link, undo and redo', async () => {
  assert.equal(await checkedObjective(), 'time');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export')]);
  const exported = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
  assert.equal(exported.planner.objective, 'time');
  assert.equal(qs.validateScenario(JSON.stringify(exported)).ok, true);
  // the link (#v1., the whole scenario) reproduces it in a new page, which plans both planners for the time
  const link = await page.waitForFunction(async () => {
    const { decodeHash } = await import('./js/url-hash.js');
    const d = location.hash.startsWith('#v1.') ? await decodeHash(location.hash) : null;
    return d && d.scenario.planner.objective === 'time' && location.href;
  }).then((h) => h.jsonValue());
  const second = await browser.context.newPage();
  await second.goto(link);
  await second.waitForFunction(() => {
    const app = window.quadsteerDemo, p = app && app.plans;
    return p && p.multi && p.baseline && p.multi.job.gen === p.baseline.job.gen && !app.baselineJob && app.rows.baseline.state === 'done';
  }, null, { timeout: 60000 });
  assert.equal(await second.$eval('#fields-objective input:checked', (i) => i.value), 'time');
  const objectives = await second.evaluate(() => [window.quadsteerDemo.plans.multi.result.metrics.objective, window.quadsteerDemo.plans.baseline.result.metrics.objective]);
  assert.deepEqual(objectives, ['time', 'time']);
  assert.equal(await second.$eval('#why-won', (p) => p.textContent), seen.timeSentence, 'the same sentence');
  await second.close();
  // undo brings the cost back (and re-plans), redo the time, like every other planner field
  await replanned(() => page.click('#btn-undo'));
  assert.equal(await checkedObjective(), 'cost');
  assert.equal((await results()).sent.multi.planner.objective, undefined);
  assert.equal((await why()).objective, 'cost');
  await replanned(() => page.click('#btn-redo'));
  assert.equal(await checkedObjective(), 'time');
  assert.equal((await results()).sent.baseline.planner.objective, 'time');
  assert.equal((await why()).text, seen.timeSentence);
});

test('switched back to cost, the card says which path wins under each objective; another scene drops the other’s line', async () => {
  await replanned(() => page.click('.segment:has(#objective-cost)'));
  assert.equal(await checkedObjective(), 'cost');
  const r = await results();
  checkTable(await objectiveTable(), r.node, 'cost');
  assert.deepEqual(r.node.multi.metrics, { ...seen.cost.multi.metrics, time_ms: r.node.multi.metrics.time_ms }, 'the cost plan as before');
  const w = await why();
  assert.equal(w.kind, 'cheaper');
  console.log(`# cost objective, env1-s1: ${w.text}`);
  const each = await whyEach();
  assert.equal(each.hidden, false);
  assert.deepEqual(each.lines.map((l) => [l.objective, l.current, l.winner]), [['cost', true, 'multi'], ['time', false, 'multi']]);
  const T = seen.time, C = seen.cost;
  assert.equal(each.lines[0].text, `Minimising cost: multi-modal wins, ${t2(u(C.baseline.metrics.cost) - u(C.multi.metrics.cost))} cheaper (${t2(u(C.multi.metrics.cost))} against ${t2(u(C.baseline.metrics.cost))}); ` +
    `as planned it drives in ${t2(u(C.multi.metrics.drive_time))} s against ${t2(u(C.baseline.metrics.drive_time))} s.`);
  assert.equal(each.lines[1].text, `Minimising driving time: multi-modal wins, ${t2(u(T.baseline.metrics.drive_time) - u(T.multi.metrics.drive_time))} s faster ` +
    `(${t2(u(T.multi.metrics.drive_time))} s against ${t2(u(T.baseline.metrics.drive_time))} s); it costs ${t2(u(T.multi.metrics.cost))} against ${t2(u(T.baseline.metrics.cost))}.`);
  for (const l of each.lines) console.log(`# ${l.text}`);
  await page.evaluate(() => document.querySelector('#why-each').scrollIntoView({ block: 'center' }));
  await page.locator('.results .card').first().screenshot({ path: path.join(shotDir, 'objective-card-each.png') });

  // another scene (spin enabled: other modes): the time objective's result is not this scene's — no lines
  await replanned(() => page.check('#mode-spin'));
  assert.equal((await whyEach()).hidden, true, 'the other objective’s line is dropped with the scene');
  // switching there shows the cost line of the new scene while the time plans, then both
  await replanned(() => page.click('.segment:has(#objective-time)'));
  const after = await whyEach();
  assert.deepEqual(after.lines.map((l) => [l.objective, l.current]), [['cost', false], ['time', true]]);
  const rs = await results();
  assert.deepEqual(rs.sent.multi.planner.modes, ['ackermann', 'lateral', 'parallel', 'spin']);
  assert.ok(after.lines[1].text.includes(`${t2(u(rs.node.multi.metrics.drive_time))} s`), `the spin scene's time plan: ${after.lines[1].text}`);
  const spinCost = await page.evaluate(() => window.quadsteerDemo.objectiveRuns.cost.multi.result.metrics.cost);
  assert.ok(after.lines[0].text.includes(t2(u(spinCost))), `the spin scene's cost plan: ${after.lines[0].text}`);
  // and back to the first scene: none of the spin scene's lines
  await replanned(() => page.uncheck('#mode-spin'));
  assert.equal((await whyEach()).hidden, true);
  await replanned(() => page.click('.segment:has(#objective-cost)'));
});

test('the control works from the keyboard: Tab reaches it, the arrow keys choose, nothing else moves', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  await bothPlanned(0);
  // what the page's own key handler did with each key (it prevents the default of every shortcut it takes)
  await page.evaluate(() => {
    window.__keys = [];
    document.addEventListener('keydown', (e) => window.__keys.push({ key: e.key, taken: e.defaultPrevented, target: e.target.id }));
  });
  await page.focus('#mode-spin');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'objective-cost', 'Tab goes from the modes to the chosen objective');
  const ring = await page.$eval('.segment:has(#objective-cost)', (l) => getComputedStyle(l).outlineStyle);
  assert.equal(ring, 'solid', 'the focused segment shows a focus ring');
  await replanned(() => page.keyboard.press('ArrowRight'));
  assert.equal(await page.evaluate(() => document.activeElement.id), 'objective-time');
  assert.equal(await checkedObjective(), 'time');
  let r = await results();
  assert.deepEqual([r.node.multi.metrics.objective, r.node.baseline.metrics.objective, r.page.multi.metrics.objective], ['time', 'time', 'time']);
  assert.equal((await why()).kind, 'faster');
  assert.deepEqual(await page.evaluate(() => window.__keys.at(-1)), { key: 'ArrowRight', taken: false, target: 'objective-cost' },
    'the arrow went to the radio group, not to the player (no seek)');
  await page.locator('#fields-objective').screenshot({ path: path.join(shotDir, 'objective-control-focused.png') });
  // Space on the chosen one changes nothing (no re-plan, no play/pause); ArrowLeft goes back to cost
  const g = await gen();
  await page.keyboard.press(' ');
  assert.equal(await checkedObjective(), 'time');
  assert.deepEqual(await page.evaluate(() => window.__keys.at(-1)), { key: ' ', taken: false, target: 'objective-time' }, 'Space on the radio is not play/pause');
  assert.equal(await gen(), g, 'and plans nothing');
  await replanned(() => page.keyboard.press('ArrowLeft'));
  assert.ok((await gen()) > g);
  assert.equal(await checkedObjective(), 'cost');
  r = await results();
  assert.equal(r.page.baseline.metrics.objective, 'cost');
  assert.equal(r.sent.multi.planner.objective, undefined);
});

test('at 1366×768 and 1024×700 the control and the table fit, uncovered, and do not overlap', async () => {
  for (const [width, height] of [[1366, 768], [1024, 700]]) {
    await page.setViewportSize({ width, height });
    await fresh('#preset=env1-s1');
    await replanned(() => page.click('.segment:has(#objective-time)'));
    const box = await page.evaluate(() => {
      const fs_ = document.querySelector('#fields-objective');
      fs_.scrollIntoView({ block: 'center' });
      const r = (el) => { const b = el.getBoundingClientRect(); return { x0: b.left, y0: b.top, x1: b.right, y1: b.bottom }; };
      const segments = [...fs_.querySelectorAll('.segment')].map((l) => {
        const b = r(l), x = (b.x0 + b.x1) / 2, y = (b.y0 + b.y1) / 2, hit = document.elementFromPoint(x, y);
        return { ...b, uncovered: l === hit || l.contains(hit), text: l.textContent, overflow: l.scrollWidth - l.clientWidth };
      });
      const panel = r(fs_.closest('details')), legend = r(fs_.querySelector('legend')), hint = r(fs_.querySelector('.objective-hint'));
      const table = document.querySelector('#objective-summary'), card = table.closest('.card');
      return { segments, panel, legend, hint, modes: r(document.querySelector('#fields-modes')), tableOverflow: table.scrollWidth - table.clientWidth,
        cardOverflow: card.scrollWidth - card.clientWidth, each: r(document.querySelector('#why-each')), sentence: r(document.querySelector('#why-won')) };
    });
    const overlaps = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) + 0.5 && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0) + 0.5;
    const [cost, time] = box.segments;
    assert.ok(cost.uncovered && time.uncovered, `${width}×${height}: both segments can be clicked`);
    assert.ok(!overlaps(cost, time) && Math.abs(cost.y0 - time.y0) < 1 && time.x0 >= cost.x1 - 1, 'side by side, one line');
    for (const s of box.segments) {
      assert.ok(s.x0 >= box.panel.x0 && s.x1 <= box.panel.x1, `${s.text} inside its panel`);
      assert.ok(s.overflow <= 0, `${s.text} fits its segment`);
      assert.ok(!overlaps(s, box.hint) && !overlaps(s, box.legend) && !overlaps(s, box.modes), `${s.text} overlaps nothing`);
    }
    assert.ok(box.modes.y1 <= box.legend.y0 && box.legend.y1 <= cost.y0 && cost.y1 <= box.hint.y0, 'modes, then "Minimise:", the choices and the hint');
    assert.ok(box.tableOverflow <= 0 && box.cardOverflow <= 0, `${width}×${height}: the tables fit the card (${box.tableOverflow}, ${box.cardOverflow} px over)`);
    assert.ok(box.sentence.y1 <= box.each.y0, 'the lines stand under the sentence');
    await page.screenshot({ path: path.join(shotDir, `objective-${width}x${height}.png`) });
    await page.evaluate(() => document.querySelector('#objective-summary').scrollIntoView({ block: 'start' }));
    await page.screenshot({ path: path.join(shotDir, `objective-${width}x${height}-card.png`) });
  }
  await page.setViewportSize({ width: 1366, height: 768 });
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
