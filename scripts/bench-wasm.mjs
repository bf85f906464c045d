// npm run bench:wasm [-- --repeat N] [SCENARIO.json …]
// Native against WebAssembly planning time, side by side in one run, for the paper scenarios (scenarios/env*.json;
// every scenario when there are none). A benchmark, not a test: it prints a Markdown table and exits 0.
//
//   search       steady_clock around HybridAStar::plan(): native from `quadsteer bench --json --repeat N`
//                (multimodal.times_ms), WASM from the same clock around the same call inside the module
//                (result.metrics.time_ms). Same code, same work: this is the ratio the target is about.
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

const ROUNDS = 5;
const WARMUP = 5;

function fail(message) {
  console.error(`bench-wasm: ${message}`);
  process.exit(2);
}

function parseArgs(argv) {
  const out = { repeat: 30, files: [] };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--repeat') {
      out.repeat = Number(argv[++i]);
      if (!Number.isInteger(out.repeat) || out.repeat < 1) fail('--repeat: must be a positive integer');
    } else if (argv[i] === '--help' || argv[i] === '-h') {
      console.log('usage: npm run bench:wasm [-- --repeat N] [SCENARIO.json …]  (default: scenarios/env*.json, 30)');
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
  const wall = [], search = [];
  let last;
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    last = qs.plan(text, undefined, { file });
    wall.push(performance.now() - t0);
    search.push(last.metrics.time_ms);
  }
  return { wall, search, expansions: last.metrics.expansions, success: last.success };
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const cli = process.env.QUADSTEER_CLI || path.join(root, 'build', 'native', 'quadsteer');
  if (!fs.existsSync(cli)) fail(`${cli} not found: run \`bash scripts/build.sh native\``);
  const wasmDir = process.env.QUADSTEER_WASM_DIR || path.join(root, 'web', 'wasm');
  if (!fs.existsSync(path.join(wasmDir, 'quadsteer.wasm')))
    fail(`${path.join(wasmDir, 'quadsteer.wasm')} not found: run \`bash scripts/build.sh wasm\``);
  const qs = await loadQuadsteer({ root, dir: wasmDir });
  const { files, note } = scenarioFiles(args.files);
  const perRound = Math.max(1, Math.ceil(args.repeat / ROUNDS));

  const rows = [];
  for (const file of files) {
    const text = fs.readFileSync(path.join(root, file), 'utf8');
    for (let i = 0; i < WARMUP; i++) qs.plan(text, undefined, { file });
    const native = [], search = [], wall = [];
    let n, w;
    for (let r = 0; r < ROUNDS; r++) {
      n = nativeRound(cli, file, perRound);
      native.push(...n.search);
      w = wasmRound(qs, text, file, perRound);
      search.push(...w.search);
      wall.push(...w.wall);
    }
    const same = n.expansions === w.expansions && n.success === w.success;
    rows.push({
      name: path.basename(file, '.json'),
      expansions: same ? String(w.expansions) : `${n.expansions} ≠ ${w.expansions} (WASM)`,
      native: median(native),
      search: median(search),
      wall: median(wall),
    });
  }

  console.log(`${note}quadsteer ${qs.version()}, Node ${process.version}: median of ${perRound * ROUNDS} plans each, ` +
              `in ${ROUNDS} alternating rounds\n`);
  console.log('| scenario | expansions | native search [ms] | WASM search [ms] | WASM/native | WASM plan() [ms] |');
  console.log('|:---|---:|---:|---:|---:|---:|');
  for (const r of rows) {
    console.log(`| ${r.name} | ${r.expansions} | ${ms(r.native)} | ${ms(r.search)} | ` +
                `${(r.search / r.native).toFixed(2)} | ${ms(r.wall)} |`);
  }
  const geo = Math.exp(rows.reduce((s, r) => s + Math.log(r.search / r.native), 0) / rows.length);
  console.log('\nsearch: steady_clock around HybridAStar::plan() (native: `quadsteer bench`; WASM: metrics.time_ms); ' +
              `geometric mean WASM/native ${geo.toFixed(2)} (target ≤ 1.5).\nWASM plan(): performance.now() ` +
              'around the JS call — also parsing, the World, the result JSON and JSON.parse.');
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
