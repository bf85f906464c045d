// The demo's teaching layer (docs/web.md, "Teaching layer"): the "What is 4WIS?" intro (one click from the header,
// closed by × or Escape with the focus back on its button, the robot drawn in each mode with the planner's wheel
// angles, fitting 1024×700 … 1920×1080), L and W dimensioned and the wheels named φ₁ FL … φ₄ RR on the Now card,
// the Curves tab's key with each mode's curvature for the robot shown, and "Why this path won": both planners'
// costs term by term and segment by segment, adding up to the costs shown, with a sentence computed from them —
// also when the multi-modal path is not cheaper and when a planner finds no path. Values are checked against the
// module in Node; every wait is on a condition.
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, loadFresh, openSuite, plannedTexts, replanAfter, shotDir, typeValue, waitForPlan } from './helpers.mjs';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
});

after(() => closeSuite({ server, browser }));

const DEG = Math.PI / 180;
const NAMES = ['φ₁ FL', 'φ₂ FR', 'φ₃ RL', 'φ₄ RR'];
const TERMS = ['length', 'reverse', 'steer', 'steer_change', 'direction_change', 'switch'];
const NOUNS = { length: 'length', reverse: 'reversing', steer: 'steering', steer_change: 'steer changes', direction_change: 'direction changes', switch: 'mode switches' };
/** A value as the page writes it for reading: at most three decimals, no trailing zeros. */
const num = (v, digits = 3) => String(Number(v.toFixed(digits)));
const fresh = (hash, timeout) => loadFresh(page, server.url, hash, timeout);
const json = (doc) => `#json=${encodeURIComponent(JSON.stringify(doc))}`;
const meets = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0);
const inside = (box, w, h) => box.x0 >= 0 && box.y0 >= 0 && box.x1 <= w && box.y1 <= h;

/** The robot of a scenario text with every key the module fills in (its defaults). */
const robotOf = (text) => JSON.parse(qs.exportScenario(text)).robot;

/** The scenario shown, as the page would plan it now. */
const shownText = () => page.evaluate(() => window.quadsteerDemo.state.toText());

// A scenario of our own robot, so that every value shown must come from the scenario, not from a default
const ROBOT = { length: 1.1, width: 0.62, wheelbase: 0.8, track: 0.5, max_steer_deg: 25 };
const OPEN = { name: 'straight-run', map: { width: 10, height: 6, resolution: 0.05, obstacles: [] },
  start: { x: 2, y: 3, theta: 0, mode: 'ackermann' }, goal: { x: 8, y: 3, theta: 0 }, planner: { modes: ['ackermann', 'lateral', 'parallel'] } };
// the robot between two walls just wider than it, ahead and behind: only sideways motion gets it out
const BOXED = { name: 'boxed-in', map: { width: 6, height: 6, resolution: 0.05, obstacles: [
  { type: 'rect', x: 1.2, y: 0, w: 0.15, h: 4.2 }, { type: 'rect', x: 2.65, y: 0, w: 0.15, h: 4.2 }] },
  start: { x: 2, y: 1.5, theta: 0, mode: 'ackermann' }, goal: { x: 2, y: 5, theta: 0 }, planner: { modes: ['ackermann', 'lateral', 'parallel'] } };

async function openDialog(button, dialog) {
  await page.click(button);
  await page.waitForFunction((d) => document.querySelector(d).open, dialog);
}

async function closeWithEscape(dialog) {
  await page.keyboard.press('Escape');
  await page.waitForFunction((d) => !document.querySelector(d).open, dialog);
}

const focusedId = () => page.evaluate(() => document.activeElement && document.activeElement.id);

