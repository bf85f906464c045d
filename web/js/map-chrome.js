// What stands around the map rather than on it: the title (side by side), the legend and the scale bar in a band
// across the top of the canvas, and the axis labels in strips along the left and bottom edges. The map's content
// (grid, obstacles, paths, poses, the robot, the tools' previews) is drawn inside `area`, the canvas below the band
// and inside the strips, so none of these ever covers what the map shows; the map is fitted below the band
// (world-view.js fitMap). The title and the legend wrap onto more rows rather than being cut; axis labels get as
// many decimals as their step needs. Everything in CSS px (screen coordinates).
import { BASELINE_COLOR, MODE_COLORS, fixed } from './config.js';
import { drawCueSample } from './mode-cues.js';
import { niceStep } from './viewport.js';

const FONT = '11px system-ui, -apple-system, "Segoe UI", sans-serif';
const TITLE_FONT = '600 12px system-ui, sans-serif';
const PAD = 5; // around the band's rows
const ROW = 20; // a row's height
const GAP = 3; // between rows
const SAMPLE = 24; // a legend item's line sample
const EDGE = 30; // the fit margin on the sides and at the bottom (the axis labels stand in it)
export const X_STRIP = 18; // the bottom strip: the x labels when the map reaches past the canvas's bottom
const Y_LABEL_GAP = 4;

const measure = (ctx, font, text) => { ctx.font = font; return ctx.measureText(text).width; };

/** The legend's items for a scene: its modes (each with its cue), the baseline, reverse, the raw and the tracked path. */
export function legendItems(scene, rawStyle, trackedStyle) {
  const items = (scene.legend || []).map((m) => ({ text: m, mode: m, color: MODE_COLORS[m] }));
  if (scene.baseline) items.push({ text: 'baseline (Hybrid A*)', color: BASELINE_COLOR, dash: [6, 4], width: 3 });
  items.push({ text: 'reverse', color: '#555', dash: [7, 5], width: 3 });
  if (scene.raw && rawStyle) items.push({ text: 'raw path (planner)', color: rawStyle.color, dash: rawStyle.dashAll, width: rawStyle.width });
  if (scene.tracked && trackedStyle) items.push({ text: 'tracked robot', color: trackedStyle.color, dash: [], width: 3 });
  return items;
}

/** The title's pieces: "Multi-modal · 15.36 m · cost 21.10 · 2 switches" → lines, broken at " · " to fit `room`. */
function titleLines(ctx, text, room) {
  const parts = text.split(' · ');
  const lines = [];
  for (const p of parts) {
    const last = lines[lines.length - 1];
    if (last !== undefined && measure(ctx, TITLE_FONT, `${last} · ${p}`) <= room) lines[lines.length - 1] = `${last} · ${p}`;
    else lines.push(p);
  }
  return lines;
}

/** A scale bar: a 1-2-5 step of about `target` px, its length and its words. */
function scaleOf(vp, target = 110) {
  const metres = niceStep(target / vp.scale);
  return { metres, len: metres * vp.scale, text: metres >= 1 ? `${+metres.toPrecision(6)} m` : `${Math.round(metres * 100)} cm` };
}

/**
 * The band's layout for a scene at the viewport's scale: rows of the title's lines, then the legend's items
 * (wrapped), and the scale bar at the right of the first row with room for it (else a row of its own).
 * Returns {top (the band's height), key (what the band shows, for refitting), title: [{text, x0, y0, x1, y1}],
 * legend: [{text, x0, y0, x1, y1, item}], scale: {x0, y0, x1, y1, len, text}}.
 */
