// The occupancy raster the brush paints into (map.raster of docs/scenario-format.md): cols × rows cells, row 0 at
// the bottom, 1 = occupied; run-length coding; and drawing shapes into it with the core's closed-set rule
// (docs/collision.md#rasterization): a cell is occupied when its closed square shares a point with the shape.

/** ⌈q⌉ where a quotient within 1e-9 of an integer counts as that integer (docs/collision.md). */
export function cellCount(extent, res) {
  const q = extent / res;
  const r = Math.round(q);
  return Math.abs(q - r) <= 1e-9 ? Math.max(r, 1) : Math.ceil(q);
}

export function gridOf(map) {
  const res = map.resolution ?? 0.05;
  const [ox, oy] = map.origin ?? [0, 0];
  return { res, ox, oy, cols: cellCount(map.width, res), rows: cellCount(map.height, res) };
}

export function encodeRuns(cells) {
  const runs = [];
  let value = 0, n = 0;
  for (let i = 0; i < cells.length; i++) {
    const v = cells[i] ? 1 : 0;
    if (v === value) n++;
    else { runs.push(n); value = v; n = 1; }
  }
  runs.push(n);
  return runs;
}

export function decodeRuns(runs, cols, rows) {
  const cells = new Uint8Array(cols * rows);
  let i = 0, value = 0;
  for (const n of runs) {
    if (value) cells.fill(1, i, Math.min(i + n, cells.length));
    i += n;
    value ^= 1;
  }
  return cells;
}

/** Nearest-cell resampling onto another grid (used when the map size or resolution changes). */
export function resample(cells, from, to) {
  const out = new Uint8Array(to.cols * to.rows);
  for (let r = 0; r < to.rows; r++) {
    const y = to.oy + (r + 0.5) * to.res;
    const fr = Math.floor((y - from.oy) / from.res);
    if (fr < 0 || fr >= from.rows) continue;
    for (let c = 0; c < to.cols; c++) {
      const x = to.ox + (c + 0.5) * to.res;
      const fc = Math.floor((x - from.ox) / from.res);
      if (fc >= 0 && fc < from.cols && cells[fr * from.cols + fc]) out[r * to.cols + c] = 1;
    }
  }
  return out;
}

const clampI = (v, lo, hi) => Math.max(lo, Math.min(hi, v));

/** The cells whose closed square meets the closed disc (x, y, r): value written = v. */
export function paintDisc(cells, g, x, y, r, v) {
  let changed = false;
  const r0 = clampI(Math.floor((y - r - g.oy) / g.res), 0, g.rows - 1);
  const r1 = clampI(Math.floor((y + r - g.oy) / g.res), 0, g.rows - 1);
  for (let row = r0; row <= r1; row++) {
    const yl = g.oy + row * g.res, yh = yl + g.res;
    const dy = y < yl ? yl - y : y > yh ? y - yh : 0;
    if (dy > r) continue;
    const half = Math.sqrt(r * r - dy * dy);
    const c0 = clampI(Math.floor((x - half - g.ox) / g.res), 0, g.cols - 1);
    const c1 = clampI(Math.floor((x + half - g.ox) / g.res), 0, g.cols - 1);
    for (let c = c0; c <= c1; c++) {
      const i = row * g.cols + c;
      if (cells[i] !== v) { cells[i] = v; changed = true; }
    }
  }
  return changed;
}

/** A brush stroke from (x0, y0) to (x1, y1): discs every quarter cell. */
export function paintSegment(cells, g, x0, y0, x1, y1, r, v) {
  const n = Math.max(1, Math.ceil(Math.hypot(x1 - x0, y1 - y0) / (g.res * 0.25)));
  let changed = false;
  for (let k = 0; k <= n; k++) changed = paintDisc(cells, g, x0 + ((x1 - x0) * k) / n, y0 + ((y1 - y0) * k) / n, r, v) || changed;
  return changed;
}

/** Draws an obstacle (rect, circle, polygon) into the cells, occupied. */
export function drawObstacle(cells, g, o) {
  if (o.type === 'rect') {
    const c0 = clampI(Math.ceil((o.x - g.ox) / g.res) - 1, 0, g.cols - 1);
    const c1 = clampI(Math.floor((o.x + o.w - g.ox) / g.res), 0, g.cols - 1);
    const r0 = clampI(Math.ceil((o.y - g.oy) / g.res) - 1, 0, g.rows - 1);
    const r1 = clampI(Math.floor((o.y + o.h - g.oy) / g.res), 0, g.rows - 1);
    for (let r = r0; r <= r1; r++) cells.fill(1, r * g.cols + c0, r * g.cols + c1 + 1);
  } else if (o.type === 'circle') {
    paintDisc(cells, g, o.x, o.y, o.r, 1);
  } else if (o.type === 'polygon') {
    const pts = o.points;
    for (let i = 0; i < pts.length; i++) {
      const [ax, ay] = pts[i], [bx, by] = pts[(i + 1) % pts.length];
      paintSegment(cells, g, ax, ay, bx, by, 0, 1);
    }
    for (let r = 0; r < g.rows; r++) {
      const yc = g.oy + (r + 0.5) * g.res;
      const xs = [];
      for (let i = 0; i < pts.length; i++) {
        const [ax, ay] = pts[i], [bx, by] = pts[(i + 1) % pts.length];
        if ((ay <= yc) !== (by <= yc)) xs.push(ax + ((yc - ay) * (bx - ax)) / (by - ay));
      }
      xs.sort((a, b) => a - b);
      for (let k = 0; k + 1 < xs.length; k += 2) {
        const c0 = clampI(Math.ceil((xs[k] - g.ox) / g.res - 0.5), 0, g.cols - 1);
        const c1 = clampI(Math.floor((xs[k + 1] - g.ox) / g.res - 0.5), 0, g.cols - 1);
        if (c1 >= c0) cells.fill(1, r * g.cols + c0, r * g.cols + c1 + 1);
      }
    }
  }
}

/** Does the obstacle come within r of the point (x, y)? (the eraser's hit test) */
export function obstacleNear(o, x, y, r) {
  if (o.type === 'rect') {
    const dx = Math.max(o.x - x, 0, x - (o.x + o.w)), dy = Math.max(o.y - y, 0, y - (o.y + o.h));
    return Math.hypot(dx, dy) <= r;
  }
  if (o.type === 'circle') return Math.hypot(x - o.x, y - o.y) <= o.r + r;
  if (o.type === 'polygon') {
    if (pointInPolygon(o.points, x, y)) return true;
    const p = o.points;
    for (let i = 0; i < p.length; i++) if (segmentDistance(x, y, p[i], p[(i + 1) % p.length]) <= r) return true;
  }
  return false;
}

export function pointInPolygon(pts, x, y) {
  let inside = false;
  for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
    const [xi, yi] = pts[i], [xj, yj] = pts[j];
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

function segmentDistance(x, y, [ax, ay], [bx, by]) {
  const vx = bx - ax, vy = by - ay, len2 = vx * vx + vy * vy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * vx + (y - ay) * vy) / len2)) : 0;
  return Math.hypot(x - (ax + t * vx), y - (ay + t * vy));
}
