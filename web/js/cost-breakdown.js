// "Why this path won": the cost of each planner's path — the multi-modal planner's and the Ackermann-only
// baseline's — term by term (the six terms of g(n), each with the paper's symbol and the weight in force) and segment
// by segment, side by side, and one sentence computed from them saying which terms make the difference; also when
// the multi-modal path is not cheaper, and when either planner found none. From each result's metrics.cost_terms
// and segments[] (docs/result-format.md); the shown numbers add up (table-rounding.js). The sentence stands in the
// Comparison card under the cost split, the tables in a dialog opened from there. Under the time objective
// (planner.objective "time") the sentence leads with the driving times as planned (metrics.drive_time), then says
// what the paths cost; under each objective the card can also say which path wins (objectiveLine, for the
// results main.js keeps per objective for the scene shown).
import { OBJECTIVES, reasonLabel, searched, stopWords } from './config.js';
import { COST_TERMS, escapeHtml, roundedTerms } from './metrics.js';
import { Modal } from './modal.js';
import { INDICATORS, TERM_SYMBOLS, costWeights, indicatorWords, notation, num, robotSymbols } from './paper-symbols.js';
import { apportion, apportionRows, roundTable } from './table-rounding.js';

const Q = 100; // shown to hundredths
const unitsOf = (v) => Math.round(Number(v.toFixed(2)) * Q); // a cost as shown, in hundredths
const shown = (u) => (u / Q).toFixed(2);
const plural = (n, word, many = `${word}es`) => `${n} ${n === 1 ? word : many}`;

/** What each term of g(n) charges, with the weight in force (the scenario's, else the default). */
export function termWeights(doc) {
  const w = costWeights(doc), q = robotSymbols(doc);
  return {
    length: `1 per metre (one step Δs = v_ref·Δt = ${num(q.ds)} m)`,
    reverse: `C_reverse = ${num(w.reverse)} per step driven in Ackermann reverse`,
    steer: `C_steer = ${num(w.steer)} per radian of |φ|, per step (ackermann, lateral)`,
    steer_change: `C_steer-change = ${num(w.steer_change)} per radian the input changes`,
    direction_change: `C_direction-change = ${num(w.direction_change)} per cusp`,
    switch: `C_switch = v_ref·t_switch + v_ref²/a_max = ${num(q.cSwitch)} per switch (${num(q.cSwitchStart)} at the start)`,
  };
}

const solved = (r) => r.state === 'done' && r.result && r.result.success && !!r.result.metrics.cost_terms;
const waiting = (r) => r.state === 'pending' || r.state === 'idle';
const who = (r) => (r.key === 'multi' ? 'the multi-modal plan' : 'the Hybrid A* baseline');

/** A solved row's path as shown: its cost and its terms (COST_TERMS order) in hundredths, adding up. */
function shownPath(r) {
  const m = r.result.metrics;
  return { cost: unitsOf(m.cost), terms: roundedTerms(m.cost_terms, m.cost) || COST_TERMS.map((t) => unitsOf(m.cost_terms[t.key] || 0)), metrics: m };
}

/** Why a plan found no path, in a few words. */
function reasonWords(result) {
  switch (result.reason) {
    case 'start_in_collision': return 'the start pose collides with an obstacle';
    case 'goal_in_collision': return 'the goal pose collides with an obstacle';
    case 'out_of_map': return 'the footprint leaves the map at the start or the goal';
    case 'no_path': return searched(result) ? 'every pose it can reach was searched' : 'the obstacles close every way from the start to the goal, before any pose was searched';
    case 'budget_exhausted': return `its ${result.metrics && result.metrics.stopped_by === 'time' ? 'time limit' : 'expansion budget'} ran out first`;
    case 'invalid_path': return 'the planner rejected the path it found';
    default: return reasonLabel(result.reason);
  }
}

/** What a row that has no result says: cancelled, invalid, an error. */
function brokenWords(r) {
  if (r.state === 'cancelled') return 'was cancelled';
  if (r.state === 'invalid') return 'was not run: the scenario is invalid';
  return `failed: ${r.error || r.state}`;
}

const list = (items) => (items.length < 2 ? items.join('') : `${items.slice(0, -1).join(', ')} and ${items.at(-1)}`);

