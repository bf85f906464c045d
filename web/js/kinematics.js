// The kinematics playground (paper Fig. 1 and the wheel equations): pick a mode, drag the steering input, and see
// the four wheels turn to their own angles as the planner computes them (WASM wheelStates, through the worker),
// the instantaneous centre of rotation, each wheel's speed arrow and the body motion that results (paper eq. 2).
import { DEG, MODE_COLORS, MODES, fixed } from './config.js';
import { NOTATION, num, robotSymbols } from './paper-symbols.js';
import { arrow, drawRobot, robotOf, wheelOffsets } from './robot-draw.js';
import { wheelName } from './robot-labels.js';
import { Viewport, paintPlainGrid } from './viewport.js';

/** Body twist from the four wheel states, paper eq. 2 in the body frame: {vx, vy, omega}. */
export function bodyTwist(wheels, robot) {
  const off = wheelOffsets(robot);
  let vx = 0, vy = 0, omega = 0;
  wheels.forEach((w, i) => {
    const [xi, yi] = off[i];
    vx += (w.speed * Math.cos(w.angle)) / 4;
    vy += (w.speed * Math.sin(w.angle)) / 4;
    omega += (w.speed * (-yi * Math.cos(w.angle) + xi * Math.sin(w.angle))) / (4 * xi * xi + 4 * yi * yi);
  });
  return { vx, vy, omega };
}

const EQUATIONS = {
  ackermann: 'cot φ₁ = −cot φ₃ = cot φ − W/L;  cot φ₂ = −cot φ₄ = cot φ + W/L;  v₁ = v₃ = v·tan φ / sin φ₁;  v₂ = v₄ = v·tan φ / sin φ₂',
  lateral: 'Ackermann with the right side as forward: L and W exchange roles; the centre moves perpendicular to the heading. The wheels stand near −90° (the right side) and steer from there, so their angles read beyond ±90°: φᵢ is measured from the body’s front (+x), counter-clockwise positive, in (−180°, 180°]',
  parallel: 'φᵢ = φ (the travel direction) and vᵢ = v for every wheel: pure translation, the heading never changes',
  spin: 'φ₁ = φ₄ = −atan(L/W),  φ₂ = φ₃ = atan(L/W);  v₂ = v₄ = −v₁ = −v₃ = v: every wheel tangent to the circle through the four; turns in place',
};

/**
 * The turning radius at steering input φ: with the front wheels alone steering (a car; its rear axle's midpoint
 * turns on R = L / tan φ) and with 4WIS counter-steer, the paper's ackermann mode (the body centre turns on
 * R = L / (2·tan φ): the rear wheels steer as far the other way, so the radius halves). Infinity when φ = 0.
 */
export function turningRadii(L, phi) {
  const t = Math.tan(Math.abs(phi));
  return t < 1e-12 ? { front: Infinity, fourWis: Infinity } : { front: L / t, fourWis: L / (2 * t) };
}

const metres = (v) => (Number.isFinite(v) ? `${fixed(v, 3)} m` : '∞ (straight)');
const radiusCell = (key, v) => `<td class="value" data-key="${key}" data-value="${Number.isFinite(v) ? v : 'Infinity'}">${metres(v)}</td>`;

/** When each mode is worth its switch, with this robot's numbers. */
function usesHtml(q, current) {
  const text = {
    ackermann: `driving on: long runs and bends, forward at speed. Its tightest turn is R = L / (2·tan φmax) = ${num(1 / q.kappa1)} m,
      half a front-steered car’s ${num(2 / q.kappa1)} m. The planner’s usual mode, and the baseline’s only one.`,
    lateral: `sideways moves without turning the body: into a slot beside the robot, through a door in the side wall, along a
      corridor the robot stands across. It turns on R = W / (2·tan φmax) = ${num(1 / q.kappa2)} m (the track W as its wheelbase).`,
    parallel: `translating in any direction with the heading fixed: diagonally out of a tight slot, small sideways corrections,
      docking square to a wall. From rest it goes straight in any direction; rolling, its course bends at most κ⁽³⁾ = ${num(q.kappa3)} 1/m.`,
    spin: `turning on the spot where there is no room to steer: a dead end, a closet, a goal facing the other way. The centre
      stays put; the wheels roll ${num(q.spinArcPerRad)} m per radian turned, which is what it costs.`,
  };
  return `<h3>When each mode is useful</h3><ul class="mode-uses">${MODES.map((m) => `<li data-mode="${m}"${m === current ? ' class="current"' : ''}>
    <span class="swatch" style="background:${MODE_COLORS[m]}"></span><b>${m}</b>: ${text[m]}</li>`).join('')}</ul>`;
}

