// The comparison card: the table shaped like the paper's Table III (one row per planner — Hybrid A* baseline
// and the multi-modal planner — columns length, cost, switches, reversals, expansions, time), the cost split
// into its terms (metrics.cost_terms, numbers and a stacked bar on a common scale), and what each search did
// (first path → final path, what stopped it, which search produced the path), and each plan's trajectory (how long
// the smoothed motion and the raw path take to drive, the steering rate used against its limit, the clearance).
// Beside Table III, both planners' cost and driving times (as planned, smoothed) under the objective
// (planner.objective: cost or driving time), which is the results' own (metrics.objective): its column underlined,
// the planner that wins under it marked; the search's figures are in the objective's units.
// docs/result-format.md#metrics.
import { OBJECTIVES, failureMessage, objectiveOf, reasonLabel, searched, stopWords, thousands } from './config.js';

/** Milliseconds: one decimal below 100 ms, whole above (keeps the column narrow), thousands separated. */
const ms = (v) => (v < 100 ? v.toFixed(1) : thousands(v.toFixed(0)));

const COLUMNS = [
  ['length', 'Length<br>[m]', (v) => v.toFixed(2), 'total arc length of the path'],
  ['cost', 'Cost', (v) => v.toFixed(2), 'the extended g(n) evaluated on the path, switches included'],
  ['switches', 'Sw.', String, 'mode switches'],
  ['reversals', 'Rev.', String, 'changes of driving direction (cusps)'],
  ['expansions', 'Expan&shy;sions', thousands, 'nodes expanded by the plan (all its searches)'],
  ['time_ms', 'Time<br>[ms]', ms, 'the planner’s own time for this plan'],
];

/**
 * The cost terms in the order of metrics.cost_terms' documentation, with their colours in the stacked bar, the
 * paper's term of g(n) ("Cost and Heuristic Functions") and what a sentence calls them (cost-breakdown.js).
 */
export const COST_TERMS = [
  { key: 'length', head: 'Length', tip: 'length: 1 per metre driven', color: '#a3adbd', name: 'Length', formula: 'Σ Δs', noun: 'length' },
  { key: 'reverse', head: 'Rev.', tip: 'reverse: C_reverse per step driven in Ackermann reverse', color: '#f28e2b',
    name: 'Reverse', formula: 'C_reverse·𝟙[d = −1]', noun: 'reversing' },
  { key: 'steer', head: 'Steer', tip: 'steer: C_steer × |φ| per step', color: '#76b7b2', name: 'Steer', formula: 'C_steer·|φ|', noun: 'steering' },
  { key: 'steer_change', head: 'Steer Δ', tip: 'steer change: C_steer-change × |Δφ| per change of input', color: '#3f8f8a',
    name: 'Steer change', formula: 'C_steer-change·|Δφ|', noun: 'steer changes' },
  { key: 'direction_change', head: 'Dir. Δ', tip: 'direction change: C_direction-change per cusp', color: '#ff9da7',
    name: 'Direction change', formula: 'C_direction-change·𝟙[d ≠ d_prev]', noun: 'direction changes' },
  { key: 'switch', head: 'Switch', tip: 'switch: C_switch per mode switch', color: '#edc948',
    name: 'Mode switch', formula: 'C_switch·𝟙[m ≠ m_prev]', noun: 'mode switches' },
];

/**
 * The terms rounded to `digits` decimals so that they add up to the cost rounded the same way (largest
 * remainder), as the table shows them: the shown terms visibly sum to the shown cost. The length term, which
 * Table III shows too (as the path's length), takes a rounding unit only when no other term can. Integers in
 * units of 10^-digits; null when the terms do not add up to the cost (then plain rounding is shown).
 */
