// The npm package in Chromium, as a web project gets it: the packed tarball installed into an empty site folder,
// served as static files. The browser entry is imported by name through an import map on a page, by path in a
// module worker, and the classic factory is loaded with importScripts() in a classic worker. Each plans the same
// scenario, and each result must equal, number for number, the package's own result in Node.
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { launchBrowser, root } from './helpers.mjs';

const site = fs.mkdtempSync(path.join(os.tmpdir(), 'quadsteer-package-site-'));
const scenario = {
  map: { width: 10, height: 5, obstacles: [{ type: 'rect', x: 4, y: 0, w: 1, h: 3 }] },
  start: { x: 1, y: 1, theta: 0 },
  goal: { x: 9, y: 1, theta: 0 },
};
const summary = `(r) => ({ success: r.success, cost: r.metrics.cost, expansions: r.metrics.expansions,
  modes: r.segments.map((s) => s.mode), poses: Array.from(r.waypointArray) })`;

const page = `<!doctype html><meta charset="utf-8"><title>quadsteer package</title><link rel="icon" href="data:,">
<script type="importmap">{"imports": {"quadsteer": "./node_modules/quadsteer/browser.mjs"}}</script>
<script type="module">
import { loadQuadsteer } from 'quadsteer';
const summary = ${summary};
const text = ${JSON.stringify(JSON.stringify(scenario))};
const fromWorker = (worker) => new Promise((resolve, reject) => {
  worker.onmessage = (e) => resolve(e.data);
  worker.onerror = (e) => reject(new Error(e.message || 'worker error'));
  worker.postMessage(text);
});
try {
  const qs = await loadQuadsteer();
  const page = summary(qs.plan(text));
  const moduleWorker = await fromWorker(new Worker('./module-worker.mjs', { type: 'module' }));
  const classicWorker = await fromWorker(new Worker('./classic-worker.js'));
  window.outcome = { version: qs.version(), page, moduleWorker, classicWorker };
} catch (e) {
  window.outcome = { error: String(e && e.stack || e) };
}
</script>`;

const moduleWorker = `import { loadQuadsteer } from './node_modules/quadsteer/browser.mjs';
const summary = ${summary};
const ready = loadQuadsteer();
self.onmessage = async (e) => postMessage(summary((await ready).plan(e.data)));
`;

const classicWorker = `importScripts('node_modules/quadsteer/dist/quadsteer.js');
const summary = ${summary};
const ready = createQuadsteer({ locateFile: (file) => 'node_modules/quadsteer/dist/' + file });
self.onmessage = async (e) => postMessage(summary((await ready).plan(e.data)));
`;

let server;
let browser;
let reference;

before(async () => {
  const pack = spawnSync(process.execPath, [path.join(root, 'scripts', 'build-package.mjs'), '--pack', site], { encoding: 'utf8' });
  assert.equal(pack.status, 0, pack.stderr);
  const tarball = pack.stdout.trim().split('\n').pop();
  fs.writeFileSync(path.join(site, 'package.json'), JSON.stringify({ name: 'site', private: true, version: '1.0.0' }));
  const install = spawnSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', tarball], { cwd: site, encoding: 'utf8' });
  assert.equal(install.status, 0, install.stderr);
  fs.writeFileSync(path.join(site, 'index.html'), page);
  fs.writeFileSync(path.join(site, 'module-worker.mjs'), moduleWorker);
  fs.writeFileSync(path.join(site, 'classic-worker.js'), classicWorker);

  const { loadQuadsteer } = createRequire(import.meta.url)(path.join(site, 'node_modules', 'quadsteer'));
  const qs = await loadQuadsteer({ root: false });
  reference = { version: qs.version(), plan: eval(summary)(qs.plan(JSON.stringify(scenario))) };

  const child = spawn(process.execPath, [path.join(root, 'scripts', 'serve.mjs'), '--port', '0', '--root', site], { stdio: ['ignore', 'pipe', 'pipe'] });
  const url = await new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/at (http:\/\/\S+)/);
      if (m) resolve(m[1]);
    });
    child.on('exit', (code) => reject(new Error(`serve.mjs exited ${code}`)));
  });
  server = { url, child };
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.child.kill('SIGTERM');
  fs.rmSync(site, { recursive: true, force: true });
});

test('the package plans in a page, a module worker and a classic worker exactly as in Node', async () => {
  assert.equal(reference.plan.success, true, 'the scenario has a path');
  await browser.page.goto(`${server.url}index.html`);
  await browser.page.waitForFunction(() => window.outcome !== undefined, null, { timeout: 60000 });
  const outcome = await browser.page.evaluate(() => window.outcome);
  assert.equal(outcome.error, undefined, outcome.error);
  assert.equal(outcome.version, reference.version);
  assert.deepEqual(outcome.page, reference.plan, 'page');
  assert.deepEqual(outcome.moduleWorker, reference.plan, 'module worker');
  assert.deepEqual(outcome.classicWorker, reference.plan, 'classic worker');
  assert.deepEqual(browser.problems, [], 'no console errors');
});