/** The comparison with front-wheel-only steering, at the slider's φ and at φmax. */
function compareHtml(mode, q, phi) {
  const deg = `${num(Math.abs(phi) / DEG, 1)}°`, maxDeg = `${num(q.phiMax / DEG, 2)}°`;
  const now = turningRadii(q.L, phi), tight = turningRadii(q.L, q.phiMax);
  const head = '<h3>Against front-wheel-only steering</h3>';
  if (mode === 'ackermann') {
    return `${head}<table class="kv kin-radii"><thead><tr><th>turning radius</th><th>at φ = ${deg}</th><th>at φmax = ${maxDeg}</th></tr></thead><tbody>
      <tr><th>front wheels only: R = L / tan φ</th>${radiusCell('r_front', now.front)}${radiusCell('r_front_max', tight.front)}</tr>
      <tr><th>4WIS counter-steer: R = L / (2·tan φ)</th>${radiusCell('r_4wis', now.fourWis)}${radiusCell('r_4wis_max', tight.fourWis)}</tr>
      </tbody></table><p class="hint">With L = ${num(q.L)} m. A car’s rear wheels do not steer, so its rear axle’s midpoint turns on
      L / tan φ; here the rear wheels steer as far the other way and the body centre turns on half that. On the picture the grey
      dotted arc is the car’s path and the hollow dot its centre of rotation (named at the bottom when it is off the picture).</p>`;
  }
  if (mode === 'lateral') {
    const lat = turningRadii(q.W, phi);
    return `${head}<p class="kin-note">A front-steered robot cannot drive sideways at all. Lateral turns on R = W / (2·tan φ) =
      <span class="value" data-key="r_lateral" data-value="${Number.isFinite(lat.fourWis) ? lat.fourWis : 'Infinity'}">${metres(lat.fourWis)}</span>
      at φ = ${deg} (W = ${num(q.W)} m acts as the wheelbase).</p>`;
  }
  if (mode === 'parallel') return `${head}<p class="kin-note">A front-steered robot must turn to go this way: at φmax = ${maxDeg} its rear axle
    turns on R = L / tan φmax = ${metres(tight.front)}. In parallel the heading never changes.</p>`;
  return `${head}<p class="kin-note">A front-steered robot cannot turn on the spot: its tightest turn is R = L / tan φmax =
    ${metres(tight.front)} (4WIS ackermann: ${metres(tight.fourWis)}). Spin turns with R = 0.</p>`;
}

export class KinematicsPlayground {
  /** wheelStates(mode, v, phi) → Promise<4 × {angle, speed}>; getDoc() → the scenario document (robot). */
  constructor(root, wheelStates, getDoc) {
    this.root = root;
    this.wheelStates = wheelStates;
    this.getDoc = getDoc;
    this.canvas = root.querySelector('canvas');
    this.ctx = this.canvas.getContext('2d');
    this.vp = new Viewport(this.canvas);
    this.mode = 'ackermann';
    this.phi = 15 * DEG;
    this.v = 1;
    this.wheels = null;
    this.error = '';
    this.slider = root.querySelector('#kin-phi');
    this.speed = root.querySelector('#kin-v');
    this.readout = root.querySelector('#kin-readout');
    root.querySelectorAll('input[name=kin-mode]').forEach((r) => r.addEventListener('change', () => { this.setMode(r.value); }));
    this.slider.addEventListener('input', () => { this.phi = Number(this.slider.value) * DEG; this.update(); });
    this.speed.addEventListener('input', () => { this.v = Number(this.speed.value); this.update(); });
    let drag = false;
    this.canvas.addEventListener('pointerdown', (e) => { drag = true; this.canvas.setPointerCapture(e.pointerId); this.dragTo(e); });
    this.canvas.addEventListener('pointermove', (e) => drag && this.dragTo(e));
    this.canvas.addEventListener('pointerup', () => (drag = false));
    new ResizeObserver(() => { if (this.vp.resize()) this.draw(); }).observe(this.canvas);
    this.inflight = false;
    this.again = false;
    this.setMode('ackermann', false);
  }

