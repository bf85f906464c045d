// Shared by the browser tests: the static server (scripts/serve.mjs on a free port), Debian's Chromium driven by
// playwright-core (never `npx playwright install`: no browser downloads here), the WebAssembly module in Node for
// reference results, and screenshots under build/e2e/.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { chromium } from 'playwright-core';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const shotDir = path.join(root, 'build', 'e2e');
fs.mkdirSync(shotDir, { recursive: true });

const CHROMIUM = process.env.QUADSTEER_CHROMIUM || '/usr/bin/chromium';
const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'];

/** The module in Node (the factory with the .wasm bytes: Node's fetch breaks the loader otherwise). */
export async function loadModule() {
  const createQuadsteer = createRequire(import.meta.url)('../../web/wasm/quadsteer.js');
  return createQuadsteer({ wasmBinary: fs.readFileSync(path.join(root, 'web', 'wasm', 'quadsteer.wasm')) });
}

/** scripts/serve.mjs on a free port: {url, stop()}. */
export async function startServer() {
  const child = spawn(process.execPath, [path.join(root, 'scripts', 'serve.mjs'), '--port', '0'], {
    cwd: root, stdio: ['ignore', 'pipe', 'pipe'],
  });
  let err = '';
  child.stderr.on('data', (d) => (err += d));
  const url = await new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`serve.mjs did not start: ${err}`)), 10000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/at (http:\/\/\S+)/);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    child.on('exit', (code) => reject(new Error(`serve.mjs exited ${code}: ${err}`)));
  });
  return {
    url,
    stop: () => new Promise((resolve) => { child.once('exit', resolve); child.kill('SIGTERM'); }),
  };
}

/** Chromium with a fresh profile; every console error, page error and unhandled rejection is collected. */
export async function launchBrowser() {
  const userDir = fs.mkdtempSync(path.join(os.tmpdir(), 'quadsteer-e2e-'));
  const context = await chromium.launchPersistentContext(userDir, {
    executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS,
    viewport: { width: 1440, height: 900 }, acceptDownloads: true,
  });
  const problems = [];
  await context.addInitScript(() => {
    window.addEventListener('unhandledrejection', (e) => {
      console.error(`unhandled rejection: ${e.reason && e.reason.stack ? e.reason.stack : e.reason}`);
    });
  });
  const watch = (page) => {
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  };
  context.on('page', watch);
  context.pages().forEach(watch);
  const page = context.pages()[0] || (await context.newPage());
  return {
    context, page, problems,
    close: async () => { await context.close(); fs.rmSync(userDir, { recursive: true, force: true }); },
  };
}

export const shot = (page, name) => page.screenshot({ path: path.join(shotDir, `${name}.png`) });

/** Screen position (page CSS px) of a world point on the main map canvas. */
export async function mapPoint(page, x, y, canvas = 'main') {
  return page.evaluate(([x, y, canvas]) => {
    const view = window.quadsteerDemo.views[canvas];
    const [sx, sy] = view.vp.toScreen(x, y);
    const r = view.canvas.getBoundingClientRect();
    return { x: r.left + sx, y: r.top + sy };
  }, [x, y, canvas]);
}

/** Drags the mouse between two world points on the map, in steps (as a person would). */
export async function dragOnMap(page, [x0, y0], [x1, y1]) {
  const a = await mapPoint(page, x0, y0), b = await mapPoint(page, x1, y1);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 8 });
  await page.mouse.up();
}

/** Waits until the multi-modal plan of a generation after `afterGen` is shown; returns the page's plan summary. */
export async function waitForPlan(page, afterGen = 0, timeout = 20000) {
  await page.waitForFunction((g) => {
    const app = window.quadsteerDemo;
    const m = app && app.plans.multi;
    return m && m.job.gen > g && app.rows.multi.state === 'done' && !app.baselineJob &&
      app.rows.baseline.state !== 'pending';
  }, afterGen, { timeout });
  return page.evaluate(() => {
    const app = window.quadsteerDemo;
    const r = app.plans.multi.result;
    return { gen: app.plans.multi.job.gen, success: r.success, reason: r.reason, metrics: r.metrics,
      waypoints: r.waypoints.map((w) => [w.x, w.y, w.theta]), scenario: app.state.toText() };
  });
}