test('the header’s “What is 4WIS?” opens the intro in one click; Escape and × close it and give the focus back', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  const button = await page.$('#btn-intro');
  assert.equal((await button.textContent()).trim(), 'What is 4WIS?');
  assert.ok(await page.evaluate(() => document.querySelector('#btn-intro').closest('header.topbar') !== null), 'the button is in the header');
  await page.evaluate(() => window.quadsteerDemo.player.pause());
  const before = await page.evaluate(() => ({ t: window.quadsteerDemo.player.t, tool: document.querySelector('.tools button.active').dataset.tool }));

  await openDialog('#btn-intro', '#intro-dialog');
  assert.ok(await page.evaluate(() => document.activeElement.closest('#intro-dialog') !== null), 'the focus is in the dialog');
  // the page's shortcuts are off behind it: → does not seek, R does not pick the rectangle tool
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('r');
  const behind = await page.evaluate(() => ({ t: window.quadsteerDemo.player.t, tool: document.querySelector('.tools button.active').dataset.tool }));
  assert.deepEqual(behind, before, 'keys typed in the dialog do not drive the page');
  assert.ok(await page.evaluate(() => document.querySelector('#intro-dialog').open), 'and it is still open');

  await closeWithEscape('#intro-dialog');
  assert.equal(await focusedId(), 'btn-intro', 'Escape gives the focus back to the button');
  await openDialog('#btn-intro', '#intro-dialog');
  await page.click('#intro-dialog [data-close]');
  await page.waitForFunction(() => !document.querySelector('#intro-dialog').open);
  assert.equal(await focusedId(), 'btn-intro', '× gives the focus back to the button');
  // Enter on the focused button opens it again: a keyboard user needs no mouse
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.querySelector('#intro-dialog').open);
  await closeWithEscape('#intro-dialog');
});

test('the intro draws the robot in each mode with the planner’s wheel angles, each wheel named, L and W dimensioned, every symbol with its value', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh(json({ ...OPEN, robot: ROBOT }));
  const text = await shownText(), robot = robotOf(text);
  await openDialog('#btn-intro', '#intro-dialog');
  const figures = await page.waitForFunction(() => {
    const canvases = [...document.querySelectorAll('#intro-dialog canvas.intro-robot')];
    return canvases.length === 5 && canvases.every((c) => c.drawn && c.drawn.labels.length === 4) &&
      canvases.map((c) => ({ mode: c.dataset.mode, drawn: c.drawn }));
  }).then((h) => h.jsonValue());

  const steer = Math.min(20, robot.max_steer_deg) * DEG;
  const inputs = { ackermann: steer, lateral: steer, parallel: 30 * DEG, spin: 0 };
  for (const { mode, drawn } of figures) {
    // L and W with this robot's values, inside the picture and clear of the wheel labels
    assert.deepEqual(drawn.dimensions.map((d) => d.text), [`L = ${num(robot.wheelbase)} m`, `W = ${num(robot.track)} m`], `${mode || 'overview'}: L and W`);
    for (const box of [...drawn.dimensions, ...drawn.labels]) assert.ok(inside(box, drawn.width, drawn.height), `${box.text} is inside the picture`);
    for (const d of drawn.dimensions) for (const l of drawn.labels) assert.ok(!meets(d, l), `${d.text} and ${l.text} do not overlap`);
    const wheels = mode ? qs.wheelStates(mode, robot.v_ref, inputs[mode], text) : [0, 1, 2, 3].map(() => ({ angle: 0 }));
    assert.deepEqual(drawn.labels.map((l) => l.text), wheels.map((w, i) => `${NAMES[i]} ${(w.angle / DEG).toFixed(1)}°`), `${mode || 'overview'}: each wheel at the planner's angle`);
  }
  const lateral = figures.find((f) => f.mode === 'lateral').drawn.labels.map((l) => parseFloat(l.text.split(' ')[2]));
  assert.ok(lateral.some((a) => Math.abs(a) > 90), `lateral wheels read beyond ±90° (${lateral.join(', ')})`);

  const words = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#intro-dialog .intro-mode')]
    .map((s) => [s.dataset.mode, s.textContent.replace(/\s+/g, ' ')])));
  const overview = (await page.textContent('#intro-dialog .intro-top')).replace(/\s+/g, ' ');
  assert.match(overview, /four-wheel independent steering/);
  assert.ok(overview.includes(`φ₁ front-left (FL), φ₂ front-right (FR), φ₃ rear-left (RL), φ₄ rear-right (RR)`), 'the paper’s numbering');
  assert.ok(overview.includes(`L = ${num(robot.wheelbase)} m and track W = ${num(robot.track)} m`));
  const cSwitch = robot.v_ref * robot.t_switch + robot.v_ref ** 2 / robot.a_max;
  assert.ok(overview.includes(`C_switch = v_ref·t_switch + v_ref²/a_max = ${num(robot.v_ref)}·${num(robot.t_switch)} + ${num(robot.v_ref)}²/${num(robot.a_max)} = ${num(cSwitch)}`), 'C_switch with its value');
  assert.match(overview, /counter-clockwise, in \(−180°, 180°\]/, 'the angle convention');
  const phiMax = robot.max_steer_deg * DEG;
  assert.ok(words.ackermann.includes(`κ⁽¹⁾ = 2·tan φmax / L = ${num(2 * Math.tan(phiMax) / robot.wheelbase)} 1/m`), words.ackermann);
  assert.ok(words.lateral.includes(`κ⁽²⁾ = 2·tan φmax / W = ${num(2 * Math.tan(phiMax) / robot.track)} 1/m`), words.lateral);
  assert.match(words.lateral, /beyond ±90°/);
  assert.ok(words.parallel.includes(`κ⁽³⁾ = φ̇max / v_ref = ${num(robot.max_steer_rate_deg * DEG / robot.v_ref)} 1/m`), words.parallel);
  assert.ok(words.spin.includes(`${num(Math.hypot(robot.wheelbase, robot.track) / 2)} m per radian`), words.spin);
  for (const mode of ['ackermann', 'lateral', 'parallel', 'spin']) assert.match(words[mode], /Drawn [^:]+: φ₁ = -?\d/, `${mode}: the caption lists the angles`);
  await closeWithEscape('#intro-dialog');
});

