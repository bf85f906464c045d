// The demo page's layout and drawing (docs/web.md, "Layout and drawing fixes"; the window sizes people use are
// layout-windows.test.mjs): nothing moves the map while a plan runs, the Curves tab dashes reverse pieces, the
// comparison tables keep their numbers apart, and the small things: scale bar, mode selects, pose labels, the
// mode-refusal message, rectangles clipped to the map, the failure banner, the wheelbase warning, the Now card's
// arrows and the spin primitives' wording. Every wait is on a condition, never on a fixed time.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, mapPoint, openSuite, replanAfter, root, shotDir, typeValue, waitForPlan } from './helpers.mjs';
import { drawnNow as drawnOn, freshPage } from './layout-helpers.mjs';

let server, browser, page, qs;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
});

after(() => closeSuite({ server, browser }));

const gen = () => page.evaluate(() => window.quadsteerDemo.gen);

const fresh = (hash, timeout) => freshPage(page, server, hash, timeout);
const drawnNow = () => drawnOn(page);

const meets = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0);
const box = (r) => ({ x0: r.left ?? r.x, y0: r.top ?? r.y, x1: (r.left ?? r.x) + r.width, y1: (r.top ?? r.y) + r.height });

test('the map does not move while a plan runs and Cancel shows; a dragged goal lands where the pointer lets go', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await fresh('#preset=env1-s1');
  // every frame, the map's box and whether Cancel shows, from before demo-sideways (whose plans take seconds) loads
  await page.evaluate(() => {
    const rec = (window.__mapBoxes = []);
    const map = document.querySelector('#map'), cancel = document.querySelector('#btn-cancel');
    const tick = () => {
      const r = map.getBoundingClientRect();
      rec.push({ x: r.x, y: r.y, w: r.width, h: r.height, cancel: !cancel.hidden && cancel.checkVisibility({ visibilityProperty: true }) });
      if (window.__recording !== false) requestAnimationFrame(tick);
    };
    tick();
  });
  const g0 = await gen();
  await page.selectOption('#preset', 'demo-sideways');
  await page.waitForFunction(() => window.__mapBoxes.some((b) => b.cancel), null, { timeout: 20000 });
  await waitForPlan(page, g0, 60000);
  const boxes = await page.evaluate(() => { window.__recording = false; return window.__mapBoxes; });
  assert.ok(boxes.some((b) => b.cancel), 'Cancel showed while the plan ran');
  assert.ok(boxes.some((b) => !b.cancel), 'and was hidden before and after');
  const moved = boxes.filter((b) => ['x', 'y', 'w', 'h'].some((k) => Math.abs(b[k] - boxes[0][k]) > 0.01));
  assert.equal(moved.length, 0, `the map's box stays ${JSON.stringify(boxes[0])}; it became ${JSON.stringify(moved[0])}`);

  // a goal dragged while a (slow) plan runs: nudged within its parking gap first, which plans for seconds, so
  // Cancel comes up mid-drag; then on out of the gap — the goal ends where the pointer lets go
  const goal = await page.evaluate(() => ({ ...window.quadsteerDemo.state.doc.goal }));
  const target = [5.4, 2.6];
  const a = await mapPoint(page, goal.x, goal.y), nudge = await mapPoint(page, goal.x + 0.05, goal.y), b = await mapPoint(page, ...target);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(nudge.x, nudge.y, { steps: 2 });
  await page.waitForFunction(() => !document.querySelector('#btn-cancel').hidden, null, { timeout: 30000 });
  await page.mouse.move(b.x, b.y, { steps: 4 });
  await page.mouse.up();
  const landed = await page.evaluate(() => window.quadsteerDemo.state.doc.goal);
  const off = Math.hypot(landed.x - target[0], landed.y - target[1]);
  assert.ok(off < 0.01, `the goal landed at (${landed.x}, ${landed.y}), ${off.toFixed(3)} m from where the pointer let go`);
  await waitForPlan(page, g0 + 1, 60000);
});

