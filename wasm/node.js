// Loads this checkout's WebAssembly module (web/wasm/, built by `npm run build:wasm`) in Node, through the npm
// package's own loader (packages/quadsteer/index.cjs), so tests and scripts load it exactly as package users do.
//
//   const { loadQuadsteer } = require('./wasm/node.js');
//   const qs = await loadQuadsteer();
//   const result = qs.plan(fs.readFileSync('scenarios/demo-corridor.json', 'utf8'));
'use strict';

const path = require('path');
const pkg = require('../packages/quadsteer/index.cjs');

const DEFAULT_DIR = path.join(__dirname, '..', 'web', 'wasm');

/**
 * @param {object} [options] the package's options (packages/quadsteer/README.md): {root, wasmBinary, dir}; dir
 *   defaults to web/wasm of this checkout
 */
function loadQuadsteer(options = {}) {
  return pkg.loadQuadsteer({ ...options, dir: options.dir || DEFAULT_DIR });
}

module.exports = { loadQuadsteer };
