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
//   Planner      performance.now() around the whole JS call planner.plan() of a createPlanner() Planner, made once
//                per scenario: the default request (the scenario's start and goal, no trajectory), the search in
//                the kept world and the result as JS values, each round after one untimed plan (as the search's
//                loop). Its ratio to the search is the median of the rounds' ratios, as WASM/native; "with
//                trajectory" is plan({trajectory: true}), the trajectory back-end too.
//
// Samples are taken in alternating rounds (native, WASM, native, …) so both see the same machine load; WASM is
// warmed up first (V8 compiles WebAssembly in tiers). Needs `bash scripts/build.sh native` and `… wasm`.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(import.meta.url);
const { loadQuadsteer } = require(path.join(root, 'wasm', 'node.js'));

const ROUNDS = 10;
const WARMUP = 5;
// Planner plans are cheap, and the code only they run (the result's marshalling, the trajectory back-end) must be
// as warm as the search's: V8 optimises a WebAssembly function only after it has run for a while.
const PLANNER_WARMUP = 20;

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
    } else if (argv[i] === '--') {
      // `node scripts/bench-wasm.mjs -- --repeat 5`, as npm's form is typed by hand: the separator, not a file
    } else if (argv[i].startsWith('-')) {
      fail(`unknown option "${argv[i]}" (usage: npm run bench:wasm [-- --repeat N] [SCENARIO.json …])`);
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

/**
 * Runs the native CLI from a small helper process, started once. The measuring process itself never forks while
 * it measures: after each fork its memory is copy-on-write until the child has exec'd, and the pages it writes next
 * fault once each. Spawning even /bin/true from this process between rounds took a Planner result's marshalling on
 * env2-s2 from 0.08 to 0.23 ms (fresh typed arrays and JS objects land on such pages); the C++ search loop, with its
 * untimed first plan, did not notice.
 */
function startNativeRunner(cli) {
  const helper = `
    const { spawnSync } = require('node:child_process');
    require('node:readline').createInterface({ input: process.stdin }).on('line', (line) => {
      const { file, repeat } = JSON.parse(line);
      const run = spawnSync(${JSON.stringify(cli)}, ['bench', '--json', '--repeat', String(repeat), file],
        { cwd: ${JSON.stringify(root)}, encoding: 'utf8', maxBuffer: 64 << 20 });
      process.stdout.write(JSON.stringify({ error: run.error && run.error.message, status: run.status,
        signal: run.signal, stdout: run.stdout, stderr: run.stderr }) + '\\n');
    });`;
  const child = spawn(process.execPath, ['-e', helper], { stdio: ['pipe', 'pipe', 'inherit'] });
  const waiting = [];
  let buffered = '';
  child.stdout.setEncoding('utf8');
  child.stdout.on('data', (chunk) => {
    buffered += chunk;
    for (let nl; (nl = buffered.indexOf('\n')) >= 0; buffered = buffered.slice(nl + 1)) {
      waiting.shift()(JSON.parse(buffered.slice(0, nl)));
    }
  });
  child.on('exit', (code) => { if (waiting.length) fail(`the native runner exited (${code})`); });
  child.stdin.on('error', (e) => fail(`the native runner: ${e.message}`));
  return {
    /** `quadsteer bench --json --repeat N FILE`'s multi-modal times, as a promise. */
    async round(file, repeat) {
      const run = await new Promise((resolve) => {
        waiting.push(resolve);
        child.stdin.write(JSON.stringify({ file, repeat }) + '\n');
      });
      if (run.error) fail(`${cli} bench ${file} did not run: ${run.error}`);
      if (run.status !== 0) fail(`${cli} bench ${file} failed (${run.status ?? run.signal}): ${run.stderr.trim()}`);
      const mm = JSON.parse(run.stdout).scenarios[0].multimodal;
      return { search: mm.times_ms, expansions: mm.expansions, success: mm.success };
    },
    stop() { child.stdin.end(); },
  };
}

function wasmRound(qs, planner, text, file, repeat) {
  const timed = qs.benchmarkPlan(text, repeat, undefined, { file });
  const wall = [], reused = [], full = [];
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    qs.plan(text, undefined, { file });
    wall.push(performance.now() - t0);
  }
  // One untimed plan first, as time_plans() does for the search: plan() has just built worlds of its own, and the
  // first plan after that runs on cold caches (while the user drags, each plan follows the last in the same world).
  let result = planner.plan();
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    result = planner.plan();
    reused.push(performance.now() - t0);
  }
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    planner.plan({ trajectory: true });
    full.push(performance.now() - t0);
  }
  const same = result.metrics.expansions === timed.expansions && result.success === timed.success;
  return { wall, reused, full, same, search: timed.times_ms, expansions: timed.expansions, success: timed.success };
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
  const native = startNativeRunner(cli);  // before the module: this is the process's last fork
  const qs = await loadQuadsteer({ root, dir: wasmDir });
  const { files, note } = scenarioFiles(args.files);
  // Up to ROUNDS alternating rounds: --repeat 3 is 3 rounds of one plan, not 10; a count the rounds cannot split
  // evenly is rounded up, and the header says to what.
  const rounds = Math.min(ROUNDS, args.repeat);
  const perRound = Math.ceil(args.repeat / rounds);

  const cases = files.map((file) => ({
    file,
    name: path.basename(file, '.json'),
    text: fs.readFileSync(path.join(root, file), 'utf8'),
    native: [], search: [], wall: [], reused: [], ratios: [], reusedRatios: [], fullRatios: [], same: true,
  }));
  for (const c of cases) {
    c.planner = qs.createPlanner(c.text, undefined, { file: c.file });
    for (let i = 0; i < WARMUP; i++) qs.plan(c.text, undefined, { file: c.file });
    for (let i = 0; i < PLANNER_WARMUP; i++) {
      c.planner.plan();
      c.planner.plan({ trajectory: true });
    }
  }
  // Rounds outermost: every scenario is sampled natively and in WASM within seconds of each other, again and
  // again, so a change in the machine's load moves both sides of each round's ratio alike.
  for (let r = 0; r < rounds; r++) {
    for (const c of cases) {
      c.n = await native.round(c.file, perRound);
      c.w = wasmRound(qs, c.planner, c.text, c.file, perRound);
      c.native.push(...c.n.search);
      c.search.push(...c.w.search);
      c.wall.push(...c.w.wall);
      c.reused.push(...c.w.reused);
      c.same = c.same && c.w.same;
      c.ratios.push(median(c.w.search) / median(c.n.search));
      c.reusedRatios.push(median(c.w.reused) / median(c.w.search));
      c.fullRatios.push(median(c.w.full) / median(c.w.search));
    }
  }
  native.stop();
  for (const c of cases) c.planner.dispose();
  const rows = cases.map((c) => ({
    name: c.name,
    expansions: c.n.expansions === c.w.expansions && c.n.success === c.w.success
      ? String(c.w.expansions) : `${c.n.expansions} ≠ ${c.w.expansions} (WASM)`,
    native: median(c.native),
    search: median(c.search),
    ratio: median(c.ratios),
    wall: median(c.wall),
    reused: median(c.reused),
    reusedRatio: median(c.reusedRatios),
    fullRatio: median(c.fullRatios),
    same: c.same,
  }));

  const rounded = perRound * rounds === args.repeat ? '' : ` (--repeat ${args.repeat} rounded up)`;
  console.log(`${note}quadsteer ${qs.version()}, Node ${process.version}: ${perRound * rounds} plans per scenario and ` +
              `side${rounded}, in ${rounds} alternating rounds of ${perRound}; times are medians of all plans, WASM/native the ` +
              `median of the rounds' ratios; ${cpu === null ? 'not pinned (no taskset)' : `both pinned to CPU ${cpu}`}\n`);
  console.log('| scenario | expansions | native search [ms] | WASM search [ms] | WASM/native | WASM plan() [ms] | ' +
              'plan() ÷ search | Planner plan() [ms] | Planner ÷ search | with trajectory ÷ search |');
  console.log('|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
  for (const r of rows) {
    console.log(`| ${r.name} | ${r.expansions} | ${ms(r.native)} | ${ms(r.search)} | ` +
                `${r.ratio.toFixed(2)} | ${ms(r.wall)} | ${(r.wall / r.search).toFixed(1)} | ` +
                `${ms(r.reused)}${r.same ? '' : ' (≠ search)'} | ${r.reusedRatio.toFixed(2)} | ${r.fullRatio.toFixed(2)} |`);
  }
  const geo = Math.exp(rows.reduce((s, r) => s + Math.log(r.ratio), 0) / rows.length);
  const worst = Math.max(...rows.map((r) => r.ratio));
  const worstReused = Math.max(...rows.map((r) => r.reusedRatio));
  console.log('\nsearch: steady_clock around HybridAStar::plan(), one world, plans timed one by one by the same C++ loop ' +
              '(native: `quadsteer bench`; WASM: benchmarkPlan()); ' +
              `WASM/native geometric mean ${geo.toFixed(2)}, worst ${worst.toFixed(2)} (target ≤ 1.5 on every scenario).\n` +
              'WASM plan(): performance.now() around the JS call — also parsing, the World, the result JSON and JSON.parse.\n' +
              'Planner plan(): performance.now() around planner.plan() of one createPlanner() per scenario (the default ' +
              `request: no trajectory): worst ${worstReused.toFixed(2)} × search (target ≤ 1.5 on every scenario); ` +
              '"with trajectory": plan({trajectory: true}), as plan() computes it.' +
              (rows.every((r) => r.same) ? '' : '\n(≠ search): the Planner\'s plan expanded another number of nodes than benchmarkPlan()\'s.'));
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