test('the Curves tab draws reverse pieces dashed, forward pieces solid', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await fresh('#preset=env1-s1');
  await page.click('[data-tab="curves"]');
  await page.waitForSelector('#curve-table tr[data-mode="spin"]');
  // the explorer starts with two headings; "Same heading" gives the poses A and B below
  await page.click('#curve-align');
  await page.waitForFunction(() => /L-S-R-/.test(document.querySelector('#curve-table tr[data-mode="lateral"]').textContent));
  const only = async (mode) => {
    for (const m of ['ackermann', 'lateral', 'parallel', 'spin']) {
      const sel = `#curve-table input[data-mode="${m}"]`;
      if (await page.$(sel)) await page.setChecked(sel, m === mode);
    }
  };
  /**
   * Along `mode`'s pieces of direction `dir` between the poses `from` → `to` (the module's curve in Node, placed as
   * the explorer places its view; away from the two robots and their arrows): the share of the canvas drawn in the
   * mode's colour, and the gaps in it.
   */
  const dashes = async (mode, dir, from, to) => {
    const c = qs.curve(mode, from, to);
    assert.ok(c.exists);
    const segments = [];
    for (let i = 0; i + 1 < c.waypoints.length; i++) {
      const a = c.waypoints[i], b = c.waypoints[i + 1];
      if (a.direction === dir) segments.push([[a.x, a.y], [b.x, b.y]]);
    }
    assert.ok(segments.length > 10, `${mode} has pieces of direction ${dir}`);
    return (await page.waitForFunction(([mode, segments, poses]) => {
      const canvas = document.querySelector('#curve-canvas'), r = canvas.getBoundingClientRect();
      const W = Math.round(r.width), H = Math.round(r.height), dpr = devicePixelRatio;
      if (canvas.width !== Math.round(W * dpr)) return false;
      // the explorer's view: [-0.5, 7] × [-0.5, 4.5] m fitted with a 12 px margin
      const s = Math.min((W - 24) / 7.5, (H - 24) / 5), ox = (W - 7.5 * s) / 2 + 0.5 * s, oy = (H + 5 * s) / 2 - 0.5 * s;
      const img = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      const colour = { ackermann: [31, 119, 180], lateral: [214, 39, 40] }[mode];
      let on = 0, n = 0, gaps = 0, off = 0;
      for (const [[ax, ay], [bx, by]] of segments) {
        const len = Math.hypot(bx - ax, by - ay) * s;
        for (let t = 0; t < len; t += 0.5) {
          const x = ax + ((bx - ax) * t) / len, y = ay + ((by - ay) * t) / len;
          if (poses.some(([px, py]) => Math.hypot(x - px, y - py) < 0.95)) continue; // under the robots and their arrows
          const k = 4 * (Math.round((oy - y * s) * dpr) * canvas.width + Math.round((ox + x * s) * dpr));
          n++;
          if (colour.every((v, j) => Math.abs(img[k + j] - v) < 45)) { if (off >= 3) gaps++; off = 0; on++; } else off++;
        }
      }
      return n > 100 && on > 0 && { share: on / n, gaps, samples: n };
    }, [mode, segments, [from, to]])).jsonValue();
  };
  const A = [1.2, 1.2, 0], B = [4.6, 2.6, 0]; // the explorer's poses

  // lateral between the default poses is L−S−R−: all reverse, dashed as the legend says
  await only('lateral');
  assert.match(await page.textContent('#curve-table tr[data-mode="lateral"]'), /L-S-R-/);
  const lateral = await dashes('lateral', -1, A, B);
  assert.ok(lateral.gaps >= 8 && lateral.share < 0.85 && lateral.share > 0.35,
    `lateral reverse is dashed: ${lateral.gaps} gaps, ${(lateral.share * 100).toFixed(0)} % drawn (${lateral.samples} samples)`);
  // ackermann L+S+R+ is forward: solid
  await only('ackermann');
  const forward = await dashes('ackermann', 1, A, B);
  assert.ok(forward.gaps <= 1 && forward.share > 0.95, `ackermann forward is solid: ${forward.gaps} gaps, ${(forward.share * 100).toFixed(0)} %`);
  // swapped, ackermann is R−S−L−: dashed
  await page.click('#curve-swap');
  await page.waitForFunction(() => /R-S-L-/.test(document.querySelector('#curve-table tr[data-mode="ackermann"]').textContent));
  const reverse = await dashes('ackermann', -1, B, A);
  assert.ok(reverse.gaps >= 8 && reverse.share < 0.85, `ackermann reverse is dashed: ${reverse.gaps} gaps, ${(reverse.share * 100).toFixed(0)} %`);
  await page.screenshot({ path: path.join(shotDir, 'layout-curves-reverse-dashed.png') });
  for (const m of ['ackermann', 'lateral', 'parallel', 'spin']) await page.setChecked(`#curve-table input[data-mode="${m}"]`, true);
  await page.click('[data-tab="plan"]');
});

/**
 * The comparison card's tables as laid out now: cells whose numbers stand closer than 6 px to their neighbour's,
 * text running out of its cell, and how far the card overflows (px; ≤ 0 when everything fits).
 */
