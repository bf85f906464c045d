// What the page teaches without relying on colour or unexplained symbols (issue 28; docs/web.md, "Teaching layer"):
// the Curves tab marks each mode's curve with the map's cue (lateral ticks, parallel rails, spin ring) and names it
// in a label that covers neither the poses nor another label, with the same cue in the table's rows; and the "Why
// this path won" dialog explains every 𝟙[·] it shows, beside it (the card's sentence too).
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, loadFresh, openSuite, shotDir, waitForBothPlans } from './helpers.mjs';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
});

after(() => closeSuite({ server, browser }));

const MODES = ['ackermann', 'lateral', 'parallel', 'spin'];
const CUES = { ackermann: 'plain', lateral: 'ticks', parallel: 'rails', spin: 'ring' };
const RGB = { ackermann: [31, 119, 180], lateral: [214, 39, 40], parallel: [44, 160, 44], spin: [148, 103, 189] };
const meet = (a, b) => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;

/** The explorer's drawing once it shows the curves of the poses it says, with a label for each shown curve. */
const drawnCurves = async (count) => (await page.waitForFunction((n) => {
  const d = document.querySelector('#curve-canvas').drawn;
  return d && d.labels && d.labels.length === n && d;
}, count)).jsonValue();

/** Only `mode`'s curve ticked in the table (all of them: null). */
async function only(mode) {
  for (const m of MODES) await page.setChecked(`#curve-table input[data-mode="${m}"]`, mode === null || m === mode);
}

/**
 * Reads the canvas at screen points (CSS px): for each, whether the pixel is the mode's colour (within 50 per
 * channel) and whether it is near white (the rails' core).
 */
const pixels = (points, mode) => page.evaluate(([points, rgb]) => {
  const canvas = document.querySelector('#curve-canvas'), dpr = devicePixelRatio;
  const img = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  return points.map(([x, y]) => {
    const k = 4 * (Math.round(y * dpr - 0.5) * canvas.width + Math.round(x * dpr - 0.5));
    const px = [img[k], img[k + 1], img[k + 2]];
    return { colour: rgb.every((v, j) => Math.abs(px[j] - v) < 50), white: px.every((v) => v > 215) };
  });
}, [points, RGB[mode]]);

/** The distance from point p to the segment a–b. */
function toSegment([px, py], [ax, ay], [bx, by]) {
  const dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  const t = l2 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2)) : 0;
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

/** Points every `step` px along a screen polyline from `first` on: [{x, y, ux, uy}]. */
function along(pts, first, step) {
  const out = [];
  let next = first, run = 0;
  for (let k = 1; k < pts.length; k++) {
    const [ax, ay] = pts[k - 1], [bx, by] = pts[k], d = Math.hypot(bx - ax, by - ay);
    if (d < 1e-9) continue;
    while (next <= run + d) {
      const f = (next - run) / d;
      out.push({ x: ax + (bx - ax) * f, y: ay + (by - ay) * f, ux: (bx - ax) / d, uy: (by - ay) / d });
      next += step;
    }
    run += d;
  }
  return out;
}

