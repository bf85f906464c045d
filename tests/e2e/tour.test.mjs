// The guided tour (tour.js, docs/web.md "Guided tour"): a Tour button in the top bar opens a non-modal step panel
// (keyboard operable, Escape closes it, Back/Next, step k of n). A scripted user completes each of the five steps on
// the presets env2-s1 and demo-spin — Ackermann alone, enable lateral, watch the switch, compare the cost terms, try
// spin — while doing the wrong thing first does not complete a step; each step's sentence is checked against the
// module's own plans (in Node) of the texts the page sent. A different preset mid-step is said and can be undone by
// the panel's reload button. At 1024×700, 1366×768 and 1920×1080 every step's panel is within the window and clear
// of the control it outlines. Every wait is on a condition.
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, loadFresh, openSuite, plannedTexts, shotDir } from './helpers.mjs';
import { covered, drawnNow, mapKeepClear } from './layout-helpers.mjs';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
});

after(() => closeSuite({ server, browser }));

const f2 = (v) => v.toFixed(2);
const fresh = (hash) => loadFresh(page, server.url, hash);
const panel = () => page.evaluate(() => {
  const p = document.querySelector('#tour-panel');
  return { step: p.dataset.step, state: p.dataset.state, count: p.querySelector('.tour-count').textContent,
    status: p.querySelector('.tour-status').textContent, todo: p.querySelector('.tour-todo').textContent.replace(/\s+/g, ' '),
    next: p.querySelector('.tour-next').textContent, notice: p.querySelector('.tour-notice').hidden ? '' : p.querySelector('.tour-notice').textContent,
    note: p.querySelector('.tour-note').hidden ? '' : p.querySelector('.tour-note').textContent };
});
const waitPanel = (fn, arg) => page.waitForFunction(fn, arg, { timeout: 90000 });
const waitDone = (step) => waitPanel((s) => {
  const p = document.querySelector('#tour-panel');
  return p.dataset.step === s && p.dataset.state === 'done';
}, step);
/** Waits until the multi-modal and baseline plans shown answer the newest request with these modes. */
const waitModes = (modes) => page.waitForFunction((want) => {
  const a = window.quadsteerDemo, m = a.plans.multi, b = a.plans.baseline;
  if (!m || !b || m.job.gen !== a.gen || b.job.gen !== a.gen || a.rows.multi.state !== 'done' || a.rows.baseline.state !== 'done') return false;
  if (m.job.world !== a.state.worldKey()) return false;
  const got = JSON.parse(m.job.args[0].text).planner.modes || ['ackermann', 'lateral', 'parallel'];
  return got.join() === want.join();
}, modes, { timeout: 90000 });
/** A little time for the tour to look at the page (it looks every 120 ms): two of its looks, as a condition. */
const tourLooked = async () => {
  const n = await page.evaluate(() => (window.quadsteerDemo.tour.looks = 0));
  await page.waitForFunction((k) => window.quadsteerDemo.tour.looks >= k + 2, n);
};

/** The module's plans of the texts the page sent for the plans shown. */
async function modulePlans() {
  const t = await plannedTexts(page);
  return { multi: qs.plan(t.multi), baseline: qs.plan(t.baseline), texts: t };
}
const longer = (a, b) => {
  const d = Number(f2(a)) - Number(f2(b));
  return Math.abs(d) < 0.005 ? 'as long as' : `${f2(Math.abs(d))} m ${d > 0 ? 'longer' : 'shorter'} than`;
};
const cheaper = (a, b) => {
  const d = Number(f2(a)) - Number(f2(b));
  return Math.abs(d) < 0.005 ? 'costs the same as' : `costs ${f2(Math.abs(d))} ${d > 0 ? 'more' : 'less'} than`;
};

async function outlined() {
  return page.$$eval('.tour-target', (els) => els.map((el) => {
    const s = getComputedStyle(el), r = el.getBoundingClientRect();
    return { id: el.id || (el.querySelector('input') && el.querySelector('input').id) || el.dataset.tab || el.className, outline: s.outlineStyle, width: parseFloat(s.outlineWidth),
      box: { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom } };
  }));
}

