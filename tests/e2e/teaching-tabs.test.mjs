// The teaching tabs' numbers against closed forms computed here and the module's own (docs/web.md, "Teaching
// layer"): the Kinematics tab shows L, W and the sliders' values and compares the turning radius with
// front-wheel-only steering (R = L / tan φ against 4WIS counter-steer R = L / (2·tan φ)) and says when each mode is
// useful; the Curves tab starts with two different headings; each motion primitive shows its cost as the planner
// charges it, with the scenario's weights (checked against a closed form and against the module's curve() cost
// of the same motion); the paper's notation (𝟙[d = −1], κ⁽³⁾, (x, y, θ, m)) is explained where it appears.
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, loadFresh, openSuite, shotDir } from './helpers.mjs';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
});

after(() => closeSuite({ server, browser }));

const DEG = Math.PI / 180;
const json = (doc) => `#json=${encodeURIComponent(JSON.stringify(doc))}`;
// a robot and weights of our own, so that every value must come from the scenario, not from a default
const ROBOT = { length: 1.1, width: 0.62, wheelbase: 0.8, track: 0.5, max_steer_deg: 25 };
const WEIGHTS = { reverse_penalty: 3, steer_penalty: 1.5, steer_change_penalty: 0.7, direction_change_penalty: 2 };
const SCENARIO = { name: 'own-robot', map: { width: 10, height: 6, resolution: 0.05, obstacles: [] },
  start: { x: 2, y: 3, theta: 0, mode: 'ackermann' }, goal: { x: 8, y: 3, theta: 0 },
  robot: ROBOT, planner: { modes: ['ackermann', 'lateral', 'parallel'], ...WEIGHTS } };

const shownText = () => page.evaluate(() => window.quadsteerDemo.state.toText());
const values = (sel) => page.$$eval(`${sel} [data-key]`, (els) => Object.fromEntries(els.map((e) => [e.dataset.key, Number(e.dataset.value)])));
const close = (a, b, what) => assert.ok(Math.abs(a - b) < 1e-12, `${what}: ${a}, expected ${b}`);

async function setSlider(sel, value) {
  await page.$eval(sel, (s, v) => { s.value = String(v); s.dispatchEvent(new Event('input')); }, value);
}