/** "1.75 on 2 mode switches (C_switch = 1, 0.75 at the start)": what the extra switches cost. */
function switchWords(units, M, B, q) {
  const n = M.metrics.switches - B.metrics.switches;
  const what = B.metrics.switches ? plural(n, 'more mode switch', 'more mode switches') : plural(n, 'mode switch');
  // a switch before the robot has moved costs less: the path's switch term then is not a multiple of C_switch
  const atStart = Math.abs(M.metrics.cost_terms.switch - M.metrics.switches * q.cSwitch) > 1e-6;
  const price = atStart ? `C_switch = ${num(q.cSwitch)}, ${num(q.cSwitchStart)} at the start` : `C_switch = ${num(q.cSwitch)}${n > 1 ? ' each' : ''}`;
  return `${shown(units)} on ${what} (${price})`;
}

/** "spends 1.00 on 1 mode switch (C_switch = 1) and 0.34 more on length, and saves 3.78 of steering (C_steer·|φ|), …" */
function trade(diffs, M, B, doc) {
  const q = robotSymbols(doc);
  const saves = diffs.filter((d) => d.units > 0).sort((a, b) => b.units - a.units);
  const pays = diffs.filter((d) => d.units < 0).sort((a, b) => a.units - b.units);
  const paid = pays.map((d) => (d.term.key === 'switch' ? switchWords(-d.units, M, B, q) : `${shown(-d.units)} more on ${d.term.noun}`));
  // the biggest saving with its term of g(n); an indicator in it said in words (the sentence stands in the card too)
  const formula = (t) => (INDICATORS[t.key] ? `${t.formula}, where ${indicatorWords(t.key, true)}` : t.formula);
  const saved = saves.map((d, i) => `${shown(d.units)} of ${d.term.noun}${i === 0 ? ` (${formula(d.term)})` : ''}`);
  if (paid.length && saved.length) return `it spends ${list(paid)}, and saves ${list(saved)}`;
  if (saved.length) return `it saves ${list(saved)}`;
  return paid.length ? `it spends ${list(paid)}` : 'term by term the same';
}

/**
 * Why the multi-modal path costs more than the baseline's (under the time objective: takes longer to drive), when
 * it does (the plan is built never to, unless…).
 */
function costlierWhy(multi, doc, objective = 'cost') {
  const m = multi.result.metrics, start = doc.start && doc.start.mode, goal = doc.goal && doc.goal.mode;
  const [asGood, better] = objective === 'time' ? ['as fast', 'faster'] : ['as cheap', 'cheaper'];
  const held = [start && start !== 'ackermann' ? `start in ${start} (the start’s mode)` : '', goal && goal !== 'ackermann' ? `end in ${goal} (the goal’s mode)` : '']
    .filter(Boolean);
  if (held.length) return `it has to ${held.join(' and ')}, where the baseline uses ackermann throughout`;
  if (m.stopped_by === 'time' || m.stopped_by === 'expansions')
    return `its search was stopped by the ${stopWords(m.stopped_by)} before it found a path ${asGood} as Ackermann alone’s`;
  if (doc.planner && doc.planner.single_mode_search === false)
    return `“Single-mode search” is off (under Planner), so it does not keep the Ackermann-only path when that is ${better}`;
  return `its search found no path ${asGood} as Ackermann alone’s`;
}

/**
 * What the cost leaves out: the two trajectories' driving times (`trajectory.metrics.execution_time`), when both
 * were computed. Empty otherwise. The cost counts metres, steering, reversing and switches; a robot, and a student
 * watching it, feels the time, which also counts the stops at every switch and cusp and the wheels' turning.
 */
export function drivingTimeWords(base, multi) {
  const t = (r) => r.result.trajectory && r.result.trajectory.metrics.execution_time;
  const tm = t(multi), tb = t(base);
  if (!(Number.isFinite(tm) && Number.isFinite(tb))) return '';
  const s = (x) => `${x.toFixed(2)} s`;
  const diff = Math.round(tm * 100) - Math.round(tb * 100);  // in hundredths, as shown
  if (diff === 0) return ` Both drive in ${s(tm)}.`;
  if (diff < 0) return ` To drive it takes ${s(tm)} against ${s(tb)}: ${(-diff / 100).toFixed(2)} s faster.`;
  return ` But it takes ${(diff / 100).toFixed(2)} s longer to drive (${s(tm)} against ${s(tb)}): the cost does not count time.`;
}

const seconds = (u) => `${shown(u)} s`; // a time in hundredths of a second, as shown
const driveUnits = (r) => unitsOf(r.result.metrics.drive_time); // the driving time as planned, in hundredths

/**
 * What the smoothed trajectories take, for the time objective's sentence: the robot the page animates drives
 * these, not the path as planned. Empty when either plan has no trajectory.
 */
