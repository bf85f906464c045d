// The package README's example, as a project outside the repository runs it: `node example.mjs SCENARIO.json`.
import { readFileSync } from 'node:fs';
import { loadQuadsteer } from 'quadsteer';

const qs = await loadQuadsteer();
const result = qs.plan(readFileSync(process.argv[2], 'utf8'));
if (!result.success) throw new Error(`no path: ${result.reason}`);
console.log(result.metrics.cost, result.segments.map((s) => s.mode).join(' → '));
