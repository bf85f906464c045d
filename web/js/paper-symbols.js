// The paper's symbols with the values of the scenario shown, for everything the page teaches: the robot (Table I:
// L, W, φmax, φ̇max, v_ref, Δt, t_switch, a_max), each mode's curvature bound ("Multi-Modal Reeds-Shepp Curves":
// κ⁽¹⁾, κ⁽²⁾, κ⁽³⁾), the mode-switch cost C_switch and the cost weights (Table II, "Cost and Heuristic Functions").
// A key the scenario leaves out has the default the page's forms show (config.js, the module's defaults).
import { DEG, WEIGHT_FIELDS } from './config.js';
import { robotOf } from './robot-draw.js';

/** The robot's quantities in SI units (angles in radians), as the planner derives them (core/src/kinematics/robot.cpp). */
export function robotSymbols(doc) {
  const r = robotOf(doc);
  const L = r.wheelbase, W = r.track, phiMax = r.max_steer_deg * DEG, phiDotMax = r.max_steer_rate_deg * DEG;
  const stopAndGo = (r.v_ref * r.v_ref) / r.a_max; // braking to rest and speeding up again
  return {
    L, W, phiMax, phiDotMax, vRef: r.v_ref, dt: r.dt, ds: r.v_ref * r.dt, tSwitch: r.t_switch, aMax: r.a_max,
    kappa1: (2 * Math.tan(phiMax)) / L, // ackermann
    kappa2: (2 * Math.tan(phiMax)) / W, // lateral: the track acts as wheelbase
    kappa3: phiDotMax / r.v_ref, // parallel, rolling at v_ref: its course turns at most this fast
    cSwitch: r.v_ref * r.t_switch + stopAndGo,
    cSwitchStart: r.v_ref * r.t_switch + stopAndGo / 2, // at the start the robot only speeds up
    spinArcPerRad: Math.hypot(L, W) / 2, // spin's length: the wheels' arc per radian turned
  };
}

/** The cost weights of g(n) in force: {reverse, steer, steer_change, direction_change} (Table II). */
export function costWeights(doc) {
  const planner = (doc && doc.planner) || {};
  const value = (key) => {
    const v = planner[`${key}_penalty`];
    return typeof v === 'number' ? v : WEIGHT_FIELDS.find((f) => f.key === `${key}_penalty`).def;
  };
  return { reverse: value('reverse'), steer: value('steer'), steer_change: value('steer_change'), direction_change: value('direction_change') };
}

/** A value for reading: at most `digits` decimals, trailing zeros dropped (2, 0.75, 1.698). */
export function num(v, digits = 3) { return String(Number(v.toFixed(digits))); }

/**
 * The paper's notation in words, for where it appears on the page (each as a `.notation` note with its
 * `data-symbol`): the indicator 𝟙[·] of the cost g(n), the search state (x, y, θ, m), the curvature bound κ⁽ᵐ⁾ of a
 * mode and parallel's κ⁽³⁾.
 */
export const NOTATION = {
  indicator: '𝟙[·] is 1 when the condition in the brackets holds and 0 when it does not: 𝟙[d = −1] charges C_reverse only on a step driven in reverse (d = −1; d = +1 is forward), 𝟙[d ≠ d_prev] charges C_direction-change only where the direction flips (a cusp), 𝟙[m ≠ m_prev] charges C_switch only where the mode changes.',
  state: '(x, y, θ, m) is one node of the search: the body centre’s position x, y [m], its heading θ, and the motion mode m it moves in (m = 1 ackermann, 2 lateral, 3 parallel; spin is this planner’s fourth). Two nodes at one pose in different modes are different nodes, joined by a switch.',
  kappa: 'κ⁽ᵐ⁾ is the sharpest curvature (1 / the turning radius) the centre’s path can have in mode m; the superscript names the mode: κ⁽¹⁾ ackermann, κ⁽²⁾ lateral, κ⁽³⁾ parallel.',
  kappa3: 'κ⁽³⁾ is parallel mode’s curvature: all four wheels point one way, so the course bends only as fast as the wheels can steer, φ̇ [rad/s], against the speed v [m/s]: κ⁽³⁾(t) = φ̇(t)/v(t), at most φ̇max / v_ref.',
};

/**
 * Each indicator of g(n) on its own, in the words of NOTATION.indicator: when it is 1 (it is 0 otherwise). For where
 * a formula with one of them stands without the whole note beside it (the Why dialog's rows and tooltips, its
 * sentence).
 */
export const INDICATORS = {
  reverse: { expr: '𝟙[d = −1]', when: 'on a step driven in reverse', detail: 'd = −1; d = +1 is forward' },
  direction_change: { expr: '𝟙[d ≠ d_prev]', when: 'where the direction d flips from the step before', detail: 'a cusp' },
  switch: { expr: '𝟙[m ≠ m_prev]', when: 'where the mode m changes from the step before', detail: 'a mode switch' },
};

/** "𝟙[d = −1] is 1 on a step driven in reverse (d = −1; d = +1 is forward), 0 otherwise"; short: without the brackets. */
export const indicatorWords = (key, short = false) => {
  const i = INDICATORS[key];
  return `${i.expr} is 1 ${i.when}${short ? '' : ` (${i.detail})`}, 0 otherwise`;
};

/**
 * The symbols of each term of g(n) (metrics.js COST_TERMS) in plain words, one sentence per term: the indicators
 * (INDICATORS), the step's steering angle φ and its change Δφ (the length's Δs its weight's words say).
 */
export const TERM_SYMBOLS = {
  reverse: indicatorWords('reverse'),
  steer: 'φ is the step’s steering angle (how far the wheels turn, in radians)',
  steer_change: 'Δφ is how far φ changed from the step before',
  direction_change: indicatorWords('direction_change'),
  switch: indicatorWords('switch'),
};

/** A notation note: `<p class="notation" data-symbol="KEY">…</p>` (or a span, inline). */
export const notation = (key, tag = 'p') => `<${tag} class="notation" data-symbol="${key}">${NOTATION[key]}</${tag}>`;
