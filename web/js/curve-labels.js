// Where the Curves tab writes each mode's name beside its curve: a box near a point of the curve, on either side of
// it, inside the canvas, clear of the two poses (robots, arrows, handles), the hint and the labels placed before,
// and covering as little of any curve as it can. Pure geometry in CSS px (screen coordinates, y down).

/** Does box a meet box b, each grown by `pad` px? Boxes are {x0, y0, x1, y1}. */
export const boxesMeet = (a, b, pad = 0) => a.x0 - pad < b.x1 && b.x0 - pad < a.x1 && a.y0 - pad < b.y1 && b.y0 - pad < a.y1;

/** The point and unit direction at `f` (0…1) of a polyline's length: {x, y, ux, uy}, or null for a polyline of no length. */
export function pointAlong(pts, f) {
  let total = 0;
  for (let k = 1; k < pts.length; k++) total += Math.hypot(pts[k][0] - pts[k - 1][0], pts[k][1] - pts[k - 1][1]);
  if (total < 1e-9) return null;
  let left = f * total;
  for (let k = 1; k < pts.length; k++) {
    const [ax, ay] = pts[k - 1], [bx, by] = pts[k], d = Math.hypot(bx - ax, by - ay);
    if (d < 1e-9) continue;
    if (left <= d || k === pts.length - 1) {
      const t = Math.min(1, left / d);
      return { x: ax + (bx - ax) * t, y: ay + (by - ay) * t, ux: (bx - ax) / d, uy: (by - ay) / d };
    }
    left -= d;
  }
  return null;
}

const FRACTIONS = [0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8, 0.12, 0.88];
const GAPS = [8, 18, 32, 50];
// farther out, all round, for a curve the poses hide (both robots near each other): its label further off, with its leader
const FAR = [70, 95, 125, 160];
const AROUND = [[1, 0], [-1, 0], [0, -1], [0, 1], [0.7, -0.7], [-0.7, -0.7], [0.7, 0.7], [-0.7, 0.7]];

/** Does the segment a–b pass through box r? (sampled every 2 px: leaders are short) */
function crosses([ax, ay], [bx, by], r) {
  const n = Math.max(1, Math.ceil(Math.hypot(bx - ax, by - ay) / 2));
  for (let i = 0; i <= n; i++) {
    const x = ax + ((bx - ax) * i) / n, y = ay + ((by - ay) * i) / n;
    if (x > r.x0 && x < r.x1 && y > r.y0 && y < r.y1) return true;
  }
  return false;
}

/** The point of box b nearest to (x, y): where a label's leader meets it. */
export const nearestOnBox = (b, [x, y]) => [Math.max(b.x0, Math.min(x, b.x1)), Math.max(b.y0, Math.min(y, b.y1))];

/** A box of w × h whose side nearest to (x, y) is `gap` px from it in the direction (nx, ny). */
function boxBeside(x, y, nx, ny, gap, w, h) {
  const cx = x + nx * (gap + Math.abs(nx) * w / 2), cy = y + ny * (gap + Math.abs(ny) * h / 2);
  return { x0: cx - w / 2, y0: cy - h / 2, x1: cx + w / 2, y1: cy + h / 2 };
}

/**
 * Places one label per item: items [{mode, w, h, pts (the curve's screen polyline), point ([x, y] for a curve of
 * no length, e.g. spin: placed around it, at least `clear` px away)}], in order; blocked: boxes no label may meet
 * (the poses, the hint); inks: screen points of every curve drawn (a label covers as few as it can); bounds {width,
 * height}. Returns per item {mode, box, anchor: [x, y] (the curve's point it names), free: true when it meets no
 * blocked box, no other label and stays inside the canvas}; a leader from the anchor to the box is kept out of the
 * other labels where a place allows.
 */
export function placeLabels(items, blocked, inks, bounds) {
  const placed = [];
  const inside = (b) => b.x0 >= 2 && b.y0 >= 2 && b.x1 <= bounds.width - 2 && b.y1 <= bounds.height - 2;
  const hard = (b) => !inside(b) || blocked.some((o) => boxesMeet(b, o, 3)) || placed.some((p) => boxesMeet(b, p.box, 4));
  const inked = (b) => inks.reduce((n, [x, y]) => n + (x > b.x0 - 2 && x < b.x1 + 2 && y > b.y0 - 2 && y < b.y1 + 2 ? 1 : 0), 0);
  for (const it of items) {
    const candidates = [];
    if (it.point) {
      const [x, y] = it.point;
      for (const gap of [...GAPS, ...FAR].map((g) => g + (it.clear || 0))) for (const [nx, ny] of AROUND) candidates.push({ anchor: [x, y], box: boxBeside(x, y, nx, ny, gap, it.w, it.h), rank: gap });
    } else {
      [0.5, 0.25, 0.75].forEach((f, i) => {
        const p = pointAlong(it.pts, f);
        if (p) for (const gap of FAR) for (const [nx, ny] of AROUND) candidates.push({ anchor: [p.x, p.y], box: boxBeside(p.x, p.y, nx, ny, gap, it.w, it.h), rank: 40 + i * 2 + gap / 4 });
      });
      FRACTIONS.forEach((f, i) => {
        const p = pointAlong(it.pts, f);
        if (!p) return;
        for (const gap of GAPS) for (const s of [1, -1]) {
          candidates.push({ anchor: [p.x, p.y], box: boxBeside(p.x, p.y, -p.uy * s, p.ux * s, gap, it.w, it.h), rank: i * 2 + gap / 4 });
        }
      });
    }
    let best = null;
    for (const c of candidates) {
      // a leader through another label would seem to name it
      const leader = nearestOnBox(c.box, c.anchor), through = placed.some((p) => crosses(c.anchor, leader, p.box) || crosses(p.anchor, nearestOnBox(p.box, p.anchor), c.box));
      const score = (hard(c.box) ? 1e6 : 0) + (through ? 400 : 0) + 8 * inked(c.box) + c.rank;
      if (!best || score < best.score) best = { ...c, score };
    }
    if (!best) continue;
    placed.push({ mode: it.mode, box: best.box, anchor: best.anchor, free: best.score < 1e6 });
  }
  return placed;
}
