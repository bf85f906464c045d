// The same with require(): `node example.cjs SCENARIO.json`.
const { readFileSync } = require('node:fs');
const { loadQuadsteer } = require('quadsteer');

loadQuadsteer().then((qs) => {
  const result = qs.plan(readFileSync(process.argv[2], 'utf8'));
  if (!result.success) throw new Error(`no path: ${result.reason}`);
  console.log(result.metrics.cost, result.segments.map((s) => s.mode).join(' → '));
});
