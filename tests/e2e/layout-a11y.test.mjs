// The page's layout and accessibility (docs/web.md, "Layout" and "Accessibility"): the tab bar is the WAI-ARIA tabs
// pattern (each tab names its panel, roving tabindex, Left/Right/Home/End select, the page's shortcuts leave those
// keys to a focused tab); every table cell's text and every other text on the page has a contrast of at least 4.5:1
// on its background (computed from the styles); at 1366×768 the paper's presets show the robot at least 30 px long;
// the map, the player, the status and the robot card are in the window without scrolling at 1024×700, 1366×768
// and 1920×1080; the first-use hint on the map shows on a first visit, covers neither robot, is dismissed by its
// keyboard-reachable × or by the first drag, and stays dismissed; on every preset at those three sizes it covers
// none of the map's title, legend, scale bar, axis labels, start and goal robots, their labels and paths. Every wait
// is on a condition, never a fixed time.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { closeSuite, mapPoint, openSuite, root, shotDir, waitForPlan } from './helpers.mjs';
import { covered, drawnNow as drawnOn, freshPage, mapKeepClear } from './layout-helpers.mjs';

let server, browser, page;

before(async () => {
  ({ server, browser, page } = await openSuite({ withModule: false }));
});

after(() => closeSuite({ server, browser }));

const fresh = (hash, timeout) => freshPage(page, server, hash, timeout);
/** The player paused (a plan plays as it arrives) and the map drawn as it is now. */
const drawnNow = async () => { await page.evaluate(() => window.quadsteerDemo.player.pause()); return drawnOn(page); };
/** The window made width × height, and the map fitted again into its canvas of the new size and drawn. */
async function resized(width, height) {
  await page.setViewportSize({ width, height });
  await page.waitForFunction(() => {
    const v = window.quadsteerDemo.views.main, r = v.canvas.getBoundingClientRect();
    return Math.abs(r.width - v.vp.width) < 1 && Math.abs(r.height - v.vp.height) < 1 && v.fitSize === `${v.vp.width}x${v.vp.height}`;
  });
  return drawnNow();
}
/** A new visit to the page (not a hash change), up to the page's modules having run; no plan waited for. */
async function revisit() {
  await page.goto('about:blank');
  await page.goto(`${server.url}#preset=env1-s1`);
  await page.waitForFunction(() => window.quadsteerDemo && window.quadsteerDemo.dragHint);
}
const meets = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0);
const SIZES = [[1024, 700], [1366, 768], [1920, 1080]];
const TABS = ['plan', 'kinematics', 'curves', 'primitives'];

/** The tabs as the page has them: name, id, aria-selected, tabindex, aria-controls, and the panel it names. */
const tabState = () => page.evaluate(() => [...document.querySelectorAll('.tabs [role="tab"]')].map((t) => {
  const panel = document.getElementById(t.getAttribute('aria-controls') || '');
  return { name: t.dataset.tab, id: t.id, selected: t.getAttribute('aria-selected'), tabIndex: t.tabIndex,
    focused: document.activeElement === t,
    panel: panel && { id: panel.id, role: panel.getAttribute('role'), labelledby: panel.getAttribute('aria-labelledby'), shown: panel.checkVisibility() } };
}));

