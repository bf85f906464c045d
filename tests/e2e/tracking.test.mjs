// Track in the browser demo (docs/web.md, "Track"), as a person uses it: the toggle beside the player drives the
// multi-modal plan with the simulated robot — a second, translucent robot on the map that moves with the planned one
// on the same clock, its path drawn faintly, an error panel in the plots and the run's figures in the Comparison card,
// every number the module's own for the same scenario text in Node (qs.track) — the noise and the seed change the run
// and stay in the link, a bad seed is refused beside its field and never sent, and toggling off removes all of it.
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, openSuite, replanAfter, shot, shotDir, typeValue, waitForPlan } from './helpers.mjs';

const PRESET = 'env1-s1';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
  await page.setViewportSize({ width: 1366, height: 768 });
  await page.goto(`${server.url}#preset=${PRESET}`);
  await waitForPlan(page);
});

after(() => closeSuite({ server, browser }));

/** A run without its wall time (a measurement). */
const withoutTime = (run) => ({ ...run, metrics: { ...run.metrics, time_ms: 0 } });

/** Waits until the page shows the tracked run of the plan shown with these options; returns it and the plan's text. */
async function waitForRun({ seed, noise }, timeout = 30000) {
  await page.waitForFunction(([seed, noise]) => {
    const app = window.quadsteerDemo, t = app.tracking, m = app.plans.multi;
    return t && t.state === 'done' && m && t.job.gen === m.job.gen && t.run.options.seed === seed && t.run.options.noise === noise &&
      document.querySelector('#tracking-summary td[data-key="mean_lateral"]');
  }, [seed, noise], { timeout });
  return page.evaluate(() => {
    const app = window.quadsteerDemo;
    return { run: app.tracking.run, text: app.plans.multi.job.args[0].text, sent: app.tracking.job.args[0].tracking,
      execution: app.plans.multi.result.trajectory.metrics.execution_time };
  });
}

/** The module's run in Node for the text the page planned. */
function moduleRun(text, options) {
  const r = qs.track(text, undefined, options);
  assert.ok(r.tracking, 'the module tracks the plan');
  return r.tracking;
}

/** Seeks (paused) and waits until the main map has drawn that instant; returns the robots it drew. */
async function robotsAt(t) {
  await page.evaluate((t) => window.quadsteerDemo.player.scrub(t), t);
  return page.waitForFunction((t) => {
    const v = window.quadsteerDemo.views.main;
    return v.robots && v.robots.robot && v.robots.robot.t === t && !v.frameQueued && v.robots;
  }, t, { timeout: 10000 }).then((h) => h.jsonValue());
}

/**
 * Pink pixels (the tracked robot's colour, #db2777, translucent) on the main map in the box around a pose: the
 * planned robot's mode colours, the paths and the walls have none.
 */
const pinkAround = (pose) => page.evaluate(({ x, y }) => {
  const v = window.quadsteerDemo.views.main, dpr = v.vp.dpr;
  const [sx, sy] = v.vp.toScreen(x, y), r = Math.ceil(v.vp.scale * 0.7);
  const x0 = Math.max(0, Math.round((sx - r) * dpr)), y0 = Math.max(0, Math.round((sy - r) * dpr));
  const w = Math.min(v.canvas.width - x0, Math.round(2 * r * dpr)), h = Math.min(v.canvas.height - y0, Math.round(2 * r * dpr));
  const data = v.canvas.getContext('2d').getImageData(x0, y0, w, h).data;
  let n = 0;
  for (let i = 0; i < data.length; i += 4) {
    const [R, G, B] = [data[i], data[i + 1], data[i + 2]];
    if (R > 150 && R - G > 70 && B > 80 && R > B + 20) n++;
  }
  return n;
}, pose);

/** The module's tracked pose at time t, interpolated between its samples as the page says it does (docs/web.md). */
function trackedAt(run, t) {
  const S = run.samples;
  let k = 0;
  while (k + 1 < S.length && S[k + 1].t <= t) k++;
  const A = S[k], B = S[Math.min(k + 1, S.length - 1)];
  const f = B.t > A.t ? Math.min(1, Math.max(0, (t - A.t) / (B.t - A.t))) : 0;
  const d = Math.atan2(Math.sin(B.theta - A.theta), Math.cos(B.theta - A.theta));
  return { x: A.x + (B.x - A.x) * f, y: A.y + (B.y - A.y) * f, theta: A.theta + d * f };
}