export function chromeLayout(ctx, vp, scene, rawStyle, trackedStyle) {
  const room = Math.max(40, vp.width - 2 * PAD);
  const rows = []; // {used} per row, from the left
  const title = [];
  if (scene.title) {
    for (const text of titleLines(ctx, scene.title, room - 12)) {
      const w = measure(ctx, TITLE_FONT, text) + 12;
      title.push({ text, row: rows.length, x0: PAD, x1: PAD + w });
      rows.push({ used: w });
    }
  }
  const legend = [];
  const items = legendItems(scene, rawStyle, trackedStyle);
  let row = -1, x = 0;
  for (const item of items) {
    const w = SAMPLE + 6 + measure(ctx, FONT, item.text) + 10;
    if (row < 0 || x + w > room) { row = rows.length; rows.push({ used: 0 }); x = 0; }
    legend.push({ text: item.text, item, row, x0: PAD + x, x1: PAD + x + w });
    x += w;
    rows[row].used = x;
  }
  // the scale bar at the right of a row with room for it: about 110 px long, shorter (down to about 40 px) rather
  // than on a row of its own
  let sc, scaleW, scaleRow = -1;
  for (const target of [110, 80, 55, 40]) {
    sc = scaleOf(vp, target);
    scaleW = measure(ctx, FONT, sc.text) + sc.len + 22;
    scaleRow = rows.findIndex((r) => room - r.used >= scaleW + 8);
    if (scaleRow >= 0) break;
  }
  if (scaleRow < 0) { sc = scaleOf(vp); scaleW = measure(ctx, FONT, sc.text) + sc.len + 22; scaleRow = rows.length; rows.push({ used: 0 }); }
  const rowY = (r) => PAD + r * (ROW + GAP);
  const place = (b) => ({ ...b, y0: rowY(b.row), y1: rowY(b.row) + ROW });
  const scale = { x0: vp.width - PAD - scaleW, x1: vp.width - PAD, y0: rowY(scaleRow), y1: rowY(scaleRow) + ROW, len: sc.len, text: sc.text, metres: sc.metres };
  const top = PAD + rows.length * ROW + (rows.length - 1) * GAP + PAD;
  const key = JSON.stringify([vp.width, scene.title || '', items.map((i) => i.text)]);
  return { top, key, title: title.map(place), legend: legend.map(place), scale, titleColor: scene.titleColor || '#111' };
}

/** The digits an axis step needs so that neighbouring labels differ: 0.05 → 2, 0.2 → 1, 2 → 0. */
export function stepDigits(step) {
  return Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
}

/**
 * The axis labels for the map at the viewport: x along the map's bottom edge, y along its left edge, or along the
 * strips at the canvas's bottom and left when the map reaches past them; only labels wholly inside the canvas and
 * below the band. Returns {x: [...], y: [...], left (the y strip's width), step, digits}, each label
 * {text, value, x0, y0, x1, y1}.
 */
export function axisLayout(ctx, vp, map, top) {
  const [ox, oy] = map.origin || [0, 0];
  const step = niceStep(70 / vp.scale), digits = stepDigits(step);
  ctx.font = FONT;
  const fmt = (v) => fixed(v, digits);
  const range = (a, b) => { const out = []; for (let k = Math.ceil(a / step - 1e-9); k * step <= b + 1e-9; k++) out.push(k * step); return out; };
  // the y labels first: their width is the left strip's
  const [mapLeft, mapTop] = vp.toScreen(ox, oy + map.height), [, mapBottom] = vp.toScreen(ox, oy);
  const ys = range(oy, oy + map.height).map((v) => ({ v, text: fmt(v), sy: vp.toScreen(0, v)[1] }));
  const widest = Math.max(0, ...ys.map((l) => ctx.measureText(l.text).width));
  const left = widest + Y_LABEL_GAP + 4;
  const bottomEdge = vp.height - X_STRIP;
  const labels = { x: [], y: [], left, step, digits };
  const tx = Math.max(mapLeft, left) - Y_LABEL_GAP;
  for (const l of ys) {
    const w = ctx.measureText(l.text).width;
    const b = { text: l.text, value: l.v, x0: tx - w, y0: l.sy - 6, x1: tx, y1: l.sy + 6 };
    if (b.y0 >= top && b.y1 <= Math.min(bottomEdge, mapBottom) + 6 && b.x0 >= 0 && l.sy >= mapTop - 0.5) labels.y.push(b);
  }
  const ty = Math.min(mapBottom, bottomEdge) + 3;
  for (const v of range(ox, ox + map.width)) {
    const text = fmt(v), w = ctx.measureText(text).width, [sx] = vp.toScreen(v, 0);
    const b = { text, value: v, x0: sx - w / 2, y0: ty, x1: sx + w / 2, y1: ty + 12 };
    if (b.x0 >= 0 && b.x1 <= vp.width && sx >= Math.max(mapLeft, left) - 0.5 && b.y1 <= vp.height) labels.x.push(b);
  }
  return labels;
}

/** The drawing area: the canvas below the band and inside the axis strips (where the map's content may be drawn). */
export function drawingArea(vp, top, axes) {
  return { x0: axes.left, y0: top, x1: vp.width, y1: vp.height - X_STRIP };
}

/** The margins the map is fitted into: below the band, clear of the y labels. */
export function fitMargins(top, left) {
  return { top: Math.max(top, 8), right: EDGE, bottom: EDGE, left: Math.max(EDGE, left + 4) };
}

