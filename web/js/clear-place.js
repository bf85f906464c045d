// Where a floating box (the map's first-use hint, the tour's step panel) stands so that it covers least of what the
// user needs to see: the boxes to keep clear each have a weight, a place costs the sum of weight × the area it
// covers of each, and the cheapest place wins — a corner first (in the order given) when it covers nothing, else
// the free place nearest an edge, else the one that covers least. The map's boxes to keep clear (the band's title,
// legend and scale bar, the axis labels, the start and goal robots and their labels, the paths) come from
// `mapBoxes`. Everything in CSS px of one frame (the canvas's or the window's).

/** What a box `a` covers of `boxes`: Σ weight · overlap area. */
export function coverCost(a, boxes) {
  let c = 0;
  for (const b of boxes) {
    const w = Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0);
    if (w <= 0) continue;
    const h = Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0);
    if (h > 0) c += (b.weight ?? 1) * w * h;
  }
  return c;
}

/**
 * A place for a w × h box inside `bounds` ({x0, y0, x1, y1}) among `boxes` ([{x0, y0, x1, y1, weight}]) to keep
 * clear: the first of `corners` (names: top-right, bottom-right, top-left, bottom-left) that covers none of them;
 * else, on a grid of `step` px, the place that covers none and is nearest the bounds' edge; else the place (corners
 * and grid) that covers least weight · area. Returns {x, y (its top left), name (the corner's, 'clear' or 'least'),
 * cost}. A box larger than the bounds stands at their top left.
 */
export function placeBox(w, h, bounds, boxes, { corners = ['top-right', 'bottom-right', 'top-left', 'bottom-left'], step = 12 } = {}) {
  const { x0, y0 } = bounds, x1 = Math.max(x0, bounds.x1 - w), y1 = Math.max(y0, bounds.y1 - h);
  const at = { 'top-right': [x1, y0], 'bottom-right': [x1, y1], 'top-left': [x0, y0], 'bottom-left': [x0, y1] };
  let least = null;
  const consider = (x, y, name) => {
    const c = coverCost({ x0: x, y0: y, x1: x + w, y1: y + h }, boxes);
    const edge = Math.min(x - x0, x1 - x, y - y0, y1 - y);
    if (!least || c < least.cost - 1e-6 || (Math.abs(c - least.cost) <= 1e-6 && edge < least.edge)) least = { x, y, name, cost: c, edge };
    return c;
  };
  for (const name of corners) if (consider(...at[name], name) <= 1e-6) return { x: at[name][0], y: at[name][1], name, cost: 0 };
  const nx = Math.floor((x1 - x0) / step), ny = Math.floor((y1 - y0) / step);
  for (let i = 0; i <= nx + 1; i++) {
    const x = i > nx ? x1 : x0 + i * step;
    for (let j = 0; j <= ny + 1; j++) consider(x, j > ny ? y1 : y0 + j * step, 'clear');
  }
  return { x: least.x, y: least.y, name: least.cost > 1e-6 ? 'least' : least.name, cost: least.cost };
}

/**
 * A polyline ([[x, y], …]) as boxes, each round a run of it at most `piece` px wide and high (a long segment is cut
 * into pieces), `pad` px wider on every side.
 */
export function polylineBoxes(points, pad, weight = 1, piece = 8) {
  const out = [];
  let box = null;
  const add = (x, y) => {
    if (box && Math.max(box.x1, x) - Math.min(box.x0, x) <= piece && Math.max(box.y1, y) - Math.min(box.y0, y) <= piece) {
      box.x0 = Math.min(box.x0, x); box.y0 = Math.min(box.y0, y); box.x1 = Math.max(box.x1, x); box.y1 = Math.max(box.y1, y);
      return;
    }
    const from = box ? box.last : [x, y];
    box = { x0: Math.min(from[0], x), y0: Math.min(from[1], y), x1: Math.max(from[0], x), y1: Math.max(from[1], y) };
    out.push(box);
  };
  for (let i = 0; i < points.length; i++) {
    const [bx, by] = points[i];
    if (i === 0) { box = { x0: bx, y0: by, x1: bx, y1: by, last: [bx, by] }; out.push(box); continue; }
    const [ax, ay] = points[i - 1], n = Math.max(1, Math.ceil(Math.hypot(bx - ax, by - ay) / piece));
    for (let k = 1; k <= n; k++) {
      const x = ax + (bx - ax) * k / n, y = ay + (by - ay) * k / n;
      add(x, y);
      box.last = [x, y];
    }
  }
  return out.map(({ x0, y0, x1, y1 }) => ({ x0: x0 - pad, y0: y0 - pad, x1: x1 + pad, y1: y1 + pad, weight }));
}

const grow = (b, d, weight, what) => ({ x0: b.x0 - d, y0: b.y0 - d, x1: b.x1 + d, y1: b.y1 + d, weight, what });

/**
 * What a box over the map must leave clear, in canvas px, `gap` px round each: the band's title, legend and scale
 * bar (weight `chrome`), the axis labels (`chrome`), the start and goal robots within `reach` px of their centres
 * and their labels (`robots`), and every path the scene draws, `pathPad` px either side of its line (`path`).
 * view: a WorldView (its drawn boxes, viewport and scene).
 */
export function mapBoxes(view, doc, { gap, reach, pathPad, chrome = 1e4, robots = 100, path = 10 }) {
  const d = view.drawn, vp = view.vp, out = [];
  if (!d) return out;
  for (const b of [d.title, d.legend, d.scaleBar]) if (b) out.push(grow(b, gap, chrome, 'chrome'));
  for (const r of (d.title && d.title.rows) || []) out.push(grow(r, gap, chrome, 'chrome'));
  for (const l of [...d.axisLabels.x, ...d.axisLabels.y]) out.push(grow(l, gap, chrome, 'axis label'));
  for (const p of [doc.start, doc.goal]) {
    if (!p) continue;
    const [x, y] = vp.toScreen(p.x, p.y);
    out.push(grow({ x0: x, y0: y, x1: x, y1: y }, reach + gap, robots, 'robot'));
  }
  for (const l of d.labels || []) out.push(grow(l, gap, robots, 'label'));
  const scene = view.getScene();
  for (const p of (scene && scene.paths) || []) {
    if (!p.points || p.points.length < 2) continue;
    out.push(...polylineBoxes(p.points.map((q) => vp.toScreen(q.x, q.y)), pathPad + gap, path));
  }
  return out;
}
