// Loads the quadsteer WebAssembly module in Node (CommonJS; `import` works too). docs/wasm.md explains why:
// the artifact is the plain MODULARIZE factory also used by the browser worker, and this Emscripten's Node
// loader must be handed the .wasm bytes (with Node ≥ 18's global fetch it otherwise fails to load them).
//
//   const { loadQuadsteer } = require('./wasm/node.js');
//   const qs = await loadQuadsteer();
//   const result = qs.plan(fs.readFileSync('scenarios/demo-corridor.json', 'utf8'));
'use strict';

const fs = require('fs');
const path = require('path');

const DEFAULT_DIR = path.join(__dirname, '..', 'web', 'wasm');

/**
 * @param {object} [options]
 * @param {string} [options.dir]  folder holding quadsteer.js and quadsteer.wasm (default: web/wasm of this checkout)
 * @param {string|false} [options.root]  host folder mounted at the same path in the module's file system and made
 *   its working directory, so scenario files' "map.image" paths resolve as in the CLI (default: process.cwd();
 *   false: mount nothing)
 * @returns {Promise<object>} the module: version, validateScenario, plan, planWithTrace, curve, wheelStates, …
 */
async function loadQuadsteer(options = {}) {
  const dir = path.resolve(options.dir || DEFAULT_DIR);
  const root = options.root === undefined ? process.cwd() : options.root;
  const createQuadsteer = require(path.join(dir, 'quadsteer.js'));
  const module = await createQuadsteer({ wasmBinary: fs.readFileSync(path.join(dir, 'quadsteer.wasm')) });
  if (root) {
    const host = path.resolve(root);
    const FS = module.FS;
    FS.mkdirTree(host);
    FS.mount(FS.filesystems.NODEFS, { root: host }, host);
    FS.chdir(host);
  }
  return module;
}

module.exports = { loadQuadsteer };