  phiRange() {
    const robot = robotOf(this.getDoc());
    if (this.mode === 'parallel') return 180;
    if (this.mode === 'spin') return 0;
    return robot.max_steer_deg;
  }

  /** update: ask the planner for the wheels now (not while the tab is hidden at start-up). */
  setMode(mode, update = true) {
    this.mode = mode;
    const r = this.phiRange();
    this.slider.min = -r; this.slider.max = r; this.slider.step = 0.5;
    this.slider.disabled = mode === 'spin';
    this.phi = Math.max(-r * DEG, Math.min(r * DEG, this.phi));
    if (mode === 'spin') this.phi = 0;
    this.slider.value = this.phi / DEG;
    this.root.querySelector('#kin-eq').textContent = EQUATIONS[mode];
    if (update) this.update();
  }

  /** Dragging on the canvas steers: the pointer's direction from the mode's virtual axle sets φ. */
  dragTo(e) {
    const r = this.canvas.getBoundingClientRect();
    const [x, y] = this.vp.toWorld(e.clientX - r.left, e.clientY - r.top);
    const robot = robotOf(this.getDoc());
    let phi;
    if (this.mode === 'ackermann') phi = Math.atan2(y, x - robot.wheelbase / 2);
    else if (this.mode === 'lateral') phi = Math.atan2(y + robot.track / 2, x) + Math.PI / 2;
    else if (this.mode === 'parallel') phi = Math.atan2(y, x);
    else { this.v = x >= 0 ? Math.abs(this.v) || 1 : -(Math.abs(this.v) || 1); this.speed.value = this.v; this.update(); return; }
    phi = Math.atan2(Math.sin(phi), Math.cos(phi));
    if (this.mode !== 'parallel') {
      // a pointer behind the axle means reverse steering: fold it to the front half-plane
      if (phi > Math.PI / 2) phi -= Math.PI; else if (phi < -Math.PI / 2) phi += Math.PI;
    }
    const lim = this.phiRange() * DEG;
    this.phi = Math.max(-lim, Math.min(lim, phi));
    this.slider.value = fixed(this.phi / DEG, 1);
    this.update();
  }

  async update() {
    if (this.inflight) { this.again = true; return; }
    this.inflight = true;
    try {
      this.wheels = await this.wheelStates(this.mode, this.v, this.phi);
      this.error = '';
    } catch (e) {
      if (e.name !== 'CancelledError') { this.wheels = null; this.error = e.message; }
    }
    this.inflight = false;
    this.draw();
    if (this.again) { this.again = false; this.update(); }
  }

  /** The robot's L and W, the sliders' values, the comparison with front-wheel-only steering and each mode's use. */
  renderInfo() {
    const q = robotSymbols(this.getDoc());
    const set = (sel, html) => { const el = this.root.querySelector(sel); if (el && el.innerHTML !== html) el.innerHTML = html; };
    this.root.querySelector('#kin-phi-value').textContent = this.mode === 'spin' ? '—' : `${fixed(this.phi / DEG, 1)}°`;
    this.root.querySelector('#kin-v-value').textContent = `${fixed(this.v, 2)} m/s`;
    set('#kin-robot', `This robot: wheelbase <b>L = <span class="value" data-key="L" data-value="${q.L}">${num(q.L)}</span> m</b>, track
      <b>W = <span class="value" data-key="W" data-value="${q.W}">${num(q.W)}</span> m</b>, φmax = ${num(q.phiMax / DEG, 2)}°; now
      ${this.mode === 'spin' ? 'spinning' : `φ = <span class="value" data-key="phi" data-value="${this.phi}">${fixed(this.phi / DEG, 1)}°</span>`},
      v = <span class="value" data-key="v" data-value="${this.v}">${fixed(this.v, 2)}</span> m/s.`);
    set('#kin-compare', compareHtml(this.mode, q, this.phi));
    set('#kin-uses', usesHtml(q, this.mode) + `<p class="notation" data-symbol="kappa3">${NOTATION.kappa3}</p>`);
  }