export function roundedTerms(terms, cost, digits = 2) {
  const q = 10 ** digits;
  const raw = COST_TERMS.map(({ key }) => Math.max(0, (terms && terms[key]) || 0) * q);
  const out = raw.map((v) => Math.floor(v + 1e-9));
  let rest = Math.round(Number(cost.toFixed(digits)) * q) - out.reduce((a, b) => a + b, 0); // the shown cost
  if (rest < 0 || rest > raw.length) return null;
  const length = COST_TERMS.findIndex((t) => t.key === 'length');
  // the length as Table III rounds it, when that is at most one unit off
  if (Math.round(raw[length]) > out[length] && rest > 0) { out[length]++; rest--; }
  const order = raw.map((v, i) => [v - Math.floor(v + 1e-9), i]).filter(([, i]) => i !== length && raw[i] > 0)
    .sort((a, b) => b[0] - a[0] || a[1] - b[1]);
  for (const [, i] of order) { if (rest <= 0) break; out[i]++; rest--; }
  if (rest > 0) out[length] += rest;
  return out;
}

const column = (key) => COLUMNS.find(([k]) => k === key);

/** The metric an objective minimises: cost → metrics.cost, time → metrics.drive_time. */
export const objectiveKey = (objective) => (objective === 'time' ? 'drive_time' : 'cost');

/**
 * The objective of the rows' results: the one their metrics name when every answered row names the same, else
 * (nothing answered yet, or one row still shows an answer to an earlier request) the scenario's. mixed: the
 * answered rows disagree — then no winner is named.
 */
export function rowsObjective(rows, planner = {}) {
  const named = [...new Set(rows.filter((r) => r.state === 'done' && r.result && r.result.metrics && r.result.metrics.objective)
    .map((r) => r.result.metrics.objective))];
  return { objective: named.length === 1 ? named[0] : objectiveOf(planner), mixed: named.length > 1 };
}

/** hundredths, as shown: values compared by what the page shows, never by digits it hides */
const hundredths = (v) => Math.round(Number(v.toFixed(2)) * 100);

/**
 * Which planner wins under the objective: {winner: key | 'tie' | null, only}. Both solved: the smaller objective
 * value as shown (hundredths); one solved: it, only; none: null.
 */
export function winnerOf(rows, objective) {
  const solved = rows.filter((r) => r.state === 'done' && r.result && r.result.success);
  const answered = rows.every((r) => r.state === 'done' && r.result);
  if (!answered) return { winner: null, only: false };
  if (solved.length === 1) return { winner: solved[0].key, only: true };
  if (solved.length !== 2) return { winner: null, only: false };
  const k = objectiveKey(objective);
  const [a, b] = solved.map((r) => hundredths(r.result.metrics[k]));
  return { winner: a === b ? 'tie' : solved[a < b ? 0 : 1].key, only: false };
}