function smoothedWords(base, multi) {
  const t = (r) => r.result.trajectory && r.result.trajectory.metrics.execution_time;
  const tm = t(multi), tb = t(base);
  if (!(Number.isFinite(tm) && Number.isFinite(tb))) return '';
  const [um, ub] = [unitsOf(tm), unitsOf(tb)];
  return um === ub ? ` Smoothed, as the robot drives them here, both take ${seconds(um)}.`
    : ` Smoothed, as the robot drives them here: ${seconds(um)} against ${seconds(ub)}.`;
}

/**
 * Under the time objective, what the multi-modal path costs against the baseline's (M, B in hundredths): the
 * objective leaves the cost out, the sentence does not. after: 'faster' (", and … less too" / ", but … more: …"),
 * 'slower' ("; it costs … less, which …" / "; it also costs … more") or 'equal' (the same driving time).
 */
function costClause(M, B, after) {
  const d = M - B, costs = `(${shown(M)} against ${shown(B)})`;
  const unseen = 'the time objective does not count the cost';
  if (after === 'faster') {
    if (d === 0) return `, at the same cost (${shown(M)})`;
    return d < 0 ? `, and costs ${shown(-d)} less too ${costs}` : `, but costs ${shown(d)} more ${costs}: ${unseen}`;
  }
  const subject = after === 'slower' ? '; it' : '; the multi-modal path';
  if (d === 0) return `; both cost ${shown(M)}`;
  return d < 0 ? `${subject} costs ${shown(-d)} less ${costs}, which the time objective does not count`
    : `${subject}${after === 'slower' ? ' also' : ''} costs ${shown(d)} more ${costs}${after === 'slower' ? '' : `: ${unseen}`}`;
}

/**
 * Both solved under the time objective: how much faster (or not) the multi-modal path is to drive as planned
 * (metrics.drive_time, compared as shown: hundredths), then what each costs, then the smoothed trajectories' times.
 * kind: faster, equal, slower; delta in hundredths of a second (baseline − multi).
 */
function compareTime(base, multi, doc) {
  const tm = driveUnits(multi), tb = driveUnits(base);
  const B = shownPath(base), M = shownPath(multi);
  const delta = tb - tm, times = `(${seconds(tm)} against ${seconds(tb)} for Hybrid A*)`, smooth = smoothedWords(base, multi);
  if (delta > 0) {
    return { kind: 'faster', delta, biggest: null,
      text: `Multi-modal is ${seconds(delta)} faster to drive as planned ${times}${costClause(M.cost, B.cost, 'faster')}.${smooth}` };
  }
  if (delta < 0) {
    return { kind: 'slower', delta, biggest: null,
      text: `Multi-modal is ${seconds(-delta)} slower to drive as planned ${times}: ${costlierWhy(multi, doc, 'time')}${costClause(M.cost, B.cost, 'slower')}.${smooth}` };
  }
  const same = M.cost === B.cost && M.terms.every((u, i) => u === B.terms[i]);
  if (!same) {
    return { kind: 'equal', delta: 0, biggest: null, text: `Both paths drive in ${seconds(tm)} as planned${costClause(M.cost, B.cost, 'equal')}.${smooth}` };
  }
  const q = robotSymbols(doc);
  const single = M.metrics.produced_by === 'single_mode' ? ' (its Ackermann-only search’s)' : '';
  return { kind: 'equal', delta: 0, biggest: null,
    text: `Both paths drive in ${seconds(tm)} as planned: the multi-modal planner found the same path${single}: no path with a mode switch ` +
      `it found was faster — at a switch the robot stops and turns its wheels, for at least t_switch = ${num(q.tSwitch)} s; both cost ${shown(M.cost)}.${smooth}` };
}

/** Both solved: how much cheaper (or not) the multi-modal path is, and which terms make the difference. */
function compare(base, multi, doc) {
  const B = shownPath(base), M = shownPath(multi), q = robotSymbols(doc);
  const diffs = COST_TERMS.map((term, i) => ({ term, units: B.terms[i] - M.terms[i] })); // > 0: multi-modal saves
  const delta = B.cost - M.cost;
  const costs = `(${shown(M.cost)} against ${shown(B.cost)} for Hybrid A*)`;
  const largest = (sign) => diffs.filter((d) => sign * d.units > 0).sort((a, b) => sign * (b.units - a.units))[0];
  if (delta > 0) {
    return { kind: 'cheaper', delta, biggest: largest(1).term.key,
      text: `Multi-modal is ${shown(delta)} cheaper ${costs}: ${trade(diffs, M, B, doc)}.${drivingTimeWords(base, multi)}` };
  }
  if (delta < 0) {
    const biggest = largest(-1);
    return { kind: 'costlier', delta, biggest: biggest ? biggest.term.key : null,
      text: `Multi-modal is ${shown(-delta)} costlier ${costs}: ${costlierWhy(multi, doc)}; ${trade(diffs, M, B, doc)}.${drivingTimeWords(base, multi)}` };
  }
  const same = diffs.every((d) => d.units === 0);
  const single = M.metrics.produced_by === 'single_mode' ? ' (its Ackermann-only search’s)' : '';
  const why = same ? `the multi-modal planner found the same path${single}: no path with a mode switch it found was cheaper — a switch costs ` +
    `C_switch = ${num(q.cSwitch)} (${num(q.cSwitchStart)} at the start) and must save more than that in steering, reversing or length`
    : trade(diffs, M, B, doc);
  return { kind: 'equal', delta: 0, biggest: null, text: `Both paths cost ${shown(M.cost)}: ${why}.${drivingTimeWords(base, multi)}` };
}