const comparisonLayout = () => page.evaluate(() => {
  const text = (el) => { const r = document.createRange(); r.selectNodeContents(el); return r.getBoundingClientRect(); };
  const close = [], spilled = [];
  for (const tr of document.querySelectorAll('.results table.metrics tr')) {
    const cells = [...tr.children].filter((c) => c.textContent.trim());
    cells.forEach((c, i) => {
      const t = text(c), r = c.getBoundingClientRect();
      if (t.left < r.left - 0.5 || t.right > r.right + 0.5) spilled.push(`${c.textContent.trim()} (${tr.closest('table').id})`);
      if (i > 0) {
        const gap = t.left - text(cells[i - 1]).right;
        if (gap < 6) close.push(`${cells[i - 1].textContent.trim()}|${c.textContent.trim()}: ${gap.toFixed(1)} px (${tr.closest('table').id})`);
      }
    });
  }
  const card = document.querySelector('.results .card');
  const big = [...document.querySelectorAll('#metrics td[data-key="expansions"], #metrics td[data-key="time_ms"]')]
    .map((td) => ({ value: Number(td.dataset.value ?? NaN), text: td.textContent.trim() }));
  return { close, spilled, big, overflow: card.scrollWidth - card.clientWidth };
});

test('the comparison tables keep adjacent numbers apart and write thousands with separators', async () => {
  for (const [width, height] of [[1366, 768], [1024, 700], [1920, 1080]]) {
    await page.setViewportSize({ width, height });
    // demo-sideways: the baseline searches 10⁴–10⁵ nodes for seconds, next to the multi-modal plan's numbers
    await fresh('#preset=demo-sideways', 120000);
    const report = await comparisonLayout();
    assert.deepEqual(report.close, [], `${width}×${height}: adjacent cells closer than 6 px`);
    assert.deepEqual(report.spilled, [], `${width}×${height}: text running out of its cell`);
    assert.ok(report.overflow <= 0, `${width}×${height}: the tables fit their card (${report.overflow} px over)`);
    const shown = report.big.map((b) => b.text);
    assert.ok(shown.some((t) => /^\d{1,3}(,\d{3})+$/.test(t)), `thousands separated: ${shown.join(' ')}`);
    for (const t of shown) assert.match(t, /^\d{1,3}(,\d{3})*(\.\d)?$/, `a number written with separators: ${t}`);
    await (await page.$('#metrics')).screenshot({ path: path.join(shotDir, `layout-comparison-${width}x${height}.png`) });
    // the widest numbers a plan on this page gives, whatever the machine's speed: seven-digit expansions (several
    // searches of 200 000 or more), a plan of two minutes under a raised time limit, a cost below 1000 m, a dozen
    // switches and reversals — Table III rendered with them still fits the card (it once overflowed by 4 px when a
    // loaded machine took 13 s for demo-sideways' baseline)
    await page.evaluate(async () => {
      const { renderMetrics } = await import('./js/metrics.js');
      const r = window.quadsteerDemo.plans.multi.result;
      const widest = { ...r, metrics: { ...r.metrics, length: 99.99, cost: 999.99, switches: 12, reversals: 12, expansions: 1234567, time_ms: 123456 } };
      renderMetrics(document.querySelector('#metrics'), [{ key: 'baseline', label: 'Hybrid A*', state: 'done', result: widest },
        { key: 'multi', label: 'Multi-modal', state: 'done', result: widest }]);
    });
    const widest = await comparisonLayout();
    assert.deepEqual(widest.big.map((b) => b.text), ['1,234,567', '123,456', '1,234,567', '123,456'], 'the widest numbers are shown');
    assert.deepEqual(widest.close, [], `${width}×${height}, widest numbers: adjacent cells closer than 6 px`);
    assert.deepEqual(widest.spilled, [], `${width}×${height}, widest numbers: text running out of its cell`);
    assert.ok(widest.overflow <= 0, `${width}×${height}, widest numbers: the tables fit their card (${widest.overflow} px over)`);
    await (await page.$('#metrics')).screenshot({ path: path.join(shotDir, `layout-comparison-widest-${width}x${height}.png`) });
  }
});