test('the Tour button in the top bar opens a non-modal step panel: keyboard operable, Escape closes it', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  assert.ok(await page.evaluate(() => document.querySelector('#btn-tour').closest('header.topbar') !== null), 'the button is in the top bar');
  assert.equal(await page.getAttribute('#btn-tour', 'aria-expanded'), 'false');
  await page.click('#btn-tour');
  await waitPanel(() => document.querySelector('#tour-panel').dataset.step === 'ackermann' && window.quadsteerDemo.tour.worlds['env2-s1']);
  const p = await panel();
  assert.equal(p.count, 'step 1 of 5');
  assert.equal(await page.getAttribute('#tour-panel', 'role'), 'dialog');
  assert.equal(await page.getAttribute('#tour-panel', 'aria-modal'), 'false');
  assert.equal(await page.getAttribute('#btn-tour', 'aria-expanded'), 'true');
  assert.equal(await page.evaluate(() => window.quadsteerDemo.currentPreset), 'env2-s1', 'the first step loads its preset');
  assert.ok(await page.evaluate(() => document.activeElement.closest('#tour-panel') !== null), 'the focus is in the panel');
  // non-modal: no dialog is open, so the page's controls and shortcuts work behind it
  assert.equal(await page.evaluate(() => document.querySelectorAll('dialog[open]').length), 0);
  assert.ok(!(await page.evaluate(() => document.querySelector('.layout').inert)));
  // Back is off at the first step; Tab walks Back → Next → …, Enter on Skip goes on, Back comes back
  assert.ok(await page.evaluate(() => document.querySelector('.tour-back').disabled));
  assert.equal(p.next, 'Skip ›', 'a step not done yet can be skipped');
  await page.focus('.tour-next');
  await page.keyboard.press('Enter');
  await waitPanel(() => document.querySelector('#tour-panel').dataset.step === 'lateral');
  assert.equal((await panel()).count, 'step 2 of 5');
  await page.keyboard.press('Shift+Tab');
  assert.ok(await page.evaluate(() => document.activeElement.classList.contains('tour-back')), 'Shift+Tab reaches Back');
  await page.keyboard.press('Enter');
  await waitPanel(() => document.querySelector('#tour-panel').dataset.step === 'ackermann');
  // Escape closes it, the focus goes back to the button, the outline goes
  await page.keyboard.press('Escape');
  await waitPanel(() => document.querySelector('#tour-panel').hidden);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'btn-tour');
  assert.equal(await page.getAttribute('#btn-tour', 'aria-expanded'), 'false');
  assert.equal(await page.$$eval('.tour-target', (els) => els.length), 0);
  // Enter on the button opens it again, at the step it was on
  await page.keyboard.press('Enter');
  await waitPanel(() => !document.querySelector('#tour-panel').hidden && document.querySelector('#tour-panel').dataset.step === 'ackermann');
  await page.click('#tour-panel .tour-close');
  await waitPanel(() => document.querySelector('#tour-panel').hidden);
});

