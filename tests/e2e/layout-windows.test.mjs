// The demo page in the window sizes people use (docs/web.md, "Layout and drawing fixes"): every control is reachable
// and uncovered at 1024×700 and 1366×768 (the map at least half the window's height), nothing is tiny at 1920×1080,
// and a window made larger keeps the map fitted. Its own file, beside layout.test.mjs, because it is the longest
// browser test: two files run at a time (docs/testing.md). Every wait is on a condition, never on a fixed time.
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, openSuite, shotDir } from './helpers.mjs';
import { drawnNow as drawnOn, freshPage } from './layout-helpers.mjs';

let server, browser, page;

before(async () => {
  ({ server, browser, page } = await openSuite({ withModule: false }));
});

after(() => closeSuite({ server, browser }));

const fresh = (hash, timeout) => freshPage(page, server, hash, timeout);
const drawnNow = () => drawnOn(page);

/**
 * Problems with the controls of the page as it is: horizontal overflow (of the page or of a scrolling column), and
 * each visible control (opened panels included) that, once scrolled into view, is not wholly in the window or is
 * covered at one of five points by another element.
 */
const controlProblems = () => page.evaluate(() => {
  const problems = [];
  const name = (el) => (el ? `${el.tagName.toLowerCase()}${el.id ? '#' + el.id : ''}${el.className && typeof el.className === 'string' ? '.' + el.className.trim().split(/\s+/).join('.') : ''}` +
    `${el.dataset && el.dataset.tool ? `[${el.dataset.tool}]` : ''}${el.textContent && el.children.length === 0 ? ` "${el.textContent.trim().slice(0, 20)}"` : ''}` : 'nothing');
  const root = document.documentElement;
  if (root.scrollWidth > innerWidth + 0.5) problems.push(`the page is ${root.scrollWidth} px wide in a ${innerWidth} px window`);
  for (const el of document.querySelectorAll('.sidebar, .results, .card, .main, .tabbar, .viewbar, .player, .topbar')) {
    if (el.scrollWidth > el.clientWidth + 1) problems.push(`${name(el)} overflows sideways (${el.scrollWidth} > ${el.clientWidth})`);
  }
  const controls = [...document.querySelectorAll('button, select, input, summary, canvas.map, canvas.plots')]
    .filter((el) => el.checkVisibility({ opacityProperty: true, visibilityProperty: true }) && el.getBoundingClientRect().width > 0);
  for (const el of controls) {
    el.scrollIntoView({ block: 'center', inline: 'center' });
    const r = el.getBoundingClientRect();
    if (r.left < -0.5 || r.top < -0.5 || r.right > innerWidth + 0.5 || r.bottom > innerHeight + 0.5) {
      problems.push(`${name(el)} is not wholly in the window when scrolled to: ${[r.left, r.top, r.right, r.bottom].map(Math.round)}`);
      continue;
    }
    for (const [fx, fy] of [[0.5, 0.5], [0.12, 0.5], [0.88, 0.5], [0.5, 0.15], [0.5, 0.85]]) {
      const x = r.left + r.width * fx, y = r.top + r.height * fy;
      const hit = document.elementFromPoint(x, y);
      if (hit !== el && !el.contains(hit)) { problems.push(`${name(el)} is covered by ${name(hit)} at (${Math.round(x)}, ${Math.round(y)})`); break; }
    }
  }
  window.scrollTo(0, 0);
  for (const el of document.querySelectorAll('.sidebar, .results')) el.scrollTop = 0;
  return { problems, count: controls.length };
});

/** The main map's box, and how much of its canvas the fitted map fills (1: to the fit margins). */
const mapFill = () => page.evaluate(() => {
  const v = window.quadsteerDemo.views.main, m = window.quadsteerDemo.state.doc.map, [ox, oy] = m.origin || [0, 0];
  const [x0, y1] = v.vp.toScreen(ox, oy + m.height), [x1, y0] = v.vp.toScreen(ox + m.width, oy);
  const r = v.canvas.getBoundingClientRect();
  return { width: r.width, height: r.height, fill: Math.max((x1 - x0) / (r.width - 60), (y0 - y1) / (r.height - 60)) };
});

test('at 1024×700 and 1366×768 every control is reachable and uncovered, and the map is at least half the window high; at 1920×1080 nothing is tiny', async () => {
  for (const [width, height] of [[1024, 700], [1366, 768], [1400, 900], [1920, 1080]]) {
    await page.setViewportSize({ width, height });
    await fresh('#preset=env1-s1');
    await page.evaluate(() => document.querySelectorAll('details.panel').forEach((d) => (d.open = true)));
    const { problems, count } = await controlProblems();
    assert.ok(count > 60, `${count} controls checked`);
    assert.deepEqual(problems, [], `${width}×${height}:\n${problems.join('\n')}`);
    const map = await mapFill();
    assert.ok(map.height >= height / 2, `${width}×${height}: the map is ${map.height} px high`);
    assert.ok(map.fill > 0.99, `${width}×${height}: the map fills its canvas (${map.fill})`);
    await page.evaluate(() => document.querySelectorAll('details.panel').forEach((d, i) => (d.open = i < 3)));
    await drawnNow();
    await page.screenshot({ path: path.join(shotDir, `layout-${width}x${height}.png`) });
    await page.screenshot({ path: path.join(shotDir, `layout-${width}x${height}-page.png`), fullPage: true });
    if (width === 1920) {
      assert.ok(map.width >= width / 2, `the map is ${map.width} px wide`);
      const sizes = await page.evaluate(() => ({
        plots: document.querySelector('#plots').getBoundingClientRect().height,
        wheelView: document.querySelector('#wheel-view').getBoundingClientRect().height,
        smallestFont: Math.min(...[...document.querySelectorAll('body *')].filter((el) => el.checkVisibility() && [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim()))
          .map((el) => parseFloat(getComputedStyle(el).fontSize))),
      }));
      assert.ok(sizes.plots >= 250, `the plots are ${sizes.plots} px high`);
      assert.ok(sizes.wheelView >= 170, `the Now card's robot view is ${sizes.wheelView} px high`);
      assert.ok(sizes.smallestFont >= 10.5, `no text smaller than 10.5 px (${sizes.smallestFont})`);
    }
  }
  // a window made larger keeps the map fitted (not drawn at the small window's scale in a corner)
  await page.setViewportSize({ width: 1024, height: 700 });
  await fresh('#preset=env1-s1');
  await page.setViewportSize({ width: 1920, height: 1080 });
  // the map's canvas at 1920 px is 960 px wide (the right-hand side in two columns, docs/web.md "Layout"), at 1024 px 484
  await page.waitForFunction(() => window.quadsteerDemo.views.main.vp.width > 900);
  const grown = await mapFill();
  assert.ok(grown.fill > 0.99, `after the window grew the map fills its canvas again (${grown.fill})`);
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
