// The map's path readout (web/js/path-cost.js): which segment each point of a path is in, and the cost so far, on
// every preset, against the module's own result — for the multi-modal plan and the Ackermann-only baseline.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { pointReadout, pointSegments, waypointCosts } from '../../web/js/path-cost.js';
import { loadModule, root } from '../e2e/helpers.mjs';

// The presets' sources (web/scenarios/ is generated later, by the page build): the module's file system sees the
// repository, so demo-rosmap's map.image resolves as in the CLI.
const dir = path.join(root, 'scenarios');
const presets = fs.readdirSync(dir).filter((f) => f.endsWith('.json'));

test('the cost so far at each segment end is the sum of the segments’ costs, and at the end the path’s cost', async () => {
  const qs = await loadModule();
  qs.FS.mkdirTree(root);
  qs.FS.mount(qs.FS.filesystems.NODEFS, { root }, root);
  qs.FS.chdir(root);
  let checked = 0;
  for (const f of presets) {
    const doc = JSON.parse(fs.readFileSync(path.join(dir, f), 'utf8'));
    const base = structuredClone(doc);
    base.planner = { ...(base.planner || {}), modes: ['ackermann'] };
    base.start.mode = 'ackermann';
    if (base.goal.mode) base.goal.mode = 'ackermann';
    for (const [which, d] of [['multi', doc], ['baseline', base]]) {
      const r = qs.plan(JSON.stringify(d), undefined, { file: `scenarios/${f}` });
      if (!r.success) continue;
      const { costs, segments, bySegment } = waypointCosts(r, d);
      // every segment has waypoints, in order; each charged what it costs
      assert.deepEqual([...new Set(segments)], r.segments.map((_, j) => j), `${f} ${which}: every segment in order`);
      r.segments.forEach((seg, j) => {
        assert.ok(Math.abs(bySegment[j] - seg.cost) < 1e-9, `${f} ${which}: segment ${j} ${bySegment[j]} = ${seg.cost}`);
        segments.forEach((i, k) => { if (i === j && k + 1 < segments.length && r.waypoints[k + 1].s > r.waypoints[k].s) assert.equal(r.waypoints[k].mode, seg.mode); });
      });
      assert.ok(Math.abs(costs.at(-1) - r.metrics.cost) < 1e-9, `${f} ${which}: ${costs.at(-1)} = cost ${r.metrics.cost}`);
      for (let k = 1; k < costs.length; k++) assert.ok(costs[k] >= costs[k - 1] - 1e-12, 'the cost so far never falls');
      // the trajectory's samples: their segment's mode, and the cost so far from 0 (or the first switch) to the cost
      const tr = r.trajectory, segs = pointSegments(r, 'trajectory', d);
      tr.samples.forEach((smp, i) => assert.equal(r.segments[segs[i]].mode, smp.mode, `${f} ${which}: sample ${i}'s mode`));
      const end = pointReadout(r, d, 'trajectory', tr.samples.length - 1);
      assert.ok(Math.abs(end.cost - r.metrics.cost) < 1e-9, `${f} ${which}: the last sample's cost so far ${end.cost} = ${r.metrics.cost}`);
      let prev = -Infinity;
      for (let i = 0; i < tr.samples.length; i++) {
        const c = pointReadout(r, d, 'trajectory', i).cost;
        assert.ok(c >= prev - 1e-9, `${f} ${which}: sample ${i}: the cost so far never falls (${c} after ${prev})`);
        prev = c;
      }
      checked++;
    }
  }
  assert.ok(checked >= 15, `${checked} plans checked`);
});