/** The modes a solved path is in, from the start's mode on, in order: "ackermann → parallel". */
export function modeSequence(result, doc) {
  const start = (doc.start && doc.start.mode) || 'ackermann'; // the scenario format's default
  return [start, ...(result.segments || []).map((s) => s.mode)].filter((m, i, all) => i === 0 || m !== all[i - 1]).join(' → ');
}

/** The largest term of a solved path. */
function largestTerm(r) {
  const P = shownPath(r);
  const i = P.terms.indexOf(Math.max(...P.terms));
  return { term: COST_TERMS[i], units: P.terms[i], cost: P.cost };
}

/** The objective a row's result was planned for ('cost' unless its metrics say 'time'). */
const objectiveOfRow = (r) => (r.result && r.result.metrics && r.result.metrics.objective === 'time' ? 'time' : 'cost');

/**
 * The sentence: {kind, text, biggest (the term key it names first, or null), delta (hundredths, baseline − multi:
 * of the cost, or under the time objective of the driving time as planned), objective}.
 * kind: pending, none (a plan cancelled, invalid or in error), cheaper, equal, costlier (cost objective), faster,
 * equal, slower (time objective), only-multi, only-baseline, neither. The objective is the results' own; while the
 * two results answer different objectives (one planner has not answered the newest request yet) it is pending.
 */
export function explain(base, multi, doc) {
  const pending = { kind: 'pending', biggest: null, delta: null, text: 'Planning… the comparison follows when both planners have answered.' };
  if (waiting(base) || waiting(multi)) return { ...pending, objective: null };
  const broken = [multi, base].find((r) => r.state !== 'done' || !r.result);
  if (broken) return { kind: 'none', biggest: null, delta: null, objective: null, text: `No comparison: ${who(broken)} ${brokenWords(broken)}.` };
  const objective = objectiveOfRow(multi);
  if (objectiveOfRow(base) !== objective) return { ...pending, objective: null };
  return { ...explainSolved(base, multi, doc, objective), objective };
}

function explainSolved(base, multi, doc, objective) {
  const time = objective === 'time';
  if (solved(base) && solved(multi)) return time ? compareTime(base, multi, doc) : compare(base, multi, doc);
  // under the time objective a path is named by its driving time as planned first, then its cost
  const figures = (r) => (time ? `${seconds(driveUnits(r))} to drive as planned, cost ${shown(unitsOf(r.result.metrics.cost))}` : `cost ${shown(unitsOf(r.result.metrics.cost))}`);
  if (solved(multi)) {
    const big = largestTerm(multi);
    return { kind: 'only-multi', biggest: big.term.key, delta: null,
      text: `Only the multi-modal planner found a path (${figures(multi)}): Hybrid A*, with Ackermann alone, found none — ${reasonWords(base.result)}. ` +
        `The multi-modal path goes ${modeSequence(multi.result, doc)} (${plural(multi.result.metrics.switches, 'mode switch')}); its largest term is ${big.term.noun} (${shown(big.units)}).` };
  }
  if (solved(base)) {
    return { kind: 'only-baseline', biggest: null, delta: null,
      text: `Only Hybrid A* found a path (${figures(base)}); the multi-modal planner found none — ${reasonWords(multi.result)}.` };
  }
  const m = reasonWords(multi.result), b = reasonWords(base.result);
  return { kind: 'neither', biggest: null, delta: null,
    text: `Neither planner found a path: ${m === b ? m : `the multi-modal planner: ${m}; Hybrid A*: ${b}`}.` };
}

// ---- which path wins under each objective ----------------------------------------------------------------------

const plannerName = (key) => (key === 'multi' ? 'multi-modal' : 'Hybrid A*');

