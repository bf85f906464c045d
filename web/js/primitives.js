// The motion primitives of each mode from one pose (paper Fig. 2), computed here from the rules of
// docs/planner.md#expansion — one search step is Δs = v_ref·Δt:
//   ackermann: steer_samples angles in [−φmax, φmax], forward and reverse; an arc of curvature 2·tan φ / L
//   lateral:   the same in the frame θ − π/2 (moving right is forward) with the track W as wheelbase
//   parallel:  parallel_directions travel directions, heading fixed; once rolling, the direction may change by
//              at most φ̇max·Δt per step (so deeper levels fan out less)
//   spin:      ±spin_step_deg in place
// Deeper levels repeat the expansion from each end pose (intra-modal only), to show how the tree grows.
// Each step costs what the planner charges it (core/src/kinematics/cost.cpp, docs/planner.md#cost), with the
// scenario's weights: Δs + C_reverse·𝟙[ackermann, d = −1] + C_steer·|φ| (ackermann, lateral) + C_steer-change·|Δφ| +
// C_direction-change·𝟙[d ≠ d_prev] (the last two after a step of the same mode; parallel's Δφ the wrapped change of
// its direction); a spin step costs its wheels' arc |Δθ|·√(L²+W²)/2.
import { DEG, MODE_COLORS, MODES } from './config.js';
import { costWeights, notation, num, robotSymbols } from './paper-symbols.js';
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

const wrapAngle = (a) => Math.atan2(Math.sin(a), Math.cos(a));

/**
 * What the planner charges for step `s` of `mode` (a primitive: {d, input}) after `prev` (the step of the same mode
 * that reached its node; null at rest: the start, or right after a switch), term by term: {length, reverse, steer,
 * steer_change, direction_change, cost}.
 */
export function stepCost(mode, s, prev, doc) {
  const q = robotSymbols(doc), w = costWeights(doc);
  const t = { length: mode === 'spin' ? Math.abs(s.input) * q.spinArcPerRad : q.ds, reverse: 0, steer: 0, steer_change: 0, direction_change: 0 };
  if (mode === 'ackermann' && s.d < 0) t.reverse = w.reverse;
  if (mode === 'ackermann' || mode === 'lateral') t.steer = w.steer * Math.abs(s.input);
  if (prev && mode !== 'spin') {
    t.steer_change = w.steer_change * (mode === 'parallel' ? Math.abs(wrapAngle(s.input - prev.input)) : Math.abs(s.input - prev.input));
    if (prev.d !== s.d) t.direction_change = w.direction_change;
  }
  t.cost = t.length + t.reverse + t.steer + t.steer_change + t.direction_change;
  return t;
}

/** The tree of `depth` levels: [{level, points, d, input, cost, g}] (cost: the step's, g: from the root). */
export function primitiveTree(mode, doc, depth) {
  const edges = [];
  let frontier = [{ pose: { x: 0, y: 0, theta: 0 }, prev: null, step: null, g: 0 }];
  for (let level = 1; level <= depth; level++) {
    const next = [];
    for (const { pose, prev, step, g } of frontier) {
      for (const s of primitives(mode, pose, doc, prev)) {
        const cost = stepCost(mode, s, step, doc).cost;
        edges.push({ level, points: s.points, d: s.d, to: s.to, input: s.input, cost, g: g + cost });
        next.push({ pose: s.to, prev: mode === 'parallel' ? s.input : null, step: s, g: g + cost });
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
      // a narrow panel: the title short, the caption on as many lines as its parts need
      ctx.fillText(ctx.measureText(title).width <= box.w - 20 ? title : `${mode}: ${n1} successors`, box.x + 10, box.y + 8);
      ctx.font = '11px system-ui, sans-serif';
      ctx.fillStyle = '#6b7280';
      // a spin step turns in place: it is measured by its rotation, not by a distance driven
      const step = mode === 'spin' ? `Δθ = ±${+(+pl.spin_step_deg).toFixed(2)}°, turning in place` : `Δs = ${ds.toFixed(2)} m`;
      const first = edges.filter((e) => e.level === 1).map((e) => e.cost);
      const lo = Math.min(...first), hi = Math.max(...first);
      const costs = lo === hi ? `cost ${lo.toFixed(2)} each` : `cost ${lo.toFixed(2)}–${hi.toFixed(2)}`;
      const caption = `${edges.length} edges in ${depth} level${depth > 1 ? 's' : ''} · ${step} · ${costs}`;
      const lines = [];
      for (const part of caption.split(' · ')) {
        const joined = lines.length ? `${lines[lines.length - 1]} · ${part}` : part;
        if (lines.length && ctx.measureText(joined).width <= box.w - 20) lines[lines.length - 1] = joined; else lines.push(part);
      }
      lines.forEach((line, k) => ctx.fillText(line, box.x + 10, box.y + 24 + 13 * k));
      drawn.push({ mode, title, caption, costs: { min: lo, max: hi } });
      ctx.strokeStyle = '#e3e6ec';
      ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w - 1, box.h - 1);
    });
    this.canvas.drawn = { panels: drawn }; // what the last draw wrote (for the tests)
    this.renderCosts(doc, depth);
  }

  /** Each mode's one-step costs (from rest) in a table, and with more levels the cheapest and dearest node reached. */
  renderCosts(doc, depth) {
    const el = this.root.querySelector('#prim-costs');
    if (!el) return;
    const html = costTablesHtml(doc, depth);
    if (el.innerHTML !== html) el.innerHTML = html;
  }
}