test('the tab bar is the WAI-ARIA tabs pattern: aria-controls and aria-labelledby, roving tabindex, arrows, Home and End', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  assert.equal(await page.getAttribute('.tabs', 'role'), 'tablist');
  let tabs = await tabState();
  assert.deepEqual(tabs.map((t) => t.name), TABS);
  for (const t of tabs) {
    assert.ok(t.id, `the ${t.name} tab has an id`);
    assert.ok(t.panel, `the ${t.name} tab's aria-controls names an element`);
    assert.equal(t.panel.id, `tab-${t.name}`, `the ${t.name} tab controls its own panel`);
    assert.equal(t.panel.role, 'tabpanel');
    assert.equal(t.panel.labelledby, t.id, `the ${t.name} panel is labelled by its tab`);
  }
  const expect = (name, tabsNow) => {
    for (const t of tabsNow) {
      const on = t.name === name;
      assert.equal(t.selected, String(on), `${t.name}: aria-selected while ${name} is selected`);
      assert.equal(t.tabIndex, on ? 0 : -1, `${t.name}: only the selected tab is in the Tab order`);
      assert.equal(t.focused, on, `${t.name}: the focus is on the selected tab`);
      assert.equal(t.panel.shown, on, `${t.name}: only the selected tab's panel shows`);
    }
  };
  expect('plan', (await tabState()).map((t) => ({ ...t, focused: t.name === 'plan' })));

  // the arrows move the focus and select, leaving the player alone (its shortcut ← → steps the time)
  await page.evaluate(() => { const p = window.quadsteerDemo.player; p.pause(); p.seek(1); });
  await page.focus('#tab-button-plan');
  const steps = [['ArrowRight', 'kinematics'], ['ArrowRight', 'curves'], ['ArrowRight', 'primitives'], ['ArrowRight', 'plan'],
    ['ArrowLeft', 'primitives'], ['Home', 'plan'], ['End', 'primitives'], ['ArrowLeft', 'curves'], ['Home', 'plan']];
  for (const [key, name] of steps) {
    await page.keyboard.press(key);
    await page.waitForFunction((n) => window.quadsteerDemo.ui.tab === n && document.activeElement.dataset.tab === n, name);
    expect(name, await tabState());
  }
  assert.equal(await page.evaluate(() => window.quadsteerDemo.player.t), 1, 'the arrows on a tab never stepped the player');
  // Tab leaves the tab bar for the panel (the other tabs are not in the Tab order)
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.getAttribute('role')), null, 'Tab goes past the other tabs');
  // a click selects too, and moves the roving tabindex
  await page.click('#tab-button-curves');
  tabs = await tabState();
  assert.deepEqual(tabs.filter((t) => t.tabIndex === 0).map((t) => t.name), ['curves']);
  await page.click('#tab-button-plan');
});

/**
 * Every visible text of `scope` (elements with a text node of their own) whose contrast on its background is below
 * 4.5:1 (3:1 for large text), with the colours and ratio. The background is composited from the element up to the
 * first opaque one (white under all); text of a disabled control is left out (WCAG 1.4.3 exempts it).
 */