test('Curves: each curve carries its mode’s cue and its name, the labels clear of the poses and of each other; the table shows the cues', async () => {
  for (const [width, height] of [[1024, 700], [1366, 768], [1920, 1080]]) {
    await page.setViewportSize({ width, height });
    await loadFresh(page, server.url, '#preset=env1-s1');
    await page.click('[data-tab="curves"]');
    await page.waitForSelector('#curve-table tr[data-mode="spin"]');
    await page.click('#curve-align'); // ackermann, lateral and parallel connect the poses
    await page.waitForFunction(() => !/no curve/.test(document.querySelector('#curve-table tr[data-mode="parallel"]').textContent));
    const d = await drawnCurves(3);
    const { from, to } = d.poses;
    const curves = qs.curve('all', [from.x, from.y, from.theta], [to.x, to.y, to.theta]).filter((c) => c.exists);
    assert.deepEqual(curves.map((c) => c.mode), ['ackermann', 'lateral', 'parallel']);
    const canvas = await page.$eval('#curve-canvas', (c) => ({ width: c.getBoundingClientRect().width, height: c.getBoundingClientRect().height }));
    for (const c of curves) {
      const label = d.labels.find((l) => l.mode === c.mode);
      assert.ok(label, `${width}×${height}: the ${c.mode} curve is named`);
      assert.equal(label.text, c.mode);
      assert.ok(label.free, `${width}×${height}: the ${c.mode} label found a free place`);
      const b = label.box;
      assert.ok(b.x0 >= 0 && b.y0 >= 0 && b.x1 <= canvas.width && b.y1 <= canvas.height, `${width}×${height}: the ${c.mode} label is on the canvas`);
      for (const [name, box] of Object.entries(d.poseBoxes)) assert.ok(!meet(b, box), `${width}×${height}: the ${c.mode} label covers the ${name} pose`);
      assert.ok(!meet(b, d.hintBox), `${width}×${height}: the ${c.mode} label covers the hint`);
      for (const o of d.labels) if (o !== label) assert.ok(!meet(b, o.box), `${width}×${height}: the ${c.mode} and ${o.mode} labels collide`);
      // the label names a point on its own curve
      const runs = d.runs.filter((r) => r.mode === c.mode);
      assert.ok(runs.every((r) => r.cue === CUES[c.mode]), `${c.mode}'s runs carry the ${CUES[c.mode]} cue`);
      const nearest = Math.min(...runs.flatMap((r) => r.points.slice(1).map((b, k) => toSegment(label.anchor, r.points[k], b))));
      assert.ok(nearest < 3, `${width}×${height}: the ${c.mode} label points at its curve (${nearest.toFixed(1)} px off)`);
    }
    assert.ok(d.cues.lateral >= 10, `lateral's ticks drawn: ${d.cues.lateral}`);
    assert.ok(d.cues.parallel >= 1, `parallel's runs drawn with rails: ${d.cues.parallel}`);
    assert.equal(d.cues.ackermann, undefined, 'ackermann is a plain line');
    await page.screenshot({ path: path.join(shotDir, `teaching-cues-curves-${width}x${height}.png`) });
  }

  // the table's rows and the key show each mode's cue as the curves do (the legend's sample, in its colour)
  const samples = await page.evaluate((rgb) => [...document.querySelectorAll('#curve-table tr[data-mode] canvas.cue-sample, #curve-key li[data-mode] canvas.cue-sample')].map((c) => {
    const img = c.getContext('2d').getImageData(0, 0, c.width, c.height).data, want = rgb[c.dataset.mode];
    let n = 0;
    for (let k = 0; k < img.length; k += 4) if (img[k + 3] > 200 && want.every((v, j) => Math.abs(img[k + j] - v) < 40)) n++;
    return { where: c.closest('table') ? 'table' : 'key', mode: c.dataset.mode, row: c.closest('[data-mode]').dataset.mode, cue: c.dataset.cue, painted: n };
  }), RGB);
  for (const where of ['table', 'key']) {
    assert.deepEqual(samples.filter((s) => s.where === where).map((s) => [s.row, s.mode, s.cue]), MODES.map((m) => [m, m, CUES[m]]), `the ${where}'s cue samples`);
  }
  for (const s of samples) assert.ok(s.painted > 10, `the ${s.where}'s ${s.mode} sample is drawn in its colour (${s.painted} px)`);

  // on the canvas, one mode at a time: lateral's ticks stand across its line every 16 px, parallel's line has a
  // white core between two rails of its colour
  const clearOf = (p, d) => [...Object.values(d.poseBoxes), ...d.labels.map((l) => l.box)]
    .every((b) => p.x < b.x0 - 6 || p.x > b.x1 + 6 || p.y < b.y0 - 6 || p.y > b.y1 + 6);
  await only('lateral');
  let d = await drawnCurves(1);
  const lateral = d.runs.filter((r) => r.mode === 'lateral').flatMap((r) => along(r.points, 8, 16).filter((p) => clearOf(p, d)));
  assert.ok(lateral.length >= 8, `lateral has ticks away from the poses: ${lateral.length}`);
  const across = (pts, off) => pts.flatMap((p) => [[p.x - p.uy * off, p.y + p.ux * off], [p.x + p.uy * off, p.y - p.ux * off]]);
  const ticks = await pixels(across(lateral, 3.5), 'lateral');
  const between = await pixels(across(lateral.map((p) => ({ ...p, x: p.x + p.ux * 8, y: p.y + p.uy * 8 })), 3.5), 'lateral');
  const share = (px) => px.filter((p) => p.colour).length / px.length;
  assert.ok(share(ticks) > 0.8, `lateral: its colour 3.5 px beside the line where the ticks are (${(share(ticks) * 100).toFixed(0)} %)`);
  assert.ok(share(between) < 0.25, `lateral: not between the ticks (${(share(between) * 100).toFixed(0)} %): ticks, not a wider line`);
  await only('parallel');
  d = await drawnCurves(1);
  const parallel = d.runs.filter((r) => r.mode === 'parallel').flatMap((r) => along(r.points, 10, 10).filter((p) => clearOf(p, d)));
  assert.ok(parallel.length >= 8, `parallel has stretches away from the poses: ${parallel.length}`);
  const core = await pixels(parallel.map((p) => [p.x, p.y]), 'parallel');
  const rails = await pixels(across(parallel, 1.7), 'parallel');
  assert.ok(core.filter((p) => p.white).length / core.length > 0.8, 'parallel: a white core along the line');
  assert.ok(share(rails) > 0.8, `parallel: rails of its colour on both sides (${(share(rails) * 100).toFixed(0)} %)`);
  await only(null);

  // the goal robot dragged onto the start snaps there: spin turns in place (the headings 90° apart, as the explorer
  // starts), named beside its dashed ring, the label clear of both robots
  await page.setViewportSize({ width: 1366, height: 768 });
  await loadFresh(page, server.url, '#preset=env1-s1');
  await page.click('[data-tab="curves"]');
  d = await drawnCurves(2);
  const box = await page.$eval('#curve-canvas', (c) => { const r = c.getBoundingClientRect(); return { x: r.left, y: r.top }; });
  const canvasSize = await page.$eval('#curve-canvas', (c) => ({ width: c.getBoundingClientRect().width, height: c.getBoundingClientRect().height }));
  // the explorer's view: [-0.5, 7] × [-0.5, 4.5] m fitted with a 12 px margin
  const screenOf = (p) => {
    const W = canvasSize.width - 24, H = canvasSize.height - 24, s = Math.min(W / 7.5, H / 5);
    return [box.x + 12 + (W - 7.5 * s) / 2 + (p.x + 0.5) * s, box.y + 12 + (H + 5 * s) / 2 - (p.y + 0.5) * s];
  };
  await page.mouse.move(...screenOf(d.poses.to));
  await page.mouse.down();
  await page.mouse.move(...screenOf(d.poses.from), { steps: 6 });
  await page.mouse.up();
  await page.waitForFunction(() => !/no curve/.test(document.querySelector('#curve-table tr[data-mode="spin"]').textContent));
  d = await (await page.waitForFunction(() => {
    const dr = document.querySelector('#curve-canvas').drawn;
    return dr && dr.labels.some((l) => l.mode === 'spin') && dr;
  })).jsonValue();
  assert.deepEqual([d.poses.to.x, d.poses.to.y], [d.poses.from.x, d.poses.from.y], 'the goal robot snapped onto the start');
  assert.ok(d.cues.spin >= 1, 'spin has its ring');
  // the robots on one another hide the short ackermann and lateral curves: their labels stand further off, all clear
  assert.deepEqual(d.labels.map((l) => l.mode), ['ackermann', 'lateral', 'spin']);
  for (const l of d.labels) {
    assert.ok(l.free, `the ${l.mode} label found a free place`);
    for (const [name, b] of Object.entries(d.poseBoxes)) assert.ok(!meet(l.box, b), `the ${l.mode} label covers the ${name} pose`);
    for (const o of d.labels) if (o !== l) assert.ok(!meet(l.box, o.box), `the ${l.mode} and ${o.mode} labels collide`);
  }
  const [cx, cy] = await page.evaluate(() => document.querySelector('#curve-canvas').drawn.runs.find((r) => r.mode === 'spin').points[0]);
  const ring = await pixels(Array.from({ length: 36 }, (_, i) => [cx + 7 * Math.cos((i * Math.PI) / 18), cy + 7 * Math.sin((i * Math.PI) / 18)]), 'spin');
  assert.ok(share(ring) > 0.3 && share(ring) < 0.95, `spin: a dashed ring of its colour 7 px round where it turns (${(share(ring) * 100).toFixed(0)} %)`);
  await page.screenshot({ path: path.join(shotDir, 'teaching-cues-curves-spin.png') });
  await page.click('[data-tab="plan"]');
});

