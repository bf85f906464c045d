// The map's drawing (docs/web.md, "The map's margins, readout and highlight"): the title, legend and scale bar stand
// in the band above the map and cover none of what it shows (obstacle cells, poses, their labels, axis labels), at
// the window sizes people use; zoomed in, the axis labels stay distinct and whole; side by side the titles and the
// legends are whole; each mode has a cue besides its colour; the readout under the pointer is the nearest sample's;
// a highlight event lights the path's segments. Every wait is on a condition, never on a fixed time.
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, mapPoint, openSuite, shotDir } from './helpers.mjs';
import { freshPage } from './layout-helpers.mjs';

let server, browser, page;

before(async () => {
  ({ server, browser, page } = await openSuite({ withModule: false }));
});

after(() => closeSuite({ server, browser }));

const SIZES = [[1024, 700], [1366, 768], [1920, 1080]];
const meets = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) + 0.01 && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0) + 0.01;
const inside = (b, w, h) => b.x0 >= -0.01 && b.y0 >= -0.01 && b.x1 <= w + 0.01 && b.y1 <= h + 0.01;

/** views[which].drawn once its scene is drawn at the canvas's present size. */
const drawnAt = (which = 'main') => page.waitForFunction((which) => {
  const v = window.quadsteerDemo.views[which];
  const r = v.canvas.getBoundingClientRect();
  return v.drawn && !v.sceneDirty && !v.frameQueued && Math.abs(v.vp.width - Math.round(r.width)) < 1 && Math.abs(v.vp.height - Math.round(r.height)) < 1 &&
    { ...v.drawn, canvas: { width: v.vp.width, height: v.vp.height } };
}, which).then((h) => h.jsonValue());

/**
 * What the map shows that nothing may cover, in screen px: every obstacle's box (drawn shapes, and each occupied
 * raster cell), the start and goal footprints (a square round each of the robot's reach) and their heading arrows.
 */
const contentBoxes = (which = 'main') => page.evaluate((which) => {
  const app = window.quadsteerDemo, v = app.views[which], vp = v.vp, doc = app.state.doc, m = doc.map;
  const box = (x0, y0, x1, y1, what) => {
    const [a, b] = vp.toScreen(x0, y1), [c, d] = vp.toScreen(x1, y0);
    return { x0: a, y0: b, x1: c, y1: d, what };
  };
  const out = [];
  for (const o of m.obstacles || []) {
    if (o.type === 'rect') out.push(box(o.x, o.y, o.x + o.w, o.y + o.h, 'rect'));
    else if (o.type === 'circle') out.push(box(o.x - o.r, o.y - o.r, o.x + o.r, o.y + o.r, 'circle'));
    else if (o.type === 'polygon') {
      const xs = o.points.map((p) => p[0]), ys = o.points.map((p) => p[1]);
      out.push(box(Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys), 'polygon'));
    }
  }
  const cells = app.state.cells;
  if (cells) {
    const res = m.resolution, [ox, oy] = m.origin || [0, 0], cols = Math.round(m.width / res), rows = Math.round(m.height / res);
    for (let r = 0; r < rows; r++) for (let c = 0; c < cols; c++) if (cells[r * cols + c]) out.push(box(ox + c * res, oy + r * res, ox + (c + 1) * res, oy + (r + 1) * res, 'cell'));
  }
  const robot = { length: 1, width: 0.62, ...(doc.robot || {}) }, reach = Math.hypot(robot.length, robot.width) / 2;
  for (const name of ['start', 'goal']) {
    const p = doc[name];
    out.push(box(p.x - reach, p.y - reach, p.x + reach, p.y + reach, name));
  }
  return out;
}, which);

/** The band's boxes of the last drawing: title, legend, scale bar. */
const bandBoxes = (d) => [['legend', d.legend], ['scale bar', d.scaleBar], ['title', d.title]].filter(([, b]) => b);

