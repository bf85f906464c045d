// The page's number formatting: fixed() (web/js/config.js) writes what toFixed() does, but never a signed zero —
// "-0" or "-0.0" for a value that rounds to zero (a wheel's steering rate of −0.0004 °/s read "-0" in the Now card);
// the CSV downloads (web/js/files.js) are the CLI's --csv and --trajectory-csv, byte for byte.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { cli, qs, readText, root, tmpDir } from './helpers.mjs';

const { fixed } = await import(path.join(root, 'web', 'js', 'config.js'));

test('fixed() drops the sign of a value that rounds to zero, and only then', () => {
  assert.equal(fixed(-0.0004, 1), '0.0');
  assert.equal(fixed(-0.4, 0), '0');
  assert.equal(fixed(-0, 2), '0.00');
  assert.equal(fixed(-1e-12, 3), '0.000');
  assert.equal(fixed(-0.06, 1), '-0.1');
  assert.equal(fixed(-12.04, 1), '-12.0');
  assert.equal(fixed(0.04, 1), '0.0');
  // against toFixed over a sweep of values and digits: the same number, the same text but for a zero's sign
  let seed = 7;
  const next = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  for (let i = 0; i < 5000; i++) {
    const v = (next() - 0.5) * 10 ** Math.floor(next() * 6 - 4), d = Math.floor(next() * 4);
    const t = v.toFixed(d), f = fixed(v, d);
    assert.ok(Number(f) === Number(t), `${v} to ${d} decimals: ${f} against ${t}`);
    assert.equal(f, Number(t) === 0 ? t.replace(/^-/, '') : t, `${v} to ${d} decimals`);
  }
});

test('the page writes the path and trajectory CSVs byte for byte as the CLI does (no "-0" either)', async () => {
  const { pathToCsv, trajectoryToCsv, formatNumber } = await import(path.join(root, 'web', 'js', 'files.js'));
  assert.equal(formatNumber(-0), '0', 'a negative zero as the CLI writes it');
  let negativeZeros = 0;
  for (const file of ['scenarios/env1-s1.json', 'scenarios/demo-sideways.json', 'scenarios/demo-spin.json']) {
    const out = path.join(tmpDir, path.basename(file, '.json'));
    const run = spawnSync(cli, ['plan', file, '--csv', `${out}.csv`, '--trajectory-csv', `${out}-trajectory.csv`], { cwd: root, encoding: 'utf8' });
    assert.equal(run.status, 0, `${file}: ${run.stderr}`);
    const r = qs.plan(readText(file));
    assert.ok(r.success, file);
    const pathText = pathToCsv(r.waypoints), trajectoryText = trajectoryToCsv(r.trajectory);
    assert.equal(pathText, fs.readFileSync(`${out}.csv`, 'utf8'), `${file}: the path CSV`);
    assert.equal(trajectoryText, fs.readFileSync(`${out}-trajectory.csv`, 'utf8'), `${file}: the trajectory CSV`);
    for (const w of r.waypoints) for (const v of [w.x, w.y, w.theta, w.steer, ...w.wheels.flatMap((k) => [k.angle, k.speed])]) if (Object.is(v, -0)) negativeZeros++;
    for (const s of r.trajectory.samples) for (const v of [s.v, s.a, s.vx, s.vy, s.omega, s.theta]) if (Object.is(v, -0)) negativeZeros++;
  }
  assert.ok(negativeZeros > 0, 'the plans carry negative zeros, so the rule is exercised');
});