test('the scale bar leaves the x-axis labels readable', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await fresh('#preset=env1-s1');
  // a map of the canvas's own shape fills it to the margins: its last x labels stand where the scale bar goes
  const c = await page.evaluate(() => { const v = window.quadsteerDemo.views.main.vp; return { w: v.width, h: v.height }; });
  const doc = JSON.parse(fs.readFileSync(path.join(root, 'web', 'scenarios', 'env1-s1.json'), 'utf8'));
  doc.map.width = 20;
  doc.map.height = Math.round((20 * (c.h - 60)) / (c.w - 60) * 20) / 20;
  doc.map.obstacles = [];
  doc.start = { x: 2, y: 2, theta: 0 };
  doc.goal = { x: 6, y: 3, theta: 0 };
  await fresh(`#json=${encodeURIComponent(JSON.stringify(doc))}`);
  await drawnNow();
  // the last label, "20" under the map's east end, is drawn: its grey text is on the canvas
  const last = await page.evaluate(() => {
    const vp = window.quadsteerDemo.views.main.vp, m = window.quadsteerDemo.state.doc.map;
    const [sx, bottom] = vp.toScreen(m.width, 0), y = Math.min(bottom + 3, vp.height - 14);
    return { text: String(m.width), x0: sx - 8, x1: sx + 8, y0: y, y1: y + 11 };
  });
  const grey = await page.evaluate((l) => {
    const v = window.quadsteerDemo.views.main, dpr = v.vp.dpr, ctx = v.canvas.getContext('2d');
    const img = ctx.getImageData(Math.floor(l.x0 * dpr), Math.floor(l.y0 * dpr), Math.ceil((l.x1 - l.x0) * dpr), Math.ceil((l.y1 - l.y0) * dpr)).data;
    let n = 0;
    for (let k = 0; k < img.length; k += 4) if (img[k] < 170 && Math.abs(img[k] - img[k + 2]) < 40 && img[k + 2] > img[k]) n++;
    return n;
  }, last);
  assert.ok(grey >= 5, `the label "${last.text}" is drawn (${grey} grey pixels)`);
  // and what the renderer says it drew: the bar clear of every x label
  const drawn = await drawnNow();
  const bar = drawn.scaleBar, labels = drawn.axisLabels.x;
  assert.ok(labels.length >= 3);
  for (const l of labels) assert.ok(!meets(bar, l), `the scale bar ${JSON.stringify(bar)} covers the label ${l.text} ${JSON.stringify(l)}`);
});

test('the start and goal mode selects show their options whole', async () => {
  for (const width of [1024, 1400]) {
    await page.setViewportSize({ width, height: 800 });
    await fresh('#preset=env1-s1');
    const cut = await page.evaluate(() => {
      const ctx = document.createElement('canvas').getContext('2d');
      return ['#start-mode', '#goal-mode'].flatMap((sel) => {
        const s = document.querySelector(sel), cs = getComputedStyle(s);
        ctx.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
        const room = s.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) - 18; // the arrow
        return [...s.options].filter((o) => ctx.measureText(o.text).width > room).map((o) => `${sel} "${o.text}" (${room.toFixed(0)} px)`);
      });
    });
    assert.deepEqual(cut, [], `${width} px: options cut off`);
  }
});

test('start and goal labels have a background, stay clear of each other and of the robots', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  // Env1-S1 as it is: the start's label stands over the maze wall north of the start
  await fresh('#preset=env1-s1');
  let drawn = await drawnNow();
  const obstacleUnder = await page.evaluate((labels) => {
    const app = window.quadsteerDemo, vp = app.views.main.vp;
    return labels.filter((l) => {
      const [x0, y1] = vp.toWorld(l.x0, l.y0), [x1, y0] = vp.toWorld(l.x1, l.y1);
      return app.state.doc.map.obstacles.some((o) => o.type === 'rect' && o.x < x1 && o.x + o.w > x0 && o.y < y1 && o.y + o.h > y0);
    }).map((l) => l.name);
  }, drawn.labels);
  assert.ok(obstacleUnder.length >= 1, 'a label stands over an obstacle');
  const dark = await page.evaluate((labels) => {
    const v = window.quadsteerDemo.views.main, dpr = v.vp.dpr, ctx = v.layer.getContext('2d');
    return labels.map((l) => {
      const img = ctx.getImageData(Math.ceil(l.x0 * dpr) + 2, Math.ceil(l.y0 * dpr) + 2, Math.floor((l.x1 - l.x0) * dpr) - 4, Math.floor((l.y1 - l.y0) * dpr) - 4).data;
      let n = 0;
      for (let k = 0; k < img.length; k += 4) if (Math.abs(img[k] - 61) < 14 && Math.abs(img[k + 1] - 68) < 14 && Math.abs(img[k + 2] - 81) < 14) n++;
      return { name: l.name, obstaclePixels: n };
    });
  }, drawn.labels);
  for (const d of dark) assert.equal(d.obstaclePixels, 0, `no obstacle shows through the ${d.name} label`);

  // start and goal close together: the labels part
  const g = await gen();
  await page.evaluate(() => window.quadsteerDemo.state.edit((d) => { d.goal = { x: d.start.x + 0.3, y: d.start.y + 0.25, theta: 0 }; }, 'param'));
  await waitForPlan(page, g);
  drawn = await drawnNow();
  const [a, b] = drawn.labels;
  assert.equal(drawn.labels.length, 2);
  assert.ok(!meets(a, b), `the labels ${JSON.stringify(a)} and ${JSON.stringify(b)} do not overlap`);
  const poses = await page.evaluate(() => {
    const app = window.quadsteerDemo, vp = app.views.main.vp, d = app.state.doc;
    return ['start', 'goal'].map((n) => { const [x, y] = vp.toScreen(d[n].x, d[n].y); return { x, y }; });
  });
  for (const l of drawn.labels) for (const p of poses)
    assert.ok(!(p.x > l.x0 && p.x < l.x1 && p.y > l.y0 && p.y < l.y1), `the ${l.name} label is off the robots' centres`);
  const clip = await page.$eval('#map', (c) => { const r = c.getBoundingClientRect(); return { x: r.x, y: r.y, width: r.width, height: r.height }; });
  await page.screenshot({ path: path.join(shotDir, 'layout-labels-close-poses.png'), clip });
});

