// The Node entry for `import`: the same loader as index.cjs (one implementation, so both behave alike).
import entry from './index.cjs';

export const loadQuadsteer = entry.loadQuadsteer;
export default loadQuadsteer;
