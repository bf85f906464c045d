// The examples in docs/cli.md are the tool's own output: every `$ quadsteer …` line in a code block is run (in a
// scratch folder that sees the repository's scenarios/ and benchmarks/) and what follows it in the block must be
// what the command prints, up to times, which depend on the machine. An example whose input is made by another
// command (a sweep's problem, a test's scenario) is listed in GENERATED with what makes it, and run after that.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { cli, root, tmpDir } from './helpers.mjs';

const docs = fs.readFileSync(path.join(root, 'docs', 'cli.md'), 'utf8');

/** Every `$ quadsteer …` command of the code blocks, with its documented output lines. */
function examples(markdown) {
  const out = [];
  for (const block of markdown.split(/^```[a-z]*$/m).filter((_, i) => i % 2 === 1)) {
    let current = null;
    for (const line of block.split('\n')) {
      if (line.startsWith('$ ')) {
        current = { command: line.slice(2), output: [] };
        out.push(current);
      } else if (current && line !== '') {
        current.output.push(line);
      }
    }
  }
  return out.filter((e) => /^(echo .* \| )?quadsteer /.test(e.command));
}

/** Inputs that other commands make: the command that writes them, run first in the scratch folder. */
const GENERATED = {
  'probs/sweep-1-0-parking.json': ['sweep', '--count', '1', '--write', 'probs', '--no-plan', '--planner', '{"time_limit_ms": 600000}'],
  'walled.json': null,        // tests/cli/common.bash's walled_scenario: written below
  'lateral-start.json': null, // a scenario starting in lateral: written below
};

const scratch = fs.mkdtempSync(path.join(tmpDir, 'docs-'));
for (const dir of ['scenarios', 'benchmarks']) fs.symlinkSync(path.join(root, dir), path.join(scratch, dir));
fs.writeFileSync(path.join(scratch, 'walled.json'), JSON.stringify({
  name: 'tiny-walled',
  map: { width: 6, height: 4, resolution: 0.1, obstacles: [
    { type: 'rect', x: 3.4, y: 1.0, w: 2.2, h: 0.2 }, { type: 'rect', x: 3.4, y: 2.8, w: 2.2, h: 0.2 },
    { type: 'rect', x: 3.4, y: 1.0, w: 0.2, h: 2.0 }, { type: 'rect', x: 5.4, y: 1.0, w: 0.2, h: 2.0 }] },
  start: { x: 1.0, y: 2.0, theta: 0 }, goal: { x: 4.5, y: 2.0, theta: 0 },
}));
fs.writeFileSync(path.join(scratch, 'lateral-start.json'), JSON.stringify({
  map: { width: 10, height: 5 }, start: { x: 1, y: 1, theta: 0, mode: 'lateral' }, goal: { x: 9, y: 4, theta: 3.14 },
}));

/** Times and shares depend on the machine: "266.7 ms", "0.37 ms = 29.6 %", and a table's time columns (a header with
 *  "ms" or "time" in it, e.g. "median ms", "median time ratio"). */
function normalise(lines) {
  const rule = /^\|[\s:|-]+\|$/;
  let timeColumns = [];
  return lines.map((line, i) => {
    if (line.startsWith('|') && rule.test(lines[i + 1] || ''))
      timeColumns = line.split('|').map((c, k) => (/\bms\b|time/.test(c) ? k : -1)).filter((k) => k >= 0);
    else if (!line.startsWith('|')) timeColumns = [];
    let out = line.replace(/\d+(\.\d+)? ms = \d+(\.\d+)? %/g, '<t> ms = <p> %').replace(/\d+(\.\d+)? ms\b/g, '<t> ms');
    if (line.startsWith('|') && !rule.test(line) && !rule.test(lines[i + 1] || '') && timeColumns.length)
      out = out.split('|').map((c, k) => (timeColumns.includes(k) ? ' <t> ' : c)).join('|');
    return out;
  });
}

function run(command) {
  // The shell runs the line as written, with `quadsteer` the binary under test; stderr and stdout interleaved as a
  // terminal shows them.
  const script = `quadsteer() { "${cli}" "$@"; }\n{ ${command}; } 2>&1`;
  return spawnSync('bash', ['-c', script], { cwd: scratch, encoding: 'utf8', timeout: 120000 });
}

const all = examples(docs);

test('docs/cli.md has examples to check', () => {
  assert.ok(all.length >= 10, `${all.length} examples`);
});

for (const example of all) {
  test(`docs/cli.md: $ ${example.command}`, () => {
    for (const [file, maker] of Object.entries(GENERATED))
      if (example.command.includes(file) && maker && !fs.existsSync(path.join(scratch, file)))
        assert.equal(spawnSync(cli, maker, { cwd: scratch }).status, 0, `making ${file}`);
    const r = run(example.command);
    const printed = r.stdout.split('\n').filter((l) => l !== '');
    const documented = example.output;
    // A documented block may show the first lines only (a table's note follows): compare what it shows.
    assert.deepEqual(normalise(printed.slice(0, documented.length)), normalise(documented),
      `the tool now prints:\n${printed.slice(0, documented.length + 2).join('\n')}`);
  });
}
