// Shared by the Node tests of the WebAssembly module: the module (loaded once per test file), the native CLI
// (built by scripts/test.sh before these run), the scenarios, and a tolerant deep comparison.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const cli = process.env.QUADSTEER_CLI || path.join(root, 'build', 'native', 'quadsteer');

const require = createRequire(import.meta.url);
const { loadQuadsteer } = require(path.join(root, 'wasm', 'node.js'));

/** The module, with the repository mounted as its working directory (map.image paths resolve as in the CLI). */
export const qs = await loadQuadsteer({ root, dir: process.env.QUADSTEER_WASM_DIR });

/** Every scenario file, relative to the repository (as the CLI is given it). */
export const scenarioFiles = fs
  .readdirSync(path.join(root, 'scenarios'))
  .filter((f) => f.endsWith('.json'))
  .sort()
  .map((f) => path.join('scenarios', f));

export const readText = (file) => fs.readFileSync(path.join(root, file), 'utf8');

export const tmpDir = fs.mkdtempSync(path.join(os.tmpdir(), 'quadsteer-node-test-'));
process.on('exit', () => fs.rmSync(tmpDir, { recursive: true, force: true }));

/** Runs the native CLI in the repository folder. */
export function runCli(args) {
  if (!fs.existsSync(cli)) throw new Error(`${cli} not found: run \`bash scripts/build.sh native\` first`);
  return spawnSync(cli, args, { cwd: root, encoding: 'utf8', maxBuffer: 256 << 20 });
}

let outCount = 0;
/** `quadsteer plan FILE --out tmp.json [extra…]`: the exit status, stderr and the parsed result. */
export function nativePlan(file, extra = []) {
  const out = path.join(tmpDir, `result-${++outCount}.json`);
  const run = runCli(['plan', file, '--out', out, ...extra]);
  assert.ok(run.status === 0 || run.status === 3, `native plan ${file} exited ${run.status}: ${run.stderr}`);
  return { status: run.status, stderr: run.stderr, result: JSON.parse(fs.readFileSync(out, 'utf8')) };
}

/** What the CLI prints after "error: ", one issue per line (the message the JS API's Error carries). */
export function cliErrorMessage(stderr) {
  return stderr
    .split('\n')
    .filter((line) => line.startsWith('error: '))
    .map((line) => line.slice('error: '.length))
    .join('\n');
}

/** Writes `text` to a scenario file in the temporary folder and returns its path. */
let fileCount = 0;
export function writeScenario(text) {
  const file = path.join(tmpDir, `scenario-${++fileCount}.json`);
  fs.writeFileSync(file, text);
  return file;
}

/**
 * Deep equality where numbers may differ by `tol` (angles also across the ±π seam: the two builds use different
 * libm implementations); `ignore` names keys left out of the comparison at any depth.
 */
export function assertClose(actual, expected, { tol = 1e-9, ignore = [], where = 'result' } = {}) {
  if (typeof expected === 'number' && typeof actual === 'number') {
    const d = Math.abs(actual - expected);
    const close = d <= tol || (Math.abs(actual) > 3 && Math.abs(expected) > 3 && Math.abs(d - 2 * Math.PI) <= tol);
    assert.ok(close, `${where}: ${actual} (WASM) differs from ${expected} (native) by ${d}`);
    return;
  }
  if (Array.isArray(expected)) {
    assert.ok(Array.isArray(actual), `${where}: expected an array`);
    assert.equal(actual.length, expected.length, `${where}: length`);
    expected.forEach((e, i) => assertClose(actual[i], e, { tol, ignore, where: `${where}[${i}]` }));
    return;
  }
  if (expected !== null && typeof expected === 'object') {
    assert.ok(actual !== null && typeof actual === 'object', `${where}: expected an object`);
    const keys = (o) => Object.keys(o).filter((k) => !ignore.includes(k)).sort();
    assert.deepEqual(keys(actual), keys(expected), `${where}: keys`);
    for (const k of keys(expected)) assertClose(actual[k], expected[k], { tol, ignore, where: `${where}.${k}` });
    return;
  }
  assert.equal(actual, expected, where);
}

/** A small, fast problem: 1.5 m straight ahead in an empty 4 m × 3 m room. */
export const smallScenario = JSON.stringify({
  name: 'small',
  map: { width: 4, height: 3, resolution: 0.05, obstacles: [{ type: 'circle', x: 3.6, y: 2.6, r: 0.2 }] },
  start: { x: 1.0, y: 1.5, theta: 0 },
  goal: { x: 2.5, y: 1.5, theta: 0 },
});
