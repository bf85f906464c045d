// The trajectory in the browser demo (docs/web.md), as a person uses it: the animation plays the planner's
// trajectory in real time (the scrubber is its time, the robot stands still and turns its wheels at a switch), the
// plots show the wheel angles, their rates and the speed against their limits, the raw path can be drawn beside the
// smoothed one, the Trajectory panel's settings are checked, sent, exported and kept in the link, the comparison
// card has each plan's execution times, and the trajectory downloads as the CLI's CSV — every value compared with
// what the module computes in Node for the same scenario text, with no console errors.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, openSuite, replanAfter, root, shot, typeValue, waitForPlan } from './helpers.mjs';

const PRESET = 'env1-s1';
const presetText = fs.readFileSync(path.join(root, 'web', 'scenarios', `${PRESET}.json`), 'utf8');

let server, browser, page, qs, ref;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
  ref = qs.plan(presetText);
  assert.equal(ref.success, true);
  assert.ok(ref.trajectory, 'the module returns a trajectory for the preset');
  await page.goto(`${server.url}#preset=${PRESET}`);
  await waitForPlan(page);
});

after(() => closeSuite({ server, browser }));

const gen = () => page.evaluate(() => window.quadsteerDemo.gen);

const edited = (action) => replanAfter(page, action);
const type = (selector, value) => typeValue(page, selector, value);

const fieldMessage = (selector) => page.$eval(selector, (i) => i.closest('.field').querySelector('.msg').textContent);

/** The scenario texts the page sent for the plans on screen, parsed. */
const sent = () => page.evaluate(() => {
  const { plans } = window.quadsteerDemo;
  return { multi: JSON.parse(plans.multi.job.args[0].text), baseline: JSON.parse(plans.baseline.job.args[0].text) };
});

/** The multi-modal plan's trajectory as the page received it (without its samples, which are large). */
const pageTrajectory = () => page.evaluate(() => {
  const tr = window.quadsteerDemo.plans.multi.result.trajectory;
  return tr ? { limits: tr.limits, metrics: tr.metrics, segments: tr.segments, samples: tr.samples.length } : null;
});

/** Moves the scrubber to t seconds, as dragging it does (the input event pauses the player). */
async function scrubTo(t) {
  await page.$eval('#scrubber', (s, t) => { s.value = String(t); s.dispatchEvent(new Event('input', { bubbles: true })); }, t);
  return page.evaluate(() => window.quadsteerDemo.t);
}

/** What the page shows now: the animated sample and the Now card's numbers. */
const now = () => page.evaluate(() => {
  const s = window.quadsteerDemo.sample;
  const cell = (k) => document.querySelector(`#now-table td[data-key="${k}"]`);
  return {
    x: s.x, y: s.y, theta: s.theta, mode: s.mode, phase: s.phase,
    phaseShown: document.querySelector('#wheel-readout .phase').dataset.phase,
    phaseText: document.querySelector('#wheel-readout .phase').textContent,
    v: Number(cell('v').dataset.value), a: Number(cell('a').dataset.value),
    angles: [...document.querySelectorAll('#wheel-table td.wheel-angle')].map((td) => Number(td.dataset.angle)),
    rates: [...document.querySelectorAll('#wheel-table td.wheel-rate')].map((td) => (td.dataset.rate === '' ? null : Number(td.dataset.rate))),
    speeds: [...document.querySelectorAll('#wheel-table td.wheel-speed')].map((td) => Number(td.dataset.speed)),
  };
});

/** Polls an async page function until it returns something truthy (a condition, not a fixed sleep). */
async function until(fn, arg, timeout = 10000) {
  const end = Date.now() + timeout;
  for (;;) {
    const v = await page.evaluate(fn, arg);
    if (v) return v;
    if (Date.now() > end) throw new Error(`condition not met within ${timeout} ms: ${fn}`);
    await new Promise((r) => setTimeout(r, 50));
  }
}

const TWO_PI = 2 * Math.PI;
const wrap = (a) => a - TWO_PI * Math.floor((a + Math.PI) / TWO_PI);
/** The distance between two wheel angles modulo π (a wheel at θ + π rolling backwards is the same wheel state). */
const distModPi = (a, b) => { const d = Math.abs(((b - a) % Math.PI + Math.PI) % Math.PI); return Math.min(d, Math.PI - d); };

