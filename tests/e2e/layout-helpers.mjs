// Shared by the layout suites (layout.test.mjs, layout-windows.test.mjs, layout-a11y.test.mjs, tour.test.mjs): a fresh
// page at a hash, the wait for the main map's scene to be drawn, and what nothing floating over the page may cover of
// the map. Every wait is on a condition, never on a fixed time.
import { waitForPlan } from './helpers.mjs';

/** A fresh page (not a hash change in the same document) at `hash` of `server`, its first plan shown. */
export async function freshPage(page, server, hash, timeout = 60000) {
  await page.goto('about:blank');
  await page.goto(`${server.url}${hash}`);
  try {
    return await waitForPlan(page, 0, timeout);
  } catch (e) {
    const seen = await page.evaluate(() => {
      const a = window.quadsteerDemo;
      return a && { gen: a.gen, rows: [a.rows.multi.state, a.rows.baseline.state], baselineJob: !!a.baselineJob,
        shown: a.plans.multi && a.plans.multi.job.gen, changes: a.changeLog, status: document.querySelector('#plan-status').textContent };
    }).catch((err) => err.message);
    throw new Error(`${e.message}\nthe page: ${JSON.stringify(seen)}`);
  }
}

/** Waits until the main map's scene was drawn for the document as it is now; returns views.main.drawn. */
export async function drawnNow(page) {
  await page.waitForFunction(() => {
    const v = window.quadsteerDemo.views.main;
    return v.drawn && !v.sceneDirty && !v.frameQueued;
  });
  return page.evaluate(() => window.quadsteerDemo.views.main.drawn);
}

/**
 * What nothing floating over the page (the first-use hint, the tour's panel) may cover of the main map, in page
 * px: the band's title, legend and scale bar, the axis labels, the start's and goal's footprints with their heading
 * handles (the arrow's tip with its handle's 7 px radius), their labels, and every path drawn, as polylines.
 * Computed from the map's drawn boxes and the scene, as map-drawing.test.mjs does; `driven`: the footprint of the
 * robot driving the path in this frame too. {canvas, boxes: [{what, x0, y0, x1, y1}], paths: [{what, points: [[x, y], …]}]}
 */
export function mapKeepClear(page, { driven = false } = {}) {
  return page.evaluate(async (driven) => {
    const { robotOf } = await import('./js/robot-draw.js');
    const { headingLength } = await import('./js/render.js');
    const app = window.quadsteerDemo, v = app.views.main, d = v.drawn, doc = app.state.doc, robot = robotOf(doc), vp = v.vp;
    const c = v.canvas.getBoundingClientRect();
    const page = (b, what) => ({ what, x0: c.left + b.x0, y0: c.top + b.y0, x1: c.left + b.x1, y1: c.top + b.y1 });
    const boxes = [];
    for (const [what, b] of [['legend', d.legend], ['scale bar', d.scaleBar], ['title', d.title]]) if (b) boxes.push(page(b, what));
    for (const l of [...d.axisLabels.x, ...d.axisLabels.y]) boxes.push(page(l, `axis label ${l.text}`));
    for (const l of d.labels || []) boxes.push(page(l, `${l.name} label`));
    const poses = [['start', doc.start, true], ['goal', doc.goal, true]];
    if (driven && v.robots && v.robots.robot) poses.push(['driven', v.robots.robot, false]);
    for (const [name, p, handle] of poses) {
      const cos = Math.cos(p.theta), sin = Math.sin(p.theta), hl = robot.length / 2, hw = robot.width / 2, len = headingLength(vp, robot);
      const pts = [[hl, hw], [hl, -hw], [-hl, hw], [-hl, -hw]].map(([u, w]) => vp.toScreen(p.x + u * cos - w * sin, p.y + u * sin + w * cos));
      const [hx, hy] = vp.toScreen(p.x + len * cos, p.y + len * sin);
      if (handle) pts.push([hx - 7, hy - 7], [hx + 7, hy + 7]);
      const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
      boxes.push(page({ x0: Math.min(...xs), y0: Math.min(...ys), x1: Math.max(...xs), y1: Math.max(...ys) }, `${name} robot`));
    }
    const paths = v.getScene().paths.filter((p) => p.points && p.points.length > 1)
      .map((p) => ({ what: `${p.planner} ${p.role} path`, points: p.points.map((q) => { const [x, y] = vp.toScreen(q.x, q.y); return [c.left + x, c.top + y]; }) }));
    return { canvas: { x0: c.left, y0: c.top, x1: c.right, y1: c.bottom }, boxes, paths };
  }, driven);
}

const boxesMeet = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) + 0.01 && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0) + 0.01;

/**
 * What `box` (page px) covers of `keep` (mapKeepClear's, and any `more` boxes [{what, …}]): the names of the boxes
 * it meets and of the paths with a point (every px along each segment) inside it and on the canvas.
 */
export function covered(box, keep, more = []) {
  const out = [...keep.boxes, ...more].filter((b) => boxesMeet(box, b)).map((b) => `${b.what} ${JSON.stringify(b)}`);
  const inBox = (x, y, b) => x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1;
  for (const p of keep.paths) {
    let hit = null;
    for (let i = 1; i < p.points.length && !hit; i++) {
      const [ax, ay] = p.points[i - 1], [bx, by] = p.points[i], n = Math.max(1, Math.ceil(Math.hypot(bx - ax, by - ay)));
      for (let k = 0; k <= n && !hit; k++) {
        const x = ax + (bx - ax) * k / n, y = ay + (by - ay) * k / n;
        if (inBox(x, y, box) && inBox(x, y, keep.canvas)) hit = [x, y];
      }
    }
    if (hit) out.push(`the ${p.what} at ${hit.map((q) => q.toFixed(0)).join(', ')}`);
  }
  return out;
}
