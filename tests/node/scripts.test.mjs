// The set-up scripts as a newcomer meets them: scripts/serve.mjs answers --help and refuses unknown options without
// starting a server, and `npm start` (scripts/start.sh) with its port taken stops at once, before any build, naming
// PORT=… in its message. The docs' tables of results are the scripts' output, rerun on a few cases (objective-table,
// tracking-table, benchmark-tables).
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { cli, root } from './helpers.mjs';

const serve = path.join(root, 'scripts', 'serve.mjs');

function run(args, options = {}) {
  return spawnSync(process.execPath, [serve, ...args], { encoding: 'utf8', timeout: 10000, ...options });
}

test('serve.mjs --help prints its usage and exits 0; unknown options exit 2; neither starts a server', () => {
  const help = run(['--help']);
  assert.equal(help.status, 0);
  assert.match(help.stdout, /^usage: node scripts\/serve\.mjs/);
  assert.doesNotMatch(help.stdout, /serving/);
  for (const args of [['--bogus'], ['--port'], ['--port', 'x'], ['extra'], ['--help=yes']]) {
    const r = run(args);
    assert.equal(r.status, 2, `${args.join(' ')}: ${r.stderr}`);
    assert.match(r.stderr, /^serve: /);
    assert.doesNotMatch(r.stdout, /serving/);
  }
});

/** A listening socket on a free port: {port, close()}. */
function occupyPort() {
  return new Promise((resolve) => {
    const server = net.createServer();
    server.listen(0, '127.0.0.1', () => resolve({ port: server.address().port, close: () => server.close() }));
  });
}

test('serve.mjs --check tells a free port from a taken one', async () => {
  const busy = await occupyPort();
  try {
    assert.equal(run(['--check', '--port', String(busy.port)]).status, 1);
  } finally {
    busy.close();
  }
  assert.equal(run(['--check', '--port', '0']).status, 0);
});

test('npm start with its port taken stops before building, and says PORT=… npm start', async () => {
  const busy = await occupyPort();
  try {
    const started = Date.now();
    const child = spawn('bash', [path.join(root, 'scripts', 'start.sh')], {
      cwd: root, env: { ...process.env, PORT: String(busy.port) }, stdio: ['ignore', 'pipe', 'pipe'],
    });
    let out = '';
    child.stdout.on('data', (d) => (out += d));
    child.stderr.on('data', (d) => (out += d));
    const code = await new Promise((resolve) => child.on('exit', resolve));
    assert.equal(code, 2, out);
    assert.match(out, new RegExp(`port ${busy.port} on 127\\.0\\.0\\.1 is in use`));
    assert.match(out, new RegExp(`PORT=${busy.port + 1} npm start`));
    assert.doesNotMatch(out, /== \[ [0-9:]+ \] setup ==/, 'it stopped before the set-up phase');
    assert.ok(Date.now() - started < 10000, 'at once');
  } finally {
    busy.close();
  }
});

test('the cost-and-time table of docs/planner.md and the README is scripts/objective-table.mjs\'s output', () => {
  const docs = ['docs/planner.md', 'README.md'].map((f) => fs.readFileSync(path.join(root, f), 'utf8'));
  const files = ['env1-s1', 'env2-s3'].map((n) => path.join(root, 'scenarios', `${n}.json`));
  const r = spawnSync(process.execPath, [path.join(root, 'scripts', 'objective-table.mjs'), '--bin', cli, ...files],
    { encoding: 'utf8', timeout: 120000 });
  assert.equal(r.status, 0, r.stderr);
  const rows = r.stdout.trim().split('\n');
  assert.equal(rows.length, 2 + 2 * files.length);  // header, rule, one row per scenario and objective
  for (const row of rows) for (const [i, text] of docs.entries()) assert.ok(text.includes(row), `${i ? 'README' : 'planner.md'} lacks: ${row}`);
});