/** rows: [{label, key, state: 'pending'|'done'|'error'|'cancelled'|'invalid', result, error}] */
export function renderMetrics(table, rows, caption = '', planner = {}) {
  const head = `<thead><tr><th>Planner</th>${COLUMNS.map(([k, h, , tip]) => `<th data-key="${k}" title="${tip}">${h}</th>`).join('')}</tr></thead>`;
  const body = rows.map((r) => {
    let cells;
    if (r.state === 'pending') cells = `<td colspan="${COLUMNS.length}" class="muted">planning…</td>`;
    else if (r.state === 'error' || r.state === 'cancelled' || r.state === 'invalid') cells = `<td colspan="${COLUMNS.length}" class="fail">${escapeHtml(r.error || r.state)}</td>`;
    else if (!r.result) cells = `<td colspan="${COLUMNS.length}" class="muted">—</td>`;
    else if (!r.result.success) {
      const m = r.result.metrics;
      cells = `<td colspan="4" class="fail" data-reason="${r.result.reason}" title="${escapeHtml(failureMessage(r.result, planner))}">${escapeHtml(reasonLabel(r.result.reason))}</td>` +
        `<td data-key="expansions">${column('expansions')[2](m.expansions)}</td><td data-key="time_ms">${column('time_ms')[2](m.time_ms)}</td>`;
    } else {
      const m = r.result.metrics;
      cells = COLUMNS.map(([k, , f]) => `<td data-key="${k}" data-value="${m[k]}">${f(m[k])}</td>`).join('');
    }
    return `<tr data-planner="${r.key}" data-state="${r.state}" data-success="${r.result ? r.result.success : ''}"><th scope="row"><span class="row-swatch ${r.key}"></span>${r.label}</th>${cells}</tr>`;
  }).join('');
  const cols = '<colgroup><col style="width:27%"><col style="width:13%"><col style="width:13%"><col style="width:8%"><col style="width:8%"><col style="width:17%"><col style="width:14%"></colgroup>';
  table.innerHTML = (caption ? `<caption>${escapeHtml(caption)}</caption>` : '') + cols + head + `<tbody>${body}</tbody>`;
  // the better length and cost in bold, as in the paper's table
  const done = rows.filter((r) => r.state === 'done' && r.result && r.result.success);
  if (done.length === 2) for (const k of ['length', 'cost']) {
    const [a, b] = done.map((r) => r.result.metrics[k]);
    if (a !== b) table.querySelector(`tr[data-planner="${done[a < b ? 0 : 1].key}"] td[data-key="${k}"]`).classList.add('best');
  }
}

/** The columns of the cost-and-driving-time table: key, heading, tooltip, the value of a solved result. */
const OBJECTIVE_COLUMNS = [
  ['cost', 'Cost', 'the cost: the paper’s weighted sum g(n), in metres — length plus the steering, reversing, steer-change, cusp and switch penalties (metrics.cost)',
    (r) => r.metrics.cost],
  ['drive_time', 'Drive [s] <br><span class="sub-head">as planned</span>',
    'driving time as planned: how long the robot takes to drive the path as the planner made it, within its limits, stopping at every cusp, mode switch and change of steering input (metrics.drive_time) — what “driving time” minimises',
    (r) => r.metrics.drive_time],
  ['execution_time', 'Smoothed [s] <br><span class="sub-head">trajectory</span>',
    'driving time of the smoothed trajectory, dwells included: what the robot drives here, in the animation (trajectory.metrics.execution_time) — at most the time as planned',
    (r) => (r.trajectory ? r.trajectory.metrics.execution_time : NaN)],
];

/**
 * Both planners' cost and driving times side by side — the cost, the driving time as planned (what the time
 * objective minimises) and the smoothed trajectory's — under the objective the results were planned for: its
 * column underlined (class objective), the winner's row marked "wins" (objective values compared as shown), the
 * better value of each column in bold. The caption says what both planners minimise.
 */
