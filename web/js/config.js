// Constants shared by the page: mode colours (the SVG figures'), and every editable parameter with its unit,
// default (docs/scenario-format.md: robot = paper Table I, planner = Table II + PlannerConfig) and local check.

export const MODES = ['ackermann', 'lateral', 'parallel', 'spin'];
export const MODE_COLORS = { ackermann: '#1f77b4', lateral: '#d62728', parallel: '#2ca02c', spin: '#9467bd' };
export const BASELINE_COLOR = '#7f7f7f';
/**
 * Each mode's cue on the map besides its colour (mode-cues.js draws them, on the path and in the legend): ackermann a
 * plain line, lateral ticks across the path (it moves sideways), parallel two rails (a line with a white core: it
 * translates, the heading held), spin a ring where the robot turns in place.
 */
export const MODE_CUES = { ackermann: 'plain', lateral: 'ticks', parallel: 'rails', spin: 'ring' };
export const DEFAULT_MODES = ['ackermann', 'lateral', 'parallel'];
export const WHEEL_NAMES = ['FL', 'FR', 'RL', 'RR'];
export const DEG = Math.PI / 180;

/** What the robot is doing, in words (a trajectory sample's phase). */
export const PHASE_WORDS = { drive: 'driving', switch: 'switching mode', steer: 'turning wheels' };

/**
 * A field: key (under robot, planner or trajectory), label, unit, default (def; null with defText and placeholder
 * when the default is not a number), kind ('number' | 'integer' | 'select' | 'checkbox'), a local check (min/max,
 * exclusive or not) and a tip. The local checks repeat the documented rules so that a value is refused at once;
 * the module's validateScenario has the last word.
 */
export const ROBOT_FIELDS = [
  { key: 'length', label: 'Body length 2l', unit: 'm', def: 1.0, gt: 0 },
  { key: 'width', label: 'Body width 2w', unit: 'm', def: 0.62, gt: 0 },
  { key: 'wheelbase', label: 'Wheelbase L', unit: 'm', def: 0.68, gt: 0 },
  { key: 'track', label: 'Track W', unit: 'm', def: 0.52, gt: 0 },
  { key: 'max_steer_deg', label: 'Max steer φmax', unit: '°', def: 30, gt: 0, lt: 90 },
  { key: 'max_steer_rate_deg', label: 'Max steer rate φ̇max', unit: '°/s', def: 360, gt: 0 },
  { key: 'v_ref', label: 'Reference speed v_ref', unit: 'm/s', def: 1.0, gt: 0 },
  { key: 'dt', label: 'Step time Δt', unit: 's', def: 0.2, gt: 0 },
  { key: 't_switch', label: 'Mode switch time', unit: 's', def: 0.5, ge: 0, le: 60 },
  { key: 'a_max', label: 'Max acceleration', unit: 'm/s²', def: 2.0, ge: 0.01, le: 50 },
];

export const WEIGHT_FIELDS = [
  { key: 'reverse_penalty', label: 'C_reverse', unit: '/step', def: 2.0, ge: 0, le: 1e4, tip: 'per Δs step driven in Ackermann reverse' },
  { key: 'steer_penalty', label: 'C_steer', unit: '/rad', def: 1.0, ge: 0, le: 1e4, tip: '× |φ| per Δs step (ackermann, lateral)' },
  { key: 'steer_change_penalty', label: 'C_steer-change', unit: '/rad', def: 1.0, ge: 0, le: 1e4, tip: '× |Δφ| per change of input' },
  { key: 'direction_change_penalty', label: 'C_direction-change', unit: '', def: 1.0, ge: 0, le: 1e4, tip: 'per change of driving direction (cusp)' },
];

const INT_MAX = 2147483647;

/**
 * What the planner minimises (planner.objective): its control stands with the motion modes (forms.js, "Minimise:
 * cost | driving time"), not in the Planner panel. Both planners of the page plan with it.
 */