const cellValue = (key) => page.$eval(`#tracking-summary td[data-key="${key}"]`, (td) => ({ value: td.dataset.value, text: td.textContent }));

test('Track drives a second robot on the same clock, draws its path and its errors, and shows the module\'s figures', async () => {
  assert.equal(await page.isHidden('#tracking-summary'), true, 'no Tracking table while Track is off');
  const off = await robotsAt(6);
  assert.equal(off.tracked, null, 'no second robot while Track is off');
  assert.equal(await pinkAround(off.robot), 0, 'nothing pink around the robot');

  await page.click('#track-toggle');
  const { run, text, sent, execution } = await waitForRun({ seed: 1, noise: 'default' });
  assert.deepEqual(sent, { seed: 1, noise: 'default' }, 'the worker was asked for the default run');
  const ref = moduleRun(text, { seed: 1, noise: 'default' });
  assert.deepEqual(withoutTime(run), withoutTime(ref), 'the page\'s run is the module\'s, sample for sample');

  // the player runs to the later of the plan's end and the tracked robot's
  const end = ref.samples[ref.samples.length - 1].t;
  const max = Number(await page.$eval('#scrubber', (s) => s.max));
  assert.equal(max, Math.max(execution, end), `scrubber max ${max}`);

  // the second robot: where the module's samples put it, at the planned robot's time, and moving with it
  const poses = [];
  for (const t of [2.2, 6, 11.3]) {
    const robots = await robotsAt(t);
    assert.ok(robots.tracked, `a tracked robot at t = ${t}`);
    assert.equal(robots.tracked.t, t, 'on the planned robot\'s clock');
    const want = trackedAt(ref, t);
    for (const k of ['x', 'y', 'theta']) assert.ok(Math.abs(robots.tracked[k] - want[k]) < 1e-9, `t = ${t}: ${k} ${robots.tracked[k]} vs ${want[k]}`);
    assert.ok(Math.hypot(robots.tracked.x - robots.robot.x, robots.tracked.y - robots.robot.y) < 0.2, 'near the planned robot');
    assert.ok(await pinkAround(robots.tracked) > 20, `the tracked robot is drawn at t = ${t}`);
    poses.push(robots.tracked);
  }
  assert.ok(Math.hypot(poses[1].x - poses[0].x, poses[1].y - poses[0].y) > 1, 'it moves');
  assert.ok(Math.hypot(poses[2].x - poses[1].x, poses[2].y - poses[1].y) > 1, 'and on');

  // playing: the tracked robot moves frame by frame with the clock
  const played = await page.evaluate(async () => {
    const app = window.quadsteerDemo, v = app.views.main;
    app.player.seek(3); app.player.play();
    const seen = [];
    await new Promise((resolve) => {
      const frame = () => {
        if (v.robots && v.robots.tracked && (!seen.length || seen[seen.length - 1].t !== v.robots.tracked.t)) seen.push(v.robots.tracked);
        if (seen.length >= 6 || app.t > 6) resolve(); else requestAnimationFrame(frame);
      };
      frame();
    });
    app.player.pause();
    return seen;
  });
  assert.ok(played.length >= 3, `frames seen while playing: ${played.length}`);
  assert.ok(played.some((p, i) => i > 0 && (p.x !== played[0].x || p.y !== played[0].y)), 'the tracked robot moves while the animation plays');

  // its path, faint, over the plan's; the legend names it
  const paths = await page.evaluate(() => window.quadsteerDemo.views.main.drawn.paths.map(({ role, source, points }) => ({ role, source, points })));
  assert.deepEqual(paths.filter((p) => p.role === 'tracked'), [{ role: 'tracked', source: 'tracking', points: ref.samples.length }]);

  // the error panel: the lateral and longitudinal errors of every sample, beside the other plots
  const plots = await page.evaluate(() => window.quadsteerDemo.plots.drawn);
  assert.deepEqual(plots.panels.map((p) => p.key), ['angle', 'rate', 'speed', 'tracking']);
  const panel = plots.panels[3];
  assert.equal(panel.label, 'error [cm]');
  assert.deepEqual(panel.points, [ref.samples.length, ref.samples.length], 'both error lines have every sample');
  assert.equal(plots.span, max, 'the plots\' time axis is the player\'s');
  const cm = ref.samples.flatMap((s) => [s.lateral_error, s.longitudinal_error]).map((e) => 100 * e);
  assert.ok(panel.lo <= Math.min(...cm) && panel.hi >= Math.max(...cm), 'the panel\'s range holds every error');

  // the Comparison card: the run's figures, the module's numbers
  const m = ref.metrics, o = m.overall;
  for (const [key, value, digits] of [['mean_lateral', o.mean_lateral, 1], ['max_lateral', o.max_lateral, 1],
    ['mean_longitudinal', o.mean_longitudinal, 1], ['max_longitudinal', o.max_longitudinal, 1]]) {
    const cell = await cellValue(key);
    assert.equal(Number(cell.value), value, `${key}: exact value`);
    assert.equal(cell.text, (100 * value).toFixed(digits), `${key}: shown in cm`);
  }
  const heading = await cellValue('mean_heading');
  assert.equal(Number(heading.value), o.mean_heading);
  assert.equal(heading.text, (o.mean_heading * 180 / Math.PI).toFixed(2));
  const goal = await cellValue('goal_position_error');
  assert.equal(Number(goal.value), m.goal_position_error);
  assert.ok(goal.text.startsWith(`${(100 * m.goal_position_error).toFixed(1)} cm`), goal.text);
  const done = await cellValue('completion_time');
  assert.equal(Number(done.value), m.completion_time);
  assert.equal(done.text, `${m.completion_time.toFixed(2)} s for ${m.planned_time.toFixed(2)} s planned`);
  assert.equal(m.planned_time, execution, 'the planned time is the plan\'s trajectory\'s');
  const clear = await cellValue('min_clearance');
  assert.equal(Number(clear.value), m.min_clearance);
  assert.ok(clear.text.startsWith(`${m.min_clearance.toFixed(3)} m`), clear.text);
  const result = await cellValue('success');
  assert.equal(result.value, String(m.success));
  assert.equal(result.text, m.success ? '✓ success' : result.text, 'the verdict');
  if (!m.success) assert.match(result.text, /collision|rest|missed/);
  assert.match(await page.textContent('#tracking-summary caption'), /noise default, seed 1/);

  await page.evaluate(() => window.quadsteerDemo.player.scrub(11.3));
  await shot(page, 'tracking-1366x768');
  await page.setViewportSize({ width: 1920, height: 1080 });
  await robotsAt(11.3);
  await shot(page, 'tracking-1920x1080');
  await page.setViewportSize({ width: 1366, height: 768 });

  // off: everything Track added goes
  await page.click('#track-toggle');
  await page.waitForFunction(() => !window.quadsteerDemo.views.main.drawn.paths.some((p) => p.role === 'tracked'));
  const gone = await robotsAt(6);
  assert.equal(gone.tracked, null, 'no second robot');
  assert.equal(await pinkAround(gone.robot), 0, 'nothing pink drawn');
  assert.equal(await page.isHidden('#tracking-summary'), true, 'no Tracking table');
  assert.equal(await page.$eval('#tracking-summary', (t) => t.innerHTML), '');
  assert.deepEqual(await page.evaluate(() => window.quadsteerDemo.plots.drawn.panels.map((p) => p.key)), ['angle', 'rate', 'speed']);
  assert.equal(Number(await page.$eval('#scrubber', (s) => s.max)), execution, 'the player ends with the plan again');
  assert.equal(await page.evaluate(() => window.quadsteerDemo.tracking), null);
});