const lowContrast = (scope) => page.evaluate((scope) => {
  const parse = (c) => { const m = c.match(/[\d.]+/g).map(Number); return { r: m[0], g: m[1], b: m[2], a: m.length > 3 ? m[3] : 1 }; };
  const over = (top, under) => ({ r: top.r * top.a + under.r * (1 - top.a), g: top.g * top.a + under.g * (1 - top.a), b: top.b * top.a + under.b * (1 - top.a), a: 1 });
  const lum = ({ r, g, b }) => {
    const f = (v) => { v /= 255; return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
    return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
  };
  const background = (el) => {
    const layers = [];
    for (let e = el; e; e = e.parentElement) {
      const c = parse(getComputedStyle(e).backgroundColor);
      if (c.a > 0) layers.push(c);
      if (c.a >= 1) break;
    }
    return layers.reverse().reduce((under, top) => over(top, under), { r: 255, g: 255, b: 255, a: 1 });
  };
  const disabled = (el) => el.closest(':disabled, .field.disabled, [aria-disabled="true"]');
  const hex = ({ r, g, b }) => '#' + [r, g, b].map((v) => Math.round(v).toString(16).padStart(2, '0')).join('');
  const out = [];
  let checked = 0;
  for (const el of document.querySelectorAll(scope)) {
    if (![...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim())) continue;
    if (!el.checkVisibility({ opacityProperty: true, visibilityProperty: true }) || disabled(el)) continue;
    const cs = getComputedStyle(el);
    const bg = background(el), fg = over(parse(cs.color), bg);
    const [hi, lo] = [lum(fg), lum(bg)].sort((a, b) => b - a);
    const ratio = (hi + 0.05) / (lo + 0.05);
    const size = parseFloat(cs.fontSize), bold = Number(cs.fontWeight) >= 700;
    const need = size >= 24 || (size >= 18.66 && bold) ? 3 : 4.5;
    checked++;
    if (ratio < need - 1e-9) out.push(`${el.tagName.toLowerCase()}.${[...el.classList].join('.')} "${el.textContent.trim().slice(0, 24)}": ${hex(fg)} on ${hex(bg)} = ${ratio.toFixed(2)}:1`);
  }
  return { checked, low: [...new Set(out)] };
}, scope);

test('every table cell and every other text on the page has a contrast of at least 4.5:1 (zero cells included)', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  // Env1-S1's cost split has zero cells (the baseline's switches, the multi-modal path's reversing)
  assert.ok(await page.$$eval('#cost-split td.zero', (t) => t.length) >= 2, 'the cost split shows zero cells');
  const cells = await lowContrast('table td, table th, table td *, table th *, table caption, table caption *');
  assert.ok(cells.checked > 60, `${cells.checked} table texts checked`);
  assert.deepEqual(cells.low, [], 'table texts under 4.5:1');
  const all = await lowContrast('body *');
  assert.ok(all.checked > 200, `${all.checked} texts checked`);
  assert.deepEqual(all.low, [], 'texts under 4.5:1 on the Plan tab');
  // the dialog's term-by-term tables (their zero cells too)
  await page.click('#btn-why');
  await page.waitForFunction(() => document.querySelector('#why-dialog').open && document.querySelector('#why-dialog table.breakdown td.zero'));
  const dialog = await lowContrast('#why-dialog *');
  assert.ok(dialog.checked > 40, `${dialog.checked} texts of the dialog checked`);
  assert.deepEqual(dialog.low, [], 'texts under 4.5:1 in “Why this path won”');
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('#why-dialog').open);
  // the teaching tabs
  for (const tab of ['kinematics', 'curves', 'primitives']) {
    await page.click(`#tab-button-${tab}`);
    const shown = await lowContrast(`#tab-${tab} *, .tabs *`);
    assert.ok(shown.checked > 3, `${tab}: ${shown.checked} texts checked`);
    assert.deepEqual(shown.low, [], `texts under 4.5:1 on the ${tab} tab`);
  }
  await page.click('#tab-button-plan');
});

test('at 1366×768 the paper’s presets show the robot at least 30 px long at fit zoom', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await fresh('#preset=env1-s1');
  const presets = ['env1-s1', 'env1-s2', 'env1-s3', 'env2-s1', 'env2-s2', 'env2-s3'];
  for (const name of presets) {
    if (name !== 'env1-s1') {
      const g = await page.evaluate(() => window.quadsteerDemo.gen);
      await page.selectOption('#preset', name);
      await waitForPlan(page, g, 60000);
    }
    await drawnNow();
    const seen = await page.evaluate(async () => {
      const { robotOf } = await import('./js/robot-draw.js');
      const app = window.quadsteerDemo, v = app.views.main, m = app.state.doc.map, [ox, oy] = m.origin || [0, 0];
      const [x0, y1] = v.vp.toScreen(ox, oy + m.height), [x1, y0] = v.vp.toScreen(ox + m.width, oy);
      const r = v.canvas.getBoundingClientRect();
      return { length: robotOf(app.state.doc).length * v.vp.scale, autoFit: v.autoFit,
        fill: Math.max((x1 - x0) / (r.width - 60), (y0 - y1) / (r.height - 60)), preset: app.currentPreset };
    });
    assert.equal(seen.preset, name);
    assert.ok(seen.autoFit && seen.fill > 0.99, `${name}: the map is at fit zoom (${seen.fill})`);
    assert.ok(seen.length >= 30, `${name}: the robot is ${seen.length.toFixed(1)} px long on the screen`);
  }
});

