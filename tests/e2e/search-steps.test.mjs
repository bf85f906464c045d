// The search, step by step (docs/web.md, "Search tree"): with the search tree on, the panel under the player replays
// the main search's expansions. Stepping to k draws exactly k closed nodes; the open set drawn at k is the one the
// module's own traced result in Node gives by the definition (docs/result-format.md, trace_generated); the connection
// appears at the step the result's first path was found, with a sentence naming its mode and expansion; the controls
// work from the keyboard; and play advances on its own until paused.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { closeSuite, openSuite, shot, waitForPlan } from './helpers.mjs';

const PRESET = 'env1-s2';

let server, browser, page, qs, reference;

before(async () => {
  ({ server, browser, page, qs } = await openSuite());
  await page.setViewportSize({ width: 1366, height: 768 });
  await page.goto(`${server.url}#preset=${PRESET}`);
  const first = await waitForPlan(page, 0, 60000);
  assert.equal(await page.isHidden('#search-steps'), true, 'no player without the search tree');
  await page.check('#show-trace');
  await waitForPlan(page, first.gen, 60000);
  await page.waitForSelector('#search-steps:not([hidden])');
  // the module's own traced result for the text the page planned: the reference for every step
  const text = await page.evaluate(() => window.quadsteerDemo.plans.multi.job.args[0].text);
  reference = qs.planWithTrace(text);
});

after(() => closeSuite({ server, browser }));

/** The open set at step k by its definition, from the module's result in Node. */
function openByDefinition(k) {
  const out = [];
  reference.trace_generated.forEach((g, i) => { if (g.by < k && (g.left < 0 || g.left > k)) out.push(i); });
  return out;
}

/** Waits until the main map has drawn step k of the search; returns what it drew. */
function drawnStep(k) {
  return page.waitForFunction((k) => {
    const v = window.quadsteerDemo.views.main;
    const d = v.drawn && v.drawn.searchSteps;
    return !v.sceneDirty && d && d.step === k && d;
  }, k, { timeout: 10000 }).then((h) => h.jsonValue());
}

const setSlider = (k) => page.$eval('.ss-slider', (s, k) => { s.value = String(k); s.dispatchEvent(new Event('input')); }, k);

test('the page shows the module\'s trace, and the player starts at the last step: the whole tree', async () => {
  // the page holds the nodes as the columns the worker moved to it (web/js/search-nodes.js): read as objects, the
  // module's own planWithTrace() arrays
  const shown = await page.evaluate(async () => {
    const { nodeObjects } = await import('./js/search-nodes.js');
    const r = window.quadsteerDemo.plans.multi.result;
    return { trace: nodeObjects(r.trace), generated: nodeObjects(r.trace_generated), connections: r.trace_connections,
      columns: [r.trace, r.trace_generated].map((c) => Object.keys(c).filter((k) => ArrayBuffer.isView(c[k])).map((k) => `${k}:${c[k].constructor.name}`).sort()) };
  });
  assert.deepEqual(shown.columns, [['mode:Uint8Array', 'parent:Int32Array', 'pose:Float64Array'],
    ['by:Int32Array', 'expanded:Int32Array', 'left:Int32Array', 'mode:Uint8Array', 'pose:Float64Array']], 'typed columns, not objects');
  assert.deepEqual(shown.trace, reference.trace);
  assert.deepEqual(shown.generated, reference.trace_generated);
  assert.deepEqual(shown.connections, reference.trace_connections);
  const K = reference.trace.length;
  assert.equal(K, reference.searches.main.expansions, 'every expansion recorded (under the trace limit)');
  const d = await drawnStep(K);
  assert.equal(d.closed, K);
  assert.equal(Number(await page.$eval('.ss-slider', (s) => s.max)), K);
  assert.match(await page.textContent('.ss-readout'), new RegExp(`Expansion ${K.toLocaleString('en-US')} of ${K.toLocaleString('en-US')}`));
});

test('stepping to k draws exactly k closed nodes and the open set the definition gives', async () => {
  const K = reference.trace.length;
  for (const k of [0, 1, 2, 7, Math.floor(K / 3), Math.floor((2 * K) / 3), K - 1]) {
    await setSlider(k);
    const d = await drawnStep(k);
    assert.equal(d.closed, k, `closed nodes drawn at step ${k}`);
    assert.deepEqual(d.open, openByDefinition(k), `open set at step ${k}`);
    if (k < K) {
      // the node expanded next is one of the open ones (the search expands only open nodes)
      const next = reference.trace_generated.findIndex((g) => g.expanded === k);
      assert.ok(d.open.includes(next), `expansion ${k + 1}'s node is open at step ${k}`);
    }
    if (k > 0) {
      const n = reference.trace[k - 1];
      assert.deepEqual(d.current, { x: n.x, y: n.y, theta: n.theta, mode: n.mode }, `the node of expansion ${k} highlighted`);
      assert.equal(d.children, reference.trace_generated.filter((g) => g.by === k - 1).length);
    } else {
      assert.equal(d.current, null);
      assert.deepEqual(d.open, [0], 'before the first expansion only the start is open');
    }
    const open = d.open.length.toLocaleString('en-US');
    assert.match(await page.textContent('.ss-readout'), new RegExp(`closed ${k.toLocaleString('en-US')} · open ${open}$`));
  }
});