test('the mode-refusal message stands under the mode checkboxes, not between them', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await fresh('#preset=env1-s1');
  await page.click('#mode-ackermann'); // the start's mode: refused
  await page.waitForFunction(() => document.querySelector('#fields-modes .msg').textContent !== '');
  const layout = await page.evaluate(() => {
    const msg = document.querySelector('#fields-modes .msg').getBoundingClientRect();
    const boxes = [...document.querySelectorAll('#fields-modes .mode-check')].map((l) => l.getBoundingClientRect());
    return { msgTop: msg.top, lowest: Math.max(...boxes.map((b) => b.bottom)), rows: new Set(boxes.map((b) => Math.round(b.top))).size };
  });
  assert.equal(layout.rows, 2, 'the four modes in two rows');
  assert.ok(layout.msgTop >= layout.lowest, `the message (top ${layout.msgTop}) is below every checkbox (bottom ${layout.lowest})`);
});

test('a rectangle drawn across the map border is clipped to the map', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await fresh('#preset=env1-s1');
  const map = await page.evaluate(() => window.quadsteerDemo.state.doc.map);
  await page.click('.tools button[data-tool="rect"]');
  const drag = async (from, to) => {
    const a = await mapPoint(page, ...from), b = await mapPoint(page, ...to);
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    await page.mouse.move(b.x, b.y, { steps: 6 });
    await page.mouse.up();
  };
  const count = map.obstacles.length;
  const g = await gen();
  await drag([18.5, 12.0], [map.width + 0.6, 13.0]); // from inside out past the east border
  await waitForPlan(page, g);
  const obstacles = await page.evaluate(() => window.quadsteerDemo.state.doc.map.obstacles);
  assert.equal(obstacles.length, count + 1);
  assert.deepEqual(obstacles.at(-1), { type: 'rect', x: 18.5, y: 12, w: +(map.width - 18.5).toFixed(4), h: 1 });
  // wholly outside: nothing added
  await drag([map.width + 0.2, 5], [map.width + 0.5, 6]);
  assert.equal((await page.evaluate(() => window.quadsteerDemo.state.doc.map.obstacles)).length, count + 1);
  await page.click('.tools button[data-tool="move"]');
});

test('the failure banner stands under the map, not over it', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await fresh('#preset=env1-s1');
  const g = await gen();
  await page.evaluate(() => window.quadsteerDemo.state.edit((d) => {
    const wall = d.map.obstacles.find((o) => o.type === 'rect' && o.h > 1.5 && o.w < 0.5 && o.x > 3 && o.y > 3); // into an inner wall
    d.goal = { ...d.goal, x: wall.x + wall.w / 2, y: wall.y + wall.h / 2 };
  }, 'param'));
  const plan = await waitForPlan(page, g);
  assert.equal(plan.success, false);
  await page.waitForFunction(() => !document.querySelector('#banner').hidden);
  // the map fitted again into the shorter canvas (Cancel or not, no pointer holds it)
  await page.waitForFunction(() => {
    const v = window.quadsteerDemo.views.main, m = window.quadsteerDemo.state.doc.map;
    const [, yBottom] = v.vp.toScreen(0, 0), [, yTop] = v.vp.toScreen(0, m.height);
    return !v.sceneDirty && yBottom <= v.vp.height - 29 && yTop >= 29 && Math.abs(v.canvas.getBoundingClientRect().height - v.vp.height) < 1;
  });
  const geo = await page.evaluate(() => {
    const v = window.quadsteerDemo.views.main, m = window.quadsteerDemo.state.doc.map, c = v.canvas.getBoundingClientRect();
    const [x0, y1] = v.vp.toScreen(0, m.height), [x1, y0] = v.vp.toScreen(m.width, 0);
    return { banner: document.querySelector('#banner').getBoundingClientRect().toJSON(), map: { x0: c.left + x0, y0: c.top + y1, x1: c.left + x1, y1: c.top + y0 }, canvas: c.toJSON(), text: document.querySelector('#banner').textContent };
  });
  assert.match(geo.text, /goal pose collides with an obstacle/);
  assert.ok(!meets(box(geo.banner), geo.map), `the banner ${JSON.stringify(geo.banner)} covers the map ${JSON.stringify(geo.map)}`);
  assert.ok(!meets(box(geo.banner), box(geo.canvas)), 'the banner is outside the map canvas');
  const labels = await page.evaluate(() => {
    const v = window.quadsteerDemo.views.main, c = v.canvas.getBoundingClientRect();
    return v.drawn.axisLabels.x.map((l) => ({ x0: c.left + l.x0, y0: c.top + l.y0, x1: c.left + l.x1, y1: c.top + l.y1 }));
  });
  for (const l of labels) assert.ok(!meets(box(geo.banner), l), 'nor over an axis label');
  await page.screenshot({ path: path.join(shotDir, 'layout-failure-banner.png') });
});