test('title, legend and scale bar cover no obstacle, pose or label, and stand inside the canvas, at 1024×700, 1366×768 and 1920×1080', async () => {
  for (const preset of ['demo-sideways', 'env2-s3', 'demo-corridor']) {
    await page.setViewportSize({ width: SIZES[0][0], height: SIZES[0][1] });
    await freshPage(page, server, `#preset=${preset}`);
    for (const [width, height] of SIZES) {
      await page.setViewportSize({ width, height });
      const d = await drawnAt();
      const { width: W, height: H } = d.canvas;
      const content = await contentBoxes();
      const labels = [...d.labels.map((l) => ({ ...l, what: `${l.name} label` })), ...d.axisLabels.x.map((l) => ({ ...l, what: `x label ${l.text}` })),
        ...d.axisLabels.y.map((l) => ({ ...l, what: `y label ${l.text}` }))];
      const where = `${preset} at ${width}×${height}`;
      for (const [name, b] of bandBoxes(d)) {
        assert.ok(inside(b, W, H), `${where}: the ${name} ${JSON.stringify(b)} is inside the ${W}×${H} canvas`);
        for (const c of [...content, ...labels]) assert.ok(!meets(b, c), `${where}: the ${name} ${JSON.stringify(b)} covers the ${c.what} ${JSON.stringify(c)}`);
        const map = await page.evaluate(() => {
          const { views, state } = window.quadsteerDemo, vp = views.main.vp, m = state.doc.map, [ox, oy] = m.origin || [0, 0];
          const [x0, y0] = vp.toScreen(ox, oy + m.height), [x1, y1] = vp.toScreen(ox + m.width, oy);
          return { x0, y0, x1, y1 };
        });
        assert.ok(!meets(b, map), `${where}: the ${name} ${JSON.stringify(b)} is off the map ${JSON.stringify(map)}`);
        assert.ok(!meets(b, d.area), `${where}: the ${name} is outside the map's drawing area`);
      }
      assert.ok(d.legend && d.scaleBar, `${where}: the legend and the scale bar are drawn`);
      // row by row: the legend's rows are what is drawn (their union spans a row the scale bar shares)
      for (const r of d.legend.rows) assert.ok(!meets(r, d.scaleBar), `${where}: legend row ${JSON.stringify(r)} and scale bar ${JSON.stringify(d.scaleBar)} apart`);
      // the pose labels stand in the drawing area, clear of the axis labels
      for (const l of d.labels) {
        assert.ok(l.x0 >= d.area.x0 && l.y0 >= d.area.y0 && l.x1 <= d.area.x1 && l.y1 <= d.area.y1, `${where}: the ${l.name} label ${JSON.stringify(l)} is in the drawing area ${JSON.stringify(d.area)}`);
        for (const a of [...d.axisLabels.x, ...d.axisLabels.y]) assert.ok(!meets(l, a), `${where}: the ${l.name} label covers the axis label ${a.text}`);
      }
      const clip = await page.$eval('#map', (c) => { const r = c.getBoundingClientRect(); return { x: r.x, y: r.y, width: r.width, height: r.height }; });
      await page.screenshot({ path: path.join(shotDir, `map-drawing-${preset}-${width}x${height}.png`), clip });
    }
  }
});