test('Kinematics: L, W and the sliders’ values; the turning radius against front-wheel-only steering; when each mode is useful', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await loadFresh(page, server.url, json(SCENARIO));
  const robot = JSON.parse(qs.exportScenario(await shownText())).robot;
  await page.click('[data-tab="kinematics"]');
  await page.check('input[name=kin-mode][value=ackermann]');
  await setSlider('#kin-phi', 20);
  await setSlider('#kin-v', 0.8);
  await page.waitForFunction(() => {
    const el = document.querySelector('#kin-compare [data-key="r_4wis"]'), v = document.querySelector('#kin-robot [data-key="v"]');
    return el && v && Number(v.dataset.value) === 0.8 && document.querySelector('#kin-readout td[data-wheel="0"]') &&
      Math.abs(Number(document.querySelector('#kin-robot [data-key="phi"]').dataset.value) - 20 * Math.PI / 180) < 1e-12;
  });
  const phi = 20 * DEG, L = robot.wheelbase, W = robot.track, phiMax = robot.max_steer_deg * DEG;
  const shown = { ...(await values('#kin-robot')), ...(await values('#kin-compare')) };
  close(shown.L, L, 'L');
  close(shown.W, W, 'W');
  close(shown.phi, phi, 'φ');
  close(shown.v, 0.8, 'v');
  assert.equal(await page.textContent('#kin-phi-value'), '20.0°', 'the steering slider shows its value');
  assert.equal(await page.textContent('#kin-v-value'), '0.80 m/s', 'the speed slider shows its value');
  const robotLine = (await page.textContent('#kin-robot')).replace(/\s+/g, ' ');
  assert.ok(robotLine.includes(`L = ${L} m`) && robotLine.includes(`W = ${W} m`), robotLine);
  // the closed forms: R_front = L / tan φ, the paper's 4WIS counter-steer R = L / (2·tan φ), at φ and at φmax
  close(shown.r_front, L / Math.tan(phi), 'R front wheels only');
  close(shown.r_4wis, L / (2 * Math.tan(phi)), 'R 4WIS');
  close(shown.r_front_max, L / Math.tan(phiMax), 'R front wheels only at φmax');
  close(shown.r_4wis_max, L / (2 * Math.tan(phiMax)), 'R 4WIS at φmax');
  const cells = await page.$$eval('#kin-compare td[data-key]', (tds) => tds.map((td) => td.textContent));
  assert.deepEqual(cells, [L / Math.tan(phi), L / Math.tan(phiMax), L / (2 * Math.tan(phi)), L / (2 * Math.tan(phiMax))].map((v) => `${v.toFixed(3)} m`));
  // the planner's own wheels turn the body about the same centre: the readout's radius is the 4WIS one
  const readout = (await page.textContent('#kin-readout')).replace(/\s+/g, ' ');
  assert.ok(readout.includes(`radius${(L / (2 * Math.tan(phi))).toFixed(3)} m`), readout);
  const drawn = await page.evaluate(() => document.querySelector('#kin-canvas').drawn);
  close(drawn.frontIcr[1], L / Math.tan(phi), 'the front-wheel-only centre drawn on the rear axle line');
  close(drawn.frontIcr[0], -L / 2, 'its x: the rear axle');
  // when each mode is useful, the chosen one marked, with this robot's radii
  const uses = await page.$$eval('#kin-uses li', (lis) => lis.map((li) => ({ mode: li.dataset.mode, current: li.classList.contains('current'), text: li.textContent.replace(/\s+/g, ' ') })));
  assert.deepEqual(uses.map((u) => u.mode), ['ackermann', 'lateral', 'parallel', 'spin']);
  assert.deepEqual(uses.filter((u) => u.current).map((u) => u.mode), ['ackermann']);
  const num = (v) => String(Number(v.toFixed(3)));
  assert.ok(uses[0].text.includes(`R = L / (2·tan φmax) = ${num(L / (2 * Math.tan(phiMax)))} m`), uses[0].text);
  assert.ok(uses[0].text.includes(`front-steered car’s ${num(L / Math.tan(phiMax))} m`), uses[0].text);
  assert.ok(uses[1].text.includes(`R = W / (2·tan φmax) = ${num(W / (2 * Math.tan(phiMax)))} m`), uses[1].text);
  assert.match(uses[1].text, /sideways/);
  assert.match(uses[2].text, /heading fixed/);
  assert.ok(uses[3].text.includes(`${num(Math.hypot(L, W) / 2)} m per radian`), uses[3].text);
  assert.match(await page.textContent('#kin-uses .notation[data-symbol="kappa3"]'), /κ⁽³⁾ is parallel mode’s curvature/);
  await page.screenshot({ path: path.join(shotDir, 'teaching-tabs-kinematics-1366x768.png') });
  // lateral: W takes L's place, and a front-steered robot cannot do it at all
  await page.check('input[name=kin-mode][value=lateral]');
  await page.waitForSelector('#kin-compare [data-key="r_lateral"]');
  const lat = await values('#kin-compare');
  const phiLat = await page.evaluate(() => Number(document.querySelector('#kin-robot [data-key="phi"]').dataset.value));
  close(lat.r_lateral, W / (2 * Math.tan(Math.abs(phiLat))), 'R lateral = W / (2·tan φ)');
  assert.match(await page.textContent('#kin-compare'), /cannot drive sideways/);
  assert.deepEqual(await page.$$eval('#kin-uses li.current', (lis) => lis.map((li) => li.dataset.mode)), ['lateral']);
  await page.check('input[name=kin-mode][value=spin]');
  await page.waitForFunction(() => /cannot turn on the spot/.test(document.querySelector('#kin-compare').textContent));
  assert.equal(await page.textContent('#kin-phi-value'), '—', 'spin has no steering input');
  await page.check('input[name=kin-mode][value=ackermann]');
  await setSlider('#kin-phi', 12);
  // another wheelbase: L and both radii follow it
  await page.evaluate(() => window.quadsteerDemo.state.edit((d) => { d.robot.wheelbase = 0.6; }, 'param'));
  await page.waitForFunction(() => Number(document.querySelector('#kin-robot [data-key="L"]').dataset.value) === 0.6);
  const again = await values('#kin-compare'), phiNow = await page.evaluate(() => Number(document.querySelector('#kin-robot [data-key="phi"]').dataset.value));
  close(again.r_front, 0.6 / Math.tan(Math.abs(phiNow)), 'R front after the new wheelbase');
  close(again.r_4wis, 0.6 / (2 * Math.tan(Math.abs(phiNow))), 'R 4WIS after the new wheelbase');
  await page.click('[data-tab="plan"]');
});

