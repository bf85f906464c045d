// The browser entry (pages and module workers): the module's factory as an ES module, with the .wasm looked up
// next to it — whatever URL the package is served from, or the one options.locateFile gives (a bundler's asset
// URL, a CDN). A classic worker uses the classic factory instead: importScripts('…/dist/quadsteer.js').
import createQuadsteer from './dist/quadsteer.browser.mjs';

const OPTIONS = ['wasmBinary', 'locateFile'];

export async function loadQuadsteer(options = {}) {
  if (options === null || typeof options !== 'object' || Array.isArray(options))
    throw new TypeError('loadQuadsteer: options must be an object such as {locateFile}');
  for (const key of Object.keys(options)) {
    if (!OPTIONS.includes(key))
      throw new TypeError(`loadQuadsteer: options.${key}: unknown option in a browser (known: ${OPTIONS.join(', ')})`);
  }
  const { wasmBinary, locateFile } = options;
  if (locateFile !== undefined && typeof locateFile !== 'function')
    throw new TypeError('loadQuadsteer: options.locateFile must be a function (file, prefix) => url');
  if (wasmBinary !== undefined && !(wasmBinary instanceof Uint8Array || wasmBinary instanceof ArrayBuffer))
    throw new TypeError('loadQuadsteer: options.wasmBinary must be a Uint8Array or ArrayBuffer');
  const here = (file) => new URL(`./dist/${file}`, import.meta.url).href;
  return createQuadsteer({
    locateFile: locateFile || here,
    ...(wasmBinary ? { wasmBinary } : {}),
  });
}

export default loadQuadsteer;