export const OBJECTIVE_FIELD = { key: 'objective', label: 'Minimise', kind: 'objective', options: ['cost', 'time'], def: 'cost',
  tip: 'what both planners minimise: the cost (the paper’s weighted sum, in metres) or the driving time of the path as planned [s]' };

/** The objectives in words: the control's labels, their tooltips, and how the page names each. */
export const OBJECTIVES = {
  cost: { label: 'cost', name: 'cost',
    tip: 'cost: the paper’s weighted sum g(n), in metres — the length plus the penalties for steering, reversing, steer changes, cusps and mode switches' },
  time: { label: 'driving time', name: 'driving time',
    tip: 'driving time: how long the robot takes to drive the path as planned [s], stopping at every cusp, mode switch and change of steering input' },
};

/** The objective a scenario's planner section asks for ('cost' unless it says 'time'). */
export function objectiveOf(planner) { return planner && planner.objective === 'time' ? 'time' : 'cost'; }

/** The planner's settings (docs/scenario-format.md#planner, core/include/quadsteer/search/planner_config.hpp). */
export const PLANNER_FIELDS = [
  OBJECTIVE_FIELD,
  { key: 'heuristic', label: 'Heuristic', kind: 'select', options: ['paper', 'cost', 'admissible'], def: 'paper',
    tip: 'paper: each mode’s shortest curve length (the paper’s h) · cost: the same curves priced by the cost model · admissible: a lower bound, searched with w = 1 (plain A*: a reference optimum)' },
  { key: 'heuristic_weight', label: 'Heuristic weight w', unit: '', def: 1.5, ge: 1, tip: 'f = g + w·h (weighted A*); the admissible heuristic always uses 1' },
  { key: 'heuristic_weight_max', label: 'Max weight', unit: '', def: 3.0, ge: 1, tip: 'while a search has found no path its weight rises: halfway to this at 10 % of max expansions, to this at 25 %' },
  { key: 'mode_selection', label: 'Mode selection', kind: 'select', options: ['all', 'heuristic'], def: 'all',
    tip: 'all: offer a switch to every other mode at every node · heuristic: only the switches the paper’s rule finds useful' },
  { key: 'single_mode_search', label: 'Single-mode search', kind: 'checkbox', def: true,
    tip: 'also search the start mode alone and keep its path when cheaper: the plan is then never costlier than that mode alone' },
  { key: 'xy_resolution', label: 'Cell size', unit: 'm', def: 0.1, gt: 0, tip: 'closed-set cell size, and the 2-D heuristic’s grid' },
  { key: 'theta_bins', label: 'Heading bins', unit: '', def: 72, kind: 'integer', ge: 8, le: 3600, tip: 'closed-set heading bins over 360°' },
  { key: 'steer_samples', label: 'Steer samples', unit: '', def: 5, kind: 'integer', ge: 1, le: 101, tip: 'steer angles from −φmax to φmax (ackermann, lateral); odd counts include straight' },
  { key: 'parallel_directions', label: 'Parallel directions', unit: '', def: 16, kind: 'integer', ge: 4, le: 360, tip: 'travel directions over the full circle (parallel)' },
  { key: 'spin_step_deg', label: 'Spin step', unit: '°', def: 5.0, gt: 0, le: 90, tip: 'heading change of one spin step' },
  { key: 'analytic_expansion_distance', label: 'Connect within', unit: 'm', def: 5.0, ge: 0, tip: 'try the analytic connection to the goal from every node this close' },
  { key: 'analytic_expansion_ratio', label: 'Connect ratio', unit: '', def: 3.5, gt: 0, tip: 'farther out, try it every ⌈h/ratio⌉ expansions' },
  { key: 'connection_curves', label: 'Connection curves', unit: '', def: 1, kind: 'integer', ge: 1, le: 4, tip: 'cheapest Reeds–Shepp words tried per mode in a connection (1–4)' },
  { key: 'improvement_ratio', label: 'Improvement ratio', unit: '', def: 2.0, ge: 0, tip: 'after its first path at E expansions a search expands at most max(ratio·E, min) more nodes looking for a cheaper one; 0 and 0: stop at the first path' },
  { key: 'improvement_min_expansions', label: 'Improvement min.', unit: 'nodes', def: 0, kind: 'integer', ge: 0, le: INT_MAX, tip: 'the improvement budget is at least this many expansions' },
  { key: 'max_gap', label: 'Max. proven gap', unit: '', def: 0, ge: 0, le: 1, tip: 'stop as soon as the path is proved within this fraction of the best possible ((cost − lower bound) / cost); 0: never stop for it' },
  { key: 'refine', label: 'Refine the path', kind: 'checkbox', def: true,
    tip: 'after the search, re-connect stretches of a multi-modal path with each mode’s cheapest curve where that is cheaper and free: switches and cusps move to where they cost least' },
  { key: 'refine_reach', label: 'Refine reach', unit: 'm', def: 6.0, ge: 0, le: 100, tip: 'the most path travel one refining curve replaces' },
  { key: 'clearance', label: 'Clearance', unit: 'm', def: 0, ge: 0, le: 1,
    tip: 'plan with the footprint grown by this on every side, so the path keeps that clearance from every obstacle and the map border (0: it may touch); where no path keeps it, the plan is made with the true footprint. A robot that drives the plan (Track) needs a few centimetres' },
  { key: 'max_expansions', label: 'Max expansions', unit: '', def: 200000, kind: 'integer', ge: 1, le: INT_MAX, tip: 'budget of each search: expanded nodes' },
  { key: 'time_limit_ms', label: 'Time limit', unit: 'ms', def: 5000, gt: 0, tip: 'budget of the whole plan (all its searches): wall-clock time' },
  { key: 'trace_limit', label: 'Trace limit', unit: 'nodes', def: 20000, kind: 'integer', ge: 0, le: INT_MAX, tip: 'most expanded nodes recorded for the search tree view' },
];