test('zoomed in, the axis labels have the decimals to be distinct, each at its value, and none is cut at the canvas edge', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await freshPage(page, server, '#preset=env2-s3');
  await drawnAt();
  const steps = [];
  for (let i = 0; i < 8; i++) {
    // zoom at a point near the map's top left corner (y ≈ 13 m there), so that the y labels are two-digit metres
    const at = await mapPoint(page, 1.2, 11.6);
    const scale = await page.evaluate(() => window.quadsteerDemo.views.main.vp.scale);
    await page.mouse.move(at.x, at.y);
    await page.mouse.wheel(0, -500);
    await page.waitForFunction((n) => window.quadsteerDemo.views.main.vp.scale > n, scale * 1.5);
    const d = await drawnAt();
    const vp = await page.evaluate(() => { const v = window.quadsteerDemo.views.main.vp; return { scale: v.scale, ox: v.ox, oy: v.oy }; });
    for (const axis of ['x', 'y']) {
      const ls = d.axisLabels[axis];
      assert.ok(ls.length >= 2, `zoom ${i}: ${ls.length} ${axis} labels`);
      const texts = ls.map((l) => l.text);
      assert.equal(new Set(texts).size, texts.length, `zoom ${i}, step ${d.axisLabels.step}: the ${axis} labels are distinct: ${texts.join(', ')}`);
      for (const l of ls) {
        // where it stands (the x label's centre, the y label's middle) is the value it reads
        const at = axis === 'x' ? ((l.x0 + l.x1) / 2 - vp.ox) / vp.scale : (vp.oy - (l.y0 + l.y1) / 2) / vp.scale;
        assert.ok(Math.abs(Number(l.text) - at) < 0.5 / vp.scale + 1e-9, `zoom ${i}: the ${axis} label ${l.text} stands at ${at}`);
        assert.ok(inside(l, d.canvas.width, d.canvas.height), `zoom ${i}: the ${axis} label ${l.text} ${JSON.stringify(l)} is whole on the canvas`);
        if (d.band) assert.ok(l.y0 >= d.band.y1, `the ${axis} label ${l.text} is below the band`);
      }
      for (const [name, b] of bandBoxes(d)) for (const l of ls) assert.ok(!meets(b, l), `the ${name} covers the label ${l.text}`);
    }
    steps.push(d.axisLabels.step);
    if (d.axisLabels.step <= 0.05 + 1e-12) break;
  }
  assert.ok(steps.at(-1) <= 0.05 + 1e-12, `zoomed in to a label step of ${steps.at(-1)} m (${steps.join(', ')})`);
  await page.screenshot({ path: path.join(shotDir, 'map-drawing-zoomed.png'), clip: await page.$eval('#map', (c) => c.getBoundingClientRect().toJSON()) });
});

test('side by side, both titles and both legends are whole at 1024×700, 1366×768 and 1920×1080', async () => {
  await page.setViewportSize({ width: 1024, height: 700 });
  await freshPage(page, server, '#preset=env2-s3&compare=side');
  for (const [width, height] of SIZES) {
    await page.setViewportSize({ width, height });
    const [main, base] = [await drawnAt('main'), await drawnAt('base')];
    const want = await page.evaluate(() => {
      const { plans } = window.quadsteerDemo;
      const t = (label, r) => `${label} · ${r.metrics.length.toFixed(2)} m · cost ${r.metrics.cost.toFixed(2)} · ${r.metrics.switches} switch${r.metrics.switches === 1 ? '' : 'es'}`;
      return { main: t('Multi-modal', plans.multi.result), base: t('Hybrid A* (baseline)', plans.baseline.result), modes: window.quadsteerDemo.state.modes };
    });
    for (const [which, d, legend] of [['main', main, [...want.modes, 'reverse']], ['base', base, ['ackermann', 'reverse']]]) {
      const where = `${which} at ${width}×${height}`;
      assert.equal(d.title.lines.join(' · '), want[which], `${where}: the title is whole (${JSON.stringify(d.title.lines)})`);
      assert.ok(d.title.lines.every((l) => !l.includes('…')), `${where}: no line is cut`);
      assert.deepEqual(d.legend.items.map((i) => i.text), legend, `${where}: every legend item`);
      for (const b of [...d.title.rows, ...d.legend.items, d.scaleBar]) assert.ok(inside(b, d.canvas.width, d.canvas.height), `${where}: ${b.text || 'scale bar'} ${JSON.stringify(b)} inside the ${d.canvas.width} px canvas`);
      for (const r of d.title.rows) for (const i of d.legend.items) assert.ok(!meets(r, i), `${where}: the title and the legend apart`);
      for (const [name, b] of bandBoxes(d)) assert.ok(!meets(b, d.map), `${where}: the ${name} is off the map`);
    }
    const clip = await page.$eval('.map-row', (c) => c.getBoundingClientRect().toJSON());
    await page.screenshot({ path: path.join(shotDir, `map-drawing-side-${width}x${height}.png`), clip });
  }
});

