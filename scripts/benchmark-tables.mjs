#!/usr/bin/env node
// Checks the public-benchmark figures of docs/benchmarks.md and the README against a fresh run of
// `quadsteer bench-external … --cases`: every case row, set row, failures and infeasible line, and the budget line
// the command prints must stand in docs/benchmarks.md as printed, except the times (the "ms" columns), the only
// figures that depend on the machine (the run plans on expansion budgets; a plan the clock stopped is named in the
// budget line, which then differs). With the whole of a set run, also its row in the README's table.
//
//   node scripts/benchmark-tables.mjs [--bin build/native/quadsteer] [SET [--dir D] [--queries N]]   (SET: all)
//   node scripts/benchmark-tables.mjs [--bin …] barn --scale-sweep [--dir D]      (the BARN scale-sweep table)
//
// With --dir (a folder holding some of a set's files) only those cases are checked: their rows, and the failures
// and infeasible entries that name them (for the sweep: the worlds' rows, not the median). Exit 0 when everything matches, 1 (each difference on stderr) when not,
// 2 on bad usage. The whole check (`all`) takes about a minute here; docs/benchmarks.md, "Budgets".
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const usage = 'usage: node scripts/benchmark-tables.mjs [--bin B] [tpcap|benchmr|barn|movingai|all] [--dir D] [--queries N]\n' +
  '       node scripts/benchmark-tables.mjs [--bin B] barn --scale-sweep [--dir D]';
const args = process.argv.slice(2);
let bin = path.join(root, 'build/native/quadsteer'), set = 'all', dir = null, queries = null, sweep = false;
for (let i = 0; i < args.length; ++i) {
  const value = () => {
    if (i + 1 >= args.length) { console.error(`benchmark-tables: ${args[i]} needs a value\n${usage}`); process.exit(2); }
    return args[++i];
  };
  if (args[i] === '--bin') bin = path.resolve(value());
  else if (args[i] === '--dir') dir = path.resolve(value());
  else if (args[i] === '--queries') queries = value();
  else if (args[i] === '--scale-sweep') sweep = true;
  else if (/^(tpcap|benchmr|barn|movingai|all)$/.test(args[i])) set = args[i];
  else { console.error(`benchmark-tables: unknown argument '${args[i]}'\n${usage}`); process.exit(2); }
}
if (dir && set === 'all') { console.error(`benchmark-tables: --dir needs one set\n${usage}`); process.exit(2); }
if (sweep && (set !== 'barn' || queries)) { console.error(`benchmark-tables: --scale-sweep runs on barn, without --queries\n${usage}`); process.exit(2); }
if (!fs.existsSync(bin)) { console.error(`benchmark-tables: no CLI at ${bin} (build it: bash scripts/build.sh cli)`); process.exit(2); }

const run = spawnSync(bin, ['bench-external', set, sweep ? '--scale-sweep' : '--cases', ...(dir ? ['--dir', dir] : []),
  ...(queries ? ['--queries', queries] : [])], { cwd: root, encoding: 'utf8', maxBuffer: 64 << 20 });
if (run.status !== 0) { console.error(`benchmark-tables: bench-external exited ${run.status}\n${run.stderr}`); process.exit(1); }

const docs = fs.readFileSync(path.join(root, 'docs/benchmarks.md'), 'utf8').split('\n');
const readme = fs.readFileSync(path.join(root, 'README.md'), 'utf8').split('\n');
const whole = !dir && !queries;  // every case of the set(s) ran: the set rows and the README are comparable
const cells = (line) => line.trim().replace(/^\||\|$/g, '').split('|').map((c) => c.trim());
const problems = [];
let checked = 0;