/** Paints the band and the strips in the canvas's ground colour (what the map reaches into them is hidden). */
export function paintMargins(ctx, vp, area) {
  vp.screenTransform(ctx);
  ctx.fillStyle = '#e9ecf1';
  ctx.fillRect(0, 0, vp.width, area.y0);
  ctx.fillRect(0, area.y0, area.x0, vp.height - area.y0);
  ctx.fillRect(area.x0, area.y1, vp.width - area.x0, vp.height - area.y1);
}

export function drawAxisLabels(ctx, vp, labels) {
  vp.screenTransform(ctx);
  ctx.font = FONT;
  ctx.fillStyle = '#5b6270';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const l of labels.x) ctx.fillText(l.text, (l.x0 + l.x1) / 2, l.y0);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const l of labels.y) ctx.fillText(l.text, l.x1, (l.y0 + l.y1) / 2);
}

const ground = (ctx, b) => {
  ctx.fillStyle = 'rgba(255,255,255,0.92)';
  ctx.beginPath();
  ctx.roundRect(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0, 4);
  ctx.fill();
};

/**
 * Draws the band: the title's lines, the legend (each mode's line with its cue, the dashed baseline and reverse,
 * the raw and tracked paths) and the scale bar. Returns the boxes drawn: {title, legend, scaleBar} (title and
 * legend: the box round all their rows, with `rows`: each row's box and text), for the tests.
 */
export function drawChrome(ctx, vp, layout) {
  vp.screenTransform(ctx);
  const out = { title: null, legend: null, scaleBar: null };
  if (layout.title.length) {
    for (const t of layout.title) ground(ctx, t);
    ctx.font = TITLE_FONT;
    ctx.fillStyle = layout.titleColor;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    for (const t of layout.title) ctx.fillText(t.text, t.x0 + 6, (t.y0 + t.y1) / 2 + 0.5);
    out.title = { ...union(layout.title), lines: layout.title.map((t) => t.text), rows: layout.title.map(({ text, x0, y0, x1, y1 }) => ({ text, x0, y0, x1, y1 })) };
  }
  if (layout.legend.length) {
    const rows = [];
    for (const it of layout.legend) {
      const r = rows[it.row] || (rows[it.row] = { x0: it.x0, y0: it.y0, x1: it.x1, y1: it.y1, items: [] });
      r.x1 = Math.max(r.x1, it.x1);
      r.items.push(it);
    }
    const drawnRows = rows.filter(Boolean);
    for (const r of drawnRows) ground(ctx, r);
    ctx.font = FONT;
    for (const it of layout.legend) {
      const y = (it.y0 + it.y1) / 2, x = it.x0 + 6, { item } = it;
      if (item.mode) drawCueSample(ctx, item.mode, x, x + SAMPLE - 4, y, item.color);
      else {
        ctx.beginPath();
        ctx.moveTo(x, y);
        ctx.lineTo(x + SAMPLE - 4, y);
        ctx.strokeStyle = item.color;
        ctx.lineWidth = item.width;
        ctx.lineCap = 'butt';
        ctx.setLineDash(item.dash || []);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      ctx.fillStyle = '#222';
      ctx.textAlign = 'left';
      ctx.textBaseline = 'middle';
      ctx.fillText(it.text, x + SAMPLE + 2, y + 0.5);
    }
    out.legend = { ...union(drawnRows), items: layout.legend.map(({ text, x0, y0, x1, y1 }) => ({ text, x0, y0, x1, y1 })),
      rows: drawnRows.map(({ x0, y0, x1, y1 }) => ({ x0, y0, x1, y1 })) };
  }
  const s = layout.scale;
  ground(ctx, s);
  const bx1 = s.x1 - 8, bx0 = bx1 - s.len, by = s.y1 - 6;
  ctx.strokeStyle = '#111';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(bx0, by - 5); ctx.lineTo(bx0, by); ctx.lineTo(bx1, by); ctx.lineTo(bx1, by - 5);
  ctx.stroke();
  ctx.font = FONT;
  ctx.fillStyle = '#111';
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  ctx.fillText(s.text, bx0 - 6, (s.y0 + s.y1) / 2 + 0.5);
  out.scaleBar = { x0: s.x0, y0: s.y0, x1: s.x1, y1: s.y1, text: s.text, metres: s.metres, px: s.len };
  return out;
}

function union(boxes) {
  return { x0: Math.min(...boxes.map((b) => b.x0)), y0: Math.min(...boxes.map((b) => b.y0)),
    x1: Math.max(...boxes.map((b) => b.x1)), y1: Math.max(...boxes.map((b) => b.y1)) };
}