export function renderObjective(table, rows, planner = {}) {
  const { objective, mixed } = rowsObjective(rows, planner);
  const minimised = objectiveKey(objective);
  const { winner, only } = mixed ? { winner: null, only: false } : winnerOf(rows, objective);
  const head = `<thead><tr><th>Planner</th>${OBJECTIVE_COLUMNS.map(([k, h, tip]) => (k === minimised
    ? `<th data-key="${k}" class="objective" title="minimised by both planners — ${tip}">${h}</th>` : `<th data-key="${k}" title="${tip}">${h}</th>`)).join('')}</tr></thead>`;
  const body = rows.map((r) => {
    const name = `<th scope="row"><span class="row-swatch ${r.key}"></span>${r.label}` +
      (winner === r.key ? ` <span class="wins" title="${only ? 'the only planner that found a path' : `the ${objective === 'time' ? 'faster path to drive as planned' : 'cheaper path'}: the one that wins when both planners minimise ${OBJECTIVES[objective].name}`}">${only ? 'only path' : 'wins'}</span>` : '') + '</th>';
    const res = r.state === 'done' && r.result && r.result.success ? r.result : null;
    if (!res) return `<tr data-planner="${r.key}">${name}<td colspan="${OBJECTIVE_COLUMNS.length}" class="muted">${escapeHtml(noNumbers(r))}</td></tr>`;
    const cells = OBJECTIVE_COLUMNS.map(([k, , , value]) => {
      const v = value(res);
      return Number.isFinite(v) ? `<td data-key="${k}" data-value="${v}">${v.toFixed(2)}</td>`
        : `<td data-key="${k}" class="muted" title="no trajectory (“Compute trajectory” under Trajectory)">—</td>`;
    }).join('');
    return `<tr data-planner="${r.key}" data-wins="${winner === r.key}">${name}${cells}</tr>`;
  }).join('');
  const caption = `<caption>Cost and driving time <span class="muted">— both planners minimise <span class="objective-name">${OBJECTIVES[objective].name}</span>` +
    `${winner === 'tie' ? `; the same ${objective === 'time' ? 'driving time' : 'cost'}` : ''}</span></caption>`;
  const cols = '<colgroup><col style="width:37%"><col style="width:19%"><col style="width:22%"><col style="width:22%"></colgroup>';
  table.innerHTML = caption + cols + head + `<tbody>${body}</tbody>`;
  Object.assign(table.dataset, { objective, winner: winner || '' });
  // the better value of each column in bold
  const done = rows.filter((r) => r.state === 'done' && r.result && r.result.success);
  if (done.length === 2) for (const [k, , , value] of OBJECTIVE_COLUMNS) {
    const [a, b] = done.map((r) => value(r.result));
    if (Number.isFinite(a) && Number.isFinite(b) && a !== b) table.querySelector(`tr[data-planner="${done[a < b ? 0 : 1].key}"] td[data-key="${k}"]`).classList.add('best');
  }
}

/** What a planner's row says when it has no numbers (yet): planning…, an error, a failure. */
function noNumbers(r) {
  if (r.state === 'pending') return 'planning…';
  if (r.state !== 'done' || !r.result) return r.error || '—';
  return reasonLabel(r.result.reason);
}

/**
 * Why no search ran for a failed result (searched() is false): the start or the goal was refused first, or the
 * obstacles close every way to the goal (no_path at 0 expansions).
 */
export function notSearchedWords(result) {
  switch (result.reason) {
    case 'start_in_collision': return 'No search ran: the start pose collides with an obstacle.';
    case 'goal_in_collision': return 'No search ran: the goal pose collides with an obstacle.';
    case 'out_of_map': return 'No search ran: the footprint leaves the map at the start or the goal.';
    case 'no_path': return 'No search ran: the obstacles close every way from the start to the goal.';
    default: return `No search ran: ${reasonLabel(result.reason)}.`;
  }
}

/**
 * The cost split: per planner a name with a stacked bar (common scale for both planners), and under it the
 * terms in columns ending with "= Cost". The shown terms add up to the shown cost (roundedTerms). weights: per term
 * the weight in force, for its heading's tooltip (cost-breakdown.js termWeights).
 */
