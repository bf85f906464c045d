// npm run bench:wasm [-- --repeat N] [SCENARIO.json …]
// Native against WebAssembly planning time, side by side in one run, for the paper scenarios (scenarios/env*.json;
// every scenario when there are none). A benchmark, not a test: it prints a Markdown table and exits 0.
//
//   search       steady_clock around each HybridAStar::plan() call, timed by the same C++ loop (time_plans in
//                core/benchmark.hpp) over one world built once: native through `quadsteer bench --json --repeat N`
//                (multimodal.times_ms), WASM through the module's benchmarkPlan(). Same code, same work, same
//                measurement: this is the ratio the target is about.
//   WASM plan()  performance.now() in Node around the whole JS plan() call: parsing the scenario, building the
//                World (distance field, footprint tables), the search, writing the result JSON and JSON.parse.
//                `quadsteer bench` does not time that work natively (a spawned CLI would add process start-up).
//
// Samples are taken in alternating rounds (native, WASM, native, …) so both see the same machine load; WASM is
// warmed up first (V8 compiles WebAssembly in tiers). Needs `bash scripts/build.sh native` and `… wasm`.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
const { loadQuadsteer } = require(path.join(root, 'wasm', 'node.js'));

const ROUNDS = 10;
const WARMUP = 5;

function fail(message) {
  console.error(`bench-wasm: ${message}`);
  process.exit(2);
}

function parseArgs(argv) {
  const out = { repeat: 50, files: [] };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--repeat') {
      out.repeat = Number(argv[++i]);
      if (!Number.isInteger(out.repeat) || out.repeat < 1) fail('--repeat: must be a positive integer');
    } else if (argv[i] === '--help' || argv[i] === '-h') {
      console.log('usage: npm run bench:wasm [-- --repeat N] [SCENARIO.json …]  (default: scenarios/env*.json, 50)');
      process.exit(0);
    } else {
      out.files.push(argv[i]);
    }
  }
  return out;
}

function scenarioFiles(given) {
  if (given.length) return { files: given.map((f) => path.relative(root, path.resolve(f))), note: '' };
  const all = fs.readdirSync(path.join(root, 'scenarios')).filter((f) => f.endsWith('.json')).sort();
  const paper = all.filter((f) => f.startsWith('env'));
  const note = paper.length ? '' : 'no paper scenarios (scenarios/env*.json): benchmarking every scenario\n';
  return { files: (paper.length ? paper : all).map((f) => path.join('scenarios', f)), note };
}

const median = (v) => {
  const s = [...v].sort((a, b) => a - b);
  const n = s.length;
  return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
};
const ms = (v) => (v < 10 ? v.toFixed(2) : v.toFixed(1));

