// The set-up scripts as a newcomer meets them: scripts/serve.mjs answers --help and refuses unknown options without
// starting a server, and `npm start` (scripts/start.sh) with its port taken stops at once, before any build, naming
// PORT=… in its message.
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import net from 'node:net';
import path from 'node:path';
import { test } from 'node:test';

import { root } from './helpers.mjs';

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