/** The module's trajectory at time t, interpolated between its samples as docs/web.md says the page does. */
function expectedAt(tr, t) {
  const S = tr.samples;
  let k = 0;
  while (k + 1 < S.length && S[k + 1].t <= t) k++;
  const A = S[k], B = S[Math.min(k + 1, S.length - 1)];
  const f = B.t > A.t ? (t - A.t) / (B.t - A.t) : 0;
  const lerp = (a, b) => a + (b - a) * f;
  return { v: lerp(A.v, B.v), a: lerp(A.a, B.a),
    wheels: A.wheels.map((w, i) => ({ angle: wrap(w.angle + wrap(B.wheels[i].angle - w.angle) * f), rate: lerp(w.rate, B.wheels[i].rate) })) };
}

test('the scrubber is the trajectory\'s time: it ends at its execution time, and 1× plays in real time', async (t) => {
  const tr = await pageTrajectory();
  assert.equal(tr.metrics.execution_time, ref.trajectory.metrics.execution_time, 'the page\'s trajectory is the module\'s');
  assert.equal(tr.samples, ref.trajectory.samples.length);
  const T = ref.trajectory.metrics.execution_time;
  const max = Number(await page.$eval('#scrubber', (s) => s.max));
  assert.ok(Math.abs(max - T) < 1e-9, `scrubber max ${max} vs execution time ${T}`);
  await page.focus('#map');
  await page.keyboard.press('End');
  assert.equal(await page.evaluate(() => window.quadsteerDemo.t), max);
  assert.equal(await page.textContent('#time'), `${T.toFixed(2)} / ${T.toFixed(2)} s`);
  await page.keyboard.press('Home');

  // 1×: the animation's clock runs at the wall clock's pace (frames longer than 0.1 s would slow it, never speed it)
  const run = await page.evaluate(async () => {
    const app = window.quadsteerDemo, p = app.player;
    p.pause(); p.speed = 1; p.seek(0);
    const t0 = performance.now();
    p.play();
    await new Promise((resolve) => { const check = () => (app.t >= 1.5 ? resolve() : requestAnimationFrame(check)); check(); });
    const wall = (performance.now() - t0) / 1000, t = app.t;
    p.pause();
    return { t, wall };
  });
  t.diagnostic(`1×: ${run.t.toFixed(3)} s of trajectory in ${run.wall.toFixed(3)} s of wall time`);
  assert.ok(run.t <= run.wall + 0.02, `no faster than real time: ${run.t.toFixed(3)} s of trajectory in ${run.wall.toFixed(3)} s`);
  assert.ok(run.t >= 0.5 * run.wall, `about real time: ${run.t.toFixed(3)} s of trajectory in ${run.wall.toFixed(3)} s`);
});

