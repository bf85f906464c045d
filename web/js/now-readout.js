// The *Now* card's numbers and the player's one-line summary, for the sample the animation shows: what the robot
// is doing (driving, switching mode, turning its wheels at rest), where, how fast, and each wheel's angle, steering
// rate and speed. A path without a trajectory has no rates or accelerations: those read "—".
import { DEG, MODE_COLORS, PHASE_WORDS, fixed } from './config.js';
import { wheelName } from './robot-labels.js';
import { drivenSpeed } from './timeline.js';

const pill = (m) => `<span class="pill" style="background:${MODE_COLORS[m]}">${m}</span>`;
const num = (v, digits, unit = '') => (v === null || v === undefined ? '—' : `${fixed(v, digits)}${unit}`);

/** The mode, or the switch under way: "ackermann → lateral". */
function modeHtml(s) { return s.switching ? `${pill(s.switching.from)} → ${pill(s.switching.to)}` : pill(s.mode); }

/**
 * Which way a spin turns: the yaw rate's sign, or — on a path without a trajectory, which has none (its spin
 * waypoints all say direction +1) — the sense the four wheels' velocities turn the body about its centre.
 */
function spinSense(s) {
  if (s.omega) return Math.sign(s.omega);
  const corner = [[1, 1], [1, -1], [-1, 1], [-1, -1]]; // FL, FR, RL, RR: signs of the wheel offsets (x, y)
  const turn = s.wheels.reduce((a, w, i) => a + w.speed * (corner[i][0] * Math.sin(w.angle) - corner[i][1] * Math.cos(w.angle)), 0);
  return Math.sign(turn);
}

function phaseHtml(s) {
  const words = s.phase !== 'drive' ? PHASE_WORDS[s.phase]
    : s.mode === 'spin' ? `turning in place, ${spinSense(s) < 0 ? 'clockwise' : 'counter-clockwise'}`
    : s.direction < 0 ? 'reverse' : 'forward';
  return `<span class="phase" data-phase="${s.phase}">${words}</span>`;
}

/** The player's line: mode, phase, speed and acceleration. */
export function nowLine(s) {
  const dwell = s.dwell ? ` (${Math.round(s.dwell.f * 100)} %)` : '';
  return `${modeHtml(s)} ${phaseHtml(s)}${dwell} · ${s.mode === 'spin' ? 'rim speed' : 'v'} = ${num(drivenSpeed(s), 2, ' m/s')}` +
    (s.a === null ? '' : ` · a = ${num(s.a, 2, ' m/s²')}`) + ` · s = ${fixed(s.s, 2)} m`;
}

/** The card: the phase, pose, speed, acceleration and yaw rate, then per wheel angle, rate and speed. */
export function nowCard(s, timeline) {
  const trajectory = timeline.kind === 'trajectory';
  const where = trajectory ? `sample ${s.index + 1} of ${s.count}` : `waypoint ${s.index + 1} of ${s.count}`;
  const speedName = s.mode === 'spin' ? 'rim speed' : 'speed v';
  const rows = s.wheels.map((w, i) => `<tr><th>${wheelName(i)}</th>` +
    `<td class="wheel-angle" data-wheel="${i}" data-angle="${w.angle}">${fixed(w.angle / DEG, 1)}°</td>` +
    `<td class="wheel-rate" data-wheel="${i}" data-rate="${w.rate ?? ''}">${w.rate === null ? '—' : fixed(w.rate / DEG, 0)}</td>` +
    `<td class="wheel-speed" data-wheel="${i}" data-speed="${w.speed}">${fixed(w.speed, 2)}</td></tr>`).join('');
  return `<div class="now-head">${modeHtml(s)} ${phaseHtml(s)}</div>
    <div class="muted">t = ${fixed(s.t, 2)} s · ${where}${trajectory ? '' : ' · no trajectory: the path at v_ref'}</div>
    <table class="kv" id="now-table"><tbody>
    <tr><th>x, y</th><td>${fixed(s.x, 2)}, ${fixed(s.y, 2)} m</td></tr><tr><th>θ</th><td>${fixed(s.theta / DEG, 1)}°</td></tr>
    <tr><th>${speedName}</th><td data-key="v" data-value="${drivenSpeed(s)}">${num(drivenSpeed(s), 2, ' m/s')}</td></tr>
    <tr><th>acceleration</th><td data-key="a" data-value="${s.a ?? ''}">${num(s.a, 2, ' m/s²')}</td></tr>
    ${trajectory ? `<tr><th>yaw rate ω</th><td>${num(s.omega === null ? null : s.omega / DEG, 1, '°/s')}</td></tr>` : `<tr><th>input φ</th><td>${num(s.steer / DEG, 1, '°')}</td></tr>`}
    </tbody></table>
    <table class="kv" id="wheel-table"><thead><tr><th>wheel</th><th>angle φᵢ</th><th>rate [°/s]</th><th>speed [m/s]</th></tr></thead><tbody>${rows}</tbody></table>`;
}