function nativeRound(cli, file, repeat) {
  const run = spawnSync(cli, ['bench', '--json', '--repeat', String(repeat), file], {
    cwd: root,
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
  if (run.status !== 0) fail(`${cli} bench ${file} failed (${run.status}): ${run.stderr.trim()}`);
  const mm = JSON.parse(run.stdout).scenarios[0].multimodal;
  return { search: mm.times_ms, expansions: mm.expansions, success: mm.success };
}

function wasmRound(qs, text, file, repeat) {
  const timed = qs.benchmarkPlan(text, repeat, undefined, { file });
  const wall = [];
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    qs.plan(text, undefined, { file });
    wall.push(performance.now() - t0);
  }
  return { wall, search: timed.times_ms, expansions: timed.expansions, success: timed.success };
}

/**
 * Runs this benchmark again pinned to one CPU (Linux `taskset`), native child processes included, and exits
 * with its status; returns the CPU when this process is that pinned run, null when pinning is unavailable. On
 * a shared machine the CPUs see different loads from other tenants: with the native process on one and Node
 * on the other, the same build measured WASM/native 1.3 to 2.0 from run to run; pinned, 1.25 to 1.5.
 */
function pinToOneCpu() {
  if (process.env.QUADSTEER_BENCH_CPU) return process.env.QUADSTEER_BENCH_CPU;
  const probe = spawnSync('taskset', ['-pc', String(process.pid)], { encoding: 'utf8' });
  const list = probe.status === 0 && /list:\s*(\S+)/.exec(probe.stdout);
  if (!list) return null;
  const cpus = list[1].split(',').flatMap((part) => {
    const [a, b = a] = part.split('-').map(Number);
    return Array.from({ length: b - a + 1 }, (_, i) => a + i);
  });
  const cpu = String(cpus[cpus.length - 1]);
  const run = spawnSync('taskset', ['-c', cpu, process.execPath, ...process.argv.slice(1)], {
    stdio: 'inherit',
    env: { ...process.env, QUADSTEER_BENCH_CPU: cpu },
  });
  process.exit(run.status ?? 1);
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const cpu = pinToOneCpu();
  const cli = process.env.QUADSTEER_CLI || path.join(root, 'build', 'native', 'quadsteer');
  if (!fs.existsSync(cli)) fail(`${cli} not found: run \`bash scripts/build.sh native\``);
  const wasmDir = process.env.QUADSTEER_WASM_DIR || path.join(root, 'web', 'wasm');
  if (!fs.existsSync(path.join(wasmDir, 'quadsteer.wasm')))
    fail(`${path.join(wasmDir, 'quadsteer.wasm')} not found: run \`bash scripts/build.sh wasm\``);
  const qs = await loadQuadsteer({ root, dir: wasmDir });
  const { files, note } = scenarioFiles(args.files);
  const perRound = Math.max(1, Math.ceil(args.repeat / ROUNDS));

  const cases = files.map((file) => ({
    file,
    name: path.basename(file, '.json'),
    text: fs.readFileSync(path.join(root, file), 'utf8'),
    native: [], search: [], wall: [], ratios: [],
  }));
  for (const c of cases) for (let i = 0; i < WARMUP; i++) qs.plan(c.text, undefined, { file: c.file });
  // Rounds outermost: every scenario is sampled natively and in WASM within seconds of each other, again and
  // again, so a change in the machine's load moves both sides of each round's ratio alike.
  for (let r = 0; r < ROUNDS; r++) {
    for (const c of cases) {
      c.n = nativeRound(cli, c.file, perRound);
      c.w = wasmRound(qs, c.text, c.file, perRound);
      c.native.push(...c.n.search);
      c.search.push(...c.w.search);
      c.wall.push(...c.w.wall);
      c.ratios.push(median(c.w.search) / median(c.n.search));
    }
  }
  const rows = cases.map((c) => ({
    name: c.name,
    expansions: c.n.expansions === c.w.expansions && c.n.success === c.w.success
      ? String(c.w.expansions) : `${c.n.expansions} ≠ ${c.w.expansions} (WASM)`,
    native: median(c.native),
    search: median(c.search),
    ratio: median(c.ratios),
    wall: median(c.wall),
  }));

  console.log(`${note}quadsteer ${qs.version()}, Node ${process.version}: ${perRound * ROUNDS} plans per scenario and ` +
              `side, in ${ROUNDS} alternating rounds of ${perRound}; times are medians of all plans, WASM/native the ` +
              `median of the rounds' ratios; ${cpu === null ? 'not pinned (no taskset)' : `both pinned to CPU ${cpu}`}\n`);
  console.log('| scenario | expansions | native search [ms] | WASM search [ms] | WASM/native | WASM plan() [ms] |');
  console.log('|:---|---:|---:|---:|---:|---:|');
  for (const r of rows) {
    console.log(`| ${r.name} | ${r.expansions} | ${ms(r.native)} | ${ms(r.search)} | ` +
                `${r.ratio.toFixed(2)} | ${ms(r.wall)} |`);
  }
  const geo = Math.exp(rows.reduce((s, r) => s + Math.log(r.ratio), 0) / rows.length);
  const worst = Math.max(...rows.map((r) => r.ratio));
  console.log('\nsearch: steady_clock around HybridAStar::plan(), one world, plans timed one by one by the same C++ loop ' +
              '(native: `quadsteer bench`; WASM: benchmarkPlan()); ' +
              `WASM/native geometric mean ${geo.toFixed(2)}, worst ${worst.toFixed(2)} (target ≤ 1.5 on every scenario).\n` +
              'WASM plan(): performance.now() around the JS call — also parsing, the World, the result JSON and JSON.parse.');
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