/**
 * The trajectory back-end (the scenario's "trajectory" section): how the path is smoothed and timed into the motion
 * the page animates. v_max has no number for a default: left empty, it is the robot's v_ref (placeholder).
 */
export const TRAJECTORY_FIELDS = [
  { key: 'enabled', label: 'Compute trajectory', kind: 'checkbox', def: true,
    tip: 'time the path within the limits below (off: no trajectory; the page then drives the path at v_ref with a fixed switch pause)' },
  { key: 'smooth', label: 'Smooth', kind: 'checkbox', def: true,
    tip: 'smooth each segment in its own mode (off: drive the raw path, stopping to turn the wheels at every steer step)' },
  { key: 'v_max', label: 'Max speed v_max', unit: 'm/s', def: null, defText: 'v_ref', placeholder: 'v_ref', ge: 0.01, le: 30,
    tip: 'speed limit of the trajectory (in spin: of the wheels’ rim); empty: the robot’s v_ref' },
  { key: 'sample_period', label: 'Sample period', unit: 's', def: 0.05, ge: 0.001, le: 10,
    tip: 'a sample every this many seconds, and at every phase boundary (start and end of every dwell and segment)' },
  { key: 'smoothing_length', label: 'Smoothing length', unit: 'm', def: 0.25, ge: 0.01, le: 10,
    tip: 'ℓ: the smoother flattens waves shorter than about 2π·ℓ (larger: smoother, farther from the raw path)' },
  { key: 'knot_spacing', label: 'Knot spacing', unit: 'm', def: 0.1, ge: 0.01, le: 1,
    tip: 'h: the smoother’s points, and the smoothed curve’s knots, every this many metres' },
  { key: 'free_clearance', label: 'Free clearance', unit: 'm', def: 0.5, ge: 0.01, le: 10,
    tip: 'where the raw footprint keeps this clearance the smoothed path may leave it freely; closer to obstacles it is held nearer, as (free_clearance / clearance)²' },
];

/** The goal region (goal.tolerance); "any heading" is goal.theta = null. */
export const GOAL_TOLERANCE_FIELDS = [
  { key: 'xy', label: 'Position tolerance', unit: 'm', def: 0, ge: 0, tip: 'the path may end this far from the goal position (0: exactly there)' },
  { key: 'theta_deg', label: 'Heading tolerance', unit: '°', def: 0, ge: 0, le: 180, tip: 'and within ± this of the goal heading (0: exactly)' },
];