/**
 * One objective's line: which planner wins under it, by how much, and the other figure of the winner (its driving
 * time as planned under cost, its cost under time). run: {base, multi}, the two rows of plans made with that
 * objective for the scene shown. {winner: multi | baseline | tie | only-multi | only-baseline | neither, html}.
 */
export function objectiveLine(objective, run) {
  const time = objective === 'time';
  const head = `<span class="objective-name">Minimising ${OBJECTIVES[objective].name}:</span> `;
  const { base, multi } = run;
  const cost = (r) => unitsOf(r.result.metrics.cost), drive = (r) => driveUnits(r);
  const line = (winner, words) => ({ winner, html: head + escapeHtml(words) });
  if (solved(base) && solved(multi)) {
    const value = time ? drive : cost;
    const [vm, vb] = [value(multi), value(base)];
    if (vm === vb) {
      const other = time ? (cost(multi) === cost(base) ? `both cost ${shown(cost(multi))}` : `multi-modal costs ${shown(cost(multi))}, Hybrid A* ${shown(cost(base))}`)
        : drive(multi) === drive(base) ? `as planned both drive in ${seconds(drive(multi))}` : `as planned multi-modal drives in ${seconds(drive(multi))}, Hybrid A* in ${seconds(drive(base))}`;
      return line('tie', time ? `a tie, both drive in ${seconds(vm)} as planned; ${other}.` : `a tie, both cost ${shown(vm)}; ${other}.`);
    }
    const [w, l] = vm < vb ? [multi, base] : [base, multi];
    const by = Math.abs(vm - vb);
    // and the figure the objective leaves out, of both
    const other = time ? (cost(w) === cost(l) ? `both cost ${shown(cost(w))}` : `it costs ${shown(cost(w))} against ${shown(cost(l))}`)
      : drive(w) === drive(l) ? `as planned both drive in ${seconds(drive(w))}` : `as planned it drives in ${seconds(drive(w))} against ${seconds(drive(l))}`;
    return line(w.key, time ? `${plannerName(w.key)} wins, ${seconds(by)} faster (${seconds(drive(w))} against ${seconds(drive(l))}); ${other}.`
      : `${plannerName(w.key)} wins, ${shown(by)} cheaper (${shown(cost(w))} against ${shown(cost(l))}); ${other}.`);
  }
  const only = solved(multi) ? multi : solved(base) ? base : null;
  if (!only) return line('neither', 'neither planner found a path.');
  return line(`only-${only.key}`, `only ${plannerName(only.key)} found a path (${time ? `${seconds(drive(only))} as planned, cost ${shown(cost(only))}`
    : `cost ${shown(cost(only))}, ${seconds(drive(only))} as planned`}).`);
}

// ---- lighting a term's or a segment's pieces on the path -------------------------------------------------------

/** The event the map listens to (path-highlight.js): detail null clears, else {kind, segments, points}. */
export const HIGHLIGHT_EVENT = 'quadsteer:highlight';

/**
 * Where a term of g(n) is paid on a solved result's path: {kind, segments: [indices], points: [{x, y, label}]}.
 * length: every segment; switch: a point at each mode switch (two waypoints of one pose and different modes,
 * docs/result-format.md#waypoints); direction_change: a point at each cusp; reverse, steer, steer_change: the
 * segments whose term is not 0 (reverse: Ackermann reverse; steer: steering in ackermann or lateral).
 */
export function termHighlight(result, kind, term) {
  const segs = result.segments || [], wps = result.waypoints || [];
  const points = [];
  if (term === 'switch' || term === 'direction_change') {
    for (let i = 1; i < wps.length; i++) {
      const a = wps[i - 1], b = wps[i];
      if (term === 'switch' && a.mode !== b.mode) points.push({ x: b.x, y: b.y, label: `${a.mode} → ${b.mode}` });
      if (term === 'direction_change' && a.mode === b.mode && a.direction !== b.direction) points.push({ x: b.x, y: b.y, label: 'cusp' });
    }
    return { kind, segments: [], points };
  }
  const segments = segs.map((seg, i) => (term === 'length' || (seg.cost_terms && seg.cost_terms[term] > 0) ? i : -1)).filter((i) => i >= 0);
  return { kind, segments, points };
}

/** One segment of a solved result's path. */
export const segmentHighlight = (kind, index) => ({ kind, segments: [index], points: [] });

/**
 * Hovering or focusing an element of `root` that names a term (data-term) or a segment (data-segment) lights its
 * pieces on that planner's path (the nearest data-planner; a term row of both planners: the multi-modal one when it
 * has a path); leaving it, or blur, clears. resultOf(kind) → the solved result of that planner, or null.
 */