test('a scripted user completes each step; the wrong thing does not complete it; each step says the module’s numbers', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  await page.evaluate(() => { window.quadsteerDemo.tour.index = 0; window.quadsteerDemo.tour.status.forEach((s) => { s.done = false; }); });
  await page.click('#btn-tour');
  await waitPanel(() => document.querySelector('#tour-panel').dataset.step === 'ackermann' && window.quadsteerDemo.tour.worlds['env2-s1']);
  await waitModes(['ackermann', 'lateral', 'parallel']);

  // ---- 1: Ackermann alone. Wrong first: untick parallel only.
  let marks = await outlined();
  assert.deepEqual(marks.map((m) => m.id), ['mode-lateral', 'mode-parallel'], 'the two checkboxes to untick are outlined');
  assert.ok(marks.every((m) => m.outline === 'solid' && m.width >= 2), 'with a visible outline');
  await page.uncheck('#mode-parallel');
  await waitModes(['ackermann', 'lateral']);
  await tourLooked();
  let p = await panel();
  assert.equal(p.state, 'todo', 'lateral still ticked: not done');
  assert.match(p.status, /Still ticked besides ackermann: lateral/);
  await page.screenshot({ path: path.join(shotDir, 'tour-1-todo-1366x768.png') });
  await page.uncheck('#mode-lateral');
  await waitDone('ackermann');
  let ref = await modulePlans();
  p = await panel();
  const a = ref.multi.metrics, doc = JSON.parse(ref.texts.multi);
  assert.deepEqual(JSON.parse(ref.texts.multi).planner.modes, ['ackermann'], 'the multi-modal planner has Ackermann alone');
  assert.ok(p.status.includes(`Ackermann alone gets there in ${f2(a.length)} m, cost ${f2(a.cost)}, ${a.reversals} reversal`), p.status);
  assert.ok(p.status.includes(`the straight line from start to goal is ${f2(Math.hypot(doc.goal.x - doc.start.x, doc.goal.y - doc.start.y))} m`), p.status);
  assert.ok(a.reversals > 0, 'Ackermann alone reverses here (the detour the tour shows)');
  assert.equal(p.next, 'Next ›');
  assert.equal((await outlined()).length, 0, 'a step done outlines nothing');
  await page.screenshot({ path: path.join(shotDir, 'tour-1-done-1366x768.png') });

  // ---- 2: enable lateral. Wrong first: parallel.
  await page.click('.tour-next');
  await waitPanel(() => document.querySelector('#tour-panel').dataset.step === 'lateral');
  assert.deepEqual((await outlined()).map((m) => m.id), ['mode-lateral']);
  await page.check('#mode-parallel');
  await waitModes(['ackermann', 'parallel']);
  await tourLooked();
  p = await panel();
  assert.equal(p.state, 'todo', 'parallel is not lateral');
  assert.equal(p.status, 'Parallel is ticked; this step asks for lateral.');
  await page.uncheck('#mode-parallel');
  await page.check('#mode-lateral');
  await waitDone('lateral');
  ref = await modulePlans();
  p = await panel();
  const m = ref.multi.metrics, b = ref.baseline.metrics;
  assert.ok(JSON.parse(ref.texts.multi).planner.modes.includes('lateral'));
  const sideways = ref.multi.segments.filter((s) => s.mode === 'lateral').reduce((x, s) => x + s.length, 0);
  assert.ok(sideways > 0, 'the plan drives sideways');
  const said = `The multi-modal plan is ${longer(m.length, b.length)} Ackermann-only (${f2(m.length)} m against ${f2(b.length)} m) and ` +
    `${cheaper(m.cost, b.cost)} it (${f2(m.cost)} against ${f2(b.cost)}), with ${m.reversals} reversals instead of ${b.reversals} and ` +
    `${m.switches} mode switch${m.switches === 1 ? '' : 'es'}. It drives ${f2(sideways)} m sideways in lateral.`;
  assert.equal(p.status, `✓ ${said}`);
  await page.screenshot({ path: path.join(shotDir, 'tour-2-done-1366x768.png') });

  // ---- 3: watch the switch. Wrong first: the baseline's robot driven to its end, then the multi-modal one short of it.
  await page.click('.tour-next');
  await waitPanel(() => document.querySelector('#tour-panel').dataset.step === 'switch');
  assert.equal(await page.evaluate(() => window.quadsteerDemo.player.t), 0, 'the step starts the animation from 0');
  const seg = ref.multi.trajectory.segments.find((s) => s.switches > 0);
  assert.ok(seg && seg.start_time > 0, 'the switch is on the way, not at the start');
  await page.selectOption('#animate-which', 'baseline');
  await page.focus('#map');
  await page.keyboard.press('End');
  await tourLooked();
  p = await panel();
  assert.equal(p.state, 'todo', 'the baseline has no switch to watch');
  assert.match(p.status, /choose Robot: multi-modal/);
  assert.deepEqual((await outlined()).map((x) => x.id), ['animate-which']);
  await page.selectOption('#animate-which', 'multi');
  await page.focus('#map');
  await page.keyboard.press('Home');
  await page.evaluate((t) => window.quadsteerDemo.player.scrub(t), seg.start_time - 0.2);
  await tourLooked();
  assert.equal((await panel()).state, 'todo', 'short of the switch: not done');
  assert.deepEqual((await outlined()).map((x) => x.id), ['btn-play', 'scrubber'], 'Play and the scrubber are outlined');
  await page.screenshot({ path: path.join(shotDir, 'tour-3-todo-1366x768.png') });
  await page.selectOption('#speed', '4');
  await page.click('#btn-play');
  await waitDone('switch');
  p = await panel();
  assert.ok(await page.evaluate(() => window.quadsteerDemo.player.t) >= seg.depart_time - 1e-9);
  const robot = JSON.parse(qs.exportScenario(ref.texts.multi)).robot;
  const cSwitch = robot.v_ref * robot.t_switch + robot.v_ref ** 2 / robot.a_max;
  assert.ok(p.status.startsWith(`✓ At ${f2(seg.start_time)} s the robot stopped and stood for ${f2(seg.depart_time - seg.start_time)} s while its wheels turned by up to `), p.status);
  assert.ok(p.status.includes(`from ${seg.mode_before} to ${seg.mode}; then it drove ${f2(seg.length)} m in ${seg.mode}.`), p.status);
  assert.ok(p.status.includes(`C_switch = v_ref·t_switch + v_ref²/a_max = ${f2(cSwitch)}.`), p.status);
  await page.screenshot({ path: path.join(shotDir, 'tour-3-done-1366x768.png') });

  // ---- 4: compare the cost terms. Wrong first: the intro dialog.
  await page.click('.tour-next');
  await waitPanel(() => document.querySelector('#tour-panel').dataset.step === 'cost');
  assert.deepEqual((await outlined()).map((x) => x.id).sort(), ['btn-why', 'cost-split']);
  await page.click('#btn-intro');
  await page.waitForFunction(() => document.querySelector('#intro-dialog').open);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('#intro-dialog').open);
  await tourLooked();
  p = await panel();
  assert.equal(p.state, 'todo', 'the intro is not the cost terms');
  assert.equal(p.status, 'The dialog has not been opened yet.');
  await page.screenshot({ path: path.join(shotDir, 'tour-4-todo-1366x768.png') });
  await page.click('#btn-why');
  await page.waitForFunction(() => document.querySelector('#why-dialog').open);
  await page.keyboard.press('Escape');
  await waitDone('cost');
  p = await panel();
  const shown = await page.$$eval('#cost-split tr.terms', (rows) => Object.fromEntries(rows.map((r) =>
    [r.dataset.planner, Object.fromEntries([...r.querySelectorAll('td[data-term]')].map((td) => [td.dataset.term, Math.round(Number(td.textContent) * 100)]))])));
  assert.ok(p.status.startsWith(`✓ The multi-modal path ${cheaper(m.cost, b.cost)} Ackermann alone’s (${f2(m.cost)} against ${f2(b.cost)}).`), p.status);
  const nouns = { length: 'length', reverse: 'reversing', steer: 'steering', steer_change: 'steer changes', direction_change: 'direction changes', switch: 'mode switches' };
  const saves = Object.keys(nouns).filter((k) => shown.baseline[k] > shown.multi[k]).sort((x, y) => (shown.baseline[y] - shown.multi[y]) - (shown.baseline[x] - shown.multi[x]));
  assert.ok(saves.length > 0);
  for (const k of Object.keys(nouns)) {
    const d = shown.baseline[k] - shown.multi[k];
    if (d > 0) assert.ok(p.status.includes(`${f2(d / 100)} on ${nouns[k]} (`), `${k}: saves ${f2(d / 100)}, as the cost split shows (${p.status})`);
    if (d < 0) assert.ok(p.status.includes(`${f2(-d / 100)} more for ${nouns[k]} (`), `${k}: pays ${f2(-d / 100)} more (${p.status})`);
  }
  assert.ok(p.status.indexOf(`on ${nouns[saves[0]]}`) < p.status.indexOf(`on ${nouns[saves.at(-1)]}`) || saves.length === 1, 'the largest saving first');
  assert.match(p.note, /𝟙\[·\] is 1 when the condition in the brackets holds/, 'the indicator notation is explained beside it');
  await page.screenshot({ path: path.join(shotDir, 'tour-4-done-1366x768.png') });

  // ---- 5: try spin, on demo-spin. Wrong first: another preset, and spin ticked there.
  await page.click('.tour-next');
  await waitPanel(() => document.querySelector('#tour-panel').dataset.step === 'spin' && window.quadsteerDemo.tour.worlds['demo-spin']);
  await waitModes(['ackermann']);
  await waitPanel(() => /Without spin \(Ackermann alone\) the plan is/.test(document.querySelector('.tour-todo').textContent));
  const noSpin = (await modulePlans()).multi;
  const todo5 = (await panel()).todo;
  assert.ok(todo5.includes(`Without spin (Ackermann alone) the plan is ${f2(noSpin.metrics.length)} m, cost ${f2(noSpin.metrics.cost)}, ${noSpin.metrics.reversals} reversal`), todo5);
  assert.deepEqual((await outlined()).map((x) => x.id), ['mode-spin']);
  await page.selectOption('#preset', 'env1-s1');
  await page.waitForFunction(() => window.quadsteerDemo.currentPreset === 'env1-s1');
  await page.check('#mode-spin');
  await waitModes(['ackermann', 'lateral', 'parallel', 'spin']);
  await tourLooked();
  p = await panel();
  assert.equal(p.state, 'off', 'another preset: the step is not checked there');
  assert.match(p.notice, /This step is about demo-spin, but the page now shows the preset env1-s1\./);
  assert.match(p.notice, /Load demo-spin again/);
  await page.screenshot({ path: path.join(shotDir, 'tour-5-other-preset-1366x768.png') });
  await page.click('.tour-reload');
  await page.waitForFunction(() => window.quadsteerDemo.tour.worlds['demo-spin'] === window.quadsteerDemo.state.worldKey());
  await waitModes(['ackermann']);
  p = await panel();
  assert.equal(p.state, 'todo', 'back on demo-spin, spin unticked again');
  assert.ok(!(await page.isChecked('#mode-spin')));
  await page.check('#mode-spin');
  await waitDone('spin');
  ref = await modulePlans();
  p = await panel();
  const s = ref.multi.metrics, w = ref.multi.waypoints;
  let turn = 0;
  for (let i = 1; i < w.length; i++) if (w[i].mode === 'spin' && w[i - 1].mode === 'spin' && w[i].x === w[i - 1].x && w[i].y === w[i - 1].y)
    turn += Math.abs(Math.atan2(Math.sin(w[i].theta - w[i - 1].theta), Math.cos(w[i].theta - w[i - 1].theta)));
  assert.ok(turn > 0);
  const spinSaid = `The robot turns ${(turn * 180 / Math.PI).toFixed(1)}° in place: the plan ${cheaper(s.cost, noSpin.metrics.cost)} the one without spin ` +
    `(${f2(s.cost)} against ${f2(noSpin.metrics.cost)}) and is ${longer(s.length, noSpin.metrics.length)} it (${f2(s.length)} m against ${f2(noSpin.metrics.length)} m), ` +
    `with ${s.reversals} reversal${s.reversals === 1 ? '' : 's'} instead of ${noSpin.metrics.reversals}.`;
  assert.equal(p.status, `✓ ${spinSaid}`);
  assert.equal(p.next, 'Finish');
  await page.screenshot({ path: path.join(shotDir, 'tour-5-done-1366x768.png') });
  await page.click('.tour-next');
  await waitPanel(() => document.querySelector('#tour-panel').hidden);
});

