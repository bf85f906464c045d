// Track: the multi-modal plan driven by a simulated 4WIS robot under closed-loop control (docs/web.md, "Track";
// the model, the controllers and the metrics: docs/tracking.md). The worker's `track` op (planner.track,
// docs/js-api.md) returns the run (docs/result-format.md, "tracking"); here it becomes a timeline on the animation's
// clock — its samples interpolated as the planned trajectory's are — for the translucent robot and the faint path on
// the map, an error panel for the plots, and its figures for the Comparison card. The seed is checked here before it
// is sent; the module has the last word.
import { escapeHtml } from './metrics.js';
import { angleDiff, fractionAt, indexAt, lerp, wrapAngle } from './timeline.js';

/** The tracked robot's and path's colour (no mode's, no planner's). */
export const TRACK_COLOR = '#db2777';
/** The tracked path: thin and faint, under the robot, over the planned trajectory. */
export const TRACKED_PATH_STYLE = { color: TRACK_COLOR, width: 1.6, alpha: 0.6, markers: false };
/** The error panel's lines. */
export const ERROR_COLORS = { lateral: TRACK_COLOR, longitudinal: '#0e7490' };

/** The disturbance presets, as `quadsteer track --noise` names them. */
export const NOISE_LEVELS = ['none', 'default', 'high'];
/** The largest seed the module takes: every whole number up to 2^53 is one JavaScript holds exactly. */
export const MAX_SEED = 2 ** 53;

/** A seed as typed: {ok: true, value} for a whole number 0 … 2^53, else {ok: false, message}. */
export function checkSeed(text) {
  const t = String(text ?? '').trim();
  const wanted = `a whole number from 0 to ${MAX_SEED} (2^53)`;
  if (t === '') return { ok: false, message: `Seed: must be ${wanted}; the field is empty` };
  if (!/^\d+$/.test(t)) return { ok: false, message: `Seed: must be ${wanted}, got “${t.length > 24 ? t.slice(0, 21) + '…' : t}”` };
  const value = Number(t);
  if (value > MAX_SEED) return { ok: false, message: `Seed: must be ${wanted}, got ${t}` };
  return { ok: true, value };
}

/**
 * A tracking run as a timeline: duration (its last sample's t, when the robot came to rest or settle_time ran out),
 * and sampleAt(t): the true pose, the wheels as they point (no speeds: the run records none) and the errors, each
 * linear between the two neighbouring samples (angles the short way).
 */
export function trackedTimeline(run) {
  const samples = run.samples;
  const n = samples.length;
  const times = Float64Array.from(samples, (s) => s.t);
  function sampleAt(t) {
    const k = indexAt(times, t);
    const A = samples[k], B = samples[Math.min(k + 1, n - 1)];
    const f = fractionAt(times, k, t);
    return {
      t, x: lerp(A.x, B.x, f), y: lerp(A.y, B.y, f), theta: A.theta + angleDiff(A.theta, B.theta) * f, mode: A.mode,
      lateral: lerp(A.lateral_error, B.lateral_error, f), longitudinal: lerp(A.longitudinal_error, B.longitudinal_error, f),
      heading: lerp(A.heading_error, B.heading_error, f),
      wheels: A.wheels_actual.map((a, i) => ({ angle: wrapAngle(a + angleDiff(a, B.wheels_actual[i]) * f), speed: 0 })),
      index: k,
    };
  }
  return { duration: n ? times[n - 1] : 0, times, samples, metrics: run.metrics, options: run.options, sampleAt };
}

/** The plots' panel of a tracked run: its lateral and longitudinal error against time [cm]. */
export function errorPanel(tracked) {
  const t = Array.from(tracked.times);
  const line = (key) => ({ t, v: tracked.samples.map((s) => s[`${key}_error`] * 100), color: ERROR_COLORS[key], width: 1.5 });
  return {
    key: 'tracking', label: 'error [cm]', lines: [line('lateral'), line('longitudinal')], minSpan: 1,
    legend: [{ text: 'tracked robot: lateral', color: ERROR_COLORS.lateral }, { text: 'longitudinal error [cm]', color: ERROR_COLORS.longitudinal }],
  };
}

const cm = (m) => (m * 100).toFixed(1);
const DEG_PER_RAD = 180 / Math.PI;