test('the intro fits the window at 1024×700, 1366×768 and 1920×1080, scrolling inside', async () => {
  for (const [width, height] of [[1024, 700], [1366, 768], [1920, 1080]]) {
    await page.setViewportSize({ width, height });
    await fresh('#preset=env1-s1');
    await openDialog('#btn-intro', '#intro-dialog');
    await page.waitForFunction(() => [...document.querySelectorAll('#intro-dialog canvas')].every((c) => c.drawn && c.drawn.labels.length === 4));
    const fit = await page.evaluate(() => {
      const d = document.querySelector('#intro-dialog').getBoundingClientRect(), body = document.querySelector('#intro-dialog .dialog-body');
      const close = document.querySelector('#intro-dialog [data-close]').getBoundingClientRect();
      return { d: { x0: d.left, y0: d.top, x1: d.right, y1: d.bottom }, close: { x0: close.left, y0: close.top, x1: close.right, y1: close.bottom },
        scrolls: body.scrollHeight > body.clientHeight + 1, sideways: body.scrollWidth - body.clientWidth };
    });
    assert.ok(inside(fit.d, width, height), `${width}×${height}: the dialog ${JSON.stringify(fit.d)} is within the window`);
    assert.ok(inside(fit.close, width, height), 'its close button is in view');
    assert.ok(fit.sideways <= 0, `${width}×${height}: nothing overflows sideways (${fit.sideways} px)`);
    await page.screenshot({ path: path.join(shotDir, `teaching-intro-${width}x${height}.png`) });
    if (fit.scrolls) {
      // its end can be scrolled to: the last mode's text wholly inside the dialog's body
      const last = await page.evaluate(() => {
        const body = document.querySelector('#intro-dialog .dialog-body');
        body.scrollTop = body.scrollHeight;
        const b = body.getBoundingClientRect(), p = [...body.querySelectorAll('.intro-mode p')].at(-1).getBoundingClientRect();
        return { inView: p.top >= b.top - 0.5 && p.bottom <= b.bottom + 0.5 };
      });
      assert.ok(last.inView, `${width}×${height}: the end of the intro scrolls into view`);
      await page.screenshot({ path: path.join(shotDir, `teaching-intro-${width}x${height}-end.png`) });
    }
    await closeWithEscape('#intro-dialog');
  }
});