test('seeking into a mode switch shows the robot at rest at the switch pose, its wheels turning between the modes\' angles', async () => {
  const tr = ref.trajectory;
  const i = tr.segments.findIndex((s) => s.switches > 0 && s.start_time > 0);
  assert.ok(i > 0, 'env1-s1 switches mode after the start');
  const seg = tr.segments[i];
  const rate = tr.limits.max_steer_rate;
  // the old mode's wheel angles (as the previous segment ends) and the new one's (as this one departs: the smoothed
  // curve's first angles), which are the planner's at the switch's two waypoints, modulo π
  const from = tr.samples.find((s) => s.t === seg.start_time).wheels;
  const to = tr.samples.find((s) => s.t === seg.depart_time).wheels;
  const k = ref.waypoints.findIndex((w, j) => j > 0 && w.mode !== ref.waypoints[j - 1].mode &&
    Math.hypot(w.x - seg.start.x, w.y - seg.start.y) < 1e-9);
  assert.ok(k > 0);
  from.forEach((w, j) => assert.ok(distModPi(w.angle, ref.waypoints[k - 1].wheels[j].angle) < 1e-3, `wheel ${j}: the old mode's angle`));
  to.forEach((w, j) => assert.ok(distModPi(w.angle, ref.waypoints[k].wheels[j].angle) < 1e-3, `wheel ${j}: the new mode's angle`));
  // each wheel's turn during the dwell (through its samples, 0.05 s apart: each step the short way), and the middle
  // of the slowest wheel's turn at φ̇max
  const dwell = tr.samples.filter((s) => s.t >= seg.start_time && s.t <= seg.depart_time);
  const turn = [0, 1, 2, 3].map((w) => dwell.slice(1).reduce((sum, s, j) => sum + wrap(s.wheels[w].angle - dwell[j].wheels[w].angle), 0));
  turn.forEach((d, w) => assert.ok(Math.abs(wrap(from[w].angle + d - to[w].angle)) < 1e-9, `wheel ${w} turns from the old angle to the new`));
  const turnTime = Math.max(...turn.map(Math.abs)) / rate;
  const tMid = seg.start_time + turnTime / 2;
  assert.ok(tMid > seg.start_time && tMid < seg.depart_time);

  await scrubTo(tMid);
  const shown = await now();
  assert.equal(shown.phase, 'switch');
  assert.equal(shown.phaseShown, 'switch');
  assert.equal(shown.phaseText, 'switching mode');
  for (const [key, value] of [['x', seg.start.x], ['y', seg.start.y], ['theta', seg.start.theta]])
    assert.ok(Math.abs(shown[key] - value) < 1e-9, `the robot stands at the switch pose: ${key} ${shown[key]} vs ${value}`);
  assert.equal(shown.v, 0, 'speed 0 at a switch');
  assert.deepEqual(shown.speeds, [0, 0, 0, 0], 'the wheels do not roll');
  const expected = expectedAt(tr, tMid);
  const elapsed = tMid - seg.start_time;
  shown.angles.forEach((a, w) => {
    assert.ok(Math.abs(wrap(a - expected.wheels[w].angle)) < 1e-9, `wheel ${w}: ${a} vs the module's ${expected.wheels[w].angle}`);
    assert.ok(Math.abs(shown.rates[w] - expected.wheels[w].rate) < 1e-9, `wheel ${w}: rate ${shown.rates[w]}`);
    assert.ok(Math.abs(shown.rates[w]) <= rate + 1e-9, `wheel ${w} within the steer-rate limit`);
    // between the old mode's angle and the new one's, along the wheel's turn
    const done = wrap(a - from[w].angle);
    if (Math.abs(turn[w]) / rate > elapsed + 1e-9) {
      // still turning at the max steering rate: exactly rate × elapsed of the way
      assert.ok(Math.sign(done) === Math.sign(turn[w]) && Math.abs(done) > 1e-3 && Math.abs(turn[w] - done) > 1e-3,
        `wheel ${w} strictly between the two modes' angles (${done} of ${turn[w]} rad)`);
      assert.ok(Math.abs(Math.abs(done) - rate * elapsed) < 1e-6, `wheel ${w} has turned ${done} rad in ${elapsed} s at ${rate} rad/s`);
    } else assert.ok(Math.abs(done - turn[w]) < 1e-6, `wheel ${w} has finished its turn`);
  });
  await page.waitForTimeout(100);
  await shot(page, '20-trajectory-switch-dwell');

  // at rest through the whole dwell; the wheels are at the new mode's angles when it departs
  for (const t of [seg.start_time + 1e-6, seg.depart_time - 1e-6]) {
    await scrubTo(t);
    const s = await now();
    assert.ok(Math.hypot(s.x - seg.start.x, s.y - seg.start.y) < 1e-9 && s.v === 0, `at rest at t = ${t}`);
  }
  const end = await now();
  end.angles.forEach((a, w) => assert.ok(distModPi(a, to[w].angle) < 1e-9, `wheel ${w} at the new mode's angle when it departs`));
});

test('the Now card follows the a_max ramp: speed and acceleration at the start of a segment', async () => {
  const tr = ref.trajectory, seg = tr.segments[0];
  const t = seg.depart_time + 0.025;
  await scrubTo(t);
  const shown = await now();
  const expected = expectedAt(tr, t);
  assert.equal(shown.phase, 'drive');
  assert.ok(Math.abs(shown.v - expected.v) < 1e-9, `v ${shown.v} vs ${expected.v}`);
  assert.ok(Math.abs(shown.v - tr.limits.a_max * 0.025) < 1e-9, 'speeding up at a_max from rest');
  assert.ok(Math.abs(shown.a - tr.limits.a_max) < 1e-9, `a ${shown.a} = a_max`);
  assert.match(await page.textContent('#now'), /forward · v = 0\.05 m\/s · a = 2\.00 m\/s²/);
});

