// The results tables and "Why this path won" (docs/web.md): no internal code (no_path, goal_in_collision, any
// snake_case code of the module) appears in the page's text; a plan refused before searching says so instead of
// "Ended by" or "every reachable pose was searched"; "enable a mode" is advised only when a mode is off, naming it;
// the what-if sliders (t_switch, a_max, C_reverse, C_steer) edit the scenario — re-plan, one undo step, the forms
// follow — and their sentence says whether the winner flipped, checked against the module's own plans (Node) of the
// texts the page sent; hovering or focusing a cost term or a segment row sends `quadsteer:highlight` with the
// pieces of the path, which the test finds on its own from the result's waypoints. Every wait is on a condition.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, loadFresh, openSuite, plannedTexts, waitForBothPlans, root, shotDir } from './helpers.mjs';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
  // every highlight the page sends, in order
  await browser.context.addInitScript(() => {
    window.__highlights = [];
    document.addEventListener('quadsteer:highlight', (e) => window.__highlights.push(e.detail));
  });
});

after(() => closeSuite({ server, browser }));

const fresh = (hash, timeout) => loadFresh(page, server.url, hash, timeout);
const json = (doc) => `#json=${encodeURIComponent(JSON.stringify(doc))}`;
const gen = () => page.evaluate(() => window.quadsteerDemo.gen);
const ALL = ['ackermann', 'lateral', 'parallel', 'spin'];

/** The module's codes with an underscore (packages/quadsteer/index.d.ts: every string of its union types). */
const CODES = [...new Set([...fs.readFileSync(path.join(root, 'packages', 'quadsteer', 'index.d.ts'), 'utf8')
  .matchAll(/\| '([a-z]+_[a-z_]+)'/g)].map((m) => m[1]))];
/** The paper's symbols the page writes with an underscore (v_ref, C_switch, g_prev, …): not codes. */
const SYMBOLS = new Set(['v_ref', 'v_max', 't_switch', 'a_max', 'C_reverse', 'C_steer', 'C_switch', 'C_direction', 'd_prev', 'm_prev', 'g_prev']);

/** Both planners' answers to one request after `afterGen`, shown (helpers.mjs waitForBothPlans). */
const bothPlanned = (afterGen) => waitForBothPlans(page, afterGen, { ofStateShown: true });

async function replanned(action) {
  const g0 = await gen();
  await action();
  return bothPlanned(g0);
}

/** The page's visible text, with the "Why this path won" dialog open too; no module code, no snake_case but symbols. */
async function assertNoCodes(what) {
  const texts = [await page.evaluate(() => document.body.innerText)];
  await page.click('#btn-why');
  await page.waitForFunction(() => document.querySelector('#why-dialog').open);
  texts.push(await page.evaluate(() => document.body.innerText));
  const titles = await page.evaluate(() => [...document.querySelectorAll('#metrics [title], #search-summary [title], #why-dialog [title], #cost-split [title]')]
    .map((e) => e.title).join('\n'));
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('#why-dialog').open);
  for (const text of texts) {
    for (const code of CODES) assert.ok(!text.includes(code), `${what}: "${code}" is shown`);
    const snake = [...new Set(text.match(/\b[A-Za-z]+_[A-Za-z_]+\b/g) || [])].filter((w) => !SYMBOLS.has(w));
    assert.deepEqual(snake, [], `${what}: snake_case in the page text`);
    assert.doesNotMatch(text, /no path: no/);
  }
  for (const code of CODES) assert.ok(!titles.includes(code), `${what}: "${code}" in a table's tooltip`);
  return texts[0];
}

const rect = (x, y, w, h) => ({ type: 'rect', x, y, w, h });
/** 6 m × 4 m with a wall across x = 3, a gap of `gap` m at y = 2 in it (0: closed). */
const wall = (gap, modes, extra = {}) => ({
  name: 'wall', map: { width: 6, height: 4, resolution: 0.05,
    obstacles: gap ? [rect(3, 0, 0.2, 2 - gap / 2), rect(3, 2 + gap / 2, 0.2, 2 - gap / 2)] : [rect(3, 0, 0.2, 4)] },
  start: { x: 1.2, y: 2, theta: 0, mode: 'ackermann' }, goal: { x: 4.8, y: 2, theta: 0 },
  planner: { modes, time_limit_ms: 20000, xy_resolution: 0.2, theta_bins: 16 }, ...extra,
});

