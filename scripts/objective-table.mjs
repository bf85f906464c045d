#!/usr/bin/env node
// The table of docs/planner.md ("Planning for time") and the README: for each scenario, the cost and the driving time
// of the multi-modal planner and the Ackermann-only baseline under both objectives (planner.objective "cost" and
// "time"). Driving time is metrics.drive_time, the path as planned (the trajectory's raw_execution_time); in brackets
// the smoothed trajectory's execution time. Plans with time_limit_ms raised to 10⁷, so that only the expansion
// budgets end a search and the table is the same on every machine.
//
//   node scripts/objective-table.mjs [--bin build/native/quadsteer] [SCENARIO.json …]   (default: scenarios/env*.json)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const args = process.argv.slice(2);
let bin = path.join(root, 'build/native/quadsteer');
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--bin') bin = path.resolve(args[++i]);
  else files.push(path.resolve(args[i]));
}
if (files.length === 0) {
  for (const f of fs.readdirSync(path.join(root, 'scenarios')).sort())
    if (/^env.*\.json$/.test(f)) files.push(path.join(root, 'scenarios', f));
}
if (!fs.existsSync(bin)) {
  console.error(`objective-table: no CLI at ${bin} (build it: npm run build)`);
  process.exit(2);
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'objective-table-'));
/** Plans `file` under `objective` (baseline: Ackermann only) and returns its result JSON. */
function plan(file, objective, baseline) {
  const scenario = JSON.parse(fs.readFileSync(file, 'utf8'));
  scenario.planner = { ...(scenario.planner || {}), objective, time_limit_ms: 1e7 };
  // A map image named relative to its scenario stays found from the scratch folder.
  if (scenario.map && typeof scenario.map.image === 'string' && !path.isAbsolute(scenario.map.image))
    scenario.map.image = path.join(path.dirname(file), scenario.map.image);
  const input = path.join(work, 'in.json'), out = path.join(work, 'out.json');
  fs.writeFileSync(input, JSON.stringify(scenario));
  try {
    execFileSync(bin, ['plan', input, '--out', out, ...(baseline ? ['--baseline'] : [])], { stdio: 'ignore' });
  } catch (e) {
    if (!fs.existsSync(out)) throw e;  // exit 3: no path, the result still says why
  }
  return JSON.parse(fs.readFileSync(out, 'utf8'));
}

const cell = (r) => {
  if (!r.success) return r.reason;
  const smoothed = r.trajectory ? ` (${r.trajectory.metrics.execution_time.toFixed(2)})` : '';
  return `${r.metrics.cost.toFixed(2)} / ${r.metrics.drive_time.toFixed(2)} s${smoothed}`;
};

console.log('| scenario | objective | multi-modal: cost / drive time (smoothed) | Ackermann only | multi-modal faster by |');
console.log('|:---|:---|---:|---:|---:|');
for (const file of files) {
  const name = path.basename(file, '.json');
  for (const objective of ['cost', 'time']) {
    const multi = plan(file, objective, false), base = plan(file, objective, true);
    const saving = multi.success && base.success
      ? `${(100 * (1 - multi.metrics.drive_time / base.metrics.drive_time)).toFixed(1)} %` : '—';
    console.log(`| ${name} | ${objective} | ${cell(multi)} | ${cell(base)} | ${saving} |`);
  }
}
fs.rmSync(work, { recursive: true, force: true });
