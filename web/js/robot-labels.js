// What a robot drawing says about itself: each wheel named as the paper numbers it (φ₁ … φ₄ for front-left,
// front-right, rear-left, rear-right, "4WIS Kinematic Model") and the wheelbase L and track W dimensioned with their
// values. The robot stands at the viewport's origin, front to the right (+x), its left side up (+y); everything is
// drawn in CSS px (the caller's context in the viewport's screen transform), and each function returns the boxes
// of what it wrote, so that the caller can say where they went (canvas.drawn).
import { WHEEL_NAMES } from './config.js';
import { num } from './paper-symbols.js';
import { wheelOffsets } from './robot-draw.js';

export const WHEEL_SYMBOLS = ['φ₁', 'φ₂', 'φ₃', 'φ₄'];

/** "φ₁ FL": the paper's symbol and the wheel's place. */
export const wheelName = (i) => `${WHEEL_SYMBOLS[i]} ${WHEEL_NAMES[i]}`;

const DIM_COLOR = '#475569';
const EXTENSION_COLOR = '#a3adbd';
export const LABEL_FONT = '11px system-ui, sans-serif';

/**
 * Each wheel's text beside it, outside a box of half-width `halfX` metres round the centre: front wheels on the
 * right, rear ones on the left (`leftGap` px further out, room for a dimension line), above the left wheels and
 * below the right ones. With `rows` (a card too narrow for text on both sides) the texts stand in a row above the
 * box of half-height `halfY` metres (the left wheels': rear, front) and one below it (the right wheels'), split at
 * the centre, each on a white ground (the L dimension's extension lines run up through the top row).
 * Returns [{text, x0, x1, y0, y1}] in wheel order.
 */
export function drawWheelLabels(ctx, vp, robot, texts, halfX, { leftGap = 0, color = '#374151', rows = false, halfY = 0 } = {}) {
  ctx.font = LABEL_FONT;
  ctx.textBaseline = 'middle';
  const [cx, cy] = vp.toScreen(0, 0);
  return wheelOffsets(robot).map(([wx, wy], i) => {
    const [, sy] = vp.toScreen(wx, wy);
    const front = wx > 0, w = ctx.measureText(texts[i]).width;
    let x, y;
    if (rows) {
      x = front ? cx + 3 : cx - 3;
      y = wy > 0 ? cy - halfY * vp.scale - 8 : cy + halfY * vp.scale + 8;
      ctx.fillStyle = '#fff';
      ctx.fillRect(front ? x - 1 : x - w - 1, y - 7, w + 2, 14);
    } else {
      x = front ? cx + halfX * vp.scale + 2 : cx - halfX * vp.scale - 2 - leftGap;
      y = sy + (wy > 0 ? -9 : 9);
    }
    ctx.fillStyle = color;
    ctx.textAlign = front ? 'left' : 'right';
    ctx.fillText(texts[i], x, y);
    return { text: texts[i], x0: front ? x : x - w, x1: front ? x + w : x, y0: y - 6, y1: y + 6 };
  });
}

/**
 * The wheelbase L as a horizontal dimension line at screen height `lineY` between the rear and front wheel
 * centres, and the track W as a vertical one at screen x `lineX` between the left and right wheel centres, each
 * with dashed extension lines from the wheel centres and its value written across it ("L = 0.68 m", W's text
 * turned along its line). Returns [{name, value, text, x0, x1, y0, y1}] for L and W.
 */
export function drawDimensions(ctx, vp, robot, { lineY, lineX }) {
  const L = robot.wheelbase, W = robot.track;
  const [xRear, yLeft] = vp.toScreen(-L / 2, W / 2), [xFront, yRight] = vp.toScreen(L / 2, -W / 2);
  ctx.save();
  ctx.lineWidth = 1;
  ctx.strokeStyle = EXTENSION_COLOR;
  ctx.setLineDash([2, 3]);
  ctx.beginPath();
  for (const x of [xRear, xFront]) { ctx.moveTo(x, yLeft); ctx.lineTo(x, lineY); } // from the left wheels up to L
  for (const y of [yLeft, yRight]) { ctx.moveTo(xRear, y); ctx.lineTo(lineX, y); } // from the rear wheels out to W
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.strokeStyle = DIM_COLOR;
  dimensionLine(ctx, [xRear, lineY], [xFront, lineY]);
  dimensionLine(ctx, [lineX, yLeft], [lineX, yRight]);
  const boxes = [
    dimensionText(ctx, 'L', L, (xRear + xFront) / 2, lineY, 0),
    dimensionText(ctx, 'W', W, lineX, (yLeft + yRight) / 2, -Math.PI / 2),
  ];
  ctx.restore();
  return boxes;
}

/** A line with a tick across each end. */
function dimensionLine(ctx, [x0, y0], [x1, y1]) {
  const len = Math.hypot(x1 - x0, y1 - y0) || 1, nx = -(y1 - y0) / len, ny = (x1 - x0) / len, t = 4;
  ctx.beginPath();
  ctx.moveTo(x0, y0); ctx.lineTo(x1, y1);
  for (const [x, y] of [[x0, y0], [x1, y1]]) { ctx.moveTo(x - nx * t, y - ny * t); ctx.lineTo(x + nx * t, y + ny * t); }
  ctx.stroke();
}

/** "L = 0.68 m" on a white ground at (x, y), turned by `angle`; its box on the canvas. */
function dimensionText(ctx, name, value, x, y, angle) {
  const text = `${name} = ${num(value)} m`;
  ctx.font = LABEL_FONT;
  const w = ctx.measureText(text).width + 6, h = 13;
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(angle);
  ctx.fillStyle = '#fff';
  ctx.fillRect(-w / 2, -h / 2, w, h);
  ctx.fillStyle = DIM_COLOR;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 0, 0.5);
  ctx.restore();
  const [bw, bh] = angle ? [h, w] : [w, h];
  return { name, value, text, x0: x - bw / 2, x1: x + bw / 2, y0: y - bh / 2, y1: y + bh / 2 };
}