const searchText = () => page.textContent('#search-summary');
const status = () => page.textContent('#plan-status');
const message = () => page.textContent('#message');

test('a goal inside an obstacle: "goal blocked", no search claimed, no code anywhere', async () => {
  const plan = await fresh(json(wall(1.6, ALL, { goal: { x: 3.1, y: 3.4, theta: 0 } })));
  assert.equal(plan.reason, 'goal_in_collision');
  await bothPlanned(plan.gen - 1);
  await assertNoCodes('goal in an obstacle');
  assert.equal(await status(), 'goal blocked');
  assert.match(await page.textContent('#metrics tr[data-planner="multi"]'), /goal blocked/);
  const search = await searchText();
  assert.match(search, /No search ran: the goal pose collides with an obstacle\./);
  for (const row of ['First path', 'Final', 'Refined', 'Proved', 'Ended by', 'search complete', 'after 0'])
    assert.ok(!search.includes(row), `"${row}" with no search: ${search}`);
  assert.doesNotMatch(await message(), /enable/i);
  await page.screenshot({ path: path.join(shotDir, 'why-card-goal-blocked.png') });
});

test('all four modes on and no path: no mode advice, and "every reachable pose" only when poses were searched', async () => {
  // the wall closes the map: the planner sees it before any expansion
  const closed = await fresh(json(wall(0, ALL)));
  assert.equal(closed.reason, 'no_path');
  assert.equal(closed.metrics.expansions, 0);
  await bothPlanned(closed.gen - 1);
  await assertNoCodes('closed wall');
  assert.equal(await status(), 'no path exists');
  assert.match(await message(), /before searching any pose/);
  assert.doesNotMatch(await message(), /every reachable pose|enable/i);
  const search = await searchText();
  assert.match(search, /No search ran: the obstacles close every way from the start to the goal\./);
  assert.ok(!search.includes('Ended by') && !search.includes('after 0'), search);
  assert.match(await page.textContent('#why-won'), /Neither planner found a path: the obstacles close every way/);
  // a gap the robot cannot pass: searched to the end, with every mode on
  const gap = await fresh(json(wall(0.55, ALL)), 90000);
  assert.equal(gap.reason, 'no_path');
  assert.ok(gap.metrics.expansions > 0);
  await bothPlanned(gap.gen - 1);
  assert.match(await message(), /every reachable pose was searched/);
  assert.doesNotMatch(await message(), /enable/i);
  assert.match(await searchText(), /Ended by/);
  await assertNoCodes('gap, all four modes');
  // spin off: the advice names it, and only it
  await replanned(() => page.click('#mode-spin'));
  const spinOff = await page.evaluate(() => window.quadsteerDemo.plans.multi.result);
  assert.deepEqual([spinOff.reason, spinOff.modes], ['no_path', ['ackermann', 'lateral', 'parallel']]);
  assert.match(await message(), /Or enable the mode that is off: spin\.$/);
  await assertNoCodes('gap, spin off');
});

// ---- the pieces of a path a term or a segment lights -------------------------------------------------------------

/**
 * From the waypoints alone (docs/result-format.md#waypoints): the runs of one mode and direction, each a segment
 * (a leading run of no length, the start's mode before a switch at the start, is no segment), and the switches.
 */
function fromWaypoints(result, startMode = 'ackermann') {
  const w = result.waypoints;
  const runs = [];
  w.forEach((p, i) => {
    const last = runs.at(-1);
    if (last && last.mode === p.mode && last.direction === p.direction) last.points.push(p);
    else runs.push({ mode: p.mode, direction: p.direction, points: [p], first: i });
  });
  if (runs.length === result.segments.length + 1 && runs[0].points.every((p) => p.s === 0)) runs.shift();
  assert.deepEqual(runs.map((r) => r.mode), result.segments.map((s) => s.mode), 'the runs are the segments');
  const indices = (keep) => runs.map((r, i) => (keep(r) ? i : -1)).filter((i) => i >= 0);
  // a switch: where a segment begins in another mode than the one before it (the start's, for the first)
  const switches = [];
  let s = 0;
  result.segments.forEach((seg, i) => {
    const before = i === 0 ? startMode : result.segments[i - 1].mode;
    if (seg.mode !== before) {
      const at = w.find((p) => p.mode === seg.mode && Math.abs(p.s - s) < 1e-9);
      switches.push({ x: at.x, y: at.y, label: `${before} → ${seg.mode}` });
    }
    s += seg.length;
  });
  return {
    length: runs.map((_, i) => i),
    reverse: indices((r) => r.mode === 'ackermann' && r.direction < 0),
    steer: indices((r) => (r.mode === 'ackermann' || r.mode === 'lateral') && r.points.some((p) => Math.abs(p.steer) > 1e-12)),
    switches,
  };
}

