// The motion primitives of each mode from one pose (paper Fig. 2), computed here from the rules of
// docs/planner.md#expansion — one search step is Δs = v_ref·Δt:
//   ackermann: steer_samples angles in [−φmax, φmax], forward and reverse; an arc of curvature 2·tan φ / L
//   lateral:   the same in the frame θ − π/2 (moving right is forward) with the track W as wheelbase
//   parallel:  parallel_directions travel directions, heading fixed; once rolling, the direction may change by
//              at most φ̇max·Δt per step (so deeper levels fan out less)
//   spin:      ±spin_step_deg in place
// Deeper levels repeat the expansion from each end pose (intra-modal only), to show how the tree grows.
import { DEG, MODE_COLORS, MODES } from './config.js';
import { drawRobot, robotOf } from './robot-draw.js';
import { Viewport, fitCanvasToCss } from './viewport.js';

const PLANNER_DEFAULTS = { steer_samples: 5, parallel_directions: 16, spin_step_deg: 5 };

/** Arc of signed curvature kappa, direction d (±1), length ds, along heading alpha = theta + frame. */
export function arcStep(p, frame, kappa, d, ds) {
  const a = p.theta + frame;
  if (Math.abs(kappa) < 1e-12) return { x: p.x + d * ds * Math.cos(a), y: p.y + d * ds * Math.sin(a), theta: p.theta };
  const da = d * ds * kappa;
  return { x: p.x + (Math.sin(a + da) - Math.sin(a)) / kappa, y: p.y - (Math.cos(a + da) - Math.cos(a)) / kappa, theta: p.theta + da };
}

/** Successors of pose p in `mode`: [{to, points (polyline), label, input}] ; `prev` is the input that led to p. */
export function primitives(mode, p, doc, prev = null) {
  const robot = robotOf(doc);
  const pl = { ...PLANNER_DEFAULTS, ...(doc.planner || {}) };
  const ds = robot.v_ref * robot.dt;
  const phiMax = robot.max_steer_deg * DEG;
  const out = [];
  const samples = (n) => (n === 1 ? [0] : Array.from({ length: n }, (_, i) => -phiMax + (2 * phiMax * i) / (n - 1)));
  if (mode === 'ackermann' || mode === 'lateral') {
    const base = mode === 'ackermann' ? robot.wheelbase : robot.track;
    const frame = mode === 'ackermann' ? 0 : -Math.PI / 2;
    for (const d of [1, -1]) for (const phi of samples(pl.steer_samples)) {
      const kappa = (2 * Math.tan(phi)) / base;
      const points = [];
      for (let i = 0; i <= 8; i++) points.push(arcStep(p, frame, kappa, d, (ds * i) / 8));
      out.push({ to: points[8], points, d, input: phi });
    }
  } else if (mode === 'parallel') {
    const n = pl.parallel_directions;
    const maxTurn = robot.max_steer_rate_deg * DEG * robot.dt;
    for (let j = 0; j < n; j++) {
      const psi = (2 * Math.PI * j) / n;
      if (prev !== null) {
        const diff = Math.abs(Math.atan2(Math.sin(psi - prev), Math.cos(psi - prev)));
        if (diff > maxTurn + 1e-9) continue;
      }
      const to = { x: p.x + ds * Math.cos(p.theta + psi), y: p.y + ds * Math.sin(p.theta + psi), theta: p.theta };
      out.push({ to, points: [p, to], d: 1, input: psi });
    }
  } else if (mode === 'spin') {
    for (const s of [1, -1]) {
      const dth = s * pl.spin_step_deg * DEG;
      const points = [];
      for (let i = 0; i <= 6; i++) points.push({ x: p.x, y: p.y, theta: p.theta + (dth * i) / 6 });
      out.push({ to: points[6], points, d: s, input: dth });
    }
  }
  return out;
}

/** The tree of `depth` levels: [{level, points, d}]. */
export function primitiveTree(mode, doc, depth) {
  const edges = [];
  let frontier = [{ pose: { x: 0, y: 0, theta: 0 }, prev: null }];
  for (let level = 1; level <= depth; level++) {
    const next = [];
    for (const { pose, prev } of frontier) {
      for (const s of primitives(mode, pose, doc, prev)) {
        edges.push({ level, points: s.points, d: s.d, to: s.to });
        next.push({ pose: s.to, prev: mode === 'parallel' ? s.input : null });
      }
    }
    frontier = next;
  }
  return edges;
}

export class PrimitivesView {
  constructor(root, getDoc) {
    this.root = root;
    this.getDoc = getDoc;
    this.canvas = root.querySelector('canvas');
    this.ctx = this.canvas.getContext('2d');
    this.depthInput = root.querySelector('#prim-depth');
    this.depthInput.addEventListener('input', () => this.draw());
    new ResizeObserver(() => this.draw()).observe(this.canvas);
  }

