// "What is 4WIS?": one paragraph on four-wheel independent steering and one on each motion mode (paper, "4WIS
// Kinematic Model", "4WIS Motion Modes", "Multi-Modal Reeds-Shepp Curves"), each with the robot of the scenario
// shown drawn in that mode — its wheels at the angles the planner's own model gives them (wheelStates, through the
// tools worker), named φ₁ … φ₄, with L and W dimensioned — and every symbol with its value.
import { BASELINE_COLOR, DEG, MODE_COLORS } from './config.js';
import { escapeHtml } from './metrics.js';
import { Modal } from './modal.js';
import { costWeights, notation, num, robotSymbols } from './paper-symbols.js';
import { WHEEL_SYMBOLS } from './robot-labels.js';
import { WheelView } from './wheel-view.js';

/** The input each mode is drawn at: v [m/s] (the robot's v_ref) and φ [rad]. */
function modeInputs(q) {
  const steer = Math.min(20 * DEG, q.phiMax); // a clear turn, within the robot's limit
  return {
    ackermann: { v: q.vRef, phi: steer, words: `at φ = ${num(steer / DEG, 1)}°, forward` },
    lateral: { v: q.vRef, phi: steer, words: `at φ = ${num(steer / DEG, 1)}°, to the right` },
    parallel: { v: q.vRef, phi: 30 * DEG, words: 'at the travel direction φ = 30°' },
    spin: { v: q.vRef, phi: 0, words: 'turning counter-clockwise' },
  };
}

function overview(q, w) {
  return `<p>A <b>four-wheel independent steering</b> (4WIS) robot steers and drives each of its four wheels with
    motors of its own. The paper numbers them φ₁ front-left (FL), φ₂ front-right (FR), φ₃ rear-left (RL), φ₄ rear-right
    (RR): each wheel sits at (±L/2, ±W/2) from the centre, with wheelbase L = ${num(q.L)} m and track W = ${num(q.W)} m. The
    steering input is limited to φmax = ${num(q.phiMax / DEG, 2)}°, and a wheel turns at up to φ̇max = ${num(q.phiDotMax / DEG, 1)}°/s. As no wheel is
    tied to another, the robot has several <b>motion modes</b>; each fixes how the four angles follow from one
    steering input φ. The planner searches poses and modes together, (x, y, θ, m), and every change of mode costs
    C_switch = v_ref·t_switch + v_ref²/a_max = ${num(q.vRef)}·${num(q.tSwitch)} + ${num(q.vRef)}²/${num(q.aMax)} =
    ${num(q.cSwitch)} (${num(q.cSwitchStart)} at the start, where the robot only speeds up): it stops, turns its wheels and
    sets off again. Steering costs C_steer·|φ| (C_steer = ${num(w.steer)}) per step Δs = v_ref·Δt = ${num(q.ds)} m,
    reversing C_reverse = ${num(w.reverse)} per step: C_reverse·𝟙[d = −1].</p>
    ${notation('state')}${notation('indicator')}
    <p class="angle-convention"><b>Wheel angles.</b> φᵢ is measured from the body’s front (+x, 0°) counter-clockwise, in
    (−180°, 180°]: 90° points to the robot’s left, −90° to its right. A wheel rolling backwards at an angle α moves as
    one rolling forwards at α ± 180°, so the trajectory may show either.</p>`;
}

function modeText(mode, q, w) {
  switch (mode) {
    case 'ackermann': return `Front and rear wheels steer in opposite directions, so that all four roll round one centre
      of rotation beside the robot: a car that steers with both axles. From the input φ, cot φ₁ = cot φ − W/L and
      cot φ₂ = cot φ + W/L, φ₃ = −φ₁, φ₄ = −φ₂ (paper eq. 5). Sharpest curvature κ⁽¹⁾ = 2·tan φmax / L =
      ${num(q.kappa1)} 1/m, a turning radius of ${num(1 / q.kappa1)} m. Backing up pays C_reverse = ${num(w.reverse)} per step.`;
    case 'lateral': return `The same counter-steering turned by 90°: the robot drives sideways with its right side
      leading. Moving right is lateral’s forward (d = +1), moving left its reverse (d = −1, which pays no C_reverse: sideways
      has no preferred side). L and W exchange roles, so κ⁽²⁾ = 2·tan φmax / W = ${num(q.kappa2)} 1/m (radius
      ${num(1 / q.kappa2)} m). The wheels stand across the body, near −90°, and steer from there: their angles read
      beyond ±90°, which is a wheel pointing right and a little back, not a fault.`;
    case 'parallel': return `All four wheels at one angle φ, the direction of travel, and one speed: the robot
      translates in any direction and its heading θ never changes. From rest it goes straight in any direction; rolling,
      its course turns at most κ⁽³⁾ = φ̇max / v_ref = ${num(q.kappa3)} 1/m (κ⁽³⁾(t) = φ̇(t)/v(t)). It pays no C_steer;
      a change of direction pays C_steer-change = ${num(w.steer_change)} per radian.`;
    case 'spin': return `Every wheel tangent to the circle through the four, at ±atan(L/W) = ±${num(Math.atan(q.L / q.W) / DEG, 1)}°,
      the left ones rolling backwards: the robot turns in place about its centre. An extension of the paper’s three
      modes (tick spin under Motion modes); its length is the wheels’ arc, |Δθ|·√(L²+W²)/2 = ${num(q.spinArcPerRad)} m
      per radian turned.`;
  }
  return '';
}