test('Curves: the explorer starts with two different headings, said in numbers; “Same heading” lines them up', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await loadFresh(page, server.url, '#preset=env1-s1');
  await page.click('[data-tab="curves"]');
  await page.waitForSelector('#curve-table tr[data-mode="spin"]');
  const poses = await page.evaluate(() => document.querySelector('#curve-canvas').drawn.poses);
  assert.ok(Math.abs(Math.atan2(Math.sin(poses.to.theta - poses.from.theta), Math.cos(poses.to.theta - poses.from.theta))) > 10 * DEG,
    `the two starting headings differ: ${poses.from.theta} and ${poses.to.theta}`);
  const thetas = await page.$$eval('#curve-poses [data-pose]', (els) => els.map((e) => Number(e.dataset.theta)));
  assert.deepEqual(thetas, [poses.from.theta, poses.to.theta]);
  const line = await page.textContent('#curve-poses');
  assert.ok(line.includes(`θ = ${(poses.from.theta / DEG).toFixed(1)}°`) && line.includes(`θ = ${(poses.to.theta / DEG).toFixed(1)}°`), line);
  // with the headings apart parallel has no curve; every curve shown is the module's, with its cost
  const rows = await page.$$eval('#curve-table tbody tr', (trs) => trs.map((tr) => ({ mode: tr.dataset.mode, text: tr.textContent.replace(/\s+/g, ' ') })));
  const curves = qs.curve('all', [poses.from.x, poses.from.y, poses.from.theta], [poses.to.x, poses.to.y, poses.to.theta]);
  for (const c of curves) {
    const row = rows.find((r) => r.mode === c.mode);
    if (c.exists) assert.ok(row.text.includes(`${c.word}${c.length.toFixed(3)}${c.cost.toFixed(3)}`), `${c.mode}: ${row.text}`);
    else assert.match(row.text, /no curve/);
  }
  assert.match(rows.find((r) => r.mode === 'parallel').text, /no curve \(headings differ\)/);
  await page.screenshot({ path: path.join(shotDir, 'teaching-tabs-curves-1366x768.png') });
  await page.click('#curve-align');
  await page.waitForFunction(() => { const p = document.querySelector('#curve-canvas').drawn.poses; return p.from.theta === p.to.theta; });
  await page.waitForFunction(() => !/no curve/.test(document.querySelector('#curve-table tr[data-mode="parallel"]').textContent));
  await page.click('[data-tab="plan"]');
});

/** The end pose of a primitive, by the closed form of an arc of curvature 2·tan φ / base along the mode's axis. */
function arcEnd(mode, phi, d, ds, robot) {
  const base = mode === 'ackermann' ? robot.wheelbase : robot.track, frame = mode === 'ackermann' ? 0 : -Math.PI / 2;
  const k = 2 * Math.tan(phi) / base;
  if (Math.abs(k) < 1e-12) return [d * ds * Math.cos(frame), d * ds * Math.sin(frame), 0];
  const da = d * ds * k;
  return [(Math.sin(frame + da) - Math.sin(frame)) / k, -(Math.cos(frame + da) - Math.cos(frame)) / k, da];
}