test('the terminal connection appears at the step of the result\'s first path, with its mode and expansion', async () => {
  const first = reference.searches.main.first_solution.expansions;
  const c = reference.trace_connections[0];
  assert.equal(c.expansion + 1, first);
  await setSlider(first - 1);
  const before = await drawnStep(first - 1);
  assert.equal(before.connection, null, 'no connection before its expansion');
  assert.match(await page.textContent('.ss-connection'), new RegExp(`No path yet: the first terminal connection succeeds at expansion ${first}\\.`));
  await page.click('.ss-jump');
  const d = await drawnStep(first);
  assert.deepEqual(d.connection, { expansion: c.expansion, mode: c.mode, word: c.word, cost: c.cost, points: c.points.length });
  assert.ok(c.points.length > 1, 'a curve drawn');
  const line = await page.textContent('.ss-connection');
  assert.equal(line, `Now, at expansion ${first.toLocaleString('en-US')}, the ${c.mode} curve (${c.word}) to the goal was collision-free: the first path, cost ${c.cost.toFixed(2)}.`);
  assert.ok(await page.$eval('.ss-connection', (p) => p.classList.contains('connected')));
  // the last connection is the main search's path: the returned path ends where its curve ends
  const last = reference.trace_connections.at(-1);
  const end = reference.waypoints.at(-1);
  assert.ok(Math.hypot(last.points.at(-1).x - end.x, last.points.at(-1).y - end.y) < 1e-6);
  await shot(page, 'search-steps-connection-1366x768');
});

test('the controls work from the keyboard: step forward and back, play and pause', async () => {
  await setSlider(10);
  await drawnStep(10);
  await page.focus('.ss-forward');
  await page.keyboard.press('Enter');
  assert.equal((await drawnStep(11)).closed, 11);
  await page.keyboard.press(',');
  assert.equal((await drawnStep(10)).closed, 10);
  await page.focus('.ss-back');
  await page.keyboard.press(' ');
  assert.equal((await drawnStep(9)).closed, 9);
  await page.focus('.ss-slider');
  await page.keyboard.press('ArrowRight');
  assert.equal((await drawnStep(10)).closed, 10);
  await page.keyboard.press('Home');
  await drawnStep(0);
  // Play (Space on the button) advances on its own; P on the panel pauses
  await page.selectOption('.ss-speed', '50');
  await page.focus('.ss-play');
  await page.keyboard.press(' ');
  assert.equal(await page.getAttribute('.ss-play', 'aria-pressed'), 'true');
  await page.waitForFunction(() => {
    const d = window.quadsteerDemo.views.main.drawn.searchSteps;
    return d && d.step >= 5;
  }, null, { timeout: 10000 });
  await page.keyboard.press('p');
  assert.equal(await page.getAttribute('.ss-play', 'aria-pressed'), 'false');
  const k = Number(await page.$eval('.ss-slider', (s) => s.value));
  const d = await drawnStep(k);
  assert.ok(k >= 5);
  assert.equal(d.closed, k);
  assert.deepEqual(d.open, openByDefinition(k));
  await page.focus('.ss-slider');
  await page.keyboard.press('End');
  await drawnStep(reference.trace.length);
});

test('play stops at each step where a terminal connection succeeds', async () => {
  await page.selectOption('.ss-speed', '1000');
  await setSlider(0);
  await drawnStep(0);
  for (const c of reference.trace_connections) {
    await page.click('.ss-play');
    await page.waitForFunction(() => document.querySelector('.ss-play').getAttribute('aria-pressed') === 'false', null, { timeout: 20000 });
    const d = await drawnStep(c.expansion + 1);
    assert.equal(d.connection.expansion, c.expansion);
    assert.match(await page.textContent('.ss-connection'), new RegExp(`^Now, at expansion ${c.expansion + 1}, the ${c.mode} curve`));
  }
  await page.click('.ss-play');  // on to the end
  await drawnStep(reference.trace.length);
});

test('the player goes with the search tree: unticked, the panel hides', async () => {
  const gen = await page.evaluate(() => window.quadsteerDemo.gen);
  await page.uncheck('#show-trace');
  await waitForPlan(page, gen, 60000);
  await page.waitForSelector('#search-steps[hidden]', { state: 'attached' });
  await page.waitForFunction(() => {
    const v = window.quadsteerDemo.views.main;
    return !v.sceneDirty && v.drawn.searchSteps === null;
  });
  assert.deepEqual(browser.problems, []);
});
