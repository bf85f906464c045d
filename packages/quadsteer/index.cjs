// The Node entry of the quadsteer package (CommonJS; index.mjs re-exports it for `import`). It hands the module
// its .wasm bytes — this Emscripten's own Node loader fails to read them under Node ≥ 18's global fetch — and, by
// default, mounts the working directory so scenario files' "map.image" paths resolve as in the CLI.
'use strict';

const fs = require('fs');
const path = require('path');

const DIST = path.join(__dirname, 'dist');
const OPTIONS = ['root', 'wasmBinary', 'dir'];

function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'string') return `the string "${value}"`;
  return typeof value === 'object' ? 'an object' : `${typeof value} ${String(value)}`;
}

function checkOptions(options) {
  if (options === null || typeof options !== 'object' || Array.isArray(options))
    throw new TypeError(`loadQuadsteer: options must be an object such as {root: false}, got ${describe(options)}`);
  for (const key of Object.keys(options)) {
    if (!OPTIONS.includes(key))
      throw new TypeError(`loadQuadsteer: options.${key}: unknown option (known: ${OPTIONS.join(', ')})`);
  }
  const { root, wasmBinary, dir } = options;
  if (root !== undefined && root !== false && (typeof root !== 'string' || root === ''))
    throw new TypeError(`loadQuadsteer: options.root must be a folder path or false, got ${describe(root)}`);
  if (wasmBinary !== undefined && !(wasmBinary instanceof Uint8Array || wasmBinary instanceof ArrayBuffer))
    throw new TypeError(`loadQuadsteer: options.wasmBinary must be a Uint8Array or ArrayBuffer, got ${describe(wasmBinary)}`);
  if (dir !== undefined && (typeof dir !== 'string' || dir === ''))
    throw new TypeError(`loadQuadsteer: options.dir must be a folder path, got ${describe(dir)}`);
}

/**
 * Loads one instance of the module. Each call gives a new, independent instance.
 * @param {{root?: string|false, wasmBinary?: Uint8Array|ArrayBuffer, dir?: string}} [options]
 *   root: host folder mounted at the same path in the module's file system and made its working directory
 *   (default process.cwd(); false mounts nothing). wasmBinary: the module's bytes (default: read from the
 *   package). dir: a folder holding another quadsteer.js + quadsteer.wasm pair (a development build).
 * @returns {Promise<object>} version, validateScenario, plan, planWithTrace, createPlanner, curve, … (README.md)
 */
async function loadQuadsteer(options = {}) {
  checkOptions(options);
  const dir = options.dir ? path.resolve(options.dir) : DIST;
  const createQuadsteer = require(path.join(dir, 'quadsteer.js'));
  const wasmBinary = options.wasmBinary || fs.readFileSync(path.join(dir, 'quadsteer.wasm'));
  const module = await createQuadsteer({ wasmBinary });
  const root = options.root === undefined ? process.cwd() : options.root;
  if (root) {
    const host = path.resolve(root);
    const FS = module.FS;
    FS.mkdirTree(host);
    FS.mount(FS.filesystems.NODEFS, { root: host }, host);
    FS.chdir(host);
  }
  return module;
}

module.exports = { loadQuadsteer, default: loadQuadsteer };