test('the Now card dimensions L and W with the robot’s values and names each wheel φ₁ FL … φ₄ RR', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  const nowCard = async (wheelbase) => {
    await page.evaluate(() => { const p = window.quadsteerDemo.player; p.pause(); p.seek(1.0); });
    return page.waitForFunction((L) => {
      const d = document.querySelector('#wheel-view').drawn;
      return d && d.robot.wheelbase === L && Math.abs(d.t - 1) < 1e-9 && d;
    }, wheelbase).then((h) => h.jsonValue());
  };
  const robot = robotOf(await shownText());
  let drawn = await nowCard(robot.wheelbase);
  assert.deepEqual(drawn.dimensions.map((d) => d.text), [`L = ${num(robot.wheelbase)} m`, `W = ${num(robot.track)} m`]);
  const angles = await page.$$eval('#wheel-table td.wheel-angle', (tds) => tds.map((td) => Number(td.dataset.angle)));
  assert.deepEqual(drawn.labels.map((l) => l.text), angles.map((a, i) => `${NAMES[i]} ${(a / (Math.PI / 180)).toFixed(1)}°`));
  assert.deepEqual(await page.$$eval('#wheel-table tbody th', (ths) => ths.map((th) => th.textContent)), NAMES, 'the table names them alike');
  for (const box of [...drawn.dimensions, ...drawn.labels]) assert.ok(inside(box, drawn.width, drawn.height), `${box.text} is inside the picture`);
  for (const d of drawn.dimensions) {
    for (const l of drawn.labels) assert.ok(!meets(d, l), `${d.text} and ${l.text} do not overlap`);
    for (const w of drawn.wheels) assert.ok(!(w.x > d.x0 && w.x < d.x1 && w.y > d.y0 && w.y < d.y1), `${d.text} is off the wheels`);
  }
  // where the wheels can read beyond ±90°, the card says why
  assert.match(await page.textContent('#angle-note'), /lateral.*beyond ±90°/s);
  await page.locator('#wheel-view').screenshot({ path: path.join(shotDir, 'teaching-now-card.png') });
  // another wheelbase: the dimension follows it
  await page.click('.panel summary:has-text("Robot")');
  await replanAfter(page, () => typeValue(page, '#f-robot-wheelbase', '0.8'));
  drawn = await nowCard(0.8);
  assert.equal(drawn.dimensions[0].text, 'L = 0.8 m');
  await page.click('.panel summary:has-text("Robot")');
});

test('the Curves tab has a key to L/S/R and +/− and each mode’s curvature for the robot shown', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  await page.click('[data-tab="curves"]');
  await page.waitForSelector('#curve-key [data-key="kappa1"]', { state: 'visible' });
  const key = (await page.textContent('#curve-key')).replace(/\s+/g, ' ');
  for (const [letter, meaning] of [['L', 'a turn to the mode’s left'], ['R', 'the same turn to the right'], ['S', 'a straight piece'],
    ['+', 'forward'], ['-', 'reverse (d = −1), dashed']]) {
    assert.ok(await page.$(`#curve-key dt:text-is("${letter}")`), `the key has ${letter}`);
    assert.ok(key.includes(meaning), `${letter}: ${meaning}`);
  }
  const values = async () => page.$$eval('#curve-key [data-key]', (els) => Object.fromEntries(els.map((e) => [e.dataset.key, { value: Number(e.dataset.value), text: e.textContent }])));
  const check = async (robot) => {
    const v = await values(), phiMax = robot.max_steer_deg * DEG;
    const expected = { kappa1: 2 * Math.tan(phiMax) / robot.wheelbase, kappa2: 2 * Math.tan(phiMax) / robot.track,
      kappa3: robot.max_steer_rate_deg * DEG / robot.v_ref, spin_arc: Math.hypot(robot.wheelbase, robot.track) / 2 };
    for (const [k, x] of Object.entries(expected)) {
      assert.ok(Math.abs(v[k].value - x) < 1e-12, `${k} = ${v[k].value}, expected ${x}`);
      assert.equal(v[k].text, x.toFixed(3));
    }
  };
  await check(robotOf(await shownText()));
  assert.ok(key.includes('κ⁽¹⁾ = 2·tan φmax / L') && key.includes('κ⁽²⁾ = 2·tan φmax / W') && key.includes('κ⁽³⁾(t) = φ̇(t)/v(t)'), 'the paper’s symbols');
  assert.match(key, /parallel: the heading never changes, so from rest the word is S, a straight line in any direction/);
  assert.match(key, /spin: turning in place/);
  // in view once its panel is scrolled to it
  const seen = await page.evaluate(() => {
    const el = document.querySelector('#curve-key'), side = el.closest('.side');
    el.scrollIntoView({ block: 'nearest' });
    const r = el.getBoundingClientRect(), s = side.getBoundingClientRect();
    return r.top >= s.top - 0.5 && r.top < s.bottom;
  });
  assert.ok(seen, 'the key can be scrolled to in the Curves panel');
  await page.screenshot({ path: path.join(shotDir, 'teaching-curve-key.png') });
  // another track: κ⁽²⁾ follows it, κ⁽¹⁾ does not move
  await page.click('.panel summary:has-text("Robot")');
  await typeValue(page, '#f-robot-track', '0.45');
  await page.waitForFunction(() => Math.abs(Number(document.querySelector('#curve-key [data-key="kappa2"]').dataset.value) - 2 * Math.tan(Math.PI / 6) / 0.45) < 1e-12);
  await check(robotOf(await shownText()));
  await page.click('.panel summary:has-text("Robot")');
  await page.click('[data-tab="plan"]');
});

