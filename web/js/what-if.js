// "What if…": sliders beside "Why this path won" for the weights that decide it — the mode switch cost
// C_switch = v_ref·t_switch + v_ref²/a_max (robot.t_switch, robot.a_max) and the planner's C_reverse
// (reverse_penalty) and C_steer (steer_penalty). A slider edits the scenario through the state, so both planners
// re-plan as after any edit, one drag is one undo step and the forms show the new value. Once both planners have
// answered for the new value, one sentence compares the winner (multi-modal or Hybrid A*, and the multi-modal
// path's modes) before and after the change — from those new results, never from a prediction. The sliders run
// over the accepted ranges (docs/scenario-format.md; the validator refuses values outside) on a ladder of round
// values, 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8 per decade, as the ranges span up to six decades.
import { PLANNER_FIELDS, ROBOT_FIELDS, WEIGHT_FIELDS } from './config.js';
import { modeSequence } from './cost-breakdown.js';
import { rowsObjective, winnerOf } from './metrics.js';
import { num, robotSymbols } from './paper-symbols.js';

const field = (list, key) => list.find((f) => f.key === key);
const MANTISSAS = [1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8];

/** The round values from min to max (min and max included; 0 first when min is 0, then from 0.01 up). */
export function ladder(min, max) {
  const out = min === 0 ? [0] : [];
  for (let e = -2; e <= 5; e++) for (const m of MANTISSAS) {
    const v = Number((m * 10 ** e).toPrecision(2));
    if (v >= Math.max(min, 0.01) && v <= max) out.push(v);
  }
  if (out.at(-1) !== max) out.push(max);
  if (min > 0 && out[0] !== min) out.unshift(min);
  return out;
}

/** The index of the ladder value nearest to v (on a log scale; 0 is its own step). */
export function nearestStep(values, v) {
  if (!(v > 0)) return 0; // 0, or below the least step: the first step
  let best = 0, err = Infinity;
  values.forEach((x, i) => {
    const d = x > 0 ? Math.abs(Math.log(x / v)) : Infinity;
    if (d < err) { best = i; err = d; }
  });
  return best;
}

/** The knobs: the scenario's section and key, what the page calls it, its unit, the accepted range and default. */
export const KNOBS = [
  { section: 'robot', key: 't_switch', label: 't_switch', name: 'Mode switch time', unit: 's' },
  { section: 'robot', key: 'a_max', label: 'a_max', name: 'Max acceleration', unit: 'm/s²' },
  { section: 'planner', key: 'reverse_penalty', label: 'C_reverse', name: 'Reverse penalty', unit: '' },
  { section: 'planner', key: 'steer_penalty', label: 'C_steer', name: 'Steering penalty', unit: '' },
].map((k) => {
  const f = field(k.section === 'robot' ? ROBOT_FIELDS : [...WEIGHT_FIELDS, ...PLANNER_FIELDS], k.key);
  const min = f.ge ?? f.gt, max = f.le;
  return { ...k, min, max, def: f.def, values: ladder(min, max) };
});

const withUnit = (v, unit) => `${num(v)}${unit ? ` ${unit}` : ''}`;
const valueOf = (doc, k) => {
  const v = doc[k.section] && doc[k.section][k.key];
  return typeof v === 'number' ? v : k.def;
};

/**
 * Who wins with these results: {id, planner: multi | baseline | tie | neither, modes, text}. id names the winner and,
 * for the multi-modal planner, its path's modes in order: two results win the same way when their ids are equal.
 * Compared as the page shows them (winnerOf: hundredths, under the objective the results were planned for).
 */