test('the noise level and the seed make another run, the module\'s, kept in the link; a new plan is tracked anew', async () => {
  await page.click('#track-toggle');
  await waitForRun({ seed: 1, noise: 'default' });
  await page.selectOption('#track-noise', 'high');
  await waitForRun({ seed: 1, noise: 'high' });
  await typeValue(page, '#track-seed', 5);
  const { run, text } = await waitForRun({ seed: 5, noise: 'high' });
  assert.deepEqual(withoutTime(run), withoutTime(moduleRun(text, { seed: 5, noise: 'high' })), 'noise high, seed 5: the module\'s run');
  assert.notDeepEqual(run.steer_offsets_deg, moduleRun(text, { seed: 1, noise: 'high' }).steer_offsets_deg, 'another seed, other offsets');
  assert.match(await page.textContent('#tracking-summary caption'), /noise high, seed 5/);

  // the link keeps Track, its noise and its seed; a new page from it shows the same run
  await page.waitForFunction(() => /track=1/.test(location.hash) && /noise=high/.test(location.hash) && /seed=5/.test(location.hash));
  const link = await page.evaluate(() => location.hash);
  const fresh = await browser.context.newPage();
  try {
    await fresh.setViewportSize({ width: 1366, height: 768 });
    await fresh.goto(`${server.url}${link}`);
    await fresh.waitForFunction(() => {
      const t = window.quadsteerDemo && window.quadsteerDemo.tracking;
      return t && t.state === 'done' && t.run.options.seed === 5 && t.run.options.noise === 'high';
    }, null, { timeout: 60000 });
    const again = await fresh.evaluate(() => ({ run: window.quadsteerDemo.tracking.run, checked: document.querySelector('#track-toggle').checked,
      noise: document.querySelector('#track-noise').value, seed: document.querySelector('#track-seed').value }));
    assert.deepEqual({ checked: again.checked, noise: again.noise, seed: again.seed }, { checked: true, noise: 'high', seed: '5' });
    assert.deepEqual(withoutTime(again.run), withoutTime(run), 'the link reproduces the run');
  } finally {
    await fresh.close();
  }

  // an edit re-plans, and the new plan is tracked (never the old run over the new plan)
  const goalY = JSON.parse(text).goal.y;
  const plan = await replanAfter(page, () => typeValue(page, '#f-goal-y', +(goalY - 0.4).toFixed(2)));
  assert.equal(plan.success, true);
  const moved = await waitForRun({ seed: 5, noise: 'high' });
  assert.notEqual(moved.text, text, 'the moved goal was planned');
  assert.deepEqual(withoutTime(moved.run), withoutTime(moduleRun(moved.text, { seed: 5, noise: 'high' })), 'the new plan\'s run');
  assert.equal(await page.evaluate(() => window.quadsteerDemo.tracking.job.gen === window.quadsteerDemo.plans.multi.job.gen), true);
});