test('Motion primitives: each step shows its cost — the planner’s g(n) with the scenario’s weights, as the module prices it', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await loadFresh(page, server.url, json(SCENARIO));
  const text = await shownText(), full = JSON.parse(qs.exportScenario(text)), robot = full.robot, pl = full.planner;
  await page.click('[data-tab="primitives"]');
  await page.waitForSelector('#prim-costs [data-cost]');
  const cost = await page.$$eval('#prim-costs [data-cost]', (els) => Object.fromEntries(els.map((e) => [e.dataset.cost, Number(e.dataset.value)])));
  const ds = robot.v_ref * robot.dt, phiMax = robot.max_steer_deg * DEG, n = pl.steer_samples;
  const phis = Array.from({ length: n }, (_, i) => -phiMax + (2 * phiMax * i) / (n - 1));
  // the closed form of one step from rest: Δs + C_reverse·𝟙[ackermann, d = −1] + C_steer·|φ|
  for (const mode of ['ackermann', 'lateral']) for (const d of [1, -1]) for (const phi of phis) {
    const key = `${mode}:${d > 0 ? '+1' : '-1'}:${phi}`;
    assert.ok(key in cost, `${key} is shown`);
    const expected = ds + (mode === 'ackermann' && d < 0 ? WEIGHTS.reverse_penalty : 0) + WEIGHTS.steer_penalty * Math.abs(phi);
    assert.ok(Math.abs(cost[key] - expected) < 1e-12, `${key}: ${cost[key]}, expected ${expected}`);
  }
  assert.ok(Math.abs(cost['parallel:rest'] - ds) < 1e-12, 'a parallel step from rest costs Δs');
  const turn = 2 * Math.PI / pl.parallel_directions;
  assert.ok(Math.abs(cost['parallel:turn'] - (ds + WEIGHTS.steer_change_penalty * turn)) < 1e-12, 'rolling, a turn of one direction pays C_steer-change·|Δψ|');
  const spinStep = pl.spin_step_deg * DEG, arc = Math.hypot(robot.wheelbase, robot.track) / 2;
  for (const s of [1, -1]) assert.ok(Math.abs(cost[`spin:${s}`] - spinStep * arc) < 1e-12, `spin ${s}: |Δθ|·√(L²+W²)/2`);
  // the module prices the same motions alike: a step at ±φmax or straight is the one Reeds–Shepp curve between its ends
  for (const mode of ['ackermann', 'lateral']) for (const d of [1, -1]) for (const phi of [-phiMax, 0, phiMax]) {
    const c = qs.curve(mode, [0, 0, 0], arcEnd(mode, phi, d, ds, robot), text);
    assert.ok(c.exists && Math.abs(c.length - ds) < 1e-9, `${mode} ${d} ${phi}: the module's curve is the step (${c.word}, ${c.length})`);
    const key = `${mode}:${d > 0 ? '+1' : '-1'}:${phis.find((p) => Math.abs(p - phi) < 1e-15)}`;
    assert.ok(Math.abs(c.cost - cost[key]) < 1e-9, `${key}: shown ${cost[key]}, the module's ${c.cost}`);
  }
  const par = qs.curve('parallel', [0, 0, 0], [ds * Math.cos(turn), ds * Math.sin(turn), 0], text);
  assert.ok(Math.abs(par.cost - cost['parallel:rest']) < 1e-9, `parallel: shown ${cost['parallel:rest']}, the module's ${par.cost}`);
  const spin = qs.curve('spin', [0, 0, 0], [0, 0, spinStep], text);
  assert.ok(Math.abs(spin.cost - cost['spin:1']) < 1e-9, `spin: shown ${cost['spin:1']}, the module's ${spin.cost}`);
  // the canvas captions say the range, and with two levels each mode's cheapest and dearest node
  let panels = await page.evaluate(() => document.querySelector('#prim-canvas').drawn.panels);
  const ack = panels.find((p) => p.mode === 'ackermann');
  assert.ok(Math.abs(ack.costs.min - ds) < 1e-12 && Math.abs(ack.costs.max - (ds + WEIGHTS.reverse_penalty + WEIGHTS.steer_penalty * phiMax)) < 1e-12, JSON.stringify(ack.costs));
  assert.ok(ack.caption.includes(`cost ${ds.toFixed(2)}–${(ds + WEIGHTS.reverse_penalty + WEIGHTS.steer_penalty * phiMax).toFixed(2)}`), ack.caption);
  await page.$eval('#prim-depth', (s) => { s.value = '2'; s.dispatchEvent(new Event('input')); });
  await page.waitForSelector('#prim-costs p[data-mode="ackermann"][data-g-max]');
  const g = await page.$eval('#prim-costs p[data-mode="ackermann"]', (p) => ({ min: Number(p.dataset.gMin), max: Number(p.dataset.gMax) }));
  // two steps, every pair by the closed form: the second pays C_steer-change·|Δφ| and C_direction-change·𝟙[d ≠ d_prev]
  const one = (d, phi) => ds + (d < 0 ? WEIGHTS.reverse_penalty : 0) + WEIGHTS.steer_penalty * Math.abs(phi);
  const pairs = [];
  for (const d1 of [1, -1]) for (const p1 of phis) for (const d2 of [1, -1]) for (const p2 of phis)
    pairs.push(one(d1, p1) + one(d2, p2) + WEIGHTS.steer_change_penalty * Math.abs(p2 - p1) + (d1 !== d2 ? WEIGHTS.direction_change_penalty : 0));
  const dearest = Math.max(...pairs);
  assert.ok(Math.abs(g.min - 2 * ds) < 1e-12, `cheapest two steps ${g.min}`);
  assert.ok(Math.abs(g.max - dearest) < 1e-12, `dearest two steps ${g.max}, expected ${dearest}`);
  // the formula with its notation explained beside it
  assert.match(await page.textContent('#prim-costs .eq'), /C_reverse·𝟙\[d = −1\]/);
  assert.match(await page.textContent('#prim-costs .notation[data-symbol="indicator"]'), /𝟙\[d = −1\] charges C_reverse only on a step driven in reverse/);
  await page.screenshot({ path: path.join(shotDir, 'teaching-tabs-primitives-1366x768.png') });
  await page.click('[data-tab="plan"]');
});