test('every step’s panel stays in the window, clear of what it outlines, of the Now card and of the map’s robots and paths at 1024×700, 1366×768 and 1920×1080', async () => {
  for (const [width, height] of [[1024, 700], [1366, 768], [1920, 1080]]) {
    await page.setViewportSize({ width, height });
    await fresh('#preset=env1-s1');
    // no plan plays as it arrives, so that the switch step is still to do when it is looked at (paused only after
    // its plan had arrived, a loaded machine let the robot drive past the switch first, and the step was done)
    await page.evaluate(() => { const a = window.quadsteerDemo; a.autoplay = false; a.player.pause(); });
    await page.evaluate(() => { const t = window.quadsteerDemo.tour; t.index = 0; t.status.forEach((s) => { s.done = false; }); });
    await page.click('#btn-tour');
    for (const [i, step] of ['ackermann', 'lateral', 'switch', 'cost', 'spin'].entries()) {
      await waitPanel((s) => {
        const t = window.quadsteerDemo.tour;
        return document.querySelector('#tour-panel').dataset.step === s && t.worlds[t.step.preset] === window.quadsteerDemo.state.worldKey() && !t.busy;
      }, step);
      // the plan of the step's scenario as shown (not one answering a request before the step set its modes: the
      // page re-plans a moment after an edit)
      await page.waitForFunction(() => {
        const a = window.quadsteerDemo;
        return a.plans.multi && a.plans.multi.job.gen === a.gen && a.rows.multi.state === 'done' && a.plans.multi.job.args[0].text === a.state.toText();
      }, null, { timeout: 90000 });
      // the map drawn for the plan shown, then two looks of the tour (it places itself again after a new drawing)
      assert.equal(await page.evaluate(() => window.quadsteerDemo.player.playing), false, 'no plan played as it arrived');
      await drawnNow(page);
      await tourLooked();
      const box = await page.evaluate(() => { const r = document.querySelector('#tour-panel').getBoundingClientRect(); return { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom }; });
      assert.ok(box.x0 >= 0 && box.y0 >= 0 && box.x1 <= width && box.y1 <= height, `${width}×${height} step ${i + 1}: the panel ${JSON.stringify(box)} is in the window`);
      // the Now card (the part of it in the window, if the results column has not scrolled it away), the map's start, goal and driven robot, their labels and the
      // paths: none under the panel (the band and the axis labels it covers only if it must)
      const now = await page.$eval('.now-card', (el) => { const r = el.getBoundingClientRect(); return { what: 'Now card', x0: r.left, y0: Math.max(0, r.top), x1: r.right, y1: Math.min(innerHeight, r.bottom) }; });
      const keep = await mapKeepClear(page, { driven: true });
      keep.boxes = keep.boxes.filter((b) => / (robot|label)$/.test(b.what) && !b.what.startsWith('axis'));
      assert.deepEqual(covered(box, keep, [now]), [], `${width}×${height} step ${i + 1}: the panel ${JSON.stringify(box)} covers nothing of these`);
      const marks = await outlined();
      assert.ok(marks.length > 0, `step ${i + 1} outlines what it asks for`);
      for (const mk of marks) {
        const meets = Math.min(mk.box.x1, box.x1) > Math.max(mk.box.x0, box.x0) && Math.min(mk.box.y1, box.y1) > Math.max(mk.box.y0, box.y0);
        assert.ok(!meets, `${width}×${height} step ${i + 1}: the panel does not cover ${mk.id}`);
        assert.ok(mk.box.y1 > 0 && mk.box.y0 < height, `${width}×${height} step ${i + 1}: ${mk.id} is scrolled into the window`);
      }
      if (step === 'cost') {
        // what the step compares and says without outlining it: both planners' rows of Table III and of the cost
        // and driving time, and the sentence under the Cost split — in the window, and none under the panel
        const about = await page.$$eval('#metrics tbody tr, #objective-summary tbody tr, #why-won', (els) => els.map((el) => {
          const r = el.getBoundingClientRect();
          return { what: el.id || `${el.closest('table').id} row ${el.rowIndex}`, x0: r.left, y0: r.top, x1: r.right, y1: r.bottom };
        }));
        assert.equal(about.length, 5, 'two rows in each table and the sentence');
        for (const b of about) assert.ok(b.y0 >= 0 && b.y1 <= height, `${width}×${height}: ${b.what} is in the window (${b.y0.toFixed(0)}–${b.y1.toFixed(0)} px)`);
        assert.deepEqual(covered(box, { boxes: [], paths: [] }, about), [], `${width}×${height} step 4: the panel ${JSON.stringify(box)} leaves the costs it compares in view`);
      }
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert.ok(overflow <= 0, `${width}×${height}: nothing overflows sideways (${overflow} px)`);
      if (step !== 'cost') {
        // the robot the step is about, in the Now card, is in the window: only the cost step outlines something further
        // down the results column (the Cost split), and the step after it scrolls back
        const robot = await page.$eval('#wheel-view', (el) => { const r = el.getBoundingClientRect(); return { y0: r.top, y1: r.bottom, scrolled: window.scrollY }; });
        assert.ok(robot.y0 >= 0 && robot.y0 + 0.5 * (robot.y1 - robot.y0) <= height,
          `${width}×${height} step ${i + 1}: the Now card's robot is in the window (${robot.y0.toFixed(0)}–${robot.y1.toFixed(0)} px; the page scrolled ${robot.scrolled} px)`);
      }
      await page.screenshot({ path: path.join(shotDir, `tour-step${i + 1}-${width}x${height}.png`) });
      if (i < 4) await page.click('.tour-next');
    }
    await page.evaluate(() => window.quadsteerDemo.tour.close());
  }
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