const cell = (key, v) => `<td data-cost="${key}" data-value="${v}">${v.toFixed(3)}</td>`;

/** The cost tables of the Motion primitives tab, with the scenario's weights. */
export function costTablesHtml(doc, depth) {
  const q = robotSymbols(doc), w = costWeights(doc);
  const origin = { x: 0, y: 0, theta: 0 };
  const deg = (a) => `${num(a / DEG, 2)}°`;
  const tables = MODES.map((mode) => {
    const steps = primitives(mode, origin, doc, null);
    let head, rows;
    if (mode === 'ackermann' || mode === 'lateral') {
      const inputs = [...new Set(steps.map((s) => s.input))];
      head = '<tr><th>φ</th><th>forward (d = +1)</th><th>reverse (d = −1)</th></tr>';
      rows = inputs.map((phi) => {
        const fwd = steps.find((s) => s.input === phi && s.d > 0), rev = steps.find((s) => s.input === phi && s.d < 0);
        return `<tr data-phi="${phi}"><th>${deg(phi)}</th>${cell(`${mode}:+1:${phi}`, stepCost(mode, fwd, null, doc).cost)}${cell(`${mode}:-1:${phi}`, stepCost(mode, rev, null, doc).cost)}</tr>`;
      }).join('');
    } else if (mode === 'parallel') {
      head = '<tr><th>direction ψ</th><th colspan="2">cost</th></tr>';
      const c = stepCost(mode, steps[0], null, doc).cost;
      rows = `<tr><th>any of ${steps.length}, from rest</th><td colspan="2" data-cost="parallel:rest" data-value="${c}">${c.toFixed(3)}</td></tr>`;
      const turn = robotSymbols(doc).phiDotMax * q.dt;
      const after = steps.filter((s) => Math.abs(wrapAngle(s.input)) <= turn + 1e-9 && s.input !== 0);
      if (after.length) {
        const s1 = after.reduce((a, b) => (Math.abs(wrapAngle(b.input)) < Math.abs(wrapAngle(a.input)) ? b : a));
        const c1 = stepCost(mode, s1, steps[0], doc).cost;
        rows += `<tr><th>rolling, turned ${deg(Math.abs(wrapAngle(s1.input)))}</th><td colspan="2" data-cost="parallel:turn" data-value="${c1}">${c1.toFixed(3)}</td></tr>`;
      }
    } else {
      head = '<tr><th>Δθ</th><th colspan="2">cost</th></tr>';
      rows = steps.map((s) => `<tr><th>${s.input > 0 ? '+' : '−'}${deg(Math.abs(s.input))}</th><td colspan="2" data-cost="spin:${s.d}" data-value="${stepCost(mode, s, null, doc).cost}">${stepCost(mode, s, null, doc).cost.toFixed(3)}</td></tr>`).join('');
    }
    let deeper = '';
    if (depth > 1) {
      const leaves = primitiveTree(mode, doc, depth).filter((e) => e.level === depth).map((e) => e.g);
      const lo = Math.min(...leaves), hi = Math.max(...leaves);
      deeper = `<p class="hint" data-mode="${mode}" data-g-min="${lo}" data-g-max="${hi}">After ${depth} steps g runs from ${lo.toFixed(3)} to ${hi.toFixed(3)}.</p>`;
    }
    return `<section class="prim-cost" data-mode="${mode}"><h4><span class="swatch" style="background:${MODE_COLORS[mode]}"></span>${mode}</h4>
      <table class="kv"><thead>${head}</thead><tbody>${rows}</tbody></table>${deeper}</section>`;
  }).join('');
  return `<h3>What one step costs <span class="muted">(the planner’s g(n), this scenario’s weights)</span></h3>
    <p class="eq">Δs + C_reverse·𝟙[d = −1] + C_steer·|φ| + C_steer-change·|Δφ| + C_direction-change·𝟙[d ≠ d_prev]</p>
    <p class="hint">Δs = v_ref·Δt = ${num(q.ds)} m, C_reverse = ${num(w.reverse)} (ackermann only), C_steer = ${num(w.steer)} per radian of φ
      (ackermann, lateral), C_steer-change = ${num(w.steer_change)} per radian of change and C_direction-change = ${num(w.direction_change)} from the
      second step on (the first after a stop pays neither); a spin step costs its wheels’ arc, |Δθ|·√(L²+W²)/2 = ${num(q.spinArcPerRad)} m per radian.</p>
    ${notation('indicator')}<div class="prim-cost-grid">${tables}</div>`;
}
