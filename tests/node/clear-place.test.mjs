// Where a floating box stands (web/js/clear-place.js, used by the map's first-use hint and the tour's panel): the
// first corner that covers nothing, else the clear place nearest an edge, else the place covering least weight·area;
// a polyline's boxes cover every point of it.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { coverCost, placeBox, polylineBoxes } from '../../web/js/clear-place.js';

const bounds = { x0: 0, y0: 0, x1: 300, y1: 200 };

test('the first corner in the order given that covers nothing', () => {
  assert.deepEqual(placeBox(100, 30, bounds, []), { x: 200, y: 0, name: 'top-right', cost: 0 });
  // top right taken: bottom right
  assert.deepEqual(placeBox(100, 30, bounds, [{ x0: 250, y0: 0, x1: 300, y1: 20 }]), { x: 200, y: 170, name: 'bottom-right', cost: 0 });
  assert.equal(placeBox(100, 30, bounds, [], { corners: ['bottom-left', 'top-left'] }).name, 'bottom-left');
});

test('no corner clear: the clear place nearest an edge; nothing clear: the one covering least weight·area', () => {
  const bands = [{ x0: 0, y0: 0, x1: 300, y1: 40 }, { x0: 0, y0: 150, x1: 300, y1: 200 }];
  const p = placeBox(100, 30, bounds, bands);
  assert.equal(p.name, 'clear');
  assert.equal(coverCost({ x0: p.x, y0: p.y, x1: p.x + 100, y1: p.y + 30 }, bands), 0);
  assert.ok(p.x === 0 || p.x === 200, `at the left or right edge (${p.x})`);
  // everything covered, the left half five times as much: the right half, as little of it as the box can
  const least = placeBox(100, 30, bounds, [{ ...bounds, weight: 1 }, { x0: 0, y0: 0, x1: 150, y1: 200, weight: 5 }]);
  assert.equal(least.name, 'least');
  assert.ok(least.x >= 150, `on the right half (${least.x})`);
  assert.equal(least.cost, 3000);
});

test('coverCost is Σ weight × overlap area', () => {
  assert.equal(coverCost({ x0: 0, y0: 0, x1: 10, y1: 10 }, [{ x0: 5, y0: 5, x1: 20, y1: 20, weight: 2 }, { x0: 10, y0: 0, x1: 20, y1: 10 }]), 50);
});

test('a polyline’s boxes cover every point of it, and none is larger than a piece and the pad', () => {
  const pts = [];
  for (let i = 0; i <= 100; i++) pts.push([i * 3, 50 + Math.sin(i / 10) * 40]);
  pts.push([300, 190]); // a long segment: cut into pieces
  const boxes = polylineBoxes(pts, 2, 7, 8);
  assert.ok(boxes.every((b) => b.weight === 7 && b.x1 - b.x0 <= 12 + 1e-9 && b.y1 - b.y0 <= 12 + 1e-9));
  for (let i = 1; i < pts.length; i++) {
    for (let k = 0; k <= 20; k++) {
      const x = pts[i - 1][0] + (pts[i][0] - pts[i - 1][0]) * k / 20, y = pts[i - 1][1] + (pts[i][1] - pts[i - 1][1]) * k / 20;
      assert.ok(boxes.some((b) => x >= b.x0 + 2 - 1e-9 && x <= b.x1 - 2 + 1e-9 && y >= b.y0 + 2 - 1e-9 && y <= b.y1 - 2 + 1e-9), `(${x}, ${y}) covered`);
    }
  }
  assert.ok(boxes.length < pts.length, `short segments merged: ${boxes.length} boxes for ${pts.length} points`);
});