/**
 * Every 𝟙[…] the dialog (or the card's sentence) shows: its expression, the text around it (the cell, paragraph or
 * tooltip it stands in, and the note right after it) — which must explain that very expression.
 */
const indicatorsShown = (root) => page.evaluate((sel) => {
  const el = document.querySelector(sel), out = [];
  const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const host = n.parentElement;
    if (!host.checkVisibility() || !n.textContent.includes('𝟙[')) continue;
    const block = host.closest('td, p, li') || host;
    const nearby = block.textContent + ' ' + (block.nextElementSibling && block.nextElementSibling.checkVisibility() ? block.nextElementSibling.textContent : '');
    for (const m of n.textContent.matchAll(/𝟙\[[^\]]*\]/g)) out.push({ expr: m[0], where: `${block.tagName.toLowerCase()}.${block.className}`, nearby });
  }
  for (const t of el.querySelectorAll('[title]')) {
    if (!t.checkVisibility()) continue;
    for (const m of t.title.matchAll(/𝟙\[[^\]]*\]/g)) out.push({ expr: m[0], where: `title of ${t.tagName.toLowerCase()}`, nearby: t.title });
  }
  return out;
}, root);

const explains = (text, expr) => {
  const e = expr.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  return new RegExp(`${e} is 1 (on|where) .*?, 0 otherwise|${e} charges C_[a-z-]+ only (on|where) |^𝟙\\[·\\] is 1 when the condition in the brackets holds and 0 when it does not`).test(text);
};