const OPEN = { name: 'open', map: { width: 12, height: 8, resolution: 0.05, obstacles: [] },
  start: { x: 2, y: 2, theta: 0 }, goal: { x: 8, y: 5, theta: 0 } };

test('a wheelbase longer than the body is warned about at its field, and the wheels are drawn where they are', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await fresh(`#json=${encodeURIComponent(JSON.stringify(OPEN))}`);
  await page.click('.panel summary:has-text("Robot")');
  const warn = '.field:has(#f-robot-wheelbase) .warn';
  assert.equal(await page.isVisible(warn), false, 'no warning for the default robot');
  await replanAfter(page, () => typeValue(page, '#f-robot-wheelbase', '1.4'));
  await page.waitForSelector(warn, { state: 'visible' });
  assert.match(await page.textContent(warn), /1\.4 m exceeds the body length 1 m/);
  const near = await page.evaluate((sel) => {
    const w = document.querySelector(sel).getBoundingClientRect(), i = document.querySelector('#f-robot-wheelbase').getBoundingClientRect();
    return { gap: w.top - i.bottom, overlapX: Math.min(w.right, i.right) - Math.max(w.left, i.left) };
  }, warn);
  assert.ok(near.gap >= 0 && near.gap < 30 && near.overlapX > 0, `the warning is right under the field (${JSON.stringify(near)})`);
  // the Now card: each wheel 0.7 m ahead or behind the centre, outside the 1 m body, and inside the picture
  await page.evaluate(() => { const p = window.quadsteerDemo.player; p.pause(); p.seek(0.5); });
  const drawn = await page.waitForFunction(() => {
    const d = document.querySelector('#wheel-view').drawn;
    return d && d.robot && d.robot.wheelbase === 1.4 && d;
  }).then((h) => h.jsonValue());
  const [fl, , rl] = drawn.wheels;
  assert.ok(Math.abs(fl.x - rl.x - 1.4 * drawn.scale) < 0.5, `front and rear wheels ${((fl.x - rl.x) / drawn.scale).toFixed(3)} m apart`);
  for (const w of drawn.wheels) assert.ok(w.x > 0 && w.x < drawn.width && w.y > 0 && w.y < drawn.height, 'each wheel is in the picture');
  await page.locator('#wheel-view').screenshot({ path: path.join(shotDir, 'layout-now-long-wheelbase.png') });
  await replanAfter(page, () => typeValue(page, '#f-robot-wheelbase', '0.68'));
  assert.equal(await page.isVisible(warn), false, 'the warning goes with the long wheelbase');
  await page.click('.panel summary:has-text("Robot")');
});

test('the Now card writes a value that rounds to zero without a sign: never "-0" or "-0.0"', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  const signedZero = /(^|[^\d.])-0(\.0+)?(?![\d.])/;
  for (const preset of ['env1-s1', 'env2-s1', 'demo-sideways']) {
    await fresh(`#preset=${preset}`, 120000);
    const D = await page.evaluate(() => window.quadsteerDemo.player.duration);
    const seen = [];
    for (let i = 0; i <= 24; i++) {
      const at = Math.round((D * i) / 24 * 100) / 100;
      await page.evaluate((at) => window.quadsteerDemo.player.scrub(at), at);
      const text = await page.waitForFunction((at) => {
        const el = document.querySelector('#wheel-readout');
        return el && el.textContent.includes(`t = ${at.toFixed(2)} s`) && el.textContent;
      }, at).then((h) => h.jsonValue());
      const cells = text.split(/\s+/).filter((w) => signedZero.test(w));
      if (cells.length) seen.push(`t = ${at}: ${cells.join(' ')}`);
    }
    assert.deepEqual(seen, [], `${preset}: signed zeros in the Now card`);
  }
});