const lastHighlight = () => page.evaluate(() => window.__highlights.at(-1));

test('hovering or focusing a term or a segment row sends the pieces of its path; leaving clears', async () => {
  const plan = await fresh('#preset=env1-s1');
  await bothPlanned(plan.gen - 1);
  const results = await page.evaluate(() => ({ multi: window.quadsteerDemo.plans.multi.result, baseline: window.quadsteerDemo.plans.baseline.result,
    start: window.quadsteerDemo.state.doc.start.mode }));
  const expect = { multi: fromWaypoints(results.multi, results.start), baseline: fromWaypoints(results.baseline) };
  // what the test relies on in this preset: switches on the multi-modal path, reversing and steering on the baseline's
  assert.ok(expect.multi.switches.length === results.multi.metrics.switches && expect.multi.switches.length > 0);
  assert.ok(expect.baseline.reverse.length > 0 && expect.baseline.steer.length > 0);
  await page.click('#btn-why');
  await page.waitForFunction(() => document.querySelector('#why-dialog').open);
  const hover = async (selector) => {
    await page.hover(selector);
    return lastHighlight();
  };
  for (const kind of ['multi', 'baseline']) {
    const e = expect[kind], cell = (term) => `#why-dialog .terms-table td[data-planner="${kind}"][data-term="${term}"]`;
    assert.deepEqual(await hover(cell('length')), { kind, segments: e.length, points: [] });
    assert.deepEqual(await hover(cell('switch')), { kind, segments: [], points: e.switches });
    assert.deepEqual(await hover(cell('reverse')), { kind, segments: e.reverse, points: [] });
    assert.deepEqual(await hover(cell('steer')), { kind, segments: e.steer, points: [] });
    for (let i = 0; i < results[kind].segments.length; i++)
      assert.deepEqual(await hover(`#why-dialog section.segments[data-planner="${kind}"] tr[data-segment="${i}"]`), { kind, segments: [i], points: [] });
  }
  // the row's name (both planners' row): the multi-modal path
  assert.deepEqual(await hover('#why-dialog .terms-table tr[data-term="switch"] th'), { kind: 'multi', segments: [], points: expect.multi.switches });
  await page.hover('#why-dialog .dialog-head h2');
  assert.equal(await lastHighlight(), null, 'leaving the rows clears');
  // the keyboard: Tab reaches the cells and rows, focus lights, blur clears
  await page.focus('#why-dialog .terms-table td[data-planner="baseline"][data-term="reverse"]');
  assert.deepEqual(await lastHighlight(), { kind: 'baseline', segments: expect.baseline.reverse, points: [] });
  await page.keyboard.press('Tab');
  assert.deepEqual(await lastHighlight(), { kind: 'multi', segments: [], points: [] }, 'the next cell: the multi-modal path has no reversing');
  await page.focus('#why-dialog .dialog-close');
  assert.equal(await lastHighlight(), null);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('#why-dialog').open);
  // the cost split in the card: its term cells too
  assert.deepEqual(await hover('#cost-split tr.terms[data-planner="baseline"] td[data-term="steer"]'), { kind: 'baseline', segments: expect.baseline.steer, points: [] });
  await page.hover('#plan-status');
  assert.equal(await lastHighlight(), null);
});

// ---- what if ------------------------------------------------------------------------------------------------------

/** The sliders' knobs (what-if.js: section, key, ladder of values), loaded when a test needs them. */
let KNOBS = null;
const loadKnobs = async () => (KNOBS ||= (await import(path.join(root, 'web', 'js', 'what-if.js'))).KNOBS);
const knob = (key) => KNOBS.find((k) => k.key === key);
const sentence = () => page.$eval('#what-if .what-if-result', (p) => ({ verdict: p.dataset.verdict, text: p.textContent }));
const sequence = (result, start) => [start, ...result.segments.map((s) => s.mode)].filter((m, i, all) => i === 0 || m !== all[i - 1]).join(' → ');