test('each mode has a cue besides its colour, on the path and in the legend: lateral ticks, parallel rails', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await freshPage(page, server, '#preset=env2-s3');
  const d = await drawnAt();
  const multi = d.paths.find((p) => p.planner === 'multi' && p.role === 'path'), base = d.paths.find((p) => p.planner === 'baseline');
  const modes = await page.evaluate(() => window.quadsteerDemo.plans.multi.result.segments.map((s) => s.mode));
  assert.ok(modes.includes('lateral') && modes.includes('parallel'), `env2-s3 drives lateral and parallel (${modes})`);
  assert.ok(multi.cues.lateral >= 3, `lateral ticks along the path (${JSON.stringify(multi.cues)})`);
  assert.equal(multi.cues.parallel, modes.filter((m) => m === 'parallel').length, `parallel drawn with rails (${JSON.stringify(multi.cues)})`);
  assert.equal(multi.cues.ackermann, undefined, 'ackermann is the plain line');
  assert.deepEqual(base.cues, {}, 'the grey baseline has no cues');
  const cues = await page.evaluate(async () => (await import('./js/config.js')).MODE_CUES);
  assert.deepEqual(cues, { ackermann: 'plain', lateral: 'ticks', parallel: 'rails', spin: 'ring' });
  // the rails show: along the parallel segment, white pixels at the line's centre, green beside them
  const px = await page.evaluate(() => {
    const app = window.quadsteerDemo, v = app.views.main, dpr = v.vp.dpr, ctx = v.layer.getContext('2d');
    const smp = app.plans.multi.result.trajectory.samples.filter((s) => s.mode === 'parallel' && s.phase === 'drive');
    let white = 0, n = 0;
    for (const s of smp.filter((_, i) => i % 5 === 2)) {
      const [x, y] = v.vp.toScreen(s.x, s.y);
      if (x < v.area.x0 + 5 || y < v.area.y0 + 5) continue;
      // the brightest pixel within a pixel of the centre (the core is antialiased)
      const d = ctx.getImageData(Math.round(x * dpr) - 1, Math.round(y * dpr) - 1, 3, 3).data;
      let best = 0;
      for (let k = 0; k < d.length; k += 4) best = Math.max(best, Math.min(d[k], d[k + 1], d[k + 2]));
      n++;
      if (best > 215) white++;
    }
    return { white, n };
  });
  assert.ok(px.n >= 10 && px.white / px.n > 0.6, `the parallel line's core is white (${px.white} of ${px.n} samples)`);
});