test('the Now card draws the robot enlarged at every window size: its wheel labels move to rows when the card is narrow', async () => {
  const overlap = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0);
  const layouts = {};
  for (const [width, height] of [[1024, 700], [1366, 768], [1920, 1080]]) {
    await page.setViewportSize({ width, height });
    await fresh('#preset=env1-s1');
    await page.evaluate(() => { const p = window.quadsteerDemo.player; p.scrub(1.0); });
    const d = await page.waitForFunction(() => {
      const d = document.querySelector('#wheel-view').drawn;
      return d && Math.abs(d.t - 1.0) < 1e-9 && d.width === Math.round(document.querySelector('#wheel-view').getBoundingClientRect().width) && d;
    }).then((h) => h.jsonValue());
    const mapScale = await page.evaluate(() => window.quadsteerDemo.views.main.vp.scale);
    const long = d.robot.length * d.scale;
    layouts[width] = d.labelLayout;
    // enlarged: at least 60 px long, and at least twice as large as on the map
    assert.ok(long >= 60, `${width}×${height}: the robot is ${long.toFixed(1)} px long in a ${d.width} px card (${d.labelLayout})`);
    assert.ok(d.scale >= 2 * mapScale, `${width}×${height}: ${d.scale.toFixed(1)} px/m against the map's ${mapScale.toFixed(1)}`);
    // the body round the wheels' centre
    const [ox, oy] = [d.wheels.reduce((a, w) => a + w.x, 0) / 4, d.wheels.reduce((a, w) => a + w.y, 0) / 4];
    const body = { x0: ox - (d.robot.length / 2) * d.scale, x1: ox + (d.robot.length / 2) * d.scale, y0: oy - (d.robot.width / 2) * d.scale, y1: oy + (d.robot.width / 2) * d.scale };
    for (const l of d.labels) {
      assert.ok(l.x0 >= 0 && l.x1 <= d.width && l.y0 >= 0 && l.y1 <= d.height, `${width}: the label ${l.text} is inside`);
      assert.ok(!overlap(l, body), `${width}: the label ${l.text} is off the robot's body`);
      for (const m of d.labels) if (m !== l) assert.ok(!overlap(l, m), `${width}: ${l.text} and ${m.text} apart`);
      for (const m of d.dimensions) assert.ok(!overlap(l, m), `${width}: ${l.text} and ${m.text} apart`);
    }
    await page.locator('#wheel-view').screenshot({ path: path.join(shotDir, `layout-now-${width}x${height}.png`) });
  }
  assert.equal(layouts[1024], 'rows', 'the narrow card at 1024 px puts the labels in rows');
});

test('the Now card never cuts off a speed arrow or a wheel label', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  // the time of the fastest wheel
  const t = await page.evaluate(() => {
    const tl = window.quadsteerDemo.plans.multi.timeline;
    let best = 0, bestT = 0;
    for (let t = 0; t <= tl.duration; t += 0.05) {
      const v = Math.max(...tl.sampleAt(t).wheels.map((w) => Math.abs(w.speed)));
      if (v > best) { best = v; bestT = t; }
    }
    return bestT;
  });
  for (const at of [1.0, t]) { // 1 s: lateral at full speed, its arrows across the body; then the fastest wheel
    await page.evaluate((at) => { const p = window.quadsteerDemo.player; p.pause(); p.seek(at); }, at);
    await page.waitForFunction((at) => (document.querySelector('#wheel-readout') || {}).textContent.includes(`t = ${at.toFixed(2)} s`), at);
    // no arrow orange on the picture's rim: no arrow runs out of it
    const rim = await page.evaluate(() => {
      const c = document.querySelector('#wheel-view'), img = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let y = 0; y < c.height; y++) for (let x = 0; x < c.width; x++) {
        if (x > 1 && y > 1 && x < c.width - 2 && y < c.height - 2) continue;
        const k = 4 * (y * c.width + x);
        if (img[k + 3] > 60 && img[k] > 180 && img[k + 1] > 70 && img[k + 1] < 170 && img[k + 2] < 80) n++;
      }
      return n;
    });
    assert.equal(rim, 0, `at t = ${at}: ${rim} arrow pixels on the edge of the Now card's picture`);
    const d = await page.waitForFunction((at) => {
      const d = document.querySelector('#wheel-view').drawn;
      return d && Math.abs(d.t - at) < 1e-9 && d;
    }, at).then((h) => h.jsonValue());
    const inside = (x, y) => x >= 0 && x <= d.width && y >= 0 && y <= d.height;
    for (const a of d.arrows) assert.ok(inside(a.x1, a.y1), `the arrow to (${a.x1.toFixed(1)}, ${a.y1.toFixed(1)}) is inside ${d.width}×${d.height}`);
    for (const l of d.labels) assert.ok(l.x0 >= 0 && l.x1 <= d.width && l.y0 >= 0 && l.y1 <= d.height, `the label ${l.text} is inside`);
    const longest = Math.max(...d.arrows.map((a) => Math.hypot(a.x1 - a.x0, a.y1 - a.y0)));
    assert.ok(longest > 10, `the arrows are drawn (${longest.toFixed(1)} px)`);
  }
  await page.locator('#wheel-view').screenshot({ path: path.join(shotDir, 'layout-now-arrows.png') });
});

