// The npm package as a project outside this repository gets it: `npm pack` of packages/quadsteer (made by
// scripts/build-package.mjs from this build's module), `npm install` of the tarball into an empty temporary folder
// (offline: the package has no dependencies), then the consumer scripts of tests/consumer/node/ run there. They
// import the package by name; their results must equal the native CLI's, number for number, and the TypeScript
// consumer must type-check against the package's declarations.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { before, test } from 'node:test';

import { assertClose, nativePlan, root, tmpDir } from './helpers.mjs';

const consumerSource = path.join(root, 'tests', 'consumer', 'node');
const project = path.join(tmpDir, 'consumer');
const scenarios = ['scenarios/env1-s1.json', 'scenarios/env2-s3.json', 'scenarios/demo-spin.json'];
const version = JSON.parse(fs.readFileSync(path.join(root, 'packages', 'quadsteer', 'package.json'), 'utf8')).version;
let tarball;

function run(command, args, options = {}) {
  const r = spawnSync(command, args, { encoding: 'utf8', maxBuffer: 256 << 20, ...options });
  assert.equal(r.status, 0, `${command} ${args.join(' ')} exited ${r.status}:\n${r.stdout}\n${r.stderr}`);
  return r.stdout;
}

before(() => {
  const packed = run(process.execPath, [path.join(root, 'scripts', 'build-package.mjs'), '--pack', tmpDir]);
  tarball = packed.trim().split('\n').pop();
  fs.mkdirSync(project);
  fs.writeFileSync(path.join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, version: '1.0.0' }));
  run('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', tarball], { cwd: project });
  for (const file of fs.readdirSync(consumerSource)) fs.copyFileSync(path.join(consumerSource, file), path.join(project, file));
});

test('the tarball holds the module, the entries, the declarations, the README and the licence, and nothing else', () => {
  assert.equal(path.basename(tarball), `quadsteer-${version}.tgz`);
  const files = run('tar', ['-tzf', tarball]).trim().split('\n').sort();
  assert.deepEqual(files, [
    'package/LICENSE',
    'package/README.md',
    'package/browser.mjs',
    'package/dist/quadsteer.browser.mjs',
    'package/dist/quadsteer.js',
    'package/dist/quadsteer.wasm',
    'package/index.cjs',
    'package/index.d.mts',
    'package/index.d.ts',
    'package/index.mjs',
    'package/package.json',
  ]);
  const installed = JSON.parse(fs.readFileSync(path.join(project, 'node_modules', 'quadsteer', 'package.json'), 'utf8'));
  assert.equal(installed.version, version);
});

for (const entry of ['example.mjs', 'example.cjs']) {
  test(`${entry} (import by name) prints the CLI's cost and modes`, () => {
    const file = scenarios[0];
    const native = nativePlan(file).result;
    const printed = run(process.execPath, [entry, path.join(root, file)], { cwd: project }).trim();
    assert.equal(printed, `${native.metrics.cost} ${native.segments.map((s) => s.mode).join(' → ')}`);
  });
}

test('plan() and a createPlanner() planner in the installed package equal quadsteer plan --out', () => {
  const files = scenarios.map((file) => path.join(root, file));
  const out = JSON.parse(run(process.execPath, ['results.mjs', ...files], { cwd: project }));
  assert.equal(out.version, version);
  for (const file of scenarios) {
    const native = nativePlan(file).result;
    const { plan, planner } = out.results[path.join(root, file)];
    assertClose(plan, native, { tol: 0, ignore: ['time_ms', 'waypointArray', 'warnings'], where: `${file}: plan()` });
    assert.equal(planner.success, native.success, `${file}: planner success`);
    assert.equal(planner.metrics.expansions, native.metrics.expansions, `${file}: planner expansions`);
    assertClose(planner.metrics.cost_terms, native.metrics.cost_terms, { tol: 0, where: `${file}: planner cost terms` });
    assertClose(planner.segments, native.segments, { tol: 0, where: `${file}: planner segments` });
    assert.deepEqual(planner.waypoints.pose, native.waypoints.flatMap((w) => [w.x, w.y, w.theta]), `${file}: planner poses`);
  }
});

for (const config of ['tsconfig.json', 'tsconfig.bundler.json']) {
  test(`the TypeScript consumer type-checks against the declarations (tsc --noEmit --strict -p ${config})`, () => {
    const tsc = path.join(root, 'node_modules', 'typescript', 'bin', 'tsc');
    const r = spawnSync(process.execPath, [tsc, '-p', path.join(project, config)], { encoding: 'utf8' });
    assert.equal(r.status, 0, `tsc failed:\n${r.stdout}${r.stderr}`);
  });
}

test('the package README\'s first example (also in README.md) runs as written and finds its path', () => {
  const readme = fs.readFileSync(path.join(root, 'packages', 'quadsteer', 'README.md'), 'utf8');
  const code = /```js\n([\s\S]*?)```/.exec(readme)[1];
  assert.ok(code.trim().split('\n').length <= 10, 'the example is at most ten lines');
  const main = fs.readFileSync(path.join(root, 'README.md'), 'utf8');
  assert.ok(main.includes('```js\n' + code + '```'), "the repository's README.md shows the same example");
  fs.writeFileSync(path.join(project, 'readme-example.mjs'), code);
  const printed = run(process.execPath, ['readme-example.mjs'], { cwd: project }).trim();
  const [success, cost, ...modes] = printed.split(' ');
  assert.equal(success, 'true', printed);
  assert.ok(Number(cost) >= 8, `cost ${cost} is at least the 8 m between start and goal`);
  assert.ok(modes.length > 0, printed);
});