/**
 * Which of the named elements are not wholly in the window with the page and every scrolling column at the top:
 * outside the window, clipped by a scrolling ancestor, or covered at their centre.
 */
const notInView = (selectors) => page.evaluate((selectors) => {
  window.scrollTo(0, 0);
  const out = [];
  for (const sel of selectors) {
    const el = document.querySelector(sel);
    if (!el || !el.checkVisibility()) { out.push(`${sel}: not shown`); continue; }
    const r = el.getBoundingClientRect();
    if (r.left < -0.5 || r.top < -0.5 || r.right > innerWidth + 0.5 || r.bottom > innerHeight + 0.5) {
      out.push(`${sel}: ${[r.left, r.top, r.right, r.bottom].map(Math.round)} in a ${innerWidth}×${innerHeight} window`);
      continue;
    }
    for (let a = el.parentElement; a && a !== document.body; a = a.parentElement) {
      const cs = getComputedStyle(a);
      if (cs.overflowY === 'visible' || cs.display === 'contents') continue;
      const c = a.getBoundingClientRect();
      if (r.top < c.top - 0.5 || r.bottom > c.bottom + 0.5) { out.push(`${sel}: clipped by ${a.className || a.id} (scroll to see)`); break; }
    }
    const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
    if (hit !== el && !el.contains(hit)) out.push(`${sel}: covered by ${hit && (hit.id || hit.className)}`);
  }
  return out;
}, selectors);

const IN_VIEW = {
  1024: ['#map', '#btn-play', '#scrubber', '#time', '#plan-status', '#compare', '#wheel-view'],
  1366: ['#map', '#btn-play', '#scrubber', '#time', '#plan-status', '#compare', '#track-toggle', '#wheel-view'],
  1920: ['#map', '#btn-play', '#scrubber', '#time', '#plan-status', '#compare', '#track-toggle', '#wheel-view', '#wheel-readout', '#metrics', '#cost-split', '#plots'],
};

test('the map, the player, the status and the robot card are in the window without scrolling at 1024×700, 1366×768 and 1920×1080', async () => {
  await page.setViewportSize({ width: SIZES[0][0], height: SIZES[0][1] });
  await fresh('#preset=env1-s1');
  // what each teaching tab shows once drawn (the curves and wheel states come from the tools worker), its backing
  // store sized to its box
  const DRAWN = { kinematics: '#kin-readout table', curves: '#curve-table tr[data-mode="spin"]', primitives: '#prim-canvas' };
  for (const [width, height] of SIZES) {
    await resized(width, height);
    assert.deepEqual(await notInView(IN_VIEW[width]), [], `${width}×${height}`);
    for (const tab of TABS) {
      await page.click(`#tab-button-${tab}`);
      if (tab === 'plan') await drawnNow();
      else {
        await page.waitForSelector(DRAWN[tab]);
        await page.waitForFunction((t) => { const c = document.querySelector(`#tab-${t} canvas`); return c.width === Math.round(Math.round(c.getBoundingClientRect().width) * devicePixelRatio); }, tab);
      }
      await page.screenshot({ path: path.join(shotDir, `layout-a11y-${width}x${height}-${tab}.png`) });
    }
    // the teaching tabs' canvases in view too
    for (const [tab, canvas] of [['kinematics', '#kin-canvas'], ['curves', '#curve-canvas'], ['primitives', '#prim-canvas']]) {
      await page.click(`#tab-button-${tab}`);
      assert.deepEqual(await notInView([canvas]), [], `${width}×${height}, ${tab}`);
    }
    await page.click('#tab-button-plan');
  }
});

