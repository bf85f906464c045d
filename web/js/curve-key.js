// The key to the Curves tab's words: what L, S, R and +, − mean in each mode, and each mode's curvature bound with
// the paper's symbols and the values of the robot shown ("Multi-Modal Reeds-Shepp Curves": κ⁽¹⁾ = 2·tan φmax / L,
// κ⁽²⁾ = 2·tan φmax / W, κ⁽³⁾(t) = φ̇(t)/v(t); docs/curves.md for the conventions).
import { DEG, MODE_COLORS } from './config.js';
import { cueSampleHtml, paintCueSamples } from './mode-cues.js';
import { costWeights, notation, num, robotSymbols } from './paper-symbols.js';

/** Each mode's sample of its line and cue, as the curves and their labels show it. */
const swatch = (mode) => cueSampleHtml(mode);

/** A value the tests and a reader can both find: its exact number in data-value, three decimals shown. */
const value = (key, v, unit) => `<span class="value" data-key="${key}" data-value="${v}">${v.toFixed(3)}</span> ${unit}`;

function letters() {
  return `<dl class="word-key">
    <dt>L</dt><dd>a turn to the mode’s left at its sharpest curvature: forward (L+) the heading θ grows, counter-clockwise;
      in reverse (L-) it falls. Lateral’s left is the robot’s front</dd>
    <dt>R</dt><dd>the same turn to the right: R+ clockwise, R- counter-clockwise</dd>
    <dt>S</dt><dd>a straight piece</dd>
    <dt>+</dt><dd>forward: ackermann towards its front, lateral towards the robot’s right side (lateral’s forward, d = +1)</dd>
    <dt>-</dt><dd>reverse (d = −1), dashed on the canvas: ackermann backwards, lateral towards the robot’s left side</dd>
  </dl>`;
}

function curvatures(q, weights) {
  const deg = num(q.phiMax / DEG, 2), rate = num(q.phiDotMax / DEG, 1);
  return `<ul class="mode-key">
    <li data-mode="ackermann">${swatch('ackermann')}<b>ackermann</b>: κ⁽¹⁾ = 2·tan φmax / L = 2·tan ${deg}° / ${num(q.L)} m =
      ${value('kappa1', q.kappa1, '1/m')} (radius ${num(1 / q.kappa1)} m); each reverse (-) piece pays C_reverse = ${num(weights.reverse)} per step Δs = ${num(q.ds)} m</li>
    <li data-mode="lateral">${swatch('lateral')}<b>lateral</b>: κ⁽²⁾ = 2·tan φmax / W = 2·tan ${deg}° / ${num(q.W)} m =
      ${value('kappa2', q.kappa2, '1/m')} (radius ${num(1 / q.kappa2)} m): the track W is its wheelbase; its reverse (-) pays no C_reverse (sideways has no preferred side)</li>
    <li data-mode="parallel">${swatch('parallel')}<b>parallel</b>: the heading never changes, so from rest the word is S, a straight line in any
      direction (only between equal headings). Rolling, its course turns at most κ⁽³⁾ = φ̇max / v_ref = ${rate}°/s / ${num(q.vRef)} m/s =
      ${value('kappa3', q.kappa3, '1/m')} (κ⁽³⁾(t) = φ̇(t)/v(t))</li>
    <li data-mode="spin">${swatch('spin')}<b>spin</b>: turning in place (only between equal positions), no curvature; its length is the wheels’ arc,
      |Δθ|·√(L²+W²)/2 = ${value('spin_arc', q.spinArcPerRad, 'm')} per radian</li>
  </ul>`;
}

/** Writes the key for the scenario `doc` (its robot and cost weights) into `el`. */
export function renderCurveKey(el, doc) {
  el.innerHTML = `<h3>Key to the words</h3>${letters()}<h3>Curvature per mode <span class="muted">(this robot)</span></h3>` +
    curvatures(robotSymbols(doc), costWeights(doc)) + notation('kappa') + notation('kappa3');
  paintCueSamples(el, MODE_COLORS);
}
