// Constants shared by the page: mode colours (the SVG figures'), and every editable parameter with its unit,
// default (docs/scenario-format.md: robot = paper Table I, planner = Table II + PlannerConfig) and local check.

export const MODES = ['ackermann', 'lateral', 'parallel', 'spin'];
export const MODE_COLORS = { ackermann: '#1f77b4', lateral: '#d62728', parallel: '#2ca02c', spin: '#9467bd' };
export const BASELINE_COLOR = '#7f7f7f';
export const DEFAULT_MODES = ['ackermann', 'lateral', 'parallel'];
export const WHEEL_NAMES = ['FL', 'FR', 'RL', 'RR'];
export const DEG = Math.PI / 180;

/**
 * A field: key (under robot or planner), label, unit, default, kind ('number' | 'integer' | 'select'),
 * a local check (min/max, exclusive or not) and a tip. The local checks repeat the documented rules so that
 * a value is refused at once; the module's validateScenario has the last word.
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
  { key: 't_switch', label: 'Mode switch time', unit: 's', def: 0.5, ge: 0 },
  { key: 'a_max', label: 'Max acceleration', unit: 'm/s²', def: 2.0, gt: 0 },
];

export const WEIGHT_FIELDS = [
  { key: 'reverse_penalty', label: 'C_reverse', unit: '/step', def: 2.0, ge: 0, tip: 'per Δs step driven in Ackermann reverse' },
  { key: 'steer_penalty', label: 'C_steer', unit: '/rad', def: 1.0, ge: 0, tip: '× |φ| per Δs step (ackermann, lateral)' },
  { key: 'steer_change_penalty', label: 'C_steer-change', unit: '/rad', def: 1.0, ge: 0, tip: '× |Δφ| per change of input' },
  { key: 'direction_change_penalty', label: 'C_direction-change', unit: '', def: 1.0, ge: 0, tip: 'per change of driving direction (cusp)' },
  { key: 'heuristic_weight', label: 'Heuristic weight w', unit: '', def: 2.0, ge: 1, tip: 'f = g + w·h (weighted A*)' },
];

export const PLANNER_FIELDS = [
  { key: 'heuristic', label: 'Heuristic', kind: 'select', options: ['paper', 'admissible'], def: 'paper' },
  { key: 'mode_selection', label: 'Mode selection', kind: 'select', options: ['heuristic', 'all'], def: 'heuristic' },
  { key: 'xy_resolution', label: 'Cell size (closed set)', unit: 'm', def: 0.1, gt: 0 },
  { key: 'theta_bins', label: 'Heading bins', unit: '', def: 72, kind: 'integer', ge: 8, le: 3600 },
  { key: 'steer_samples', label: 'Steer samples', unit: '', def: 5, kind: 'integer', ge: 1, le: 101 },
  { key: 'parallel_directions', label: 'Parallel directions', unit: '', def: 16, kind: 'integer', ge: 4, le: 360 },
  { key: 'parallel_heading_tolerance_deg', label: 'Parallel heading tol.', unit: '°', def: 1.0, ge: 0, lt: 180 },
  { key: 'spin_step_deg', label: 'Spin step', unit: '°', def: 5.0, gt: 0, le: 90 },
  { key: 'analytic_expansion_distance', label: 'Connect within', unit: 'm', def: 5.0, ge: 0 },
  { key: 'analytic_expansion_ratio', label: 'Connect ratio', unit: '', def: 3.5, gt: 0 },
  { key: 'max_expansions', label: 'Max expansions', unit: '', def: 200000, kind: 'integer', ge: 1, le: 2147483647 },
  { key: 'time_limit_ms', label: 'Time limit', unit: 'ms', def: 5000, gt: 0 },
  { key: 'trace_limit', label: 'Trace limit', unit: 'nodes', def: 20000, kind: 'integer', ge: 0, le: 2147483647 },
];

/** The messages shown for each planner failure reason (docs/planner.md#failure). */
export const FAILURE_MESSAGES = {
  start_in_collision: 'The start pose collides with an obstacle: move the start or erase the obstacle under the robot.',
  goal_in_collision: 'The goal pose collides with an obstacle: move the goal or erase the obstacle under it.',
  out_of_map: 'The robot’s footprint at the start or the goal leaves the map: move it away from the border.',
  no_path: 'No path exists: every reachable pose was searched. Open a gap, or enable more modes.',
  budget_exhausted: 'Search budget exhausted (max expansions or time limit) before a path was found. Raise the budget under Planner, or enable more modes.',
};

/** Local check of one field value; returns an error message or ''. */
export function checkField(field, raw) {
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