test('Why this path won: every 𝟙[·] in the dialog, and in the card’s sentence, is explained beside it', async () => {
  // C_reverse = 4: the baseline's reversing becomes the biggest saving, named with its term in the sentence
  await page.setViewportSize({ width: 1366, height: 768 });
  await loadFresh(page, server.url, '#preset=env1-s1');
  const g0 = await page.evaluate(() => window.quadsteerDemo.gen);
  await page.evaluate(() => window.quadsteerDemo.state.edit((d) => { d.planner.reverse_penalty = 4; }, 'param'));
  await waitForBothPlans(page, g0, { whyShown: true, ofStateShown: true });
  const card = await page.textContent('#why-won');
  assert.ok(card.includes('of reversing (C_reverse·𝟙[d = −1]'), `the sentence names reversing's term first: ${card}`);
  for (const o of await indicatorsShown('#why-won')) assert.ok(explains(o.nearby, o.expr), `the card: ${o.expr} unexplained in "${o.nearby}"`);
  await page.click('#btn-why');
  await page.waitForFunction(() => document.querySelector('#why-dialog').open && document.querySelector('#why-dialog .terms-table'));
  const shown = await indicatorsShown('#why-dialog');
  const exprs = [...new Set(shown.map((o) => o.expr))].sort();
  assert.deepEqual(exprs, ['𝟙[d = −1]', '𝟙[d ≠ d_prev]', '𝟙[m ≠ m_prev]', '𝟙[·]'].sort(), 'the dialog shows the three indicators of g(n) and the note on 𝟙[·]');
  assert.ok(shown.some((o) => o.where.startsWith('td.formula')) && shown.some((o) => o.where.startsWith('p.hint')) &&
    shown.some((o) => o.where.startsWith('p.why-sentence')) && shown.some((o) => o.where.startsWith('title')), JSON.stringify(shown.map((o) => o.where)));
  for (const o of shown) assert.ok(explains(o.nearby, o.expr), `${o.where}: ${o.expr} is not explained beside it ("${o.nearby.slice(0, 200)}")`);
  // the plain words themselves, as the intro's note has them
  const terms = await page.$$eval('#why-dialog .terms-table tr[data-term]', (trs) => Object.fromEntries(trs.map((tr) => [tr.dataset.term, (tr.querySelector('.sym-note') || {}).textContent || ''])));
  assert.equal(terms.reverse, '𝟙[d = −1] is 1 on a step driven in reverse (d = −1; d = +1 is forward), 0 otherwise');
  assert.match(terms.direction_change, /^𝟙\[d ≠ d_prev\] is 1 where the direction d flips from the step before \(a cusp\), 0 otherwise$/);
  assert.match(terms.switch, /^𝟙\[m ≠ m_prev\] is 1 where the mode m changes from the step before \(a mode switch\), 0 otherwise$/);
  assert.match(terms.steer, /^φ is the step’s steering angle/);
  assert.match(terms.steer_change, /^Δφ is how far φ changed/);
  assert.match(await page.textContent('#why-dialog .notation[data-symbol="indicator"]'), /^𝟙\[·\] is 1 when the condition in the brackets holds and 0 when it does not/);
  await page.screenshot({ path: path.join(shotDir, 'teaching-cues-why-1366x768.png') });
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('#why-dialog').open);
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