/** What the breakdown dialog shows, read back: each planner's segment rows and path row, and the term table. */
const readBreakdown = () => page.evaluate(() => {
  const hundredths = (td) => Math.round(Number(td.textContent) * 100);
  const planners = {};
  for (const s of document.querySelectorAll('#why-dialog .segments')) {
    const rows = [...s.querySelectorAll('tbody tr[data-segment]')].map((tr) => ({
      mode: tr.dataset.mode, terms: [...tr.querySelectorAll('td[data-term]')].map((td) => ({ key: td.dataset.term, shown: hundredths(td), exact: Number(td.dataset.value) })),
      cost: { shown: hundredths(tr.querySelector('td[data-key="cost"]')), exact: Number(tr.querySelector('td[data-key="cost"]').dataset.value) } }));
    const path = s.querySelector('tr.path-row');
    planners[s.dataset.planner] = { solved: s.dataset.solved === 'true', text: s.textContent, rows,
      columnsAddUp: s.querySelector('table') && s.querySelector('table').dataset.columnsAddUp === 'true',
      path: path && { terms: [...path.querySelectorAll('td[data-term]')].map(hundredths), cost: hundredths(path.querySelector('td[data-key="cost"]')) },
      box: s.getBoundingClientRect().toJSON(), overflow: s.scrollWidth - s.clientWidth };
  }
  const terms = {};
  for (const tr of document.querySelectorAll('#why-dialog .terms-table tbody tr[data-term]')) {
    terms[tr.dataset.term] = { weight: tr.querySelector('.weight').textContent, formula: tr.querySelector('.sym').textContent,
      baseline: tr.querySelector('td[data-planner="baseline"]').textContent, multi: tr.querySelector('td[data-planner="multi"]').textContent };
  }
  const s = document.querySelector('#why-dialog .why-sentence');
  return { planners, terms, sentence: s.textContent, kind: s.dataset.kind, biggest: s.dataset.biggest, text: document.querySelector('#why-dialog').textContent };
});

/** The term the multi-modal path saves most on, from the module's own results in Node. */
function biggestSaving(base, multi) {
  return TERMS.map((k) => [k, base.metrics.cost_terms[k] - multi.metrics.cost_terms[k]]).sort((a, b) => b[1] - a[1])[0][0];
}

