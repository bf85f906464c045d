// The page's number formatting (web/js/config.js): fixed() writes what toFixed() does, but never a signed zero —
// "-0" or "-0.0" for a value that rounds to zero (a wheel's steering rate of −0.0004 °/s read "-0" in the Now card).
import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';

import { root } from './helpers.mjs';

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