  draw() {
    const vp = this.vp, ctx = this.ctx;
    vp.resize();
    this.renderInfo();
    const robot = robotOf(this.getDoc());
    const span = Math.max(robot.length, robot.width) * 3.2;
    vp.fit(-span / 2, -span / 2 * 0.75, span / 2, span / 2 * 0.75, 10);
    paintPlainGrid(vp, ctx);
    const color = MODE_COLORS[this.mode];
    if (!this.wheels) {
      drawRobot(ctx, { x: 0, y: 0, theta: 0 }, robot, { color, px: vp.px(1) });
      this.readout.textContent = this.error || 'computing…';
      return;
    }
    const tw = bodyTwist(this.wheels, robot);
    // the body's motion over the next second: ghost footprints along the arc
    const poseAt = (t) => {
      if (Math.abs(tw.omega) < 1e-9) return { x: tw.vx * t, y: tw.vy * t, theta: 0 };
      const th = tw.omega * t;
      return { x: (tw.vx * Math.sin(th) - tw.vy * (1 - Math.cos(th))) / tw.omega,
        y: (tw.vx * (1 - Math.cos(th)) + tw.vy * Math.sin(th)) / tw.omega, theta: th };
    };
    ctx.globalAlpha = 0.35;
    for (const t of [0.4, 0.8, 1.2]) drawRobot(ctx, poseAt(t * Math.sign(this.v || 1)), robot, { color, fill: 0, px: vp.px(1), lineWidth: 1, dashed: true });
    ctx.globalAlpha = 1;
    ctx.beginPath();
    for (let i = 0; i <= 60; i++) { const p = poseAt((1.5 * i) / 60 * Math.sign(this.v || 1)); if (i) ctx.lineTo(p.x, p.y); else ctx.moveTo(p.x, p.y); }
    ctx.strokeStyle = color;
    ctx.lineWidth = vp.px(2);
    ctx.setLineDash([vp.px(6), vp.px(4)]);
    ctx.stroke();
    ctx.setLineDash([]);
    // ICR and the axle lines through it
    const off = wheelOffsets(robot);
    let icr = null;
    if (Math.abs(tw.omega) > 1e-9) {
      icr = [-tw.vy / tw.omega, tw.vx / tw.omega];
      ctx.strokeStyle = '#9aa3b2';
      ctx.lineWidth = vp.px(1);
      ctx.setLineDash([vp.px(3), vp.px(3)]);
      ctx.beginPath();
      off.forEach(([wx, wy]) => { ctx.moveTo(wx, wy); ctx.lineTo(icr[0], icr[1]); });
      ctx.moveTo(0, 0); ctx.lineTo(icr[0], icr[1]);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.beginPath();
      ctx.arc(icr[0], icr[1], vp.px(5), 0, 2 * Math.PI);
      ctx.fillStyle = '#111';
      ctx.fill();
    }
    // front-wheel-only steering at the same φ: the car's rear-axle midpoint on R = L / tan φ about a centre on the rear axle line
    let frontIcr = null;
    if (this.mode === 'ackermann' && Math.abs(Math.tan(this.phi)) > 1e-9) {
      const L = robot.wheelbase, R = L / Math.tan(this.phi); // signed: left turns have the centre on the left (+y)
      frontIcr = [-L / 2, R];
      const sweep = (1.5 * this.v) / R; // the car's heading change over the same 1.5 s
      ctx.beginPath();
      ctx.arc(frontIcr[0], frontIcr[1], Math.abs(R), -Math.sign(R) * Math.PI / 2, -Math.sign(R) * Math.PI / 2 + sweep, sweep < 0);
      ctx.strokeStyle = '#6b7280';
      ctx.lineWidth = vp.px(1.5);
      ctx.setLineDash([vp.px(3), vp.px(4)]);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.beginPath();
      ctx.arc(frontIcr[0], frontIcr[1], vp.px(5), 0, 2 * Math.PI);
      ctx.strokeStyle = '#4b5563';
      ctx.lineWidth = vp.px(1.5);
      ctx.stroke();
    }
    this.canvas.drawn = { mode: this.mode, phi: this.phi, icr, frontIcr };
    drawRobot(ctx, { x: 0, y: 0, theta: 0 }, robot, { color, fill: 0.2, wheels: this.wheels, px: vp.px(1), lineWidth: 2,
      arrows: robot.length * 0.5, arrowColor: '#e07b00' });
    // centre velocity
    arrow(ctx, 0, 0, tw.vx * robot.length * 0.5, tw.vy * robot.length * 0.5, vp.px(1), '#111', 2);
    // labels
    vp.screenTransform(ctx);
    ctx.font = '600 12px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    off.forEach(([wx, wy], i) => {
      const [sx, sy] = vp.toScreen(wx * 1.45, wy * 1.6);
      ctx.fillStyle = '#333';
      ctx.fillText(wheelName(i), sx, sy);
    });
    if (icr) {
      const [sx, sy] = vp.toScreen(icr[0], icr[1]);
      if (sx > 0 && sx < vp.width && sy > 0 && sy < vp.height) { ctx.textAlign = 'left'; ctx.fillStyle = '#111'; ctx.fillText('ICR', sx + 8, sy - 8); }
      else { ctx.textAlign = 'left'; ctx.fillStyle = '#6b7280'; ctx.fillText(`ICR off-screen at (${fixed(icr[0], 2)}, ${fixed(icr[1], 2)}) m`, 10, vp.height - 14); }
    }
    if (frontIcr) {
      const [sx, sy] = vp.toScreen(frontIcr[0], frontIcr[1]);
      ctx.textAlign = 'left';
      ctx.fillStyle = '#4b5563';
      if (sx > 0 && sx < vp.width && sy > 0 && sy < vp.height) ctx.fillText('front-wheel-only ICR', sx + 8, sy + 12);
      else ctx.fillText(`front-wheel-only ICR off-screen at (${fixed(frontIcr[0], 2)}, ${fixed(frontIcr[1], 2)}) m`, 10, vp.height - 32);
    }
    this.renderReadout(tw, icr);
  }

  renderReadout(tw, icr) {
    const rows = this.wheels.map((w, i) => `<tr><th>${wheelName(i)}</th><td data-wheel="${i}" data-angle="${w.angle}">${fixed(w.angle / DEG, 2)}°</td><td>${fixed(w.speed, 3)}</td></tr>`).join('');
    const R = icr ? Math.hypot(icr[0], icr[1]) : Infinity;
    this.readout.innerHTML = `<table class="kv"><thead><tr><th>wheel</th><th>angle φᵢ</th><th>speed vᵢ [m/s]</th></tr></thead><tbody>${rows}</tbody></table>
      <table class="kv"><tbody>
      <tr><th>input φ</th><td>${fixed(this.phi / DEG, 1)}°</td></tr><tr><th>v</th><td>${fixed(this.v, 2)} m/s</td></tr>
      <tr><th>ẋ (body)</th><td>${fixed(tw.vx, 3)} m/s</td></tr><tr><th>ẏ (body)</th><td>${fixed(tw.vy, 3)} m/s</td></tr>
      <tr><th>θ̇</th><td>${fixed(tw.omega / DEG, 1)} °/s</td></tr>
      <tr><th>ICR</th><td>${icr ? `(${fixed(icr[0], 3)}, ${fixed(icr[1], 3)}) m` : 'at infinity'}</td></tr>
      <tr><th>radius</th><td>${Number.isFinite(R) ? fixed(R, 3) + ' m' : '∞'}</td></tr></tbody></table>`;
  }
}
