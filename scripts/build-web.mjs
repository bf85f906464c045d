#!/usr/bin/env node
// Generates the demo's scenario presets (docs/web.md): every scenarios/*.json is checked with the WebAssembly
// module's validateScenario and copied to web/scenarios/, and web/scenarios/index.json lists them — generated,
// never kept by hand. A scenario whose map comes from a ROS map_server image (map.image) cannot be read by the
// page (the browser has no file system for the YAML and the PGM): the module's exportScenario embeds it as a
// self-contained scenario (map.raster).
//   node scripts/build-web.mjs            (needs web/wasm/quadsteer.{js,wasm}: npm run build:wasm)
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const srcDir = path.join(root, 'scenarios');
const outDir = path.join(root, 'web', 'scenarios');
const wasmDir = path.join(root, 'web', 'wasm');

if (!fs.existsSync(path.join(wasmDir, 'quadsteer.wasm'))) {
  console.error('build-web: web/wasm/quadsteer.wasm is missing: run `npm run build:wasm` first');
  process.exit(1);
}
const createQuadsteer = createRequire(import.meta.url)(path.join(wasmDir, 'quadsteer.js'));
const qs = await createQuadsteer({ wasmBinary: fs.readFileSync(path.join(wasmDir, 'quadsteer.wasm')) });

// The module's file system sees the repository, so map.image paths resolve as in the CLI.
qs.FS.mkdirTree(root);
qs.FS.mount(qs.FS.filesystems.NODEFS, { root }, root);
qs.FS.chdir(root);

fs.rmSync(outDir, { recursive: true, force: true });
fs.mkdirSync(outDir, { recursive: true });

const presets = [];
let failed = false;
for (const file of fs.readdirSync(srcDir).filter((f) => f.endsWith('.json')).sort()) {
  const rel = `scenarios/${file}`;
  const text = fs.readFileSync(path.join(srcDir, file), 'utf8');
  const report = qs.validateScenario(text, { file: rel });
  if (!report.ok) {
    console.error(`build-web: ${rel} is invalid:\n  ` + report.errors.map((e) => `${e.path}: ${e.message}`).join('\n  '));
    failed = true;
    continue;
  }
  let doc = JSON.parse(text);
  let embedded = false;
  if (doc.map && doc.map.image !== undefined) {
    doc = JSON.parse(qs.exportScenario(text, { file: rel }));
    embedded = true;
  }
  const name = doc.name || path.basename(file, '.json');
  fs.writeFileSync(path.join(outDir, file), JSON.stringify(doc, null, 1) + '\n');
  presets.push({ name, file, description: doc.description || '', embedded_raster: embedded });
}

// Paper scenarios first (env…), then the demos, each group by name.
presets.sort((a, b) => (a.name.startsWith('env') === b.name.startsWith('env') ? a.name.localeCompare(b.name)
  : a.name.startsWith('env') ? -1 : 1));
const index = { generated_by: 'scripts/build-web.mjs', wasm_version: qs.version(), presets };
fs.writeFileSync(path.join(outDir, 'index.json'), JSON.stringify(index, null, 2) + '\n');
console.log(`build-web: ${presets.length} presets in web/scenarios/`);
process.exit(failed ? 1 : 0);