test('the plots draw each wheel\'s angle and rate with the ±φ̇max lines, the speed with v_max, and clicking seeks', async () => {
  await page.evaluate(() => window.quadsteerDemo.player.pause());
  const drawn = await until(() => { const d = window.quadsteerDemo.plots.drawn; return d && d.kind === 'trajectory' && d; });
  assert.deepEqual(drawn.panels.map((p) => p.key), ['angle', 'rate', 'speed']);
  const [angle, rate, speed] = drawn.panels;
  assert.equal(angle.lines, 4);
  assert.equal(rate.lines, 4);
  const limit = (ref.trajectory.limits.max_steer_rate * 180) / Math.PI;
  assert.deepEqual(rate.limits.map((l) => Math.round(l.value * 1e9) / 1e9), [limit, -limit], 'the rate plot\'s limits are ±φ̇max in °/s');
  assert.equal(speed.limits[0].value, ref.trajectory.limits.v_max);
  assert.ok(ref.trajectory.samples.every((s) => s.v >= -1e-12), 'env1-s1 never reverses: no −v_max line');
  assert.equal(speed.limits.length, 1);
  // the limit lines are on the canvas: red along their rows, and not between them
  const redShare = (y) => page.evaluate(([y, p]) => {
    const c = document.querySelector('#plots'), dpr = window.quadsteerDemo.plots.drawn.dpr;
    const row = c.getContext('2d').getImageData(Math.round(p.x0 * dpr), Math.floor(y * dpr), Math.round((p.x1 - p.x0) * dpr), 1).data;
    let red = 0;
    for (let i = 0; i < row.length; i += 4) if (row[i] > 170 && row[i + 1] < 110 && row[i + 2] < 110 && row[i + 3] > 200) red++;
    return red / (row.length / 4);
  }, [y, rate]);
  for (const l of rate.limits) {
    const share = await redShare(Math.round(l.y) + 0.5);
    assert.ok(share > 0.4, `the ${l.value}°/s line is drawn (${(share * 100).toFixed(0)} % of its row is red)`);
  }
  const between = await redShare((rate.limits[0].y + rate.y1) / 2 - 3);
  assert.ok(between < 0.05, `no red between the lines (${between})`);

  // a click in the plots seeks to the time under the pointer
  const box = await page.$eval('#plots', (c) => { const r = c.getBoundingClientRect(); return { left: r.left, top: r.top }; });
  const T = drawn.duration, tClick = 5;
  await page.mouse.click(box.left + speed.x0 + ((speed.x1 - speed.x0) * tClick) / T, box.top + (speed.y0 + speed.y1) / 2);
  const t = await page.evaluate(() => window.quadsteerDemo.t);
  assert.ok(Math.abs(t - tClick) <= T / (speed.x1 - speed.x0), `seeks to ${tClick} s (${t})`);
  await shot(page, '21-trajectory-plots');
});

test('the raw-path option draws the planner\'s waypoints over the smoothed trajectory', async () => {
  const view = (d) => d.paths.map((p) => `${p.planner}:${p.source}:${p.role}:${p.points}`);
  const drawnBefore = await until(() => window.quadsteerDemo.views.main.drawn);
  assert.deepEqual(view(drawnBefore), [`baseline:trajectory:path:${await page.evaluate(() => window.quadsteerDemo.plans.baseline.result.trajectory.samples.length)}`,
    `multi:trajectory:path:${ref.trajectory.samples.length}`], 'by default each plan\'s trajectory (its samples) is drawn');
  // dark pixels of the raw path's colour around a waypoint in the middle of the path, on the map's scene layer
  const mid = ref.waypoints[Math.floor(ref.waypoints.length / 2)];
  const dark = () => page.evaluate(([x, y]) => {
    const view = window.quadsteerDemo.views.main, dpr = view.vp.dpr;
    const [sx, sy] = view.vp.toScreen(x, y);
    const d = view.layer.getContext('2d').getImageData(Math.round(sx * dpr) - 3, Math.round(sy * dpr) - 3, 7, 7).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.max(d[i], d[i + 1], d[i + 2]) < 120) n++;
    return n;
  }, [mid.x, mid.y]);
  assert.equal(await dark(), 0, 'the trajectory alone is drawn in the mode colour there');

  await page.check('#show-raw');
  const drawn = await until(() => { const d = window.quadsteerDemo.views.main.drawn; return d.paths.some((p) => p.role === 'raw') && d; });
  assert.ok(view(drawn).includes(`multi:waypoints:raw:${ref.waypoints.length}`), view(drawn).join(' '));
  assert.ok(view(drawn).some((p) => p.startsWith('baseline:waypoints:raw:')));
  assert.equal(drawn.paths.at(-1).role, 'raw', 'drawn last, on top of the trajectories');
  const after = await dark();
  assert.ok(after > 0, `the raw path is drawn over the trajectory (${after} dark pixels)`);
  // kept in the link (Copy link writes the page's state, options included, into the address)
  await page.click('#btn-link');
  const ui = await until(async () => {
    const { decodeHash } = await import('./js/url-hash.js');
    const d = location.hash.startsWith('#v1.') ? await decodeHash(location.hash) : null;
    return d && d.ui.raw === true && d.ui;
  });
  assert.equal(ui.raw, true);
  await shot(page, '22-raw-path');
  await page.uncheck('#show-raw');
  await until(() => !window.quadsteerDemo.views.main.drawn.paths.some((p) => p.role === 'raw'));
});