/** The hint's box and the start's and goal's (footprint with heading handle, and label) in page px. */
const hintAndRobots = () => page.evaluate(async () => {
  const { robotOf } = await import('./js/robot-draw.js');
  const app = window.quadsteerDemo, v = app.views.main, d = app.state.doc, robot = robotOf(d), c = v.canvas.getBoundingClientRect();
  const hint = document.querySelector('#drag-hint'), h = hint.getBoundingClientRect();
  const robots = ['start', 'goal'].map((name) => {
    const p = d[name], cos = Math.cos(p.theta), sin = Math.sin(p.theta);
    const pts = [[robot.length / 2, robot.width / 2], [robot.length / 2, -robot.width / 2], [-robot.length / 2, robot.width / 2], [-robot.length / 2, -robot.width / 2],
      [robot.length / 2 + 0.6, 0]].map(([u, w]) => v.vp.toScreen(p.x + u * cos - w * sin, p.y + u * sin + w * cos));
    const xs = pts.map((q) => c.left + q[0]), ys = pts.map((q) => c.top + q[1]);
    return { name, x0: Math.min(...xs), y0: Math.min(...ys), x1: Math.max(...xs), y1: Math.max(...ys) };
  });
  const labels = (v.drawn.labels || []).map((l) => ({ name: `${l.name} label`, x0: c.left + l.x0, y0: c.top + l.y0, x1: c.left + l.x1, y1: c.top + l.y1 }));
  return { shown: !hint.hidden && hint.checkVisibility(), text: hint.textContent.replace(/\s+/g, ' ').trim(), corner: hint.dataset.corner,
    hint: { x0: h.left, y0: h.top, x1: h.right, y1: h.bottom }, canvas: { x0: c.left, y0: c.top, x1: c.right, y1: c.bottom }, keep: [...robots, ...labels],
    stored: localStorage.getItem('quadsteer:drag-hint-dismissed') };
});

const assertClear = (s, where) => {
  assert.ok(s.shown, `${where}: the hint shows`);
  assert.ok(meets(s.hint, s.canvas), `${where}: the hint is on the map`);
  for (const k of s.keep) assert.ok(!meets(s.hint, k), `${where}: the hint ${JSON.stringify(s.hint)} covers the ${k.name} ${JSON.stringify(k)}`);
};

/** Waits for the hint to have been placed after the latest draw of the map. */
const placed = async () => { await drawnNow(); await page.waitForFunction(() => document.querySelector('#drag-hint').dataset.corner); return hintAndRobots(); };