test('hovering the path shows the nearest sample’s mode, wheel angles, s and cost so far; start and goal still drag', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await freshPage(page, server, '#preset=env2-s3');
  await drawnAt();
  // a sample in the middle of the lateral segment, away from the start and the goal
  const target = await page.evaluate(() => {
    const r = window.quadsteerDemo.plans.multi.result, smp = r.trajectory.samples;
    const lateral = smp.map((s, i) => [s, i]).filter(([s]) => s.mode === 'lateral' && s.phase === 'drive');
    const [s, i] = lateral[Math.floor(lateral.length / 2)];
    return { i, x: s.x, y: s.y };
  });
  const p = await mapPoint(page, target.x, target.y);
  await page.mouse.move(p.x + 20, p.y - 40);
  await page.mouse.move(p.x + 2, p.y + 1, { steps: 3 });
  const shown = await page.waitForFunction(() => window.quadsteerDemo.views.main.readout).then((h) => h.jsonValue());
  const check = await page.evaluate((shown) => {
    const app = window.quadsteerDemo, r = app.plans.multi.result, smp = r.trajectory.samples[shown.index];
    const [sx, sy] = app.views.main.vp.toScreen(smp.x, smp.y);
    const before = r.segments.slice(0, shown.values.segment).reduce((a, s) => a + s.cost, 0);
    return { mode: smp.mode, s: smp.s, wheels: smp.wheels.map((w) => ((w.angle * 180) / Math.PI).toFixed(1).replace(/^-(0\.0)$/, '$1')), sx, sy, before,
      segCost: r.segments[shown.values.segment].cost, segMode: r.segments[shown.values.segment].mode, samples: r.trajectory.samples.length };
  }, shown);
  assert.equal(shown.source, 'pointer');
  assert.equal(shown.pathSource, 'trajectory');
  assert.ok(Math.abs(shown.index - target.i) <= 3, `the sample under the pointer (${shown.index}, aimed at ${target.i})`);
  const c = await page.$eval('#map', (el) => el.getBoundingClientRect().toJSON());
  assert.ok(Math.hypot(check.sx + c.left - (p.x + 2), check.sy + c.top - (p.y + 1)) <= 8 + 1e-6, 'the sample read is within 8 px of the pointer');
  assert.ok(Math.abs(shown.x - check.sx) < 1e-6 && Math.abs(shown.y - check.sy) < 1e-6, 'the ring is at the sample');
  assert.equal(shown.values.mode, check.mode);
  assert.equal(check.segMode, check.mode, 'the segment named is of the sample’s mode');
  assert.match(shown.lines[0], new RegExp(`^${check.mode} · segment ${shown.values.segment + 1} of \\d+$`));
  assert.equal(shown.lines[1], ['FL', 'FR', 'RL', 'RR'].map((n, i) => `${n} ${check.wheels[i]}°`).join('  '), 'the four wheel angles are the sample’s');
  assert.equal(shown.lines[2], `s = ${check.s.toFixed(2)} m · cost so far ${shown.values.cost.toFixed(2)}`);
  assert.ok(shown.values.cost > check.before + 1e-9 && shown.values.cost < check.before + check.segCost - 1e-9,
    `the cost so far ${shown.values.cost} is within its segment's span (${check.before} … ${check.before + check.segCost})`);
  assert.ok(shown.box.x0 >= 0 && shown.box.x1 <= 1366 && shown.box.y0 >= 0, 'the readout is on the canvas');
  await page.screenshot({ path: path.join(shotDir, 'map-drawing-readout.png'), clip: await page.$eval('#map', (c) => c.getBoundingClientRect().toJSON()) });

  // over the goal: no readout (it is the goal's), and the goal drags as before
  const goal = await page.evaluate(() => ({ ...window.quadsteerDemo.state.doc.goal }));
  const g = await mapPoint(page, goal.x, goal.y);
  await page.mouse.move(g.x, g.y, { steps: 3 });
  await page.waitForFunction(() => window.quadsteerDemo.views.main.readout === null);
  await page.mouse.down();
  const to = await mapPoint(page, goal.x - 0.5, goal.y);
  await page.mouse.move(to.x, to.y, { steps: 5 });
  assert.equal(await page.evaluate(() => window.quadsteerDemo.views.main.readout), null, 'no readout while dragging');
  await page.mouse.up();
  const moved = await page.evaluate(() => window.quadsteerDemo.state.doc.goal);
  assert.ok(Math.abs(moved.x - (goal.x - 0.5)) < 0.02 && Math.abs(moved.y - goal.y) < 0.02, `the goal was dragged to (${moved.x}, ${moved.y})`);
});