test('“Why this path won” splits both planners’ costs per term and per segment, side by side, adding up to the costs shown', async () => {
  for (const [preset, [width, height]] of [['env1-s1', [1366, 768]], ['env2-s1', [1024, 700]], ['env1-s3', [1920, 1080]]]) {
    await page.setViewportSize({ width, height });
    await fresh(`#preset=${preset}`);
    const texts = await plannedTexts(page);
    const node = { multi: qs.plan(texts.multi), baseline: qs.plan(texts.baseline) };
    assert.ok(node.multi.success && node.baseline.success);
    await openDialog('#btn-why', '#why-dialog');
    const b = await readBreakdown();
    const shownCosts = await page.$$eval('#metrics tr[data-planner] td[data-key="cost"]', (tds) => Object.fromEntries(tds.map((td) => [td.closest('tr').dataset.planner, td.textContent])));
    for (const kind of ['baseline', 'multi']) {
      const p = b.planners[kind], r = node[kind];
      assert.ok(p.solved, `${preset}: ${kind} has its segments`);
      assert.deepEqual(p.rows.map((row) => row.mode), r.segments.map((s) => s.mode), `${preset} ${kind}: one row per segment`);
      p.rows.forEach((row, i) => {
        const seg = r.segments[i];
        assert.equal(row.terms.reduce((a, t) => a + t.shown, 0), row.cost.shown, `${preset} ${kind} segment ${i + 1}: the shown terms add up to its shown cost`);
        assert.ok(Math.abs(row.cost.shown - seg.cost * 100) <= 1, 'which is its cost rounded down or up');
        for (const t of row.terms) {
          assert.equal(t.exact, seg.cost_terms[t.key], `${kind} segment ${i + 1} ${t.key}: the result's own value`);
          assert.ok(Math.abs(t.shown - t.exact * 100) < 1 + 1e-9, `${t.key} ${t.shown} is ${t.exact} rounded down or up`);
        }
        assert.ok(Math.abs(TERMS.reduce((a, k) => a + seg.cost_terms[k], 0) - seg.cost) < 1e-9, 'the exact terms add up to the segment cost');
      });
      const sumOfRows = p.rows.reduce((a, row) => a + row.cost.shown, 0);
      assert.equal(sumOfRows, p.path.cost, `${preset} ${kind}: the segments' shown costs add up to the path's`);
      assert.equal((p.path.cost / 100).toFixed(2), shownCosts[kind], `${preset} ${kind}: the path's cost is the one in the comparison table`);
      assert.equal((p.path.cost / 100).toFixed(2), r.metrics.cost.toFixed(2));
      assert.ok(p.columnsAddUp, `${preset} ${kind}: the columns add up too`);
      TERMS.forEach((k, j) => assert.equal(p.rows.reduce((a, row) => a + row.terms[j].shown, 0), p.path.terms[j], `${kind} ${k}: its column adds up to the path's term`));
      // the path's terms are the cost split's, number for number
      const split = await page.$$eval(`#cost-split tr.terms[data-planner="${kind}"] td[data-term]`, (tds) => tds.map((td) => Math.round(Number(td.textContent) * 100)));
      assert.deepEqual(p.path.terms, split, `${preset} ${kind}: the path row is the cost split's`);
      assert.ok(p.overflow <= 0, `${preset} ${kind}: its table fits (${p.overflow} px over)`);
    }
    // side by side: the multi-modal table right of the baseline's, on the same line
    const [bl, mm] = [b.planners.baseline.box, b.planners.multi.box];
    assert.ok(Math.abs(bl.top - mm.top) < 1 && mm.left >= bl.right, `${width}×${height}: side by side (${JSON.stringify([bl, mm])})`);

    // every term with the paper's symbol and the weight in force
    const robot = robotOf(texts.multi), cSwitch = robot.v_ref * robot.t_switch + robot.v_ref ** 2 / robot.a_max;
    const planner = JSON.parse(qs.exportScenario(texts.multi)).planner;
    assert.equal(b.terms.reverse.formula, 'C_reverse·𝟙[d = −1]');
    assert.ok(b.terms.reverse.weight.startsWith(`C_reverse = ${num(planner.reverse_penalty)} per step`), b.terms.reverse.weight);
    assert.ok(b.terms.steer.weight.startsWith(`C_steer = ${num(planner.steer_penalty)} per radian`), b.terms.steer.weight);
    assert.ok(b.terms.steer_change.weight.startsWith(`C_steer-change = ${num(planner.steer_change_penalty)}`));
    assert.ok(b.terms.direction_change.weight.startsWith(`C_direction-change = ${num(planner.direction_change_penalty)} per cusp`));
    assert.ok(b.terms.switch.weight.startsWith(`C_switch = v_ref·t_switch + v_ref²/a_max = ${num(cSwitch)} per switch`), b.terms.switch.weight);
    assert.ok(b.terms.switch.multi.includes(`(${node.multi.metrics.switches} switch`), 'the switches counted');

    // the sentence: how much cheaper, and the biggest saving named first — computed here from the module's numbers
    const delta = ((Math.round(node.baseline.metrics.cost * 100) - Math.round(node.multi.metrics.cost * 100)) / 100).toFixed(2);
    const biggest = biggestSaving(node.baseline, node.multi);
    assert.equal(b.kind, 'cheaper');
    assert.equal(b.biggest, biggest, `${preset}: the biggest saving is ${biggest}`);
    assert.ok(b.sentence.startsWith(`Multi-modal is ${delta} cheaper (${node.multi.metrics.cost.toFixed(2)} against ${node.baseline.metrics.cost.toFixed(2)} for Hybrid A*)`), b.sentence);
    assert.match(b.sentence, new RegExp(`saves \\d+\\.\\d\\d of ${NOUNS[biggest]} `), `${preset}: "${b.sentence}" names ${biggest} first`);
    if (node.multi.metrics.switches) assert.match(b.sentence, new RegExp(`spends \\d+\\.\\d\\d on ${node.multi.metrics.switches} mode switch`));
    // and what the cost leaves out: both trajectories' driving times, the difference as shown
    const [tm, tb] = [node.multi.trajectory.metrics.execution_time, node.baseline.trajectory.metrics.execution_time];
    const hundredths = Math.round(tm * 100) - Math.round(tb * 100);
    assert.ok(b.sentence.endsWith(hundredths === 0 ? ` Both drive in ${tm.toFixed(2)} s.`
      : hundredths < 0 ? ` To drive it takes ${tm.toFixed(2)} s against ${tb.toFixed(2)} s: ${(-hundredths / 100).toFixed(2)} s faster.`
        : ` But it takes ${(hundredths / 100).toFixed(2)} s longer to drive (${tm.toFixed(2)} s against ${tb.toFixed(2)} s): the cost does not count time.`),
    `${preset}: the driving times in "${b.sentence}"`);
    assert.equal(await page.textContent('#why-won'), b.sentence, 'the Comparison card says the same');
    assert.doesNotMatch(b.text, /NaN|undefined/);
    await page.screenshot({ path: path.join(shotDir, `teaching-why-${preset}-${width}x${height}.png`) });
    // the dialog fits the window
    const d = await page.$eval('#why-dialog', (el) => { const r = el.getBoundingClientRect(); return { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom }; });
    assert.ok(inside(d, width, height), `${width}×${height}: the dialog is within the window`);
    await closeWithEscape('#why-dialog');
    assert.equal(await focusedId(), 'btn-why', 'the focus is back on its button');
  }
  // the card with the sentence, at the size where the results stand beside the map
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  await page.locator('.results .card').first().screenshot({ path: path.join(shotDir, 'teaching-why-card.png') });
});

