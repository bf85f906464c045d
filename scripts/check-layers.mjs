#!/usr/bin/env node
// The include rule of docs/architecture.md ("Rooms"), read from the code's own #include lines: each part of the
// core is a folder (core/include/quadsteer/PART/ and core/src/PART/) whose files include only their own part and
// the parts below it; io sits on the core, the tools library (tools/) on io; nothing of ours includes a
// deprecated 0.3 path (core/deprecated/), which only forwards. Exit 0 when every include keeps the rule, 1 with
// one line per broken include (file:line: what and why), 2 on bad usage.
// Usage: node scripts/check-layers.mjs [--root DIR]      (DIR: the source tree, default this script's repository)
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

// Every part and the parts it may include besides itself, from the bottom up. A part that is not listed here
// fails the check: a new folder is placed in the picture before it is used.
const CORE_BELOW = {
  common: [],
  kinematics: ['common'],
  world: ['common', 'kinematics'],
  curves: ['common', 'kinematics'],
  path: ['common', 'kinematics', 'curves'],
  search: ['common', 'kinematics', 'world', 'curves', 'path'],
  refine: ['common', 'kinematics', 'world', 'curves', 'path', 'search'],
  trajectory: ['common', 'kinematics', 'world', 'curves', 'path'],
  tracking: ['common', 'kinematics', 'world', 'curves', 'path', 'trajectory'],
  plan: ['common', 'kinematics', 'world', 'curves', 'path', 'search', 'refine', 'trajectory', 'tracking'],
};
const CORE_PARTS = Object.keys(CORE_BELOW);
const MAY_INCLUDE = {
  ...CORE_BELOW,
  io: CORE_PARTS,
  tools: [...CORE_PARTS, 'io'],
};
// Third-party headers only the edge may use: the core does no I/O and knows no file format.
const EDGE_ONLY = [/^nlohmann\//, /^emscripten\//, /^(iostream|fstream|filesystem)$/];

function usage(message) {
  console.error(`check-layers: ${message}\nusage: node scripts/check-layers.mjs [--root DIR]`);
  process.exit(2);
}

function parseArgs(argv) {
  let root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--root' && i + 1 < argv.length) root = path.resolve(argv[++i]);
    else if (argv[i] === '--help') {
      console.log('usage: node scripts/check-layers.mjs [--root DIR]  (docs/architecture.md, "Rooms")');
      process.exit(0);
    } else usage(`unknown argument ${argv[i]}`);
  }
  if (!fs.existsSync(path.join(root, 'core', 'include', 'quadsteer'))) usage(`${root} has no core/include/quadsteer/`);
  return root;
}

function listFiles(dir, pattern) {
  if (!fs.existsSync(dir)) return [];
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) return listFiles(full, pattern);
    return pattern.test(entry.name) ? [full] : [];
  });
}

// Every #include of a file: { line, target, quoted } (target as written, e.g. "quadsteer/world/world.hpp").
function includesOf(file) {
  return fs.readFileSync(file, 'utf8').split('\n').flatMap((text, i) => {
    const m = /^\s*#\s*include\s*([<"])([^>"]+)[>"]/.exec(text);
    return m ? [{ line: i + 1, target: m[2], quoted: m[1] === '"' }] : [];
  });
}

// The part an included quadsteer/ header belongs to, or null for one that is not in a part folder.
function partOfHeader(target) {
  const m = /^quadsteer\/([^/]+)\/[^/]+$/.exec(target);
  if (!m) return target === 'quadsteer/version.hpp' ? 'common' : null;  // generated, depends on nothing
  return m[1];
}

