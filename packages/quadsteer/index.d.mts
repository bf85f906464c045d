// The declarations of the `import` entries (index.mjs in Node, browser.mjs elsewhere): the same as index.d.ts,
// which TypeScript reads as CommonJS declarations (the package is not "type": "module"), plus the default export an
// ES module import gets.
export * from './index.js';
import { loadQuadsteer } from './index.js';
export default loadQuadsteer;