test('the comparison card: each plan\'s execution time, raw path time, steering rate against its limit and clearance', async () => {
  const cells = (planner) => page.$$eval(`#trajectory-summary tr[data-planner="${planner}"] td[data-key]`, (tds) =>
    Object.fromEntries(tds.map((td) => [td.dataset.key, { text: td.textContent, value: Number(td.dataset.value), limit: Number(td.dataset.limit), best: td.classList.contains('best') }])));
  const results = await page.evaluate(() => {
    const { plans } = window.quadsteerDemo;
    return { multi: plans.multi.result.trajectory, baseline: plans.baseline.result.trajectory };
  });
  const shown = { multi: await cells('multi'), baseline: await cells('baseline') };
  assert.equal(shown.multi.execution_time.value, ref.trajectory.metrics.execution_time, 'the module\'s execution time');
  for (const key of ['multi', 'baseline']) {
    const m = results[key].metrics, c = shown[key];
    assert.equal(c.execution_time.text, m.execution_time.toFixed(2));
    assert.equal(c.raw_execution_time.text, m.raw_execution_time.toFixed(2));
    assert.equal(c.raw_execution_time.value, m.raw_execution_time);
    assert.equal(c.min_clearance.text, m.min_clearance.toFixed(3));
    const deg = (r) => ((r * 180) / Math.PI).toFixed(0);
    assert.equal(c.max_wheel_steer_rate.text, `${deg(m.max_wheel_steer_rate)} / ${deg(results[key].limits.max_steer_rate)}`);
    assert.ok(m.max_wheel_steer_rate <= results[key].limits.max_steer_rate + 1e-9);
  }
  const faster = results.multi.metrics.execution_time < results.baseline.metrics.execution_time ? 'multi' : 'baseline';
  const slower = faster === 'multi' ? 'baseline' : 'multi';
  assert.equal(shown[faster].execution_time.best, true, 'the shorter execution time in bold');
  assert.equal(shown[slower].execution_time.best, false);
});

test('smooth off drives the raw path: the execution time shown is the raw path\'s', async () => {
  await page.click('.panel summary:has-text("Trajectory")');
  const raw = ref.trajectory.metrics.raw_execution_time;
  assert.ok(ref.trajectory.metrics.execution_time < raw, 'smoothing makes env1-s1 faster');
  const plan = await edited(() => page.uncheck('#f-trajectory-smooth'));
  assert.equal(plan.success, true);
  const { multi, baseline } = await sent();
  assert.deepEqual(multi.trajectory, { smooth: false });
  assert.deepEqual(baseline.trajectory, { smooth: false });
  const tr = await pageTrajectory();
  assert.equal(tr.metrics.execution_time, raw, 'the raw path\'s execution time');
  assert.ok(tr.segments.every((s) => s.smoothing === 'disabled' || s.smoothing === 'not_needed'));
  const cell = await page.$eval('#trajectory-summary tr[data-planner="multi"] td[data-key="execution_time"]', (td) => ({ text: td.textContent, value: Number(td.dataset.value) }));
  assert.equal(cell.value, raw);
  assert.equal(cell.text, raw.toFixed(2));
  assert.equal(await page.$eval('#trajectory-summary tr[data-planner="multi"] td[data-key="raw_execution_time"]', (td) => td.textContent), raw.toFixed(2));
  assert.ok(Math.abs(Number(await page.$eval('#scrubber', (s) => s.max)) - raw) < 1e-9, 'the scrubber runs to the raw time');
  const back = await edited(() => page.check('#f-trajectory-smooth'));
  assert.equal(back.success, true);
  assert.equal((await sent()).multi.trajectory, undefined, 'back at the default: no trajectory section');
  assert.equal((await pageTrajectory()).metrics.execution_time, ref.trajectory.metrics.execution_time);
});