/** Does the robot's footprint at (x, y, theta) meet the axis-aligned box? (separating axes) */
export function footprintMeetsBox({ x, y, theta }, robot, box) {
  const c = Math.cos(theta), s = Math.sin(theta), hl = robot.length / 2, hw = robot.width / 2;
  const corners = [[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]].map(([u, v]) => [x + u * c - v * s, y + u * s + v * c]);
  const boxCorners = [[box.x0, box.y0], [box.x1, box.y0], [box.x1, box.y1], [box.x0, box.y1]];
  const axes = [[1, 0], [0, 1], [c, s], [-s, c]];
  for (const [ax, ay] of axes) {
    const p = corners.map(([px, py]) => px * ax + py * ay), q = boxCorners.map(([px, py]) => px * ax + py * ay);
    if (Math.max(...p) < Math.min(...q) || Math.max(...q) < Math.min(...p)) return false;
  }
  return true;
}

/**
 * Waits until both planners have answered one request after `afterGen` and the page shows those answers; returns
 * that generation. `whyShown`: the Why card has its answer too; `ofStateShown`: the request was the scenario shown.
 */
export async function waitForBothPlans(page, afterGen, { whyShown = false, ofStateShown = false, timeout = 60000 } = {}) {
  const h = await page.waitForFunction(([g, whyShown, ofStateShown]) => {
    const app = window.quadsteerDemo, { multi, baseline } = app.plans;
    return multi && baseline && multi.job.gen > g && baseline.job.gen === multi.job.gen && !app.baselineJob &&
      app.rows.multi.state === 'done' && app.rows.baseline.state === 'done' &&
      app.rows.multi.result === multi.result && app.rows.baseline.result === baseline.result &&
      (!whyShown || document.querySelector('#why-won').dataset.kind !== 'pending') &&
      (!ofStateShown || multi.job.args[0].text === app.state.toText()) && multi.job.gen;
  }, [afterGen, whyShown, ofStateShown], { timeout });
  return h.jsonValue();
}

/** Does something that edits the scenario and waits for the re-planned result (of both planners). */
export async function replanAfter(page, action) {
  const before = await page.evaluate(() => window.quadsteerDemo.gen);
  await action();
  return waitForPlan(page, before);
}

/** Types a value into a field and presses Enter, as a person would. */
export async function typeValue(page, selector, value) {
  await page.fill(selector, String(value));
  await page.press(selector, 'Enter');
}

/** What every browser suite starts with: the page server, the browser and its page, and the WASM module in Node
 *  (the reference the page is compared with) unless `withModule` is false. */
export async function openSuite({ withModule = true } = {}) {
  const [server, browser, qs] = await Promise.all([startServer(), launchBrowser(), withModule ? loadModule() : null]);
  return { server, browser, page: browser.page, qs };
}

/** Closes what openSuite opened, as much of it as was opened. */
export async function closeSuite({ server, browser } = {}) {
  if (browser) await browser.close();
  if (server) await server.stop();
}

/** A fresh page (not a hash change in the same document) at `hash`, its first plan shown; returns waitForPlan's. */
export async function loadFresh(page, url, hash, timeout = 60000) {
  await page.goto('about:blank');
  await page.goto(`${url}${hash}`);
  return waitForPlan(page, 0, timeout);
}

/** The scenario texts the page sent for the plans it shows: {multi, baseline} (the workers' requests). */
export const plannedTexts = (page) => page.evaluate(() => {
  const { plans } = window.quadsteerDemo;
  return { multi: plans.multi.job.args[0].text, baseline: plans.baseline.job.args[0].text };
});