const SPIN = {
  name: 'spin-closet',
  map: { width: 7.0, height: 4.0, resolution: 0.05, obstacles: [
    { type: 'rect', x: 0.8, y: 1.1, w: 0.2, h: 1.8 }, { type: 'rect', x: 0.8, y: 1.1, w: 1.75, h: 0.2 },
    { type: 'rect', x: 0.8, y: 2.7, w: 1.75, h: 0.2 }, { type: 'rect', x: 2.35, y: 2.45, w: 0.2, h: 0.45 },
    { type: 'rect', x: 2.35, y: 1.1, w: 0.2, h: 0.45 }] },
  start: { x: 5.5, y: 2.0, theta: 3.14159265, mode: 'ackermann' },
  goal: { x: 1.675, y: 2.0, theta: 0.0 },
  planner: { modes: ['ackermann', 'lateral', 'parallel', 'spin'], time_limit_ms: 20000 },
};

test('spin is a turn in place: primitives labelled by their rotation, the Now card says which way it turns', async () => {
  await page.setViewportSize({ width: 1400, height: 900 });
  for (const trajectory of [true, false]) {
    const doc = trajectory ? SPIN : { ...SPIN, trajectory: { enabled: false } };
    await fresh(`#json=${encodeURIComponent(JSON.stringify(doc))}`, 120000);
    const spin = await page.evaluate(() => {
      const app = window.quadsteerDemo, r = app.plans.multi.result, w = r.waypoints;
      const k = w.findIndex((p, i) => i > 0 && p.mode === 'spin' && w[i - 1].mode === 'spin');
      const dTheta = Math.atan2(Math.sin(w[k].theta - w[k - 1].theta), Math.cos(w[k].theta - w[k - 1].theta));
      const tl = app.plans.multi.timeline;
      let t = null;
      for (let s = 0; s <= tl.duration && t === null; s += 0.02) { const x = tl.sampleAt(s); if (x.mode === 'spin' && x.phase === 'drive' && Math.abs(x.wheels[0].speed) > 0.05) t = s + 0.1; }
      return { dTheta, t };
    });
    assert.ok(spin.t !== null, 'the plan spins');
    await page.evaluate((t) => { const p = window.quadsteerDemo.player; p.pause(); p.seek(t); }, spin.t);
    const words = spin.dTheta < 0 ? 'turning in place, clockwise' : 'turning in place, counter-clockwise';
    await page.waitForFunction((w) => document.querySelector('#wheel-readout .now-head') && document.querySelector('#wheel-readout .now-head').textContent.includes(w), words);
    assert.ok((await page.textContent('#now')).includes(words), `the line under the scrubber says "${words}"`);
    assert.ok(!/forward|reverse/.test(await page.textContent('#wheel-readout .now-head')), 'not "forward" or "reverse"');
  }
  await page.click('[data-tab="primitives"]');
  const panels = await page.waitForFunction(() => { const d = document.querySelector('#prim-canvas').drawn; return d && d.panels.length === 4 && d.panels; })
    .then((h) => h.jsonValue());
  const spinPanel = panels.find((p) => p.mode === 'spin');
  assert.match(spinPanel.caption, /Δθ = ±5°/);
  assert.match(spinPanel.caption, /in place/);
  assert.doesNotMatch(spinPanel.caption, /Δs/);
  for (const p of panels.filter((q) => q.mode !== 'spin')) assert.match(p.caption, /Δs = 0\.20 m/);
  await page.screenshot({ path: path.join(shotDir, 'layout-primitives-spin.png') });
  await page.click('[data-tab="plan"]');
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