/**
 * Every code a plan's result can carry, in a few words (docs/result-format.md: `reason`, `stopped_by`,
 * `produced_by`; packages/quadsteer/index.d.ts FailureReason, StopCause, PathSource): for the tables, the status
 * line and the map's title, where a sentence (failureMessage) does not fit. Users never see the codes themselves.
 */
const REASON_LABELS = {
  // reason (FailureReason, and 'none' on success)
  none: 'path found',
  start_in_collision: 'start blocked',
  goal_in_collision: 'goal blocked',
  out_of_map: 'outside the map',
  no_path: 'no path exists',
  budget_exhausted: 'no path within the budget',
  invalid_path: 'path failed its check',
  cancelled: 'stopped by cancel', // also a StopCause: the request's cancel check (the page's Cancel, a superseded plan)
  // stopped_by (StopCause; its 'none' is stopWords' to say: it depends on converged)
  improvement: 'improvement budget',
  gap: 'proof of the gap',
  expansions: 'expansion budget',
  time: 'time limit',
  // produced_by (PathSource)
  search: 'multi-modal search',
  single_mode: 'single-mode search',
};

/**
 * A result's code in words: reasonLabel('goal_in_collision') → 'goal blocked'. Covers every reason, stop cause
 * and path source the module returns; an unknown code (a newer module) is shown with spaces, never as snake_case.
 */
export function reasonLabel(code) {
  return REASON_LABELS[code] || String(code ?? '').replace(/_/g, ' ');
}

/**
 * The sentences for each planner failure reason (docs/planner.md#failure); see failureMessage(), which adds what
 * can be done about it (which modes to enable, when some are off).
 */
export const FAILURE_MESSAGES = {
  start_in_collision: 'The start pose collides with an obstacle: move the start or erase the obstacle under the robot. Nothing was searched.',
  goal_in_collision: 'The goal pose collides with an obstacle: move the goal or erase the obstacle under it. Nothing was searched.',
  out_of_map: 'The robot’s footprint at the start or the goal leaves the map: move it away from the border. Nothing was searched.',
  no_path: 'No path exists: every reachable pose was searched. Open a gap.',
  budget_exhausted: 'No path found within the search budget: max expansions (for each search) or the time limit (for the whole plan, all its searches together) ran out first. Raise them under Planner.',
  invalid_path: 'The planner rejected the path it found (its own check failed: a defect of the planner, not of your scenario). Export the scenario and report it.',
  cancelled: 'Planning was cancelled before it found a path. Press Re-plan to plan again.',
};

/** The failures found before any search ran (the result has no `searches`, 0 expansions). */
export const REFUSED_BEFORE_SEARCH = ['start_in_collision', 'goal_in_collision', 'out_of_map'];

/**
 * Did any search run for this result? Not when the start or the goal was refused first (no `searches`), nor when
 * the searches expanded nothing (no_path at 0 expansions: the obstacles close every way from the start to the goal,
 * which the 2-D heuristic sees before the first expansion).
 */
export function searched(result) {
  return !!(result && result.searches && !REFUSED_BEFORE_SEARCH.includes(result.reason) && result.metrics && result.metrics.expansions > 0);
}

/** Words for a search's stopped_by (docs/result-format.md#metrics); none: it ran out of nodes worth expanding. */
export function stopWords(stoppedBy, converged) {
  if (stoppedBy === 'none') return converged ? 'no cheaper path left' : 'search complete';
  return reasonLabel(stoppedBy);
}

/** 12345 → "12,345" (toLocaleString would load ICU's data on first use: 100 ms). */
export function thousands(v) { return String(v).replace(/\B(?=(\d{3})+(?!\d))/g, ','); }

/**
 * v with `digits` decimals, never "-0" or "-0.0": a value that rounds to zero is shown without a sign (a wheel that
 * stopped steering at −0.0004 rad/s reads "0", not "-0").
 */