export function winnerWords(rows, doc) {
  const { objective } = rowsObjective(rows);
  const { winner, only } = winnerOf(rows, objective);
  const row = (key) => rows.find((r) => r.key === key);
  const time = objective === 'time';
  const value = (r) => (time ? `${r.result.metrics.drive_time.toFixed(2)} s` : r.result.metrics.cost.toFixed(2));
  const multi = row('multi'), base = row('baseline');
  const figures = () => `${value(multi)} against ${value(base)}${time ? ' to drive as planned' : ''}`;
  if (winner === 'multi') {
    const modes = modeSequence(multi.result, doc);
    return { id: `multi:${modes}`, planner: 'multi', modes,
      text: only ? `only multi-modal finds a path (${modes}, ${time ? `${value(multi)} to drive` : `cost ${value(multi)}`})`
        : `multi-modal wins (${modes}), ${figures()}` };
  }
  if (winner === 'baseline') {
    return { id: 'baseline', planner: 'baseline', modes: 'ackermann',
      text: only ? `only Hybrid A* finds a path (${time ? `${value(base)} to drive` : `cost ${value(base)}`})`
        : `Hybrid A* wins, ${value(base)} against ${value(multi)} for multi-modal (${modeSequence(multi.result, doc)})` };
  }
  if (winner === 'tie') {
    const modes = modeSequence(multi.result, doc);
    return { id: 'tie', planner: 'tie', modes,
      text: `a tie: both ${time ? 'drive in' : 'cost'} ${value(multi)}${modes === 'ackermann' ? ', both in Ackermann alone' : ` (multi-modal: ${modes})`}` };
  }
  return { id: 'neither', planner: 'neither', modes: '', text: 'neither planner finds a path' };
}

/** "t_switch 0.5 → 3 s (C_switch 1.5 → 3.5)": what changed, in the order the sliders were moved. */
function changeWords(changes, before, after) {
  const parts = changes.map(({ knob, from, to }) => `${knob.label} ${num(from)} → ${withUnit(to, knob.unit)}`);
  const robot = changes.some((c) => c.knob.section === 'robot');
  const [c0, c1] = [robotSymbols(before).cSwitch, robotSymbols(after).cSwitch];
  return parts.join(' and ') + (robot && num(c0) !== num(c1) ? ` (C_switch ${num(c0)} → ${num(c1)})` : '');
}

/**
 * The sentence: what changed, then "the winner flipped: …" (another planner wins, or it is now a tie), "the winner
 * flipped to other modes: …" (multi-modal still wins, with a path in other modes) or "still …".
 */
export function flipSentence(changes, beforeDoc, afterDoc, before, after) {
  const what = changeWords(changes, beforeDoc, afterDoc);
  if (!before) return { verdict: 'new', text: `${what}: ${after.text}. (No result before the change to compare with.)` };
  if (before.id === after.id) return { verdict: 'still', text: `${what}: still ${after.text}; before, ${before.text}.` };
  if (before.planner === after.planner)
    return { verdict: 'flipped', text: `${what}: the winner flipped to other modes: ${after.text}; before, ${before.text}.` };
  return { verdict: 'flipped', text: `${what}: the winner flipped: now ${after.text}; before, ${before.text}.` };
}

const IDLE = 'Move a slider: both planners plan again, and this says whether the winner flips.';

export class WhatIf {
  /**
   * root: the element to fill; state: the ScenarioState; current(): do the shown results answer the scenario as it
   * is now (both planners, one request)?
   */
  constructor(root, state, current) {
    this.root = root;
    this.state = state;
    this.current = current;
    this.settled = null; // {winner, doc}: the newest results that answer the scenario as it was
    // {before, beforeDoc, changes: [{knob, from, to}], text, answered}: one change (a drag, a key step) and the
    // winner before it; during a drag each plan that answers shows its sentence, against the winner before the drag
    this.pending = null;
    this.gesture = false; // within one drag (or one key step): one undo entry
    this.own = false;
    this.build();
    state.addEventListener('change', () => {
      // another edit (a form, the map, undo, a preset): the sentence no longer speaks of the scenario shown, nor
      // do the results before it (a slider moved before they are in has nothing to compare with)
      if (!this.own) { this.settled = null; if (this.pending || this.result.dataset.verdict) this.reset(); }
      this.sync();
    });
  }

  build() {
    this.root.innerHTML = '<legend>What if… <span class="sub">each slider plans again</span></legend>';
    this.inputs = new Map();
    for (const k of KNOBS) {
      const row = document.createElement('div');
      row.className = 'what-if-row';
      const id = `what-if-${k.key}`;
      row.innerHTML = `<label for="${id}" title="${k.name}: ${num(k.min)} … ${withUnit(k.max, k.unit)}">${k.label}</label>` +
        `<input type="range" id="${id}" min="0" max="${k.values.length - 1}" step="1" data-key="${k.key}">` +
        `<output for="${id}" id="${id}-value"></output>`;
      const input = row.querySelector('input'), output = row.querySelector('output');
      input.addEventListener('input', () => this.moved(k, input));
      input.addEventListener('change', () => {
        this.gesture = false;
        if (this.pending && this.pending.answered) this.pending = null; // its last value is answered: the sentence stands
      });
      this.inputs.set(k.key, { knob: k, input, output });
      this.root.append(row);
    }
    this.cost = document.createElement('p');
    this.cost.className = 'what-if-cost';
    this.result = document.createElement('p');
    this.result.className = 'what-if-result';
    this.result.setAttribute('aria-live', 'polite');
    this.result.textContent = IDLE;
    this.root.append(this.cost, this.result);
    this.sync();
  }