test('a bad seed is refused beside its field, never sent, and the run in force stays', async () => {
  const before = await waitForRun({ seed: 5, noise: 'high' });
  const sentBefore = await page.evaluate(() => window.quadsteerDemo.tracking.job);
  for (const bad of ['abc', '-3', '1.5', String(2 ** 53 + 2), '']) {
    await typeValue(page, '#track-seed', bad);
    const shown = await page.evaluate(() => ({ msg: document.querySelector('#track-seed-msg').textContent,
      visible: !!document.querySelector('#track-seed-msg').offsetParent, invalid: document.querySelector('#track-seed').classList.contains('invalid'),
      seed: window.quadsteerDemo.ui.seed, job: window.quadsteerDemo.tracking.job }));
    assert.match(shown.msg, /^Seed: .*whole number from 0 to 9007199254740992/, `"${bad}": the message says what a seed is`);
    assert.ok(shown.visible && shown.invalid, `"${bad}": the message stands next to the field, which is marked`);
    assert.equal(shown.seed, 5, `"${bad}": the seed in force stays`);
    assert.deepEqual(shown.job, sentBefore, `"${bad}": nothing was sent`);
  }
  // the message sits beside the field, in the player's row of Track controls
  const [field, msg] = await Promise.all(['#track-seed', '#track-seed-msg'].map((s) => page.$eval(s, (e) => e.getBoundingClientRect().toJSON())));
  assert.ok(msg.left >= field.right - 1 && Math.abs(msg.top + msg.height / 2 - (field.top + field.height / 2)) < field.height, 'beside the field');
  const clip = await page.evaluate(() => {
    const [a, b] = ['.track-toggle', '#track-options'].map((s) => document.querySelector(s).getBoundingClientRect());
    const x = Math.min(a.left, b.left) - 4, y = Math.min(a.top, b.top) - 4;
    return { x, y, width: Math.max(a.right, b.right) + 4 - x, height: Math.max(a.bottom, b.bottom) + 4 - y };
  });
  await page.screenshot({ path: path.join(shotDir, 'tracking-bad-seed.png'), clip });
  assert.deepEqual(withoutTime((await waitForRun({ seed: 5, noise: 'high' })).run), withoutTime(before.run), 'the run shown is the seed in force\'s');

  await typeValue(page, '#track-seed', 7);
  await waitForRun({ seed: 7, noise: 'high' });
  assert.equal(await page.textContent('#track-seed-msg'), '', 'a valid seed clears the message');
  assert.equal(await page.$eval('#track-seed', (i) => i.classList.contains('invalid')), false);
  assert.deepEqual(browser.problems, [], 'no console error, page error or unhandled rejection');
});