test('the tracking tables of docs/tracking.md and the README are scripts/tracking-table.mjs\'s output', () => {
  const docs = ['docs/tracking.md', 'README.md'].map((f) => fs.readFileSync(path.join(root, f), 'utf8'));
  const files = ['env1-s1', 'env2-s3'].map((n) => path.join(root, 'scenarios', `${n}.json`));
  const r = spawnSync(process.execPath, [path.join(root, 'scripts', 'tracking-table.mjs'), '--bin', cli, ...files],
    { encoding: 'utf8', timeout: 120000 });
  assert.equal(r.status, 0, r.stderr);
  const rows = r.stdout.trim().split('\n').filter((row) => row.startsWith('| env'));
  assert.equal(rows.length, 2 * files.length);  // one row per scenario in each table
  for (const row of rows) assert.ok(docs[0].includes(row), `tracking.md lacks: ${row}`);
  // The README carries the first table (errors of the smoothed trajectory).
  for (const row of rows.slice(0, files.length)) assert.ok(docs[1].includes(row), `README lacks: ${row}`);
});

test('docs/benchmarks.md\'s TPCAP failures and maze-32-32-4 queries are what bench-external prints, rerun on its expansion budget', () => {
  // A cheap part of `node scripts/benchmark-tables.mjs all`: TPCAP's five baseline failures (two of them end at the
  // expansion budget, so the check fails if a clock decides them) and the first 12 maze-32-32-4 queries (infeasible
  // ones, a baseline no_path the multi-modal planner solves). About 10 s of CPU time.
  const script = path.join(root, 'scripts', 'benchmark-tables.mjs');
  const data = path.join(root, 'benchmarks', 'external');
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'benchmark-tables-'));
  try {
    const tpcap = path.join(work, 'tpcap'), maze = path.join(work, 'maze');
    fs.mkdirSync(tpcap);
    fs.mkdirSync(maze);
    for (const n of [1, 4, 7, 13, 20]) fs.copyFileSync(path.join(data, 'tpcap', `Case${n}.csv`), path.join(tpcap, `Case${n}.csv`));
    for (const f of ['maze-32-32-4-random-1.scen', 'maze-32-32-4.map']) fs.copyFileSync(path.join(data, 'movingai', f), path.join(maze, f));
    const check = (...args) => spawnSync(process.execPath, [script, '--bin', cli, ...args], { encoding: 'utf8', timeout: 180000 });
    const t = check('tpcap', '--dir', tpcap);
    assert.equal(t.status, 0, t.stderr);
    assert.match(t.stdout, /: 7 lines of `quadsteer bench-external tpcap --dir .*` match docs\/benchmarks\.md$/m);  // 5 cases, failures, budget
    const m = check('movingai', '--dir', maze, '--queries', '12');
    assert.equal(m.status, 0, m.stderr);
    assert.match(m.stdout, /: 15 lines of /);  // 12 cases, failures, infeasible, budget
  } finally {
    fs.rmSync(work, { recursive: true, force: true });
  }
});

test('bench-wasm.mjs runs as many plans as --repeat asks, and says when it rounds up', () => {
  const run = (repeat) => spawnSync(process.execPath,
    [path.join(root, 'scripts', 'bench-wasm.mjs'), '--repeat', String(repeat), path.join(root, 'scenarios', 'env2-s2.json')],
    { encoding: 'utf8', timeout: 240000, cwd: root, env: { ...process.env, QUADSTEER_CLI: cli } });
  const three = run(3);
  assert.equal(three.status, 0, three.stderr);
  assert.match(three.stdout, /: 3 plans per scenario and side, in 3 alternating rounds of 1;/);
  const odd = run(12);
  assert.equal(odd.status, 0, odd.stderr);
  assert.match(odd.stdout, /: 20 plans per scenario and side \(--repeat 12 rounded up\), in 10 alternating rounds of 2;/);
});

test('the tarball `npm pack` leaves, as the README says to run it, is ignored by git', () => {
  for (const file of ['quadsteer-0.3.0.tgz', 'packages/quadsteer/quadsteer-0.3.0.tgz']) {
    const r = spawnSync('git', ['check-ignore', '--no-index', '-q', file], { cwd: root });
    assert.equal(r.status, 0, `${file} is not ignored`);
  }
});