test('the Trajectory panel: the module\'s keys with its defaults; a v_max of 100 is refused at its field, 0.5 is sent and obeyed', async () => {
  const exported = JSON.parse(qs.exportScenario(JSON.stringify({ map: { width: 10, height: 5 },
    start: { x: 1, y: 1, theta: 0 }, goal: { x: 9, y: 4, theta: 0 } }))).trajectory;
  const fields = await page.evaluate(() => import('./js/config.js').then((m) => m.TRAJECTORY_FIELDS.map((f) => [f.key, f.def])));
  assert.deepEqual(fields.map(([k]) => k).sort(), Object.keys(exported).sort(), 'a field for every trajectory key');
  for (const [key, def] of fields) assert.equal(def, exported[key], `trajectory.${key}: the module's default`);
  assert.equal(await page.inputValue('#f-trajectory-sample_period'), '0.05');
  assert.equal(await page.inputValue('#f-trajectory-smoothing_length'), '0.25');
  assert.equal(await page.inputValue('#f-trajectory-v_max'), '', 'v_max: empty');
  assert.equal(await page.$eval('#f-trajectory-v_max', (i) => i.placeholder), 'v_ref', 'empty means v_ref');
  assert.equal(await page.isChecked('#f-trajectory-smooth'), true);

  // refused locally, with the message next to the field; nothing applied, sent or re-planned
  const g0 = await gen();
  for (const [key, value, message] of [['v_max', '100', /must be ≤ 30/], ['v_max', '0', /must be ≥ 0.01/],
    ['sample_period', '0', /must be ≥ 0.001/], ['smoothing_length', '11', /must be ≤ 10/], ['sample_period', 'fast', /must be a number/]]) {
    await type(`#f-trajectory-${key}`, value);
    assert.match(await fieldMessage(`#f-trajectory-${key}`), message, `${key} = ${value}`);
    assert.equal(await page.$eval(`#f-trajectory-${key}`, (i) => i.getAttribute('aria-invalid')), 'true');
    assert.equal(await page.evaluate(() => window.quadsteerDemo.state.toDoc().trajectory), undefined, `${key} = ${value} not applied`);
  }
  assert.equal(await gen(), g0, 'no re-plan for refused values');
  await type('#f-trajectory-sample_period', '');
  await type('#f-trajectory-smoothing_length', '');

  const plan = await edited(() => type('#f-trajectory-v_max', '0.5'));
  assert.equal(plan.success, true);
  assert.equal(await fieldMessage('#f-trajectory-v_max'), '');
  const { multi } = await sent();
  assert.deepEqual(multi.trajectory, { v_max: 0.5 });
  const tr = await pageTrajectory();
  assert.equal(tr.limits.v_max, 0.5);
  assert.ok(tr.metrics.max_speed <= 0.5 + 1e-12, `max speed ${tr.metrics.max_speed}`);
  assert.ok(tr.metrics.execution_time > ref.trajectory.metrics.execution_time, 'slower at half the speed');
  assert.equal(tr.metrics.execution_time, qs.plan(JSON.stringify(multi)).trajectory.metrics.execution_time, 'as the module plans the text sent');
  await until(() => { const d = window.quadsteerDemo.plots.drawn; return d && d.panels[2].limits[0].value === 0.5; });
  const empty = await edited(() => type('#f-trajectory-v_max', ''));
  assert.equal(JSON.parse(empty.scenario).trajectory, undefined, 'empty again: v_ref, the key left out');
});