test('where the multi-modal path is not cheaper the sentence says so and why', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  // a straight run: Ackermann alone is already the cheapest
  await fresh(json(OPEN));
  let texts = await plannedTexts(page);
  const same = [qs.plan(texts.multi), qs.plan(texts.baseline)];
  assert.equal(same[0].metrics.cost.toFixed(2), same[1].metrics.cost.toFixed(2));
  await page.waitForFunction(() => document.querySelector('#why-won').dataset.kind !== 'pending');
  let why = await page.$eval('#why-won', (p) => ({ kind: p.dataset.kind, text: p.textContent }));
  assert.equal(why.kind, 'equal');
  assert.ok(why.text.startsWith(`Both paths cost ${same[0].metrics.cost.toFixed(2)}:`), why.text);
  assert.match(why.text, /a switch costs C_switch = 1 \(0\.75 at the start\) and must save more than that/);
  // the start in lateral: the multi-modal plan must leave it, the baseline starts in ackermann
  await fresh(json({ ...OPEN, start: { ...OPEN.start, mode: 'lateral' } }));
  texts = await plannedTexts(page);
  const [multi, base] = [qs.plan(texts.multi), qs.plan(texts.baseline)];
  assert.ok(multi.metrics.cost > base.metrics.cost, 'the multi-modal path costs more here');
  await page.waitForFunction(() => document.querySelector('#why-won').dataset.kind !== 'pending');
  why = await page.$eval('#why-won', (p) => ({ kind: p.dataset.kind, text: p.textContent }));
  assert.equal(why.kind, 'costlier');
  const more = ((Math.round(multi.metrics.cost * 100) - Math.round(base.metrics.cost * 100)) / 100).toFixed(2);
  assert.ok(why.text.startsWith(`Multi-modal is ${more} costlier`), why.text);
  assert.match(why.text, /it has to start in lateral \(the start’s mode\), where the baseline uses ackermann throughout/);
  assert.match(why.text, /spends 0\.75 on 1 mode switch \(C_switch = 1, 0\.75 at the start\)/);
});