test('the first-use hint shows on a first visit clear of the robots; its × (by keyboard) or the first drag dismisses it for good', async () => {
  await page.setViewportSize({ width: 1366, height: 768 });
  await page.goto(server.url);
  await page.evaluate(() => localStorage.removeItem('quadsteer:drag-hint-dismissed'));
  await page.setViewportSize({ width: SIZES[0][0], height: SIZES[0][1] });
  await fresh('#preset=env1-s1');
  for (const [width, height] of SIZES) {
    await resized(width, height);
    const s = await placed();
    assert.equal(s.text, 'Drag the start or the goal robot to move it; its round handle turns it. ×');
    assertClear(s, `${width}×${height}`);
    await page.screenshot({ path: path.join(shotDir, `layout-a11y-hint-${width}x${height}.png`) });
  }
  // a robot brought under the hint: it goes to another corner
  await resized(1366, 768);
  let s = await placed();
  const corner = s.corner;
  const spot = await page.evaluate((h) => {
    const v = window.quadsteerDemo.views.main, c = v.canvas.getBoundingClientRect();
    return v.vp.toWorld((h.x0 + h.x1) / 2 - c.left, (h.y0 + h.y1) / 2 - c.top);
  }, s.hint);
  const g = await page.evaluate(() => window.quadsteerDemo.gen);
  await page.evaluate(([x, y]) => window.quadsteerDemo.state.edit((d) => { d.goal = { ...d.goal, x: +x.toFixed(2), y: +y.toFixed(2) }; }, 'param'), spot);
  await waitForPlan(page, g, 60000);
  s = await placed();
  assert.notEqual(s.corner, corner, 'the hint left the corner the goal came to');
  assertClear(s, 'the goal where the hint was');
  assert.equal(s.stored, null, 'an edit in the fields does not dismiss it');

  // the × is reached by the keyboard from the map, and dismisses it for good
  await page.focus('#map');
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.className), 'drag-hint-close', 'Tab from the map reaches the hint’s ×');
  assert.equal(await page.getAttribute('.drag-hint-close', 'aria-label'), 'Dismiss the hint');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.querySelector('#drag-hint').hidden);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'map', 'the focus goes back to the map');
  assert.equal(await page.evaluate(() => localStorage.getItem('quadsteer:drag-hint-dismissed')), '1');
  await revisit();
  assert.equal(await page.isHidden('#drag-hint'), true, 'dismissed: not shown on the next visit');

  // a first visit again: the first drag of a robot dismisses it, for good too
  await page.evaluate(() => localStorage.removeItem('quadsteer:drag-hint-dismissed'));
  await fresh('#preset=env1-s1');
  assert.ok((await placed()).shown);
  const start = await page.evaluate(() => ({ ...window.quadsteerDemo.state.doc.start }));
  const a = await mapPoint(page, start.x, start.y), b = await mapPoint(page, start.x - 0.3, start.y);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 4 });
  assert.equal(await page.isVisible('#drag-hint'), true, 'still shown while the drag goes on');
  await page.mouse.up();
  await page.waitForFunction(() => document.querySelector('#drag-hint').hidden);
  assert.equal(await page.evaluate(() => localStorage.getItem('quadsteer:drag-hint-dismissed')), '1');
  await revisit();
  assert.equal(await page.isHidden('#drag-hint'), true, 'dragged once: not shown on the next visit');
});

test('on every preset at 1024×700, 1366×768 and 1920×1080 the hint covers none of the band, the axis labels, the robots, their labels and the paths', async () => {
  const presets = JSON.parse(fs.readFileSync(path.join(root, 'web', 'scenarios', 'index.json'), 'utf8')).presets.map((p) => p.name);
  assert.ok(presets.length >= 10, `the presets: ${presets.join(', ')}`);
  await page.setViewportSize({ width: SIZES[0][0], height: SIZES[0][1] });
  await page.goto(server.url);
  await page.evaluate(() => localStorage.removeItem('quadsteer:drag-hint-dismissed'));
  for (const preset of presets) {
    await page.setViewportSize({ width: SIZES[0][0], height: SIZES[0][1] });
    await fresh(`#preset=${preset}`);
    for (const [width, height] of SIZES) {
      await resized(width, height);
      const s = await placed(), where = `${preset} at ${width}×${height}`;
      assert.ok(s.shown, `${where}: the hint shows`);
      assert.ok(s.hint.x0 >= s.canvas.x0 && s.hint.y0 >= s.canvas.y0 && s.hint.x1 <= s.canvas.x1 && s.hint.y1 <= s.canvas.y1,
        `${where}: the hint ${JSON.stringify(s.hint)} is on the map's canvas ${JSON.stringify(s.canvas)}`);
      assert.deepEqual(covered(s.hint, await mapKeepClear(page)), [], `${where}: the hint ${JSON.stringify(s.hint)} (${s.corner}) covers nothing of these`);
      const clip = await page.$eval('.map-row', (el) => el.getBoundingClientRect().toJSON());
      await page.screenshot({ path: path.join(shotDir, `layout-a11y-hint-${preset}-${width}x${height}.png`), clip });
    }
  }
});

test('no console errors, page errors or unhandled rejections', () => {
  assert.deepEqual(browser.problems, []);
});