/** Who wins in the module's own plans of the texts the page sent: the id the sentence's verdict rests on. */
async function moduleWinner() {
  const texts = await plannedTexts(page);
  const multi = qs.plan(texts.multi), base = qs.plan(texts.baseline);
  const start = JSON.parse(texts.multi).start.mode || 'ackermann';
  const cost = (r) => Math.round(Number(r.metrics.cost.toFixed(2)) * 100);
  const modes = sequence(multi, start);
  const id = cost(multi) === cost(base) ? 'tie' : cost(multi) < cost(base) ? `multi:${modes}` : 'baseline';
  return { id, modes, multi: multi.metrics.cost.toFixed(2), base: base.metrics.cost.toFixed(2) };
}

/** Moves a slider to a value of its ladder (as the keyboard or a drag does: input, then change). */
async function slide(key, value) {
  const index = knob(key).values.indexOf(value);
  assert.ok(index >= 0, `${value} is on ${key}'s ladder`);
  await page.locator(`#what-if-${key}`).fill(String(index));
}

async function slideAndWait(key, value) {
  await replanned(() => slide(key, value));
  await page.waitForFunction(() => !['pending', ''].includes(document.querySelector('#what-if .what-if-result').dataset.verdict));
  return sentence();
}

test('the what-if sliders re-plan and the sentence says, from the new plans, whether the winner flipped', async () => {
  await loadKnobs();
  const plan = await fresh('#preset=demo-corridor');
  await bothPlanned(plan.gen - 1);
  const sliders = await page.$$eval('#what-if input[type=range]', (els) => els.map((e) => ({ key: e.dataset.key, min: e.min, max: e.max, label: e.labels[0].textContent })));
  assert.deepEqual(sliders.map((s) => s.label), ['t_switch', 'a_max', 'C_reverse', 'C_steer']);
  // the ladders span the accepted ranges (docs/scenario-format.md), which the validator refuses outside
  assert.deepEqual(KNOBS.map((k) => [k.key, k.values[0], k.values.at(-1)]),
    [['t_switch', 0, 60], ['a_max', 0.01, 50], ['reverse_penalty', 0, 1e4], ['steer_penalty', 0, 1e4]]);
  assert.match(await page.textContent('#what-if .what-if-cost'), /C_switch = v_ref·t_switch \+ v_ref²\/a_max = 1·0\.5 \+ 1²\/2 = 1$/);
  let before = await moduleWinner();
  assert.ok(before.id.startsWith('multi:'), before.id);
  const undo0 = await page.evaluate(() => window.quadsteerDemo.state.undoStack.length);
  await page.screenshot({ path: path.join(shotDir, 'why-card-what-if-before.png') });

  // t_switch 0.5 → 3 s, then 10 s, then C_reverse 2 → 20: each verdict from the module's plans of the new texts
  for (const [key, value, words] of [['t_switch', 3, 't_switch 0.5 → 3 s (C_switch 1 → 3.5)'], ['t_switch', 10, 't_switch 3 → 10 s (C_switch 3.5 → 10.5)'],
    ['reverse_penalty', 20, 'C_reverse 2 → 20']]) {
    const s = await slideAndWait(key, value);
    const doc = JSON.parse(await page.evaluate(() => window.quadsteerDemo.state.toText()));
    assert.equal((knob(key).section === 'robot' ? doc.robot : doc.planner)[key], value, 'the scenario has the value');
    assert.equal(await page.inputValue(`#f-${knob(key).section}-${key}`), String(value), 'the form shows it');
    const now = await moduleWinner();
    assert.ok(s.text.startsWith(`${words}: `), s.text);
    if (now.id === before.id) {
      assert.equal(s.verdict, 'still');
      assert.match(s.text, /: still /);
      assert.doesNotMatch(s.text, /flipped/);
    } else {
      assert.equal(s.verdict, 'flipped');
      assert.match(s.text, /the winner flipped/);
    }
    if (now.id.startsWith('multi:')) assert.ok(s.text.includes(`multi-modal wins (${now.modes}), ${now.multi} against ${now.base}`), s.text);
    if (now.id === 'tie') assert.ok(s.text.includes(`a tie: both cost ${now.multi}`), s.text);
    await page.screenshot({ path: path.join(shotDir, `why-card-what-if-${key}-${value}.png`) });
    before = now;
  }
  assert.equal(await page.evaluate(() => window.quadsteerDemo.state.undoStack.length), undo0 + 3, 'one undo step per move');

  // undo: the value comes back to the slider and the forms, and the sentence no longer speaks of it
  await replanned(() => page.click('#btn-undo'));
  assert.equal(await page.inputValue('#f-planner-reverse_penalty'), '2');
  assert.equal(await page.$eval('#what-if-reverse_penalty', (e) => e.getAttribute('aria-valuetext')), 'C_reverse = 2');
  assert.equal((await sentence()).verdict, '');

  // the keyboard, to the ends of the range: End is the most the validator accepts, Home the least
  await page.focus('#what-if-a_max');
  await replanned(() => page.keyboard.press('End'));
  assert.equal(JSON.parse(await page.evaluate(() => window.quadsteerDemo.state.toText())).robot.a_max, 50);
  assert.equal(await page.evaluate(() => window.quadsteerDemo.rows.multi.state), 'done', 'a_max 50 is accepted');
  await replanned(() => page.keyboard.press('Home'));
  assert.equal(JSON.parse(await page.evaluate(() => window.quadsteerDemo.state.toText())).robot.a_max, 0.01);
  assert.equal(await page.evaluate(() => window.quadsteerDemo.rows.multi.state), 'done', 'a_max 0.01 is accepted');
  await page.waitForFunction(() => !['pending', ''].includes(document.querySelector('#what-if .what-if-result').dataset.verdict));
  assert.match((await sentence()).text, /^a_max 50 → 0\.01 m\/s² \(C_switch 10\.02 → 110\): /);
});

