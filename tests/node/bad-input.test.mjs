// The bad-input catalogue (tests/bad-input/expected.tsv) through the WebAssembly module: each scenario the CLI
// rejects (exit 2) throws an Error with the expected message naming the file; a valid problem without a path
// (exit 3) or with one (exit 0) is a result with success false / true. After every case the module still plans.
// tests/cli/bad_input.sh runs the same catalogue through the CLI.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { cliErrorMessage, qs, root, runCli, smallScenario, writeScenario } from './helpers.mjs';

const DIR = 'tests/bad-input';

/** The lines of expected.tsv: {file, exit, message} (message '' = no check). */
const cases = fs
  .readFileSync(path.join(root, DIR, 'expected.tsv'), 'utf8')
  .split('\n')
  .filter((line) => line.trim() !== '' && !line.startsWith('#'))
  .map((line) => {
    const [file, exit, message = ''] = line.split('\t');
    return { file, exit: Number(exit), message };
  });

/**
 * Where the module's file system differs from the host's, the message the module must give instead. Emscripten's
 * /dev has null, random and urandom but no zero (so image-dev-null.json and yaml-dev-urandom.json cover a device).
 */
const WASM_MESSAGE = {
  'image-dev-zero.json': 'map.image: cannot read "/dev/zero": No such file or directory',
  'yaml-dev-zero.json': 'maps/dev-zero.yaml: image: cannot read image "/dev/zero": No such file or directory',
};

function assertStillPlans(after) {
  const r = qs.plan(smallScenario);
  assert.equal(r.success, true, `a good plan right after ${after} succeeds`);
  assert.ok(r.waypoints.length > 1);
}

test('the catalogue lists every scenario file of tests/bad-input once', () => {
  assert.ok(cases.length >= 60, `${cases.length} cases`);
  for (const c of cases) assert.ok([0, 2, 3].includes(c.exit), `${c.file}: exit ${c.exit}`);
  const listed = cases.map((c) => c.file);
  assert.equal(new Set(listed).size, listed.length, 'a file is listed twice');
  const files = fs.readdirSync(path.join(root, DIR)).filter((f) => f.endsWith('.json')).sort();
  assert.deepEqual([...listed].sort(), files);
});

for (const { file, exit, message: cliMessage } of cases) {
  const message = WASM_MESSAGE[file] ?? cliMessage;
  const bytes = fs.readFileSync(path.join(root, DIR, file));
  const text = bytes.toString('utf8');
  if (!Buffer.from(text, 'utf8').equals(bytes)) {
    // A JS string cannot carry bytes that are not UTF-8: they arrive as U+FFFD, which makes a different (valid)
    // text. The module must treat that text exactly as the CLI treats the same text in a file.
    test(`${file}: not UTF-8; the module sees U+FFFD and agrees with the CLI on that text`, () => {
      assert.ok(text.includes('\uFFFD'));
      const decoded = writeScenario(text);
      const native = runCli(['plan', decoded]);
      if (native.status === 2) {
        assert.throws(() => qs.plan(text, undefined, { file: decoded }), (e) => e.message === cliErrorMessage(native.stderr));
      } else {
        assert.equal(qs.plan(text, undefined, { file: decoded }).success, native.status === 0, native.stderr);
      }
      assertStillPlans(file);
    });
    continue;
  }

  test(`${file}: ${exit === 2 ? 'Error' : exit === 3 ? 'no path' : 'a path'}${message ? `, "${message}"` : ''}`, () => {
    const name = `${DIR}/${file}`;
    if (exit === 2) {
      assert.throws(
        () => qs.plan(text, undefined, { file: name }),
        (e) => {
          assert.ok(e instanceof Error, `throws an Error, got ${e}`);
          assert.ok(e.message.includes(message), `message lacks "${message}":\n${e.message}`);
          assert.doesNotMatch(e.message, /internal error/i);
          // Every issue names the scenario or the YAML/PGM it reads, all inside tests/bad-input/.
          for (const line of e.message.split('\n')) assert.ok(line.startsWith(`${DIR}/`), `line without the file: ${line}`);
          return true;
        },
      );
    } else {
      const r = qs.plan(text, undefined, { file: name });
      assert.equal(r.success, exit === 0, `success (reason ${r.reason})`);
      if (message) {
        const warnings = r.warnings.map((w) => [w.file, w.path, w.message].filter(Boolean).join(': '));
        assert.ok(warnings.some((w) => w.includes(message)), `no warning with "${message}": ${warnings.join(' | ')}`);
      }
    }
    assertStillPlans(file);
  });
}
