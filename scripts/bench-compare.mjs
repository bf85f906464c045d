#!/usr/bin/env node
// The tables of scripts/bench-vs-release.sh: reads the rounds' `quadsteer bench --json` files of both binaries and
// prints, per scenario set, the median over the rounds of each scenario's planning time (multi-modal and
// Ackermann-only baseline) with cost and expansions, the new/old ratios and their geometric mean; for a set of
// many problems, the median and p90 over the problems of those times and of the cost change against the baseline.
//
//   node scripts/bench-compare.mjs [--json] --rev REV --work DIR --rounds N SET…
import { readFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';

const args = process.argv.slice(2);
const option = (name) => {
  const i = args.indexOf(name);
  if (i < 0) return undefined;
  const value = args[i + 1];
  args.splice(i, 2);
  return value;
};
const asJson = args.includes('--json');
if (asJson) args.splice(args.indexOf('--json'), 1);
const rev = option('--rev');
const work = option('--work');
const rounds = Number(option('--rounds'));
const sets = args;

const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  if (s.length === 0) return NaN;
  const m = Math.floor(s.length / 2);
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
};
const quantile = (xs, q) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  if (s.length === 0) return NaN;
  return s[Math.min(s.length - 1, Math.ceil(q * s.length) - 1)];
};
const geomean = (xs) => {
  const s = xs.filter((x) => Number.isFinite(x) && x > 0);
  return s.length ? Math.exp(s.reduce((a, x) => a + Math.log(x), 0) / s.length) : NaN;
};

/// Per scenario name: the planners' cost, expansions and the times of every round.
function load(set, which) {
  const byName = new Map();
  for (let r = 1; r <= rounds; ++r) {
    const file = join(work, `${set}.${which}.${r}.json`);
    if (!existsSync(file)) continue;
    let bench;
    try {
      bench = JSON.parse(readFileSync(file, 'utf8'));
    } catch {
      continue;  // a binary that failed on the set: its rows stay empty
    }
    for (const s of bench.scenarios ?? []) {
      const name = s.scenario ?? s.file;
      const row = byName.get(name) ?? { multimodal: { times: [] }, baseline: { times: [] } };
      for (const planner of ['multimodal', 'baseline']) {
        const p = s[planner];
        if (!p) continue;
        Object.assign(row[planner], { cost: p.success ? p.cost : NaN, expansions: p.expansions, success: p.success });
        row[planner].times.push(p.median_ms);
      }
      byName.set(name, row);
    }
  }
  return byName;
}

const fmt = (x, digits = 2) => (Number.isFinite(x) ? x.toFixed(digits) : '—');
const ratio = (a, b) => (Number.isFinite(a) && Number.isFinite(b) && b > 0 ? a / b : NaN);

const report = { rev, rounds, sets: [] };
const lines = [];
for (const set of sets) {
  const old = load(set, 'old'), now = load(set, 'new');
  const names = [...now.keys()].filter((n) => old.has(n));
  const rows = names.map((name) => {
    const o = old.get(name), n = now.get(name);
    const row = { name };
    for (const planner of ['multimodal', 'baseline']) {
      row[planner] = {
        old_ms: median(o[planner].times), new_ms: median(n[planner].times),
        old_cost: o[planner].cost, new_cost: n[planner].cost,
        old_expansions: o[planner].expansions, new_expansions: n[planner].expansions,
      };
      row[planner].ratio = ratio(row[planner].new_ms, row[planner].old_ms);
    }
    return row;
  });
  const summary = {
    problems: rows.length,
    multimodal_time_ratio_geomean: geomean(rows.map((r) => r.multimodal.ratio)),
    baseline_time_ratio_geomean: geomean(rows.map((r) => r.baseline.ratio)),
    multimodal_ms: { old_median: median(rows.map((r) => r.multimodal.old_ms)), new_median: median(rows.map((r) => r.multimodal.new_ms)),
                     old_p90: quantile(rows.map((r) => r.multimodal.old_ms), 0.9), new_p90: quantile(rows.map((r) => r.multimodal.new_ms), 0.9) },
    median_cost_change: median(rows.map((r) => ratio(r.multimodal.new_cost, r.multimodal.old_cost) - 1)),
    new_costlier_than_its_baseline: rows.filter((r) => r.multimodal.new_cost > r.baseline.new_cost + 1e-9).length,
    old_costlier_than_its_baseline: rows.filter((r) => r.multimodal.old_cost > r.baseline.old_cost + 1e-9).length,
    solved: { old: rows.filter((r) => Number.isFinite(r.multimodal.old_cost)).length, new: rows.filter((r) => Number.isFinite(r.multimodal.new_cost)).length },
  };
  report.sets.push({ set, rows, summary });

  lines.push(`### ${set}: this tree against ${rev}, ${rounds} alternating rounds, medians`, '');
  if (rows.length <= 12) {
    lines.push('| scenario | multi-modal ms old → new | ratio | expansions | cost old → new | baseline ms old → new | ratio |',
               '|---|---:|---:|---:|---:|---:|---:|');
    for (const r of rows) {
      const m = r.multimodal, b = r.baseline;
      lines.push(`| ${r.name} | ${fmt(m.old_ms)} → ${fmt(m.new_ms)} | ${fmt(m.ratio)}× | ${m.old_expansions} → ${m.new_expansions} | ` +
                 `${fmt(m.old_cost)} → ${fmt(m.new_cost)} | ${fmt(b.old_ms)} → ${fmt(b.new_ms)} | ${fmt(b.ratio)}× |`);
    }
    lines.push('');
  }
  const s = summary;
  lines.push(`Geometric mean of the time ratios: multi-modal ${fmt(s.multimodal_time_ratio_geomean)}×, baseline ${fmt(s.baseline_time_ratio_geomean)}×. ` +
             `Multi-modal median ${fmt(s.multimodal_ms.old_median)} → ${fmt(s.multimodal_ms.new_median)} ms, p90 ${fmt(s.multimodal_ms.old_p90)} → ${fmt(s.multimodal_ms.new_p90)} ms. ` +
             `Median cost change ${fmt(100 * s.median_cost_change, 1)} %. Costlier than their own baseline: old ${s.old_costlier_than_its_baseline}, new ${s.new_costlier_than_its_baseline} of ${s.problems}. ` +
             `Solved: old ${s.solved.old}, new ${s.solved.new}.`, '');
}
if (asJson) console.log(JSON.stringify(report, null, 2));
else console.log(lines.join('\n'));