function check(root) {
  const problems = [];
  const rel = (file) => path.relative(root, file);
  const report = (file, line, message) => problems.push(`${rel(file)}${line ? `:${line}` : ''}: ${message}`);

  // The layout: only part folders under core/include/quadsteer/ and core/src/, each one a known part.
  for (const base of ['core/include/quadsteer', 'core/src']) {
    for (const entry of fs.readdirSync(path.join(root, base), { withFileTypes: true })) {
      const where = path.join(root, base, entry.name);
      if (!entry.isDirectory()) report(where, 0, `a file outside the part folders (put it in one of ${[...CORE_PARTS, 'io'].join(', ')})`);
      else if (!(entry.name in MAY_INCLUDE) || entry.name === 'tools') report(where, 0, `folder "${entry.name}" is not a part of docs/architecture.md's rule (add it to scripts/check-layers.mjs and the docs first)`);
    }
  }

  // Which part each of our files is in.
  const owned = [];
  for (const part of Object.keys(MAY_INCLUDE)) {
    if (part === 'tools') continue;
    for (const base of [`core/include/quadsteer/${part}`, `core/src/${part}`]) {
      for (const file of listFiles(path.join(root, base), /\.(hpp|cpp)$/)) owned.push({ file, part });
    }
  }
  for (const base of ['tools/include', 'tools/src']) {
    for (const file of listFiles(path.join(root, base), /\.(hpp|cpp)$/)) {
      if (base === 'tools/include' && !rel(file).startsWith(path.join('tools', 'include', 'quadsteer', 'tools'))) {
        report(file, 0, 'a tools header outside tools/include/quadsteer/tools/');
      }
      owned.push({ file, part: 'tools' });
    }
  }

  for (const { file, part } of owned) {
    for (const inc of includesOf(file)) {
      if (!inc.target.startsWith('quadsteer/')) {
        if (part !== 'io' && part !== 'tools' && EDGE_ONLY.some((re) => re.test(inc.target))) {
          report(file, inc.line, `${part} includes <${inc.target}>: only io and the tools may (the core does no I/O)`);
        }
        if (inc.quoted) report(file, inc.line, `"${inc.target}": include our headers by their quadsteer/PART/ path`);
        continue;
      }
      const target = partOfHeader(inc.target);
      if (target === null) {
        report(file, inc.line, `${inc.target} is a deprecated 0.3 path: include quadsteer/PART/${path.basename(inc.target)}`);
      } else if (target !== part && !MAY_INCLUDE[part].includes(target)) {
        const why = (MAY_INCLUDE[target] || []).includes(part) ? `${target} is above ${part}` : `${target} is beside ${part}, not below it`;
        report(file, inc.line, `${part} may not include ${inc.target} (${why}); ${part} includes only ${[part, ...MAY_INCLUDE[part]].join(', ')}`);
      }
    }
  }

  // The rest of the tree uses the new paths too (tests/consumer/ checks on purpose that the old ones still work).
  for (const dir of ['cli', 'wasm', 'tests', 'bench', 'fuzz', 'examples']) {
    for (const file of listFiles(path.join(root, dir), /\.(hpp|cpp)$/)) {
      if (rel(file).startsWith(path.join('tests', 'consumer'))) continue;
      for (const inc of includesOf(file)) {
        if (inc.target.startsWith('quadsteer/') && partOfHeader(inc.target) === null) {
          report(file, inc.line, `${inc.target} is a deprecated 0.3 path: include quadsteer/PART/${path.basename(inc.target)}`);
        }
      }
    }
  }

  // A deprecated header forwards to exactly one header of a part, and holds nothing else.
  for (const file of listFiles(path.join(root, 'core/deprecated/quadsteer'), /\.hpp$/)) {
    const incs = includesOf(file);
    const code = fs.readFileSync(file, 'utf8').split('\n')
      .filter((l) => l.trim() && !l.trim().startsWith('//') && !/^\s*#\s*(include|pragma once)/.test(l));
    if (incs.length !== 1 || partOfHeader(incs[0].target) === null || code.length) {
      report(file, 0, 'a deprecated header must only forward: one #include of a quadsteer/PART/ header and nothing else');
    } else if (!fs.existsSync(path.join(root, 'core/include', incs[0].target))) {
      report(file, incs[0].line, `forwards to ${incs[0].target}, which does not exist`);
    }
  }
  return { problems, files: owned.length };
}

const root = parseArgs(process.argv.slice(2));
const { problems, files } = check(root);
if (problems.length) {
  console.error(problems.join('\n'));
  console.error(`check-layers: ${problems.length} include${problems.length > 1 ? 's break' : ' breaks'} the rule of docs/architecture.md ("Rooms")`);
  process.exit(1);
}
console.log(`check-layers: ${files} files of the core, io and tools keep the include rule`);