test('a drag is one undo step, and the sentence speaks of the value where it ends', async () => {
  await loadKnobs();
  const plan = await fresh('#preset=demo-corridor');
  await bothPlanned(plan.gen - 1);
  const undo0 = await page.evaluate(() => window.quadsteerDemo.state.undoStack.length);
  await page.locator('#what-if-steer_penalty').scrollIntoViewIfNeeded(); // the card may stand below the fold
  const box = await page.locator('#what-if-steer_penalty').boundingBox();
  const g0 = await gen();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
  await page.mouse.down();
  for (const f of [0.55, 0.6, 0.65, 0.7]) await page.mouse.move(box.x + box.width * f, box.y + box.height / 2, { steps: 3 });
  await page.mouse.up();
  await bothPlanned(g0);
  await page.waitForFunction(() => !['pending', ''].includes(document.querySelector('#what-if .what-if-result').dataset.verdict));
  const value = knob('steer_penalty').values[Number(await page.inputValue('#what-if-steer_penalty'))];
  const doc = JSON.parse(await page.evaluate(() => window.quadsteerDemo.state.toText()));
  assert.equal(doc.planner.steer_penalty, value);
  assert.equal(await page.evaluate(() => window.quadsteerDemo.state.undoStack.length), undo0 + 1, 'the whole drag is one undo step');
  const s = await sentence();
  assert.ok(s.text.startsWith(`C_steer 1 → ${value}: `), s.text);
  const now = await moduleWinner();
  assert.ok(now.id.startsWith('multi:') ? s.text.includes(`multi-modal wins (${now.modes})`) : now.id === 'tie' ? s.text.includes('a tie') : true, s.text);
});

test('screenshots of the card with its sliders at three window sizes', async () => {
  for (const [w, h] of [[1024, 700], [1366, 768], [1920, 1080]]) {
    await page.setViewportSize({ width: w, height: h });
    await page.$eval('#what-if', (el) => el.scrollIntoView({ block: 'center' }));
    await page.screenshot({ path: path.join(shotDir, `why-card-${w}x${h}.png`) });
    await page.locator('.why-won').screenshot({ path: path.join(shotDir, `why-card-${w}x${h}-sliders.png`) });
    const fits = await page.$eval('#what-if', (el) => [...el.querySelectorAll('input, output, label')].every((c) => {
      const r = c.getBoundingClientRect(), f = el.getBoundingClientRect();
      return r.width > 0 && r.left >= f.left - 0.5 && r.right <= f.right + 0.5;
    }));
    assert.ok(fits, `${w}×${h}: every slider, label and value inside the box`);
  }
  await page.setViewportSize({ width: 1440, height: 900 });
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