const MODE_TITLES = { ackermann: 'Ackermann <span class="sub">m = 1</span>', lateral: 'Lateral <span class="sub">m = 2</span>',
  parallel: 'Parallel <span class="sub">m = 3</span>', spin: 'Spin <span class="sub">extension</span>' };

/** The notation a mode's paragraph introduces, explained under it. */
const MODE_NOTES = { ackermann: 'kappa', parallel: 'kappa3' };

function body(q, w, inputs) {
  const modes = Object.keys(inputs).map((mode) => `<section class="intro-mode" data-mode="${mode}">
      <h3><span class="swatch" style="background:${MODE_COLORS[mode]}"></span>${MODE_TITLES[mode]}</h3>
      <canvas class="intro-robot" data-mode="${mode}" aria-label="The robot in ${mode} mode, each wheel at its angle"></canvas>
      <p class="intro-caption" data-mode="${mode}">Drawn ${escapeHtml(inputs[mode].words)}.</p>
      <p>${modeText(mode, q, w)}</p>${MODE_NOTES[mode] ? notation(MODE_NOTES[mode]) : ''}</section>`).join('');
  return `<div class="intro-top"><div>${overview(q, w)}</div>
      <figure><canvas class="intro-robot" data-mode="" aria-label="The robot with its wheels numbered and L and W dimensioned"></canvas>
      <figcaption>The robot of this scenario, front to the right, wheels straight.</figcaption></figure></div>
    <div class="intro-modes">${modes}</div>
    <p class="hint">Try each mode in the <b>Kinematics</b> tab, their curves in <b>Curves</b>; the Comparison card’s
      <b>Why this path won</b> splits a plan’s cost into these terms.</p>`;
}

/** The wheels' angles for a caption: "φ₁ = 26.8°, φ₂ = 15.9°, …". */
const angleWords = (wheels) => wheels.map((wh, i) => `${WHEEL_SYMBOLS[i]} = ${num(wh.angle / DEG, 1)}°`).join(', ');

export class Intro {
  /** wheelStates(mode, v, phi) → Promise<4 × {angle, speed}> (the planner's); getDoc() → the scenario shown. */
  constructor(dialog, opener, wheelStates, getDoc) {
    this.dialog = dialog;
    this.wheelStates = wheelStates;
    this.getDoc = getDoc;
    this.generation = 0; // answers for an earlier opening are dropped
    this.modal = new Modal(dialog, opener, () => this.render());
  }

  render() {
    const doc = this.getDoc(), q = robotSymbols(doc), w = costWeights(doc), inputs = modeInputs(q);
    const gen = ++this.generation;
    const root = this.dialog.querySelector('.dialog-body');
    root.innerHTML = body(q, w, inputs);
    const straight = [0, 1, 2, 3].map(() => ({ angle: 0, speed: 0, rate: null }));
    const figure = (mode) => new WheelView(root.querySelector(`canvas[data-mode="${mode}"]`));
    // drawn once the dialog has its size (showModal follows this call)
    requestAnimationFrame(() => figure('').draw({ t: 0, mode: 'ackermann', wheels: straight }, doc, { color: BASELINE_COLOR }));
    for (const [mode, { v, phi, words }] of Object.entries(inputs)) {
      this.wheelStates(mode, v, phi).then((wheels) => {
        if (gen !== this.generation) return;
        figure(mode).draw({ t: 0, mode, wheels: wheels.map((wh) => ({ ...wh, rate: null })) }, doc);
        root.querySelector(`.intro-caption[data-mode="${mode}"]`).textContent = `Drawn ${words}: ${angleWords(wheels)}.`;
      }, (e) => {
        if (gen === this.generation && e.name !== 'CancelledError') root.querySelector(`.intro-caption[data-mode="${mode}"]`).textContent = e.message;
      });
    }
  }
}
