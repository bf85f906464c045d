#!/usr/bin/env node
// A tiny dependency-free static file server for the browser demo in web/ (docs/web.md).
//   node scripts/serve.mjs [--port N] [--host H] [--root DIR] [--check] [--help]   (env: PORT, HOST; defaults 8080, 127.0.0.1)
// Serves GET/HEAD only, never outside the root, with the MIME types the demo needs (application/wasm for
// WebAssembly.instantiateStreaming). --port 0 picks a free port. Prints "serving DIR at URL" once listening.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
  '.csv': 'text/csv; charset=utf-8',
  '.pgm': 'image/x-portable-graymap',
  '.yaml': 'text/yaml; charset=utf-8',
};

const USAGE = `usage: node scripts/serve.mjs [--port N] [--host H] [--root DIR] [--check]
  Serves the browser demo (default root: web/) on http://HOST:PORT/ (defaults 127.0.0.1 and 8080; env PORT, HOST).
  --port 0 picks a free port. --check only tells whether the port is free: exit 0 if it is, 1 if not.
  --help prints this.`;

/** --name VALUE / --name=VALUE options; anything else is refused before a server starts. */
function parseOptions(argv) {
  const known = { port: true, host: true, root: true, check: false, help: false };
  const out = {};
  for (let i = 0; i < argv.length; ++i) {
    const m = argv[i].match(/^--([a-z]+)(?:=(.*))?$/);
    if (!m || !(m[1] in known)) usage(`unknown argument '${argv[i]}'`);
    const [, name, inline] = m;
    if (!known[name]) {
      if (inline !== undefined) usage(`--${name} takes no value`);
      out[name] = true;
    } else if (inline !== undefined) {
      out[name] = inline;
    } else {
      if (i + 1 >= argv.length) usage(`--${name} needs a value`);
      out[name] = argv[++i];
    }
  }
  return out;
}

function usage(problem) {
  console.error(`serve: ${problem}\n${USAGE}`);
  process.exit(2);
}

const options = parseOptions(process.argv.slice(2));
if (options.help) {
  console.log(USAGE);
  process.exit(0);
}
const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(options.root ?? path.join(here, '..', 'web'));
const host = options.host ?? process.env.HOST ?? '127.0.0.1';
const port = Number(options.port ?? process.env.PORT ?? 8080);
if (!Number.isInteger(port) || port < 0 || port > 65535) usage(`--port: must be an integer from 0 to 65535, got '${options.port ?? process.env.PORT}'`);

if (options.check) {
  // Whether the port can be listened on now (npm start asks before it spends minutes building).
  const probe = http.createServer();
  probe.once('error', () => process.exit(1));
  probe.listen(port, host, () => probe.close(() => process.exit(0)));
} else {
  serve();
}

// Cross-origin isolation: the page may then share memory with its workers (SharedArrayBuffer), which is how it
// stops a running plan without restarting the worker (docs/web.md, "Cancelling a plan"). The page loads nothing
// from other origins, so requiring CORP of embedded resources costs nothing.
const ISOLATION = { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' };

function send(res, status, text) {
  res.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', 'Content-Length': Buffer.byteLength(text) });
  res.end(text);
}

function serve() {
  const server = http.createServer((req, res) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') return send(res, 405, 'method not allowed\n');
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    } catch {
      return send(res, 400, 'bad request\n');
    }
    let file = path.resolve(root, '.' + pathname);
    if (file !== root && !file.startsWith(root + path.sep)) return send(res, 403, 'forbidden\n');
    fs.stat(file, (err, st) => {
      if (!err && st.isDirectory()) {
        if (!pathname.endsWith('/')) {
          res.writeHead(301, { Location: pathname + '/' });
          return res.end();
        }
        file = path.join(file, 'index.html');
      }
      // Opened first, then measured and read through the same descriptor: a file replaced or removed meanwhile
      // (build-web.mjs rewrites web/scenarios/) is a 404 or the old file whole, never a crash of the server.
      fs.open(file, 'r', (err2, fd) => {
        if (err2) return send(res, 404, `not found: ${pathname}\n`);
        fs.fstat(fd, (err3, st2) => {
          if (err3 || !st2.isFile()) {
            fs.close(fd, () => {});
            return send(res, 404, `not found: ${pathname}\n`);
          }
          res.writeHead(200, {
            'Content-Type': MIME[path.extname(file).toLowerCase()] || 'application/octet-stream',
            'Content-Length': st2.size,
            'Cache-Control': 'no-cache',
            ...ISOLATION,
          });
          if (req.method === 'HEAD') {
            fs.close(fd, () => {});
            return res.end();
          }
          const stream = fs.createReadStream(null, { fd });
          stream.on('error', () => res.destroy());
          stream.pipe(res);
        });
      });
    });
  });

  server.on('error', (e) => {
    console.error(`serve: cannot listen on ${host}:${port}: ${e.message}`);
    process.exit(1);
  });
  server.listen(port, host, () => {
    const { port: actual } = server.address();
    if (!fs.existsSync(path.join(root, 'wasm', 'quadsteer.wasm')))
      console.warn(`serve: warning: ${root}/wasm/quadsteer.wasm is missing; run \`npm run build:wasm\``);
    console.log(`serving ${root} at http://${host}:${actual}/`);
  });
  for (const sig of ['SIGINT', 'SIGTERM']) process.on(sig, () => server.close(() => process.exit(0)));
}