export function renderCostSplit(table, rows, weights = {}) {
  const ok = (r) => r.state === 'done' && r.result && r.result.success && r.result.metrics.cost_terms;
  const scale = Math.max(0, ...rows.filter(ok).map((r) => r.result.metrics.cost));
  const n = COST_TERMS.length + 1;
  const head = `<thead><tr>${COST_TERMS.map((t) =>
    `<th data-term="${t.key}" title="${escapeHtml(weights[t.key] ? `${t.tip}; ${weights[t.key]}` : t.tip)}" style="border-bottom-color:${t.color}">${t.head}</th>`).join('')}` +
    '<th data-key="cost" title="the cost: the sum of the terms">= Cost</th></tr></thead>';
  const body = rows.map((r) => {
    const name = `<span class="bar-name"><span class="row-swatch ${r.key}"></span>${r.label}</span>`;
    if (!ok(r)) return `<tr class="bar-row" data-planner="${r.key}"><td colspan="${n}"><div class="bar-line">${name}<span class="muted">${escapeHtml(noNumbers(r))}</span></div></td></tr>`;
    const m = r.result.metrics;
    const shown = roundedTerms(m.cost_terms, m.cost);
    const cells = COST_TERMS.map((t, i) => {
      const v = m.cost_terms[t.key] || 0;
      const text = shown ? (shown[i] / 100).toFixed(2) : v.toFixed(2);
      return `<td data-term="${t.key}" data-value="${v}" title="${t.tip}: ${v}"${v === 0 ? ' class="zero"' : ''}>${text}</td>`;
    }).join('');
    const bar = COST_TERMS.filter((t) => m.cost_terms[t.key] > 0).map((t) =>
      `<span style="width:${(100 * m.cost_terms[t.key]) / m.cost}%;background:${t.color}" title="${t.tip}: ${m.cost_terms[t.key].toFixed(2)}"></span>`).join('');
    return `<tr class="bar-row" data-planner="${r.key}"><td colspan="${n}"><div class="bar-line">${name}<span class="bar-track">` +
      `<span class="cost-bar" style="width:${scale > 0 ? (100 * m.cost) / scale : 0}%">${bar}</span></span></div></td></tr>` +
      `<tr class="terms" data-planner="${r.key}">${cells}<td data-key="cost" data-value="${m.cost}">${m.cost.toFixed(2)}</td></tr>`;
  }).join('');
  table.innerHTML = '<caption>Cost split <span class="muted">— the terms add up to the cost</span></caption>' + head + `<tbody>${body}</tbody>`;
}

/**
 * The proven gap in words: how close to the best possible path this one is known to be — the cheapest under the
 * cost objective, the fastest to drive under the time objective.
 */
export function provedWords(gap, objective = 'cost') {
  const best = objective === 'time' ? 'the fastest possible' : 'the best possible';
  if (!(gap > 0)) return best;
  const percent = 100 * gap;
  return `within ${percent < 10 ? percent.toFixed(1) : percent.toFixed(0)} % of ${best}`;
}

/** A value in the objective's units: 21.10 (cost), 19.01 s (time). */
export const objectiveValue = (v, objective) => `${v.toFixed(2)}${objective === 'time' ? ' s' : ''}`;

/**
 * What refinement did to a plan's searched path, in words (docs/planner.md, "Refinement"): under the time
 * objective from the searched path's driving time (it lowers that; the cost may rise).
 */
export function refinedWords(refinement, objective = 'cost') {
  if (!refinement) return 'not refined: one mode';
  if (refinement.stopped_by === 'time') return 'stopped by the time limit';
  const time = objective === 'time';
  if (!(refinement.replaced > 0)) return time ? 'no faster curve found' : 'no cheaper curve found';
  const n = refinement.replaced;
  const before = time ? `${refinement.drive_time_before.toFixed(2)} s` : refinement.cost_before.toFixed(2);
  return `from ${before}, ${n} ${n === 1 ? 'stretch' : 'stretches'} re-connected`;
}

/** A search's own line, for the tooltip: what it did (its figures in the objective's units). */
function searchLine(name, s, objective) {
  const who = name === 'single_mode' || (s.modes && s.modes.length === 1) ? `${(s.modes || ['?'])[0]}-only search` : 'multi-modal search';
  const v = (x) => objectiveValue(x, objective);
  const found = s.found ? `first path ${v(s.first_solution.cost)} at ${thousands(s.first_solution.expansions)}, best ${v(s.best_cost)}` : 'no path';
  return `${who}: ${thousands(s.expansions)} expansions, ${found}; ended by ${stopWords(s.stopped_by, s.converged)}` +
    (s.lower_bound !== null && s.lower_bound !== undefined ? `; nothing ${objective === 'time' ? 'faster' : 'cheaper'} than ${v(s.lower_bound)} left to find` : '');
}