test('from the keyboard, the focused map shows the readout where the robot is, and follows ←/→', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await freshPage(page, server, '#preset=env1-s1');
  await drawnAt();
  await page.mouse.move(1, 1);
  await page.keyboard.press('Shift'); // a key first: the focus that follows shows as keyboard focus
  await page.evaluate(() => { window.quadsteerDemo.player.pause(); document.querySelector('#map').focus(); });
  await page.keyboard.press('Home');
  // Home puts the robot, and so the readout, at the path's first sample (a readout drawn before, at the time the
  // animation had reached, is not the one to start from: it can be the path's last sample)
  const first = await page.waitForFunction(() => {
    const d = window.quadsteerDemo, r = d.views.main.readout;
    return d.player.t === 0 && r && r.source === 'keyboard' && r.index === 0 && r;
  }).then((h) => h.jsonValue());
  // 1 s forward per press; pressed again while the readout has not moved on (an answer arriving meanwhile, the
  // baseline's, may restart the animation at 0 on a loaded machine)
  let later = null;
  for (let tries = 0; tries < 8 && !later; tries++) {
    await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('Shift+ArrowRight');
    later = await page.waitForFunction((i) => { const r = window.quadsteerDemo.views.main.readout; return r && r.index > i && r; }, first.index, { timeout: 5000 })
      .then((h) => h.jsonValue(), () => null);
  }
  if (!later) {
    const seen = await page.evaluate(() => ({ focus: document.activeElement && (document.activeElement.id || document.activeElement.className),
      t: window.quadsteerDemo.t, readout: window.quadsteerDemo.views.main.readout, perf: window.quadsteerDemo.perf.planLog.slice(-4) }));
    assert.fail(`the readout did not follow the robot forward from sample ${first.index}: ${JSON.stringify(seen)}`);
  }
  const t = await page.evaluate(() => window.quadsteerDemo.player.t);
  const smp = await page.evaluate((i) => window.quadsteerDemo.plans.multi.result.trajectory.samples[i], later.index);
  assert.ok(smp.t <= t + 1e-9, `the sample read (t = ${smp.t}) is where the robot has reached (t = ${t})`);
  assert.equal(later.values.mode, smp.mode);
  const live = await page.evaluate(() => document.querySelector('#map ~ .sr-only').textContent);
  assert.match(live, /^Path at the robot: /);
});

test('a highlight event lights the segments on the path and rings the points; null clears it', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await freshPage(page, server, '#preset=env2-s3');
  await drawnAt();
  const want = await page.evaluate(() => {
    const r = window.quadsteerDemo.plans.multi.result, smp = r.trajectory.samples;
    const seg1 = smp.filter((s, i) => window.quadsteerDemo.views.main.getScene().paths.find((p) => p.planner === 'multi' && p.role === 'path').segmentOf[i] === 1);
    return { modes: r.segments.map((s) => s.mode), seg1: seg1.length, seg1Mode: seg1[0].mode, at: { x: seg1[0].x, y: seg1[0].y } };
  });
  assert.equal(want.seg1Mode, want.modes[1], 'the samples of segment 1 are in its mode');
  await page.evaluate(async (at) => {
    const { highlight } = await import('./js/path-highlight.js');
    highlight({ kind: 'multi', segments: [1], points: [{ x: at.x, y: at.y, label: 'switch' }] });
  }, want.at);
  const d = await page.waitForFunction(() => { const d = window.quadsteerDemo.views.main.drawn; return d.highlight && !window.quadsteerDemo.views.main.sceneDirty && d; }).then((h) => h.jsonValue());
  assert.equal(d.highlight.kind, 'multi');
  assert.deepEqual(d.highlight.pieces.map((p) => p.segment), [1], 'segment 1 lit, as one piece');
  assert.ok(Math.abs(d.highlight.pieces[0].points - want.seg1) <= 1, `over its ${want.seg1} samples (${d.highlight.pieces[0].points})`);
  const ring = await page.evaluate((at) => window.quadsteerDemo.views.main.vp.toScreen(at.x, at.y), want.at);
  assert.equal(d.highlight.rings.length, 1);
  assert.ok(Math.hypot(d.highlight.rings[0].x - ring[0], d.highlight.rings[0].y - ring[1]) < 1e-6 && d.highlight.rings[0].label === 'switch');
  await page.screenshot({ path: path.join(shotDir, 'map-drawing-highlight.png'), clip: await page.$eval('#map', (c) => c.getBoundingClientRect().toJSON()) });
  // the baseline's segment 0 on the overlaid map too; then cleared
  await page.evaluate(async () => (await import('./js/path-highlight.js')).highlight({ kind: 'baseline', segments: [0], points: [] }));
  await page.waitForFunction(() => { const h = window.quadsteerDemo.views.main.drawn.highlight; return h && h.kind === 'baseline' && h.pieces.length === 1 && h.pieces[0].segment === 0; });
  await page.evaluate(async () => (await import('./js/path-highlight.js')).highlight(null));
  await page.waitForFunction(() => window.quadsteerDemo.views.main.drawn.highlight === null && !window.quadsteerDemo.views.main.sceneDirty);
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
