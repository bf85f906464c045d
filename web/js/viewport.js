// World (metres, y up) ↔ canvas (CSS pixels, y down), with pan and zoom, and HiDPI backing stores.

export class Viewport {
  constructor(canvas) {
    this.canvas = canvas;
    this.scale = 40; // CSS px per metre
    this.ox = 20; // CSS px of world x = 0
    this.oy = 400; // CSS px of world y = 0
    this.width = 1;
    this.height = 1;
    this.dpr = 1;
  }

  /** Matches the backing store to the element's size; true when it changed. */
  resize() {
    const r = this.canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    if (w === this.width && h === this.height && dpr === this.dpr) return false;
    this.width = w; this.height = h; this.dpr = dpr;
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    return true;
  }

  /**
   * Shows the box [x0, x1] × [y0, y1] whole, centred in the canvas less a margin in CSS px: a number for every side,
   * or {top, right, bottom, left}.
   */
  fit(x0, y0, x1, y1, margin = 28) {
    const m = typeof margin === 'number' ? { top: margin, right: margin, bottom: margin, left: margin } : margin;
    const w = Math.max(x1 - x0, 1e-6), h = Math.max(y1 - y0, 1e-6);
    const W = this.width - m.left - m.right, H = this.height - m.top - m.bottom;
    this.scale = Math.max(1e-3, Math.min(W / w, H / h));
    this.ox = m.left + (W - w * this.scale) / 2 - x0 * this.scale;
    this.oy = m.top + (H + h * this.scale) / 2 + y0 * this.scale;
  }

  toScreen(x, y) { return [this.ox + x * this.scale, this.oy - y * this.scale]; }
  toWorld(px, py) { return [(px - this.ox) / this.scale, (this.oy - py) / this.scale]; }

  /** ctx in world coordinates (metres, y up). */
  worldTransform(ctx) { ctx.setTransform(this.dpr * this.scale, 0, 0, -this.dpr * this.scale, this.dpr * this.ox, this.dpr * this.oy); }
  /** ctx in CSS pixels. */
  screenTransform(ctx) { ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0); }
  /** n CSS px in metres. */
  px(n) { return n / this.scale; }

  zoomAt(px, py, factor) {
    const [wx, wy] = this.toWorld(px, py);
    this.scale = Math.max(2, Math.min(2000, this.scale * factor));
    this.ox = px - wx * this.scale;
    this.oy = py + wy * this.scale;
  }

  pan(dx, dy) { this.ox += dx; this.oy += dy; }

  /** The world rectangle visible. */
  visible() {
    const [x0, y1] = this.toWorld(0, 0), [x1, y0] = this.toWorld(this.width, this.height);
    return { x0, y0, x1, y1 };
  }
}

/** A step from 1-2-5 × 10^k near `target`. */
export function niceStep(target) {
  const p = 10 ** Math.floor(Math.log10(target));
  const m = target / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

/** White background and a light metric grid (lines about 40 px apart) for the teaching views; leaves the context
 * in the viewport's world transform. */
export function paintPlainGrid(vp, ctx) {
  vp.screenTransform(ctx);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, vp.width, vp.height);
  vp.worldTransform(ctx);
  const { x0, y0, x1, y1 } = vp.visible();
  const step = niceStep(40 / vp.scale);
  ctx.beginPath();
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) { ctx.moveTo(x, y0); ctx.lineTo(x, y1); }
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) { ctx.moveTo(x0, y); ctx.lineTo(x1, y); }
  ctx.strokeStyle = '#eef0f4';
  ctx.lineWidth = vp.px(1);
  ctx.stroke();
}

/** Sizes a canvas's backing store to its CSS box at the device pixel ratio; returns the CSS size {W, H}. */
export function fitCanvasToCss(canvas) {
  const r = canvas.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  const W = Math.max(1, Math.round(r.width)), H = Math.max(1, Math.round(r.height));
  if (canvas.width !== Math.round(W * dpr) || canvas.height !== Math.round(H * dpr)) {
    canvas.width = Math.round(W * dpr);
    canvas.height = Math.round(H * dpr);
  }
  return { W, H, dpr };
}