test('a planner without a path is said so, with no NaN and no numbers of the world before', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  const old = await page.evaluate(() => {
    const { rows } = window.quadsteerDemo;
    return [rows.multi.result.metrics.cost.toFixed(2), rows.baseline.result.metrics.cost.toFixed(2)];
  });
  // the dialog open while another world loads: everything it and the card show once the world has changed is
  // recorded, at every change of either
  await openDialog('#btn-why', '#why-dialog');
  const g0 = await page.evaluate(() => window.quadsteerDemo.gen);
  await page.evaluate((hash) => {
    const app = window.quadsteerDemo, before = app.state.worldKey(), seen = (window.__whySeen = []);
    const record = () => {
      if (app.state.worldKey() !== before) seen.push(document.querySelector('#why-won').textContent + ' | ' + document.querySelector('#why-dialog .dialog-body').textContent);
    };
    for (const el of [document.querySelector('#why-won'), document.querySelector('#why-dialog')])
      new MutationObserver(record).observe(el, { subtree: true, childList: true, characterData: true });
    location.hash = hash;
  }, json(BOXED));
  await waitForPlan(page, g0);
  await page.waitForFunction(() => document.querySelector('#why-won').dataset.kind === 'only-multi');
  const seen = await page.evaluate(() => window.__whySeen);
  assert.ok(seen.length > 0);
  for (const s of seen) {
    for (const cost of old) assert.ok(!s.includes(cost), `the cost ${cost} of the world before is not shown: "${s.slice(0, 200)}"`);
    assert.doesNotMatch(s, /NaN|undefined/);
  }
  const texts = await plannedTexts(page);
  const [multi, base] = [qs.plan(texts.multi), qs.plan(texts.baseline)];
  assert.ok(multi.success && !base.success && base.reason === 'no_path', 'only sideways motion gets the robot out');
  const b = await readBreakdown();
  assert.ok(b.sentence.startsWith(`Only the multi-modal planner found a path (cost ${multi.metrics.cost.toFixed(2)}): Hybrid A*, with Ackermann alone, found none — every pose it can reach was searched.`), b.sentence);
  assert.ok(b.sentence.includes(`goes ackermann → ${multi.segments[0].mode} (1 mode switch)`), b.sentence);
  assert.equal(b.planners.baseline.solved, false);
  assert.match(b.planners.baseline.text, /no path: every pose it can reach was searched/);
  assert.equal(b.terms.steer.baseline, '—', 'no numbers for the baseline');
  assert.ok(b.planners.multi.solved);
  assert.equal(b.planners.multi.path.cost / 100, Number(multi.metrics.cost.toFixed(2)));
  await page.screenshot({ path: path.join(shotDir, 'teaching-why-baseline-failed.png') });
  await closeWithEscape('#why-dialog');
  // neither: the goal inside a wall
  await fresh(json({ ...BOXED, goal: { x: 1.27, y: 2, theta: 0 } }));
  await page.waitForFunction(() => document.querySelector('#why-won').dataset.kind === 'neither');
  assert.equal(await page.textContent('#why-won'), 'Neither planner found a path: the goal pose collides with an obstacle.');
  await openDialog('#btn-why', '#why-dialog');
  const none = await readBreakdown();
  assert.ok(!none.planners.multi.solved && !none.planners.baseline.solved);
  assert.doesNotMatch(none.text, /NaN|undefined/);
  await closeWithEscape('#why-dialog');
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