test('the trajectory settings are exported with the scenario and kept in the link', async () => {
  const plan = await edited(() => type('#f-trajectory-smoothing_length', '0.5'));
  assert.equal(plan.success, true);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-export')]);
  const exported = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
  assert.deepEqual(exported.trajectory, { smoothing_length: 0.5 });
  assert.equal(qs.validateScenario(JSON.stringify(exported)).ok, true);
  await until(() => location.hash.startsWith('#v1.'));
  const second = await browser.context.newPage();
  await second.goto(page.url());
  const again = await waitForPlan(second);
  assert.equal(again.scenario, plan.scenario, 'the link reproduces the scenario');
  assert.equal(await second.inputValue('#f-trajectory-smoothing_length'), '0.5');
  assert.equal(await second.evaluate(() => window.quadsteerDemo.plans.multi.result.trajectory.metrics.execution_time),
    (await pageTrajectory()).metrics.execution_time);
  await second.close();
  await edited(() => type('#f-trajectory-smoothing_length', ''));
});

test('the trajectory downloads as CSV with the CLI\'s columns, one row per sample, every number exact', async () => {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-trajectory-csv')]);
  assert.match(download.suggestedFilename(), /-trajectory\.csv$/);
  const lines = fs.readFileSync(await download.path(), 'utf8').split('\n');
  assert.equal(lines.pop(), '', 'ends with a newline');
  assert.equal(lines[0], 't,x,y,theta,mode,direction,phase,segment,s,v,a,vx,vy,omega,fl_angle,fl_rate,fl_speed,fr_angle,fr_rate,' +
    'fr_speed,rl_angle,rl_rate,rl_speed,rr_angle,rr_rate,rr_speed');
  const samples = ref.trajectory.samples;
  assert.equal(lines.length - 1, samples.length);
  samples.forEach((x, k) => {
    const cols = lines[k + 1].split(',');
    const expected = [x.t, x.x, x.y, x.theta, x.mode, x.direction, x.phase, x.segment, x.s, x.v, x.a, x.vx, x.vy, x.omega,
      ...x.wheels.flatMap((w) => [w.angle, w.rate, w.speed])];
    assert.equal(cols.length, expected.length);
    cols.forEach((text, i) => {
      if (typeof expected[i] === 'string') assert.equal(text, expected[i]);
      else {
        assert.ok(Object.is(Number(text), expected[i]) || (expected[i] === 0 && Number(text) === 0), `row ${k} column ${i}: ${text} vs ${expected[i]}`);
        assert.doesNotMatch(text, /\.\d*0$|\.$|e\+?0*$/, `row ${k} column ${i}: ${text} is written shortest`);
      }
    });
  });
});

test('without a trajectory the page drives the geometric path at v_ref, as before', async () => {
  const plan = await edited(() => page.uncheck('#f-trajectory-enabled'));
  assert.equal(plan.success, true);
  assert.deepEqual((await sent()).multi.trajectory, { enabled: false });
  assert.equal(await pageTrajectory(), null, 'the result has no trajectory');
  // the path's timeline: s / v_ref, and max(t_switch, 0.25 s) at each switch
  const wps = ref.waypoints;
  const switches = wps.filter((w, i) => i > 0 && w.mode !== wps[i - 1].mode).length;
  const expected = wps.at(-1).s / 1.0 + switches * 0.5;
  assert.ok(Math.abs(Number(await page.$eval('#scrubber', (s) => s.max)) - expected) < 1e-6);
  const drawn = await until(() => { const d = window.quadsteerDemo.plots.drawn; return d && d.kind === 'path' && d; });
  assert.deepEqual(drawn.panels.map((p) => p.key), ['angle', 'wheel_speed']);
  assert.deepEqual((await until(() => window.quadsteerDemo.views.main.drawn)).paths.map((p) => `${p.planner}:${p.source}`), ['baseline:waypoints', 'multi:waypoints']);
  assert.match(await page.textContent('#trajectory-summary tr[data-planner="multi"]'), /trajectory off/);
  await page.click('#btn-trajectory-csv');
  await page.waitForFunction(() => !document.querySelector('#toast').hidden && /no trajectory/.test(document.querySelector('#toast').textContent));
  await scrubTo(1);
  const s = await now();
  assert.equal(s.phase, 'drive');
  assert.deepEqual(s.rates, [null, null, null, null], 'a path has no wheel rates');
  await shot(page, '23-no-trajectory-fallback');
  await edited(() => page.check('#f-trajectory-enabled'));
  assert.equal((await pageTrajectory()).metrics.execution_time, ref.trajectory.metrics.execution_time);
  await page.click('.panel summary:has-text("Trajectory")');
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