export function wireHighlights(root, resultOf) {
  let shown = 'null'; // nothing lit
  const send = (detail) => {
    const key = JSON.stringify(detail);
    if (key === shown) return;
    shown = key;
    document.dispatchEvent(new CustomEvent(HIGHLIGHT_EVENT, { detail }));
  };
  const detailOf = (target) => {
    const el = target instanceof Element && (target.closest('[data-segment]') || target.closest('[data-term]'));
    if (!el || !root.contains(el)) return null;
    const owner = el.closest('[data-planner]');
    let kind = owner && root.contains(owner) ? owner.dataset.planner : '';
    if (!kind) kind = resultOf('multi') ? 'multi' : 'baseline';
    const result = resultOf(kind);
    if (!result) return null;
    if (el.dataset.segment !== undefined) return segmentHighlight(kind, Number(el.dataset.segment));
    return termHighlight(result, kind, el.dataset.term);
  };
  const enter = (e) => send(detailOf(e.target));
  const leave = (e) => { if (!detailOf(e.relatedTarget)) send(null); };
  root.addEventListener('mouseover', enter);
  root.addEventListener('focusin', enter);
  root.addEventListener('mouseout', leave);
  root.addEventListener('focusout', leave);
  return { clear: () => send(null) };
}

// ---- the tables ---------------------------------------------------------------------------------------------

/** How a segment moves, in words. */
function segmentWords(seg) {
  if (seg.length === 0) return 'switch in place';
  switch (seg.mode) {
    case 'ackermann': return seg.direction < 0 ? 'reverse' : 'forward';
    case 'lateral': return seg.direction < 0 ? 'sideways, left' : 'sideways, right';
    case 'parallel': return 'translating';
    case 'spin': return 'turning in place';
    default: return '';
  }
}

const pill = (mode) => `<span class="pill mode-${mode}">${mode}</span>`;

/**
 * A solved result's segments as shown: each segment's terms (hundredths) adding up to its shown cost, the
 * segments' costs to the path's shown cost and, where rounding allows (`columns`), each term's column to the path's
 * term as the cost split shows it.
 */
function shownSegments(result) {
  const m = result.metrics, segs = result.segments || [];
  const total = unitsOf(m.cost);
  const cells = segs.map((s) => COST_TERMS.map((t) => Math.max(0, s.cost_terms[t.key] || 0) * Q));
  const rowTargets = apportion(segs.map((s) => s.cost * Q), total) || segs.map((s) => unitsOf(s.cost));
  const pathTerms = roundedTerms(m.cost_terms, m.cost) || COST_TERMS.map((t) => unitsOf(m.cost_terms[t.key] || 0));
  const table = roundTable(cells, rowTargets, pathTerms);
  const rows = table || apportionRows(cells, rowTargets) || cells.map((r) => r.map(Math.round));
  return { rows, rowTargets, pathTerms, total, columns: !!table };
}

const cell = (attrs, html, cls = '') => `<td ${attrs}${cls ? ` class="${cls}"` : ''}>${html}</td>`;

function segmentTable(r, doc) {
  const title = `<h3><span class="row-swatch ${r.key}"></span>${r.label}</h3>`;
  if (!solved(r)) {
    const why = waiting(r) ? 'planning…' : r.state !== 'done' || !r.result ? brokenWords(r) : `no path: ${reasonWords(r.result)}`;
    return `<section class="segments" data-planner="${r.key}" data-solved="false">${title}<p class="muted">${escapeHtml(why)}</p></section>`;
  }
  const S = shownSegments(r.result), weights = termWeights(doc);
  const head = `<thead><tr><th>#</th><th class="left">Segment</th>${COST_TERMS.map((t) =>
    `<th data-term="${t.key}" title="${escapeHtml(`${t.formula}: ${weights[t.key]}${TERM_SYMBOLS[t.key] ? `; ${TERM_SYMBOLS[t.key]}` : ''}`)}" style="border-bottom-color:${t.color}">${t.head}</th>`).join('')}<th>= Cost</th></tr></thead>`;
  const body = r.result.segments.map((seg, i) => {
    const terms = COST_TERMS.map((t, j) => cell(`data-term="${t.key}" data-value="${seg.cost_terms[t.key] || 0}" title="${seg.cost_terms[t.key] || 0}"`,
      shown(S.rows[i][j]), S.rows[i][j] === 0 ? 'zero' : '')).join('');
    return `<tr data-segment="${i}" data-mode="${seg.mode}" tabindex="0" title="segment ${i + 1}: hover or focus to light it on the map"><td>${i + 1}</td><td class="seg" title="${seg.length} m">${pill(seg.mode)} ${segmentWords(seg)}</td>` +
      `${terms}${cell(`data-key="cost" data-value="${seg.cost}" title="${seg.cost}"`, shown(S.rowTargets[i]))}</tr>`;
  }).join('');
  const m = r.result.metrics;
  const path = `<tr class="path-row"><td></td><th scope="row">Path</th>${COST_TERMS.map((t, j) =>
    cell(`data-term="${t.key}" data-value="${m.cost_terms[t.key] || 0}" title="${m.cost_terms[t.key] || 0}"`, shown(S.pathTerms[j]))).join('')}${cell(`data-key="cost" data-value="${m.cost}" title="${m.cost}"`, shown(S.total))}</tr>`;
  const note = S.columns ? '' : '<p class="hint">Rounded to hundredths, a column may differ from the path’s term by 0.01; each row adds up.</p>';
  return `<section class="segments" data-planner="${r.key}" data-solved="true">${title}` +
    `<table class="breakdown" data-columns-add-up="${S.columns}">${head}<tbody>${body}${path}</tbody></table>${note}</section>`;
}