/** The table row `line` (under `header`) in docs/benchmarks.md, the "ms" columns aside. */
function checkRow(line, header) {
  const mine = cells(line);
  const masked = (row) => row.map((c, i) => (/\bms$/.test(header[i]) ? '' : c)).join('|');
  const candidates = docs.filter((d) => d.startsWith('|') && cells(d)[0] === mine[0] && cells(d).length === mine.length);
  if (!candidates.some((d) => masked(cells(d)) === masked(mine)))
    problems.push(`docs/benchmarks.md: ${candidates.length ? 'differs from' : 'lacks'} ${line}` +
      (candidates.length ? `\n  (it has: ${candidates.join('\n   or: ')})` : ''));
  ++checked;
}

/** "label (reason), …" → Map label → reason ("none": empty). */
const entries = (list) => new Map(list === 'none' ? [] : [...list.matchAll(/\s*([^,(]+?) \(([^)]+)\)/g)].map((m) => [m[1], m[2]]));

/** A failures or infeasible line: the same entries for the cases this run planned. */
function checkList(line, labels) {
  const [, head, rest] = line.match(/^(\S+ (?:failures|infeasible)): (.*)$/);
  const doc = docs.find((d) => d.startsWith(`${head}: `));
  if (!doc) { problems.push(`docs/benchmarks.md lacks the line ${line}`); return; }
  const parts = (text) => (head.endsWith('failures') ? text.match(/^Hybrid A\*: (.*); multi-modal: (.*)$/).slice(1) : [text]);
  const mine = parts(rest), theirs = parts(doc.slice(head.length + 2));
  mine.forEach((list, k) => {
    const a = entries(list), b = entries(theirs[k]);
    for (const [label, reason] of a) if (b.get(label) !== reason) problems.push(`docs/benchmarks.md: ${head}: ${label} (${reason}) is not in: ${doc}`);
    for (const [label, reason] of b) if (labels.has(label) && a.get(label) !== reason) problems.push(`docs/benchmarks.md: ${head}: ${label} (${reason}), but the run: ${line}`);
  });
  ++checked;
}

const readmeName = { tpcap: 'TPCAP', benchmr: 'Bench-MR', barn: 'BARN', movingai: 'MovingAI' };
const out = run.stdout.split('\n');
const labels = new Set(out.filter((l) => l.startsWith('| ') && !/^\| (case|Set|:---) /.test(l)).map((l) => cells(l)[0]));
let header = null;
for (let i = 0; i < out.length; ++i) {
  const line = out[i];
  if (line.startsWith('|')) {
    if (/^\| :---/.test(line)) continue;
    if (!header) { header = cells(line); continue; }
    const row = cells(line);
    if (row[0] === '**median**' && !whole) continue;  // the sweep's median over the worlds that ran
    if (header[0] === 'Set') {
      if (!whole) continue;
      checkRow(line, header);
      // The README's row: multi-modal solved, Hybrid A* solved, the median cost ratio.
      const name = readmeName[row[0]];
      const r = readme.find((l) => l.startsWith(`| ${name} `));
      const want = [`**${row[8]}**`, row[4], row[12]];
      if (!r || cells(r).slice(2, 5).join('|') !== want.join('|')) problems.push(`README.md: the ${name} row should read ${want.join(' | ')} (multi-modal, Hybrid A*, cost ratio): ${r ?? 'no row'}`);
      ++checked;
    } else checkRow(line, header);
  } else {
    header = null;
    if (/^\S+ (failures|infeasible): /.test(line)) checkList(line, labels);
    else if (line.startsWith('Budget: ')) {
      if (!docs.includes(line)) problems.push(`docs/benchmarks.md lacks the line ${line}`);
      ++checked;
    }
  }
}
if (problems.length) {
  for (const p of problems) console.error(p);
  console.error(`benchmark-tables: ${problems.length} of ${checked} lines differ from \`quadsteer bench-external ${set}${sweep ? ' --scale-sweep' : ''}\``);
  process.exit(1);
}
console.log(`benchmark-tables: ${checked} lines of \`quadsteer bench-external ${set}${sweep ? ' --scale-sweep' : ''}${dir ? ` --dir ${path.relative(root, dir) || dir}` : ''}\` match docs/benchmarks.md${whole && !sweep ? ' and the README' : ''}`);
