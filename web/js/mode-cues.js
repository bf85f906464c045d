// The non-colour cue of each mode on the map (config.js MODE_CUES), so that a path's modes can be told apart without
// their colours: ackermann a plain line, lateral short ticks across the path (every CUE_SPACING px), parallel two
// rails (the line drawn wider with a white core, render.js drawPath), spin a ring where the robot turns in place.
// The same drawing serves the path and the legend (one sample). Drawn in CSS px: the context is in screen coordinates.
import { MODE_CUES } from './config.js';

/** Screen px between two cue glyphs along a path. */
export const CUE_SPACING = 16;

/** One glyph at (x, y) on a path going in direction (ux, uy) (unit vector), in the mode's colour. */
export function drawCueGlyph(ctx, mode, x, y, ux, uy, color) {
  const cue = MODE_CUES[mode];
  if (cue === 'ticks') {
    const h = 4.5; // half the tick's length, across the path
    ctx.beginPath();
    ctx.moveTo(x - uy * h, y + ux * h);
    ctx.lineTo(x + uy * h, y - ux * h);
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    ctx.lineCap = 'butt';
    ctx.stroke();
  } else if (cue === 'ring') {
    ctx.beginPath();
    ctx.arc(x, y, 7, 0, 2 * Math.PI);
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    ctx.setLineDash([3, 2]);
    ctx.stroke();
    ctx.setLineDash([]);
  }
}

/**
 * The glyphs of one run of a path (screen points [[x, y], …] of one mode), every CUE_SPACING px from half of it on;
 * a spin run (no travel on the map) gets one ring at its place. Returns how many glyphs it drew.
 */
export function drawRunCues(ctx, mode, pts, color) {
  const cue = MODE_CUES[mode];
  if (!cue || cue === 'plain' || cue === 'rails' || pts.length === 0) return 0; // rails: drawn with the line
  if (cue === 'ring') {
    drawCueGlyph(ctx, mode, pts[0][0], pts[0][1], 1, 0, color);
    return 1;
  }
  let n = 0, next = CUE_SPACING / 2;
  let along = 0;
  for (let k = 1; k < pts.length; k++) {
    const [ax, ay] = pts[k - 1], [bx, by] = pts[k];
    const d = Math.hypot(bx - ax, by - ay);
    if (d < 1e-9) continue;
    const ux = (bx - ax) / d, uy = (by - ay) / d;
    while (next <= along + d) {
      const f = next - along;
      drawCueGlyph(ctx, mode, ax + ux * f, ay + uy * f, ux, uy, color);
      n++;
      next += CUE_SPACING;
    }
    along += d;
  }
  return n;
}

/** The width of a mode's line on the path, and of its white core (rails), for a path `width` px wide. */
export function railWidths(width) { return [width + 2, Math.max(1.6, width * 0.55)]; }

/** The legend's sample of a mode: a line from (x0, y) to (x1, y) with the mode's cue on it. */
export function drawCueSample(ctx, mode, x0, x1, y, color, width = 3) {
  const cue = MODE_CUES[mode];
  ctx.setLineDash([]);
  ctx.lineCap = 'round';
  if (cue === 'ring') { drawCueGlyph(ctx, mode, (x0 + x1) / 2, y, 1, 0, color); return; }
  const [outer, core] = railWidths(width);
  ctx.beginPath();
  ctx.moveTo(x0, y);
  ctx.lineTo(x1, y);
  ctx.strokeStyle = color;
  ctx.lineWidth = cue === 'rails' ? outer : width;
  ctx.stroke();
  if (cue === 'rails') { ctx.strokeStyle = '#fff'; ctx.lineWidth = core; ctx.stroke(); }
  if (cue === 'ticks') for (const f of [0.2, 0.5, 0.8]) drawCueGlyph(ctx, mode, x0 + (x1 - x0) * f, y, 1, 0, color);
}

/** The size [CSS px] of a cue sample in a table or list (cueSampleHtml). */
const SAMPLE_W = 26, SAMPLE_H = 18;

/**
 * A mode's cue sample for a table row or a list (the legend's sample, drawn by paintCueSamples): a small canvas,
 * hidden from screen readers (the row names the mode in words), with its cue in data-cue.
 */
export function cueSampleHtml(mode) {
  return `<canvas class="cue-sample" data-mode="${mode}" data-cue="${MODE_CUES[mode] || 'plain'}" width="${SAMPLE_W}" height="${SAMPLE_H}" aria-hidden="true"></canvas>`;
}

/** Draws every cue sample under `root` (cueSampleHtml's canvases) in its mode's colour, sharp on HiDPI screens. */
export function paintCueSamples(root, colors) {
  const dpr = window.devicePixelRatio || 1;
  for (const c of root.querySelectorAll('canvas.cue-sample')) {
    c.width = Math.round(SAMPLE_W * dpr);
    c.height = Math.round(SAMPLE_H * dpr);
    const ctx = c.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, SAMPLE_W, SAMPLE_H);
    drawCueSample(ctx, c.dataset.mode, 4, SAMPLE_W - 4, SAMPLE_H / 2, colors[c.dataset.mode]);
  }
}
