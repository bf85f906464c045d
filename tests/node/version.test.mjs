// One version number (docs/versioning.md): CMake's project() and every place that repeats it — both package.json
// files, the CLI's --version, the module's version(), the changelog's newest entry — say the same.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { qs, root, runCli } from './helpers.mjs';

const cmake = /project\(\s*quadsteer\s+VERSION\s+([0-9]+\.[0-9]+\.[0-9]+)/.exec(
  fs.readFileSync(path.join(root, 'CMakeLists.txt'), 'utf8'),
)?.[1];
const readJson = (file) => JSON.parse(fs.readFileSync(path.join(root, file), 'utf8'));

test('CMakeLists.txt names a MAJOR.MINOR.PATCH version', () => {
  assert.match(String(cmake), /^\d+\.\d+\.\d+$/);
});

test('both package.json files carry the CMake version', () => {
  assert.equal(readJson('packages/quadsteer/package.json').version, cmake, 'packages/quadsteer/package.json');
  assert.equal(readJson('package.json').version, cmake, 'package.json');
});

test('quadsteer --version and the module\'s version() print it', () => {
  const run = runCli(['--version']);
  assert.equal(run.status, 0, run.stderr);
  assert.equal(run.stdout.trim().split('\n')[0].split(' ')[1], cmake, `quadsteer --version printed ${run.stdout}`);
  assert.equal(qs.version(), cmake);
});

test('CHANGELOG.md\'s newest entry is this version, and every entry is dated and newer than the one after', () => {
  const text = fs.readFileSync(path.join(root, 'CHANGELOG.md'), 'utf8');
  const entries = [...text.matchAll(/^## \[(\d+\.\d+\.\d+)\] — (\d{4}-\d{2}-\d{2})$/gm)].map((m) => ({
    version: m[1],
    date: m[2],
  }));
  assert.ok(entries.length > 0, 'no "## [X.Y.Z] — YYYY-MM-DD" entry');
  assert.equal(entries[0].version, cmake, 'the newest entry');
  const key = (v) => v.split('.').map(Number).reduce((a, n) => a * 1000 + n, 0);
  for (let i = 1; i < entries.length; i++) {
    assert.ok(key(entries[i - 1].version) > key(entries[i].version), `${entries[i - 1].version} before ${entries[i].version}`);
    assert.ok(entries[i - 1].date >= entries[i].date, `${entries[i - 1].version}'s date`);
  }
});