test('the paper’s notation is explained where it appears: (x, y, θ, m) and 𝟙[·] in the intro, κ⁽³⁾ there and in the Curves key', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await loadFresh(page, server.url, '#preset=env1-s1');
  await page.click('#btn-intro');
  await page.waitForFunction(() => document.querySelector('#intro-dialog').open);
  const intro = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#intro-dialog .notation')].map((n) => [n.dataset.symbol, n.textContent])));
  assert.match(intro.state, /^\(x, y, θ, m\) is one node of the search: the body centre’s position x, y \[m\], its heading θ, and the motion mode m/);
  assert.match(intro.indicator, /^𝟙\[·\] is 1 when the condition in the brackets holds and 0 when it does not/);
  assert.match(intro.kappa3, /κ⁽³⁾\(t\) = φ̇\(t\)\/v\(t\)/);
  assert.match(intro.kappa, /κ⁽¹⁾ ackermann, κ⁽²⁾ lateral, κ⁽³⁾ parallel/);
  // each note stands right after the text that uses its symbol
  const after = await page.evaluate(() => ({
    state: document.querySelector('#intro-dialog .notation[data-symbol="state"]').previousElementSibling.textContent.includes('(x, y, θ, m)') ||
      [...document.querySelectorAll('#intro-dialog .intro-top p')].some((p) => p.textContent.includes('(x, y, θ, m)')),
    kappa3: document.querySelector('#intro-dialog .intro-mode[data-mode="parallel"] .notation[data-symbol="kappa3"]') !== null,
  }));
  assert.deepEqual(after, { state: true, kappa3: true });
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('#intro-dialog').open);
  await page.click('[data-tab="curves"]');
  await page.waitForSelector('#curve-key .notation[data-symbol="kappa3"]');
  assert.match(await page.textContent('#curve-key .notation[data-symbol="kappa"]'), /κ⁽ᵐ⁾ is the sharpest curvature/);
  await page.click('[data-tab="plan"]');
});

test('the tabs at 1024×700, 1366×768 and 1920×1080: nothing overflows sideways, the new text is in its column', async () => {
  for (const [width, height] of [[1024, 700], [1366, 768], [1920, 1080]]) {
    await page.setViewportSize({ width, height });
    await loadFresh(page, server.url, '#preset=env1-s1');
    for (const [tab, sel] of [['kinematics', '#kin-compare [data-key="r_4wis"]'], ['curves', '#curve-poses [data-pose]'], ['primitives', '#prim-costs [data-cost]']]) {
      await page.click(`[data-tab="${tab}"]`);
      await page.waitForSelector(sel);
      if (tab === 'kinematics') await page.waitForSelector('#kin-readout td[data-wheel="0"]');
      const fit = await page.evaluate((s) => {
        const el = document.querySelector(s).closest('.side'), r = el.getBoundingClientRect();
        return { sideways: document.documentElement.scrollWidth - document.documentElement.clientWidth, inner: el.scrollWidth - el.clientWidth, x1: r.right };
      }, sel);
      assert.ok(fit.sideways <= 0, `${width}×${height} ${tab}: the page does not overflow sideways (${fit.sideways} px)`);
      assert.ok(fit.inner <= 0, `${width}×${height} ${tab}: its column does not overflow sideways (${fit.inner} px)`);
      assert.ok(fit.x1 <= width, `${width}×${height} ${tab}: the column is in the window`);
      await page.screenshot({ path: path.join(shotDir, `teaching-tabs-${tab}-${width}x${height}.png`) });
    }
    await page.click('[data-tab="plan"]');
  }
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
