// The Curves tab's label places (web/js/curve-labels.js, docs/web.md "Curves"): beside the curve, clear of what
// must stay visible and of each other, on the canvas; further off when the blocked boxes hide the curve.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { boxesMeet, placeLabels, pointAlong } from '../../web/js/curve-labels.js';

const bounds = { width: 400, height: 300 };
const line = (x0, y0, x1, y1, n = 40) => Array.from({ length: n + 1 }, (_, i) => [x0 + ((x1 - x0) * i) / n, y0 + ((y1 - y0) * i) / n]);

test('pointAlong finds the point and direction at a share of the length; none on a polyline of no length', () => {
  assert.deepEqual(pointAlong([[0, 0], [10, 0], [10, 10]], 0.75), { x: 10, y: 5, ux: 0, uy: 1 });
  assert.equal(pointAlong([[3, 3], [3, 3]], 0.5), null);
});

test('two labels of curves close together: each beside its own curve, apart, clear of the blocked boxes', () => {
  const a = line(50, 150, 350, 150), b = line(50, 160, 350, 160);
  const blocked = [{ x0: 30, y0: 130, x1: 90, y1: 180 }, { x0: 310, y0: 130, x1: 370, y1: 180 }];
  const placed = placeLabels([{ mode: 'ackermann', w: 90, h: 18, pts: a }, { mode: 'parallel', w: 80, h: 18, pts: b }], blocked, [...a, ...b], bounds);
  assert.deepEqual(placed.map((p) => [p.mode, p.free]), [['ackermann', true], ['parallel', true]]);
  assert.ok(!boxesMeet(placed[0].box, placed[1].box), 'the labels are apart');
  for (const p of placed) {
    for (const o of blocked) assert.ok(!boxesMeet(p.box, o), `${p.mode} clear of the blocked box`);
    assert.ok([...a, ...b].every(([x, y]) => !(x > p.box.x0 && x < p.box.x1 && y > p.box.y0 && y < p.box.y1)), `${p.mode} covers no curve`);
  }
});

test('a curve hidden under a blocked box, and a point curve (spin): labelled further off, clear of it', () => {
  const hidden = line(190, 140, 210, 160, 8);
  const blocked = [{ x0: 150, y0: 100, x1: 250, y1: 200 }];
  const placed = placeLabels([{ mode: 'lateral', w: 70, h: 18, pts: hidden }, { mode: 'spin', w: 50, h: 18, pts: [[200, 150], [200, 150]], point: [200, 150], clear: 10 }],
    blocked, hidden, bounds);
  assert.deepEqual(placed.map((p) => [p.mode, p.free]), [['lateral', true], ['spin', true]]);
  for (const p of placed) assert.ok(!boxesMeet(p.box, blocked[0]), `${p.mode} clear of the box`);
  assert.ok(!boxesMeet(placed[0].box, placed[1].box));
  assert.deepEqual(placed[1].anchor, [200, 150], 'spin names its point');
});