/** The terms side by side: the paper's term and its weight, each planner's value, and the difference. */
function termTable(base, multi, doc) {
  const weights = termWeights(doc);
  const P = { baseline: solved(base) && shownPath(base), multi: solved(multi) && shownPath(multi) };
  const count = (key, m) => (key === 'switch' ? plural(m.switches, 'switch') : key === 'direction_change' ? plural(m.reversals, 'cusp', 'cusps') : '');
  const value = (kind, i, key) => {
    const p = P[kind];
    if (!p) return cell(`data-planner="${kind}" data-term="${key}"`, '—', 'muted');
    const extra = count(key, p.metrics);
    const exact = p.metrics.cost_terms[key] || 0;
    return cell(`data-planner="${kind}" data-term="${key}" data-value="${exact}" title="${exact}" tabindex="0"`,
      `${shown(p.terms[i])}${extra ? ` <span class="muted">(${extra})</span>` : ''}`);
  };
  const diff = (a, b, attrs) => {
    if (!P.baseline || !P.multi) return cell(attrs, '—', 'muted');
    const d = a - b;
    return cell(`${attrs} data-units="${d}"`, d === 0 ? '0.00' : `${d > 0 ? '+' : '−'}${shown(Math.abs(d))}`, d < 0 ? 'saves' : d > 0 ? 'pays' : 'zero');
  };
  const rows = COST_TERMS.map((t, i) => `<tr data-term="${t.key}"><th scope="row"><span class="term-swatch" style="background:${t.color}"></span>${t.name}</th>` +
    // the formula's symbols in words, in its own cell (TERM_SYMBOLS: 𝟙[·], φ, Δφ)
    `<td class="formula"><span class="sym">${t.formula}</span>${TERM_SYMBOLS[t.key] ? `<span class="sym-note" data-term="${t.key}">${escapeHtml(TERM_SYMBOLS[t.key])}</span>` : ''}` +
    `<span class="weight">${escapeHtml(weights[t.key])}</span></td>` +
    `${value('baseline', i, t.key)}${value('multi', i, t.key)}${diff(P.multi && P.multi.terms[i], P.baseline && P.baseline.terms[i], `data-term="${t.key}"`)}</tr>`).join('');
  const total = (kind) => (P[kind] ? cell(`data-planner="${kind}" data-key="cost" data-value="${P[kind].metrics.cost}" title="${P[kind].metrics.cost}"`, shown(P[kind].cost)) : cell(`data-planner="${kind}" data-key="cost"`, '—', 'muted'));
  return `<table class="breakdown terms-table"><thead><tr><th>Term</th><th class="left">In g(n), and its weight here</th>` +
    '<th><span class="row-swatch baseline"></span>Hybrid A*</th><th><span class="row-swatch multi"></span>Multi-modal</th><th>Multi-modal − Hybrid A*</th></tr></thead>' +
    `<tbody>${rows}<tr class="path-row"><th scope="row">= Cost g</th><td></td>${total('baseline')}${total('multi')}` +
    `${diff(P.multi && P.multi.cost, P.baseline && P.baseline.cost, 'data-key="cost"')}</tr></tbody></table>`;
}

export class CostBreakdown {
  /**
   * summary: the sentence's element in the Comparison card; opener: its button; dialog: the breakdown's; each: the
   * list under the sentence of which path wins under each objective.
   */
  constructor(summary, opener, dialog, each = null) {
    this.summary = summary;
    this.each = each;
    this.dialog = dialog;
    this.rows = null;
    this.doc = null;
    this.modal = new Modal(dialog, opener, () => this.renderDialog());
    // a term or a segment of the tables lights its pieces on the path; closing the dialog clears
    this.highlights = [];
    const inDialog = this.lightFrom(dialog.querySelector('.dialog-body'));
    dialog.addEventListener('close', () => inDialog.clear());
  }