  draw() {
    const c = this.canvas, ctx = this.ctx;
    const { W, H, dpr } = fitCanvasToCss(c);
    if (W < 80 || H < 80) return; // hidden tab
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W, H);
    const doc = this.getDoc();
    const robot = robotOf(doc);
    const depth = Number(this.depthInput.value);
    this.root.querySelector('#prim-depth-value').textContent = depth;
    const ds = robot.v_ref * robot.dt;
    // 4 × 1 or 2 × 2 panels, whichever gives the larger panels
    const cols = Math.min(W / 4, H) > Math.min(W / 2, H / 2) ? 4 : 2, rows = Math.ceil(MODES.length / cols);
    const pw = W / cols, ph = H / rows;
    const reach = ds * depth * 1.2;
    const hx = Math.max(reach, robot.length / 2 + 0.05), hy = Math.max(reach, robot.width / 2 + 0.05);
    const pl = { ...PLANNER_DEFAULTS, ...(doc.planner || {}) };
    const drawn = [];
    MODES.forEach((mode, i) => {
      const box = { x: (i % cols) * pw, y: Math.floor(i / cols) * ph, w: pw, h: ph };
      const vp = new Viewport(c);
      vp.width = W; vp.height = H; vp.dpr = dpr;
      vp.scale = Math.min((box.w - 20) / (2 * hx), (box.h - 50) / (2 * hy));
      vp.ox = box.x + box.w / 2;
      vp.oy = box.y + 30 + (box.h - 30) / 2;
      const edges = primitiveTree(mode, doc, depth);
      ctx.save();
      ctx.beginPath(); ctx.rect(box.x, box.y, box.w, box.h); ctx.clip();
      vp.worldTransform(ctx);
      drawRobot(ctx, { x: 0, y: 0, theta: 0 }, robot, { color: '#9aa3b2', fill: 0.08, px: vp.px(1), lineWidth: 1 });
      const color = MODE_COLORS[mode];
      for (const e of edges) {
        ctx.beginPath();
        if (mode === 'spin') {
          // spin: show the heading change as a short arc at the front of the robot
          const rr = robot.length * 0.55;
          e.points.forEach((p, k) => (k ? ctx.lineTo(rr * Math.cos(p.theta), rr * Math.sin(p.theta)) : ctx.moveTo(rr * Math.cos(p.theta), rr * Math.sin(p.theta))));
        } else e.points.forEach((p, k) => (k ? ctx.lineTo(p.x, p.y) : ctx.moveTo(p.x, p.y)));
        ctx.strokeStyle = color;
        ctx.globalAlpha = e.level === 1 ? 1 : e.level === 2 ? 0.55 : 0.3;
        ctx.lineWidth = vp.px(e.level === 1 ? 2.2 : 1.2);
        ctx.setLineDash(e.d < 0 && mode !== 'spin' ? [vp.px(4), vp.px(3)] : []);
        ctx.stroke();
      }
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
      for (const e of edges) if (e.level === 1) {
        if (mode === 'spin') drawRobot(ctx, e.to, robot, { color, fill: 0, px: vp.px(1), lineWidth: 1 });
        ctx.beginPath();
        ctx.arc(e.to.x, e.to.y, vp.px(2.5), 0, 2 * Math.PI);
        ctx.fillStyle = color;
        ctx.fill();
      }
      if (mode === 'spin') {
        // which way each spin successor turns, at the end of its arc
        const rr = robot.length * 0.55;
        ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
        ctx.font = '11px system-ui, sans-serif';
        ctx.fillStyle = color;
        ctx.textAlign = 'right';
        const step = +(+pl.spin_step_deg).toFixed(2);
        for (const e of edges) if (e.level === 1) {
          const [sx, sy] = vp.toScreen(rr * Math.cos(e.to.theta), rr * Math.sin(e.to.theta));
          const ccw = e.d > 0;
          const text = ccw ? `↺ +${step}° counter-clockwise` : `↻ −${step}° clockwise`;
          const w = ctx.measureText(text).width, y = ccw ? sy - 18 : sy + 4;
          ctx.fillStyle = 'rgba(255,255,255,0.9)';
          ctx.fillRect(sx - 9 - w, y, w + 6, 14);
          ctx.fillStyle = color;
          ctx.textBaseline = 'top';
          ctx.fillText(text, sx - 6, y + 1);
        }
      }
      ctx.restore();
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.font = '600 12px system-ui, sans-serif';
      ctx.fillStyle = color;
      ctx.textAlign = 'left';
      ctx.textBaseline = 'top';
      const n1 = edges.filter((e) => e.level === 1).length;
      const title = `${mode}: ${n1} successors per node`;
      ctx.fillText(title, box.x + 10, box.y + 8);
      ctx.font = '11px system-ui, sans-serif';
      ctx.fillStyle = '#6b7280';
      // a spin step turns in place: it is measured by its rotation, not by a distance driven
      const step = mode === 'spin' ? `Δθ = ±${+(+pl.spin_step_deg).toFixed(2)}°, turning in place` : `Δs = ${ds.toFixed(2)} m`;
      const caption = `${edges.length} edges in ${depth} level${depth > 1 ? 's' : ''} · ${step}`;
      ctx.fillText(caption, box.x + 10, box.y + 24);
      drawn.push({ mode, title, caption });
      ctx.strokeStyle = '#e3e6ec';
      ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w - 1, box.h - 1);
    });
    this.canvas.drawn = { panels: drawn }; // what the last draw wrote (for the tests)
  }
}