/** What the run's result says in words: success, a collision, a robot that did not settle or missed the goal. */
function verdict(m, options) {
  if (m.collision) return { kind: 'collision', text: `✗ collision at ${m.collision_time.toFixed(2)} s`, title: 'the tracked footprint touched an obstacle or the map border' };
  if (!m.settled) return { kind: 'unsettled', text: '✗ did not come to rest', title: `not at rest ${options.settle_time} s after the planned end` };
  if (!m.success) return { kind: 'missed', text: `✗ missed the goal by ${cm(m.goal_position_error)} cm`, title: `the goal tolerance is ${cm(options.goal_tolerance)} cm` };
  return { kind: 'success', text: '✓ success', title: `no collision, at rest within ${cm(options.goal_tolerance)} cm of the goal` };
}

/**
 * The Tracking table of the Comparison card. view: null (Track off: the table is emptied and hidden) or
 * {state: 'pending' | 'done' | 'none' | 'error', run?, planned?: the tracked plan's trajectory metrics, noise, seed,
 * message?}. Every number cell carries its exact value in data-value (metres, seconds, radians).
 */
export function renderTracking(table, view) {
  if (!view) { table.innerHTML = ''; table.hidden = true; return; }
  table.hidden = false;
  const caption = `<caption>Tracking <span class="muted">— the multi-modal plan driven by a simulated robot, noise ` +
    `${escapeHtml(view.noise)}, seed ${escapeHtml(String(view.seed))}</span></caption>`;
  if (view.state !== 'done') {
    const words = view.state === 'pending' ? 'tracking…' : view.state === 'none' ? 'no path to track' : view.message || 'tracking failed';
    table.innerHTML = `${caption}<tbody><tr data-state="${view.state}"><td class="${view.state === 'error' ? 'fail' : 'muted'}">${escapeHtml(words)}</td></tr></tbody>`;
    return;
  }
  const m = view.run.metrics, o = m.overall;
  const cell = (key, scale, digits) => `<td data-key="${key}" data-value="${o[key]}">${(o[key] * scale).toFixed(digits)}</td>`;
  const errorRow = (name, key, unit, scale, digits) => `<tr><th scope="row">${name} <span class="muted">[${unit}]</span></th>` +
    cell(`mean_${key}`, scale, digits) + cell(`max_${key}`, scale, digits) + '</tr>';
  const wide = (name, key, value, html, title) => `<tr><th scope="row">${name}</th>` +
    `<td colspan="2" class="wide" data-key="${key}" data-value="${value}" title="${escapeHtml(title)}">${html}</td></tr>`;
  const planned = view.planned;
  const v = verdict(m, view.run.options);
  table.innerHTML = caption +
    '<colgroup><col style="width:34%"><col style="width:33%"><col style="width:33%"></colgroup>' +
    '<thead><tr><th title="against the planned trajectory at the same instant, in its frame of travel">Error</th>' +
    '<th title="mean of the absolute error over every control step">mean</th><th title="largest absolute error">max</th></tr></thead><tbody>' +
    errorRow('Lateral', 'lateral', 'cm', 100, 1) +
    errorRow('Longitudinal', 'longitudinal', 'cm', 100, 1) +
    errorRow('Heading', 'heading', '°', DEG_PER_RAD, 2) +
    wide('Goal error', 'goal_position_error', m.goal_position_error,
      `${cm(m.goal_position_error)} cm <span class="muted">and ${(m.goal_heading_error * DEG_PER_RAD).toFixed(2)}°</span>`,
      'where the robot stopped, from the trajectory\'s end: position and heading') +
    wide('Completed', 'completion_time', m.completion_time,
      `${m.completion_time.toFixed(2)} s <span class="muted">for ${m.planned_time.toFixed(2)} s planned</span>`,
      'when the robot came to rest at the end, against the trajectory\'s execution time') +
    wide('Clearance', 'min_clearance', m.min_clearance,
      `${m.min_clearance.toFixed(3)} m <span class="muted">${planned ? `for ${planned.min_clearance.toFixed(3)} m planned` : ''}</span>`,
      `the tracked footprint's least distance to an obstacle or the map border, at t = ${m.min_clearance_time.toFixed(2)} s`) +
    `<tr data-result="${v.kind}"><th scope="row">Result</th><td colspan="2" class="wide verdict ${v.kind}" data-key="success" data-value="${m.success}" title="${escapeHtml(v.title)}">${escapeHtml(v.text)}</td></tr>` +
    '</tbody>';
}
