#!/usr/bin/env node
// The tracking tables of docs/tracking.md and the README: each scenario planned (time_limit_ms raised to 10⁷, so that only
// the expansion budgets end a search and the plan is the same on every machine), then its smoothed trajectory and its raw
// path driven by the simulated robot (`quadsteer track`, and `track --raw`) with the given disturbances. The first table
// is the smoothed trajectory's errors, switch points included; the second what the back-end buys: raw against smoothed.
//
//   node scripts/tracking-table.mjs [--bin build/native/quadsteer] [--noise default] [--seed 1] [SCENARIO.json …]
//                                    (default: scenarios/env*.json)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const args = process.argv.slice(2);
let bin = path.join(root, 'build/native/quadsteer'), noise = 'default', seed = '1';
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--bin') bin = path.resolve(args[++i]);
  else if (args[i] === '--noise') noise = args[++i];
  else if (args[i] === '--seed') seed = args[++i];
  else files.push(path.resolve(args[i]));
}
if (files.length === 0) {
  for (const f of fs.readdirSync(path.join(root, 'scenarios')).sort())
    if (/^env.*\.json$/.test(f)) files.push(path.join(root, 'scenarios', f));
}
if (!fs.existsSync(bin)) {
  console.error(`tracking-table: no CLI at ${bin} (build it: npm run build)`);
  process.exit(2);
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'tracking-table-'));
/** Plans and tracks `file` (raw: the unsmoothed path) and returns the result JSON with its `tracking`. */
function track(file, raw) {
  const scenario = JSON.parse(fs.readFileSync(file, 'utf8'));
  scenario.planner = { ...(scenario.planner || {}), time_limit_ms: 1e7 };
  if (scenario.map && typeof scenario.map.image === 'string' && !path.isAbsolute(scenario.map.image))
    scenario.map.image = path.join(path.dirname(file), scenario.map.image);
  const input = path.join(work, 'in.json'), out = path.join(work, 'out.json');
  fs.writeFileSync(input, JSON.stringify(scenario));
  try {
    execFileSync(bin, ['track', input, '--noise', noise, '--seed', seed, '--out', out, ...(raw ? ['--raw'] : [])],
      { stdio: 'ignore' });
  } catch (e) {
    if (!fs.existsSync(out)) throw e;  // exit 1: the run failed, the result says how
  }
  return JSON.parse(fs.readFileSync(out, 'utf8'));
}

const cm = (m) => (100 * m).toFixed(1);
const deg = (r) => (r * 180 / Math.PI).toFixed(2);
const verdict = (m) => (m.success ? 'yes' : m.collision ? `collision at ${m.collision_time.toFixed(2)} s` : 'no');

const rows = files.map((file) => ({ name: path.basename(file, '.json'), smooth: track(file, false), raw: track(file, true) }));

console.log('| scenario | mean / max lateral [cm] | mean / max longitudinal [cm] | mean / max heading [°] | near switches: lateral / longitudinal [cm] | goal error [cm] | completion / planned [s] | min clearance [cm] | success |');
console.log('|:---|---:|---:|---:|---:|---:|---:|---:|:---|');
for (const { name, smooth } of rows) {
  const m = smooth.tracking.metrics, o = m.overall, s = m.near_switches;
  const near = s.steps > 0 ? `${cm(s.mean_lateral)} / ${cm(s.mean_longitudinal)}` : '—';
  console.log(`| ${name} | ${cm(o.mean_lateral)} / ${cm(o.max_lateral)} | ${cm(o.mean_longitudinal)} / ${cm(o.max_longitudinal)} | ` +
    `${deg(o.mean_heading)} / ${deg(o.max_heading)} | ${near} | ${cm(m.goal_position_error)} | ` +
    `${m.completion_time.toFixed(2)} / ${m.planned_time.toFixed(2)} | ${cm(m.min_clearance)} | ${verdict(m)} |`);
}
console.log('');
console.log('| scenario | raw path: mean / max lateral [cm] | mean / max longitudinal [cm] | goal error [cm] | driving time [s] | smoothed: mean / max lateral [cm] | mean / max longitudinal [cm] | goal error [cm] | driving time [s] |');
console.log('|:---|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const { name, smooth, raw } of rows) {
  const cells = (r) => {
    const m = r.tracking.metrics, o = m.overall;
    return `${cm(o.mean_lateral)} / ${cm(o.max_lateral)} | ${cm(o.mean_longitudinal)} / ${cm(o.max_longitudinal)} | ` +
      `${cm(m.goal_position_error)} | ${m.completion_time.toFixed(2)}`;
  };
  console.log(`| ${name} | ${cells(raw)} | ${cells(smooth)} |`);
}
fs.rmSync(work, { recursive: true, force: true });