/**
 * What each search did, one column pair per planner: the first path (cost, at how many expansions), the final
 * path (cost, after how many in all), and what ended the search. The note says when the multi-modal plan's path
 * came from its single-mode search. Under the time objective the first path, final, refined and proved figures are
 * driving times [s] (first_solution, lower_bound and gap are in the objective's units).
 */
export function renderSearch(table, rows, note, planner = {}) {
  const { objective } = rowsObjective(rows, planner);
  const time = objective === 'time';
  const v = (x) => objectiveValue(x, objective);
  const unsearched = (r) => r.state === 'done' && r.result && !r.result.success && !searched(r.result);
  const head = `<thead><tr><th>Search</th>${rows.map((r) => {
    const obj = r.state === 'done' && r.result && r.result.metrics ? r.result.metrics.objective || objective : objective;
    const tip = r.state === 'done' && r.result ? (unsearched(r) ? notSearchedWords(r.result)
      : Object.entries(r.result.searches || {}).map(([k, s]) => searchLine(k, s, obj)).join('\n')) : '';
    return `<th colspan="2" data-planner="${r.key}" title="${escapeHtml(tip)}"><span class="row-swatch ${r.key}"></span>${r.label}</th>`;
  }).join('')}</tr></thead>`;
  const done = (r) => r.state === 'done' && r.result;
  // a plan refused before searching has no first path, final, refinement, proof or end to show: one cell says so
  const notRun = (r, span) => `<td colspan="2"${span > 1 ? ` rowspan="${span}"` : ''} class="words not-searched" data-planner="${r.key}" ` +
    `data-key="not_searched" data-reason="${r.result.reason}">${escapeHtml(notSearchedWords(r.result))}</td>`;
  const cell = (r, key, value, html, cls = '') => `<td data-planner="${r.key}" data-key="${key}" data-value="${value}"${cls ? ` class="${cls}"` : ''}>${html}</td>`;
  const cols = `<colgroup><col style="width:20%">${rows.map(() => '<col style="width:16%"><col style="width:24%">').join('')}</colgroup>`;
  if (rows.every(unsearched)) {
    // nothing was searched: no "First path", "Ended by" … rows, only what happened instead
    table.innerHTML = cols + head + `<tbody><tr><th scope="row" title="what the planner did">Search</th>${rows.map((r) => notRun(r, 1)).join('')}</tr></tbody>`;
    table.dataset.objective = objective;
    if (note) { note.hidden = true; note.innerHTML = ''; }
    return;
  }
  const first = rows.map((r) => {
    if (unsearched(r)) return notRun(r, 5);
    const f = done(r) && r.result.success && r.result.metrics.first_solution;
    if (!f) return `<td colspan="2" data-planner="${r.key}" class="muted">${escapeHtml(done(r) ? 'none' : noNumbers(r))}</td>`;
    return cell(r, 'first_cost', f.cost, v(f.cost)) + cell(r, 'first_expansions', f.expansions, `<span class="muted">at</span> ${thousands(f.expansions)}`);
  }).join('');
  const key = objectiveKey(objective);
  const final = rows.map((r) => {
    if (unsearched(r)) return '';
    if (!done(r)) return `<td colspan="2" data-planner="${r.key}"></td>`;
    const m = r.result.metrics;
    return (r.result.success ? cell(r, key, m[key], `<span class="muted">→</span> ${v(m[key])}`) : `<td data-planner="${r.key}" class="muted">—</td>`) +
      cell(r, 'expansions', m.expansions, `<span class="muted">after</span> ${thousands(m.expansions)}`);
  }).join('');
  const refined = rows.map((r) => {
    if (unsearched(r)) return '';
    if (!done(r)) return `<td colspan="2" data-planner="${r.key}"></td>`;
    if (!r.result.success) return `<td colspan="2" data-planner="${r.key}" class="muted">—</td>`;
    const f = r.result.refinement;
    const changed = f && f.replaced > 0;
    return `<td colspan="2" class="words${changed ? '' : ' muted'}" data-planner="${r.key}" data-key="refinement" ` +
      `data-value="${f ? (time ? f.drive_time_before : f.cost_before) : ''}">${escapeHtml(refinedWords(f, objective))}</td>`;
  }).join('');
  const proved = rows.map((r) => {
    if (unsearched(r)) return '';
    if (!done(r)) return `<td colspan="2" data-planner="${r.key}"></td>`;
    if (!r.result.success) return `<td colspan="2" data-planner="${r.key}" class="muted">—</td>`;
    const m = r.result.metrics;
    const bound = time ? `no path can be driven (as planned) faster than ${v(m.lower_bound)}` : `no path can cost less than ${v(m.lower_bound)}`;
    return `<td colspan="2" class="words" data-planner="${r.key}" data-key="gap" data-value="${m.gap}" data-lower-bound="${m.lower_bound}" ` +
      `title="${bound}, within the search’s grid of cells and headings">${provedWords(m.gap, objective)}</td>`;
  }).join('');
  const ended = rows.map((r) => {
    if (unsearched(r)) return '';
    if (!done(r)) return `<td colspan="2" data-planner="${r.key}"></td>`;
    const m = r.result.metrics;
    return `<td colspan="2" class="words" data-planner="${r.key}" data-key="stopped_by" data-value="${m.stopped_by}" data-produced-by="${m.produced_by || ''}">${stopWords(m.stopped_by, m.converged)}</td>`;
  }).join('');
  const what = time ? 'its driving time as planned [s]' : 'its cost';
  const better = time ? 'faster' : 'cheaper';
  table.innerHTML = cols + head + `<tbody><tr><th scope="row" title="the plan’s first path: ${what}, and the expansions (all searches) when it was found">First path</th>${first}</tr>` +
    `<tr><th scope="row" title="the path returned, after looking for ${better} ones: ${what}, and the expansions in all">Final</th>${final}</tr>` +
    `<tr><th scope="row" title="after the search, stretches of a multi-modal path re-connected by a mode’s cheapest curve where that is ${better} and free: switches and cusps move to where they ${time ? 'take least time' : 'cost least'}">Refined</th>${refined}</tr>` +
    `<tr><th scope="row" title="how far from the ${time ? 'fastest' : 'best'} possible path the search has proved this one to be: (${time ? 'driving time' : 'cost'} − lower bound) / ${time ? 'driving time' : 'cost'}">Proved</th>${proved}</tr>` +
    `<tr><th scope="row" title="what ended the search">Ended by</th>${ended}</tr></tbody>`;
  table.dataset.objective = objective;
  // which search produced the multi-modal plan's path, when it was not the multi-modal search
  const multi = rows.find((r) => r.key === 'multi' && done(r) && r.result.success);
  const single = multi && multi.result.metrics.produced_by === 'single_mode' && multi.result.searches && multi.result.searches.single_mode;
  if (note) {
    note.hidden = !single;
    note.innerHTML = '';
    if (single) {
      const mode = (single.modes || ['start mode'])[0];
      const main = multi.result.searches.main;
      const name = mode.charAt(0).toUpperCase() + mode.slice(1);
      note.innerHTML = `<span class="row-swatch multi"></span>Multi-modal: the ${escapeHtml(name)}-only search found the ${better} path` +
        (main && main.found ? ` (${v(single.best_cost)}; the multi-modal search’s best was ${v(main.best_cost)}).` : '.');
    }
  }
}