export function fixed(v, digits) {
  const t = v.toFixed(digits);
  return /^-0(\.0*)?$/.test(t) ? t.slice(1) : t;
}

/** "a", "a or b", "a, b or c". */
const orList = (items) => (items.length < 2 ? items.join('') : `${items.slice(0, -1).join(', ')} or ${items.at(-1)}`);

/**
 * What enabling modes could do for a failed plan: " Or enable a mode that is off: spin." — only when some mode is
 * off, naming those; nothing for the Hybrid A* baseline (its result's modes are fewer than the planner section's:
 * it drives Ackermann alone by definition).
 */
function modeAdvice(result, planner) {
  const enabled = planner.modes || DEFAULT_MODES;
  const used = result.modes || enabled;
  if (used.length < enabled.length && used.every((m) => enabled.includes(m))) return '';
  const off = MODES.filter((m) => !used.includes(m));
  return off.length ? ` Or enable ${off.length === 1 ? 'the mode that is off' : 'a mode that is off'}: ${orList(off)}.` : '';
}

/**
 * The message for a failed plan: FAILURE_MESSAGES, made precise where the result says more — which budget ran
 * out (per search) for budget_exhausted, the planner's own words for invalid_path, a no_path found before any
 * expansion — and, for no_path and budget_exhausted, which modes that are off might help. planner: the scenario's
 * planner section (for the budgets and modes in force).
 */
export function failureMessage(result, planner = {}) {
  const reason = result.reason;
  if (reason === 'invalid_path') return FAILURE_MESSAGES.invalid_path + (result.message ? ` The check says: ${result.message}` : '');
  const advice = reason === 'no_path' || reason === 'budget_exhausted' ? modeAdvice(result, planner) : '';
  if (reason === 'no_path' && !searched(result))
    return 'No path exists: the obstacles close every way from the start to the goal, which the planner saw before searching any pose. Open a gap.' + advice;
  if (reason !== 'budget_exhausted') return FAILURE_MESSAGES[reason] ? FAILURE_MESSAGES[reason] + advice : `No path: ${reasonLabel(reason)}.`;
  const maxExp = planner.max_expansions ?? 200000, limit = planner.time_limit_ms ?? 5000;
  const name = ([key, s]) => (key === 'main' && !(s.modes && s.modes.length === 1) ? 'the multi-modal search' : `the ${(s.modes || ['start mode'])[0]}-only search`);
  if (result.metrics && result.metrics.stopped_by === 'time')
    return `No path found within the time limit: the plan’s ${thousands(limit)} ms (Time limit under Planner, shared by its searches) ran out first. Raise it.` + advice;
  const spent = Object.entries(result.searches || {}).filter(([, s]) => s.stopped_by === 'expansions').map(name);
  return `No path found within the expansion budget: each search may expand ${thousands(maxExp)} nodes (Max expansions under Planner)` +
    (spent.length ? `; ${spent.join(' and ')} ${spent.length > 1 ? 'both reached it' : 'reached it'}` : '') + '. Raise it.' + advice;
}

/** Local check of one field value; returns an error message or ''. */
export function checkField(field, raw) {
  if (field.kind === 'checkbox') return '';
  if (field.kind === 'select') return field.options.includes(raw) ? '' : `must be one of ${field.options.join(', ')}`;
  const text = String(raw).trim();
  if (text === '') return '';
  const v = Number(text);
  if (!Number.isFinite(v)) return 'must be a number';
  if (field.kind === 'integer' && !Number.isInteger(v)) return 'must be an integer';
  if (field.gt !== undefined && !(v > field.gt)) return `must be > ${field.gt}`;
  if (field.ge !== undefined && !(v >= field.ge)) return `must be ≥ ${field.ge}`;
  if (field.lt !== undefined && !(v < field.lt)) return `must be < ${field.lt}`;
  if (field.le !== undefined && !(v <= field.le)) return `must be ≤ ${field.le}`;
  return '';
}