  /** The sliders, their values and C_switch as the scenario has them. */
  sync() {
    const doc = this.state.doc;
    for (const { knob, input, output } of this.inputs.values()) {
      const v = valueOf(doc, knob);
      input.value = String(nearestStep(knob.values, v));
      output.value = withUnit(v, knob.unit);
      input.setAttribute('aria-valuetext', `${knob.label} = ${withUnit(v, knob.unit)}`);
    }
    const q = robotSymbols(doc);
    this.cost.textContent = `C_switch = v_ref·t_switch + v_ref²/a_max = ${num(q.vRef)}·${num(q.tSwitch)} + ${num(q.vRef)}²/${num(q.aMax)} = ${num(q.cSwitch)}`;
  }

  reset() {
    this.pending = null;
    this.result.textContent = IDLE;
    this.result.dataset.verdict = '';
  }

  /** A slider moved: the scenario takes its value (one undo entry per drag), and the sentence waits for the plans. */
  moved(knob, input) {
    const to = knob.values[Number(input.value)];
    const from = valueOf(this.state.doc, knob);
    if (to === from) return;
    if (!this.pending) this.pending = { before: this.settled && this.settled.winner, beforeDoc: this.settled ? this.settled.doc : this.state.toDoc(), changes: [] };
    this.pending.answered = false;
    this.pending.replanned = false;
    const change = this.pending.changes.find((c) => c.knob === knob);
    if (change) change.to = to; else this.pending.changes.push({ knob, from, to });
    this.pending.changes = this.pending.changes.filter((c) => c.from !== c.to);
    const apply = (d) => { d[knob.section] = d[knob.section] || {}; d[knob.section][knob.key] = to; };
    this.own = true;
    try {
      if (this.gesture) { apply(this.state.doc); this.state.changed('preview'); }
      else { this.gesture = true; this.state.edit(apply, 'what-if'); }
    } finally { this.own = false; }
    this.pending.text = this.state.toText();
    this.result.dataset.verdict = 'pending';
    this.result.textContent = this.pending.changes.length ? `${changeWords(this.pending.changes, this.pending.beforeDoc, this.state.doc)}: planning…`
      : 'Back to the values before: planning…';
  }

  /** The planners' rows shown (main.js updateMetrics): once they answer the scenario as it is, the sentence. */
  update(rows) {
    const waiting = rows.some((r) => r.state === 'pending' || r.state === 'idle');
    if (this.pending && waiting) this.pending.replanned = true; // the plans of the change are under way
    const broken = rows.find((r) => ['invalid', 'error', 'cancelled'].includes(r.state));
    if (this.pending && this.pending.replanned && broken && !waiting) {
      // no new results to compare: said so, never a guess
      this.pending = null;
      this.result.dataset.verdict = 'none';
      this.result.textContent = `No comparison: the ${broken.key === 'multi' ? 'multi-modal' : 'Hybrid A*'} plan ${broken.state === 'cancelled' ? 'was cancelled' : broken.state === 'invalid' ? 'was refused: the scenario is invalid' : 'failed'}.`;
      return;
    }
    const answered = rows.every((r) => r.state === 'done' && r.result) && this.current();
    if (!answered) return;
    const winner = winnerWords(rows, this.state.doc);
    const doc = this.state.toDoc();
    const p = this.pending;
    if (p && !p.answered && p.text === this.state.toText()) {
      p.answered = true;
      if (!this.gesture) this.pending = null;
      const s = p.changes.length ? flipSentence(p.changes, p.beforeDoc, doc, p.before, winner)
        : { verdict: 'still', text: `Back to the values before: ${winner.text}.` };
      this.result.textContent = s.text;
      this.result.dataset.verdict = s.verdict;
    }
    if (!this.pending) this.settled = { winner, doc };
  }
}