const DEG_PER_RAD = 180 / Math.PI;

/**
 * The trajectory table: per planner the execution time of its smoothed trajectory (Smoothed) and of its raw path
 * (Planned: driven within the same limits, stopping at every steer step — metrics.drive_time, what the time
 * objective minimises), the fastest wheel steering rate used against the limit,
 * and the smallest clearance; the shorter execution time in bold. The caption states the limits.
 */
export function renderTrajectory(table, rows) {
  const traj = (r) => r.state === 'done' && r.result && r.result.success && r.result.trajectory;
  const head = '<thead><tr><th>Planner</th>' +
    '<th data-key="execution_time" title="time to drive the smoothed trajectory, dwells included: what the robot drives here (the animation)">Smoothed<br>[s]</th>' +
    '<th data-key="raw_execution_time" title="time to drive the raw path within the same limits, stopping to turn the wheels at every cusp, switch and steer step: the driving time as planned (Drive in the table above)">Planned<br>[s]</th>' +
    '<th data-key="max_wheel_steer_rate" title="the fastest any wheel steers, against the robot’s max steer rate">Steer rate<br>[°/s]</th>' +
    '<th data-key="min_clearance" title="the smallest distance from the footprint to an obstacle or the map border along the trajectory">Clear&shy;ance [m]</th></tr></thead>';
  const body = rows.map((r) => {
    const name = `<th scope="row"><span class="row-swatch ${r.key}"></span>${r.label}</th>`;
    const tr = traj(r);
    if (!tr) {
      const why = r.state === 'done' && r.result && r.result.success ? 'trajectory off (“Compute trajectory” under Trajectory)' : noNumbers(r);
      return `<tr data-planner="${r.key}" data-trajectory="false">${name}<td colspan="4" class="muted">${escapeHtml(why)}</td></tr>`;
    }
    const m = tr.metrics, limit = tr.limits.max_steer_rate;
    const smoothed = `${m.smoothed_segments} of ${tr.segments.length} segment${tr.segments.length === 1 ? '' : 's'} smoothed; computed in ${ms(m.time_ms)} ms`;
    return `<tr data-planner="${r.key}" data-trajectory="true">${name}` +
      `<td data-key="execution_time" data-value="${m.execution_time}" title="${smoothed}">${m.execution_time.toFixed(2)}</td>` +
      `<td data-key="raw_execution_time" data-value="${m.raw_execution_time}">${m.raw_execution_time.toFixed(2)}</td>` +
      `<td data-key="max_wheel_steer_rate" data-value="${m.max_wheel_steer_rate}" data-limit="${limit}" title="limit φ̇max = ${(limit * DEG_PER_RAD).toFixed(1)}°/s">` +
      `${(m.max_wheel_steer_rate * DEG_PER_RAD).toFixed(0)}<span class="muted"> / ${(limit * DEG_PER_RAD).toFixed(0)}</span></td>` +
      `<td data-key="min_clearance" data-value="${m.min_clearance}" title="at t = ${m.min_clearance_time.toFixed(2)} s">${m.min_clearance.toFixed(3)}</td></tr>`;
  }).join('');
  const first = rows.map(traj).find(Boolean);
  const l = first && first.limits;
  const caption = l ? `<caption>Trajectory <span class="muted">— within v_max ${+l.v_max.toFixed(3)} m/s, a_max ${+l.a_max.toFixed(3)} m/s², φ̇max ${+(l.max_steer_rate * DEG_PER_RAD).toFixed(1)}°/s</span></caption>`
    : '<caption>Trajectory</caption>';
  const cols = '<colgroup><col style="width:27%"><col style="width:15%"><col style="width:15%"><col style="width:22%"><col style="width:21%"></colgroup>';
  table.innerHTML = caption + cols + head + `<tbody>${body}</tbody>`;
  // the faster trajectory in bold, as the better length and cost are
  const both = rows.filter(traj);
  if (both.length === 2) {
    const [a, b] = both.map((r) => r.result.trajectory.metrics.execution_time);
    if (a !== b) table.querySelector(`tr[data-planner="${both[a < b ? 0 : 1].key}"] td[data-key="execution_time"]`).classList.add('best');
  }
}

export function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}