  /**
   * The terms and segments named in `root` (the dialog's tables, the card's cost split) light their pieces of the
   * path shown; a new result clears what they lit (its rows are drawn anew, with no mouseout).
   */
  lightFrom(root) {
    const wired = wireHighlights(root, (kind) => this.solvedResult(kind));
    this.highlights.push(wired);
    return wired;
  }

  /** The solved result of a planner shown ('multi', 'baseline'), or null. */
  solvedResult(kind) {
    const r = this.rows && this.rows.find((row) => row.key === kind);
    return r && solved(r) ? r.result : null;
  }

  /**
   * rows: the two planners' rows of the world shown ({key, label, state, result, error}); doc: its scenario;
   * runs: per objective ('cost', 'time') the rows {base, multi} of its plans for the scene shown, 'pending' while
   * the objective in force is being planned, or null (none for this scene).
   */
  update(rows, doc, runs = {}) {
    if (this.rows && rows.some((r, i) => !this.rows[i] || r.result !== this.rows[i].result)) this.highlights.forEach((h) => h.clear()); // another path
    this.rows = rows;
    this.doc = doc;
    const why = this.explanation();
    this.summary.textContent = why.text;
    Object.assign(this.summary.dataset, { kind: why.kind, biggest: why.biggest || '', delta: why.delta ?? '', objective: why.objective || '' });
    this.renderEach(runs, doc);
    if (this.modal.isOpen) this.renderDialog();
  }

  /**
   * Which path wins under each objective: shown once the scene has results under the objective not in force (the
   * user switched), one line per objective with results for this scene (or "planning…" for the one in force).
   */
  renderEach(runs, doc) {
    if (!this.each) return;
    const current = doc && doc.planner && doc.planner.objective === 'time' ? 'time' : 'cost';
    const other = current === 'time' ? 'cost' : 'time';
    const known = (o) => runs[o] && runs[o] !== 'pending';
    if (!known(other)) { this.each.hidden = true; this.each.replaceChildren(); return; }
    this.each.innerHTML = ['cost', 'time'].map((o) => {
      const attrs = `data-objective="${o}" data-current="${o === current}"`;
      if (known(o)) {
        const { winner, html } = objectiveLine(o, runs[o]);
        return `<li ${attrs} data-winner="${winner}">${html}</li>`;
      }
      return runs[o] === 'pending' ? `<li ${attrs} data-winner=""><span class="objective-name">Minimising ${OBJECTIVES[o].name}:</span> planning…</li>` : '';
    }).join('');
    this.each.hidden = false;
  }

  explanation() {
    const [base, multi] = this.planners();
    return explain(base, multi, this.doc);
  }

  planners() { return ['baseline', 'multi'].map((k) => this.rows.find((r) => r.key === k)); }

  renderDialog() {
    if (!this.rows) return;
    const [base, multi] = this.planners(), why = this.explanation();
    const body = this.dialog.querySelector('.dialog-body');
    const scroll = body.scrollTop; // a new plan while it is open keeps the reader's place
    const timeNote = why.objective === 'time' ? '<p class="hint objective-note">Both planners minimised the driving time as planned; ' +
      'the tables below are their paths’ costs, which that objective does not count.</p>' : '';
    body.innerHTML = `<p class="why-sentence" data-kind="${why.kind}" data-biggest="${why.biggest || ''}" data-objective="${why.objective || ''}">${escapeHtml(why.text)}</p>` +
      `${timeNote}<h3>Term by term</h3>${termTable(base, multi, this.doc)}` +
      `<h3>Segment by segment <span class="muted">— a segment is one mode and one direction; a switch belongs to the segment it begins</span></h3>` +
      `<div class="segment-tables">${segmentTable(base, this.doc)}${segmentTable(multi, this.doc)}</div>` +
      '<p class="hint">g(n) = g_prev + Δs + C_reverse·𝟙[d = −1] + C_steer·|φ| + C_steer-change·|Δφ| + C_direction-change·𝟙[d ≠ d_prev] + ' +
      'C_switch·𝟙[m ≠ m_prev], summed over the path (paper, “Cost and Heuristic Functions”); g_prev is the cost up to the step before. ' +
      'Hover a number for its exact value; hover or focus (Tab) a planner’s term or a segment to light it on the map.</p>' +
      notation('indicator'); // 𝟙[·] explained beside the formula, as in the intro
    body.scrollTop = scroll;
  }
}
