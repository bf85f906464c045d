// "A cost term or a segment row lights its pieces on the path": a table row (or a test) calls highlight(detail),
// which dispatches `quadsteer:highlight` on the document; main.js keeps the newest detail for the scene and the
// maps draw it (drawPathHighlight): the path's segments thicker, with a glow, and the points as rings with labels.
// detail: null (clear) or {kind: 'multi' | 'baseline', segments: [indices into result.segments], points: [{x, y, label}]}.
import { MODE_COLORS } from './config.js';

export const HIGHLIGHT_EVENT = 'quadsteer:highlight';

/** Asks the maps to light pieces of a path (or, with null, to clear them). */
export function highlight(detail = null) {
  document.dispatchEvent(new CustomEvent(HIGHLIGHT_EVENT, { detail: detail || null }));
}

const GLOW = '#facc15';

/**
 * Draws a highlight over the paths drawn (scene paths: {points, segmentOf, planner, role}): every run of points of
 * a lit segment on the planner's own path (role 'path'), a glow under a thicker line in the mode's colour (a segment
 * that does not move, a switch in place or a spin, as a glowing dot), then each point as a ring with its label.
 * Returns what it drew, {kind, segments, pieces: [{segment, points}], rings: [{x, y, label}] (screen px)}, or null.
 */
/** A ring of radius r at screen (x, y) in `color`, on a white halo so that it reads on any background. */
export function haloRing(ctx, x, y, r, width, color) {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.lineWidth = width + 2;
  ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.stroke();
  ctx.lineWidth = width;
  ctx.strokeStyle = color;
  ctx.stroke();
}

export function drawPathHighlight(ctx, vp, paths, detail) {
  if (!detail) return null;
  const lit = new Set(detail.segments || []);
  const drawn = { kind: detail.kind, segments: [...lit], pieces: [], rings: [] };
  const path = paths.find((p) => p.planner === detail.kind && p.role === 'path' && p.segmentOf);
  vp.screenTransform(ctx);
  ctx.save();
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  if (path && lit.size) {
    const pts = path.points, seg = path.segmentOf;
    let i = 0;
    while (i < pts.length) {
      if (!lit.has(seg[i])) { i++; continue; }
      let j = i;
      while (j + 1 < pts.length && seg[j + 1] === seg[i]) j++;
      const screen = [];
      for (let k = i; k <= Math.min(j + 1, pts.length - 1); k++) screen.push(vp.toScreen(pts[k].x, pts[k].y));
      const moves = screen.some(([x, y]) => Math.hypot(x - screen[0][0], y - screen[0][1]) > 0.5);
      const color = MODE_COLORS[pts[i].mode] || '#111';
      for (const [width, stroke, alpha] of [[14, GLOW, 0.55], [7, '#fff', 0.9], [5, color, 1]]) {
        ctx.globalAlpha = alpha;
        ctx.strokeStyle = stroke;
        ctx.fillStyle = stroke;
        ctx.lineWidth = width;
        ctx.beginPath();
        if (moves) { ctx.moveTo(...screen[0]); for (const p of screen.slice(1)) ctx.lineTo(...p); ctx.stroke(); }
        else { ctx.arc(screen[0][0], screen[0][1], width / 2 + 2, 0, 2 * Math.PI); ctx.fill(); }
      }
      ctx.globalAlpha = 1;
      drawn.pieces.push({ segment: seg[i], points: screen.length });
      i = j + 1;
    }
  }
  ctx.font = '600 11px system-ui, sans-serif';
  for (const p of detail.points || []) {
    const [x, y] = vp.toScreen(p.x, p.y);
    haloRing(ctx, x, y, 8, 2.5, '#111827');
    if (p.label) {
      const w = ctx.measureText(p.label).width + 8;
      ctx.fillStyle = 'rgba(255,255,255,0.94)';
      ctx.fillRect(x + 11, y - 19, w, 16);
      ctx.fillStyle = '#111827';
      ctx.textAlign = 'left';
      ctx.textBaseline = 'middle';
      ctx.fillText(p.label, x + 15, y - 11);
    }
    drawn.rings.push({ x, y, label: p.label || '' });
  }
  ctx.restore();
  return drawn;
}
