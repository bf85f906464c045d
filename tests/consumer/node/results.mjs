// `node results.mjs SCENARIO.json…`: plans each scenario with the installed package, once with plan() and once with
// a planner object from createPlanner(), and prints both results as one JSON document (typed arrays as plain arrays),
// for tests/node/package-consumer.test.mjs to compare with the CLI's.
import { readFileSync } from 'node:fs';
import { loadQuadsteer } from 'quadsteer';

const qs = await loadQuadsteer();
const plain = (value) =>
  JSON.parse(JSON.stringify(value, (key, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v)));

const out = {};
for (const file of process.argv.slice(2)) {
  const text = readFileSync(file, 'utf8');
  const planner = qs.createPlanner(text, undefined, { file });
  out[file] = { plan: plain(qs.plan(text, undefined, { file })), planner: plain(planner.plan()) };
  planner.dispose();
}
console.log(JSON.stringify({ version: qs.version(), results: out }));
