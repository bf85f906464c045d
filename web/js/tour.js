// The guided tour: five steps on two presets, from Ackermann steering alone to a plan that turns in place. Each
// step loads its preset (and the modes it starts from), says what to do, outlines the control it asks for, and
// watches the page's own state — the modes ticked, the plans that arrived for the world shown, the player's time,
// the tab, the "Why this path won" dialog — until the user has done it; then it says what happened, in numbers
// computed from the plans shown. A non-modal panel (role="dialog", aria-modal false): the page stays usable
// behind it, Escape or × closes it, Back and Next move between the steps.
import { coverCost, mapBoxes, placeBox } from './clear-place.js';
import { DEFAULT_MODES, failureMessage } from './config.js';
import { COST_TERMS, roundedTerms } from './metrics.js';
import { NOTATION, robotSymbols } from './paper-symbols.js';
import { robotOf } from './robot-draw.js';
import { currentPlan } from './scene.js';

/** The presets of the tour: a side-parking slot where Ackermann alone needs a reversal, and a closet to turn in. */
export const TOUR_PRESETS = { parking: 'env2-s1', closet: 'demo-spin' };

const f2 = (v) => v.toFixed(2);
/**
 * The weight (per px²) of what the panel must never cover (the outlined controls, the Now card, the map's robots
 * and paths): 1 px² of it weighs more than all the rest the panel could cover (its area at weight ≤ MENTIONED).
 */
const HARD = 1e7;
/** The weight of what a step's text is about without outlining it (its `mentions`): kept clear unless it cannot be. */
const MENTIONED = 50;
/** The weight of the wheel plots: what the robot's wheels did, the page's own lesson, rather not covered. */
const PLOTS = 20;
const plural = (n, one, many = `${one}s`) => `${n} ${n === 1 ? one : many}`;
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));

/** The modes a plan was asked for (its request's planner.modes, or the default three). */
const requestModes = new WeakMap();
export function modesOf(plan) {
  if (!plan) return [];
  let modes = requestModes.get(plan.job);
  if (!modes) {
    const planner = JSON.parse(plan.job.args[0].text).planner || {};
    modes = planner.modes || DEFAULT_MODES;
    requestModes.set(plan.job, modes);
  }
  return modes;
}

/** A planner's plan that answers the newest request for the world shown, or null while one is on its way. */
function freshPlan(app, kind) {
  const p = currentPlan(app, kind);
  const row = app.rows[kind];
  return p && row.state === 'done' && row.result === p.result && p.job.gen === app.gen ? p : null;
}

/** How far a path turns in place (spin): Σ|Δθ| between its spin waypoints [rad]. */
export function spinTurn(result) {
  const w = result.waypoints;
  let turn = 0;
  for (let i = 1; i < w.length; i++)
    if (w[i].mode === 'spin' && w[i - 1].mode === 'spin' && w[i].x === w[i - 1].x && w[i].y === w[i - 1].y) turn += Math.abs(wrap(w[i].theta - w[i - 1].theta));
  return turn;
}

/** Metres a path drives in a mode. */
const metresIn = (result, mode) => result.segments.filter((s) => s.mode === mode).reduce((a, s) => a + s.length, 0);

/** "0.58 m longer" / "3.20 m shorter" / "as long", comparing a with b. */
function longer(a, b) {
  const d = Number(f2(a)) - Number(f2(b));
  if (Math.abs(d) < 0.005) return 'as long as';
  return `${f2(Math.abs(d))} m ${d > 0 ? 'longer' : 'shorter'} than`;
}
function cheaper(a, b) {
  const d = Number(f2(a)) - Number(f2(b));
  if (Math.abs(d) < 0.005) return 'costs the same as';
  return `costs ${f2(Math.abs(d))} ${d > 0 ? 'more' : 'less'} than`;
}

/** One sentence on a single path: length, cost, reversals, switches. */
function pathWords(r) {
  const m = r.metrics;
  return `${f2(m.length)} m, cost ${f2(m.cost)}, ${plural(m.reversals, 'reversal')}, ${plural(m.switches, 'mode switch', 'mode switches')}`;
}

/** The first mode switch of a plan's timeline: {t0, t1, from, to, segment} or null. */
export function firstSwitch(plan) {
  const d = plan && plan.timeline && plan.timeline.dwells ? plan.timeline.dwells.find((x) => x.phase === 'switch') : null;
  return d || null;
}

/** A path's cost terms in hundredths as the Cost split shows them (rounded to add up to the shown cost). */
function shownTerms(metrics) {
  const rounded = roundedTerms(metrics.cost_terms, metrics.cost);
  return rounded || COST_TERMS.map(({ key }) => Math.round((metrics.cost_terms[key] || 0) * 100));
}

/** "a, b and c" */
const and = (items) => (items.length < 2 ? items.join('') : `${items.slice(0, -1).join(', ')} and ${items.at(-1)}`);

/**
 * What the multi-modal path saves and pays over Ackermann alone's, term by term as the Cost split shows them,
 * largest first: {text, saves: [keys], pays: [keys], delta: {key: hundredths saved}}.
 */
export function termComparison(multi, base) {
  const a = shownTerms(multi.metrics), b = shownTerms(base.metrics);
  const rows = COST_TERMS.map(({ key, noun, formula }, i) => ({ key, noun, formula, d: b[i] - a[i] }));
  const saves = rows.filter((r) => r.d > 0).sort((x, y) => y.d - x.d);
  const pays = rows.filter((r) => r.d < 0).sort((x, y) => x.d - y.d);
  const words = (items, join) => and(items.map((r) => join(f2(Math.abs(r.d) / 100), `${r.noun} (${r.formula})`)));
  let text = `The multi-modal path ${cheaper(multi.metrics.cost, base.metrics.cost)} Ackermann alone’s (${f2(multi.metrics.cost)} against ${f2(base.metrics.cost)}).`;
  if (saves.length) text += ` It saves ${words(saves, (v, t) => `${v} on ${t}`)}`;
  if (pays.length) text += `${saves.length ? '; it pays' : ' It pays'} ${words(pays, (v, t) => `${v} more for ${t}`)}`;
  if (saves.length || pays.length) text += '.';
  return { text, saves: saves.map((r) => r.key), pays: pays.map((r) => r.key), delta: Object.fromEntries(rows.map((r) => [r.key, r.d])) };
}

/**
 * The steps. Each has its preset, `modes(current)` → the modes it starts from (null: keep them), `targets`
 * (selectors of the controls it asks for, outlined), `mentions` (selectors of what else its text is about, kept
 * clear), `todo(ctx)` (the instruction), `check(ctx)` → {done, hint, result}: whether the user has done it, what is
 * missing, and what happened.
 */
const STEPS = [
  {
    id: 'ackermann', preset: TOUR_PRESETS.parking, title: 'Ackermann steering alone',
    modes: () => null,
    targets: () => ['#mode-lateral', '#mode-parallel'],
    todo: () => `This is <b>${TOUR_PRESETS.parking}</b>: side parking into a kerbside slot between two parked robots. Under
      <b>Motion modes</b>, untick <b>lateral</b> and <b>parallel</b>, so that the planner may only steer as a car-like robot does (Ackermann).`,
    check({ app, modes }) {
      if (modes.length !== 1 || modes[0] !== 'ackermann') {
        const extra = modes.filter((m) => m !== 'ackermann');
        return { done: false, hint: extra.length ? `Still ticked besides ackermann: ${extra.join(', ')}.` : 'Tick ackermann again: it is the mode this step keeps.' };
      }
      const plan = freshPlan(app, 'multi');
      if (!plan || modesOf(plan).join() !== 'ackermann') return { done: false, hint: 'Planning with Ackermann alone…' };
      const r = plan.result, d = app.state.doc;
      if (!r.success) return { done: true, result: `Ackermann alone finds no path here: ${failureMessage(r, d.planner)}` };
      const straight = Math.hypot(d.goal.x - d.start.x, d.goal.y - d.start.y);
      return { done: true, result: `Ackermann alone gets there in ${pathWords(r)}; the straight line from start to goal is
        ${f2(straight)} m. ${r.metrics.reversals ? `Each reversal is a stop to back up: a car cannot slide into the gap.` : ''}` };
    },
  },
  {
    id: 'lateral', preset: TOUR_PRESETS.parking, title: 'Enable lateral',
    modes: (current) => (current.includes('lateral') ? ['ackermann'] : null),
    targets: () => ['#mode-lateral'],
    todo: () => `Tick <b>lateral</b>: the robot may also drive sideways, its four wheels turned across the body. The grey dashed
      path stays Ackermann alone (the baseline).`,
    check({ app, modes }) {
      if (!modes.includes('lateral')) return { done: false, hint: modes.includes('parallel') ? 'Parallel is ticked; this step asks for lateral.' : 'Lateral is not ticked yet.' };
      const multi = freshPlan(app, 'multi'), base = freshPlan(app, 'baseline');
      if (!multi || !modesOf(multi).includes('lateral') || !base) return { done: false, hint: 'Planning with lateral…' };
      const m = multi.result, b = base.result;
      if (!m.success) return { done: true, result: `With lateral the planner finds no path either: ${failureMessage(m, app.state.doc.planner)}` };
      const sideways = metresIn(m, 'lateral');
      const how = sideways > 0 ? ` It drives ${f2(sideways)} m sideways in lateral.` : ' It does not use lateral here.';
      if (!b.success) return { done: true, result: `Ackermann alone found no path; with lateral: ${pathWords(m)}.${how}` };
      return { done: true, result: `The multi-modal plan is ${longer(m.metrics.length, b.metrics.length)} Ackermann-only
        (${f2(m.metrics.length)} m against ${f2(b.metrics.length)} m) and ${cheaper(m.metrics.cost, b.metrics.cost)} it
        (${f2(m.metrics.cost)} against ${f2(b.metrics.cost)}), with ${plural(m.metrics.reversals, 'reversal')} instead of
        ${b.metrics.reversals} and ${plural(m.metrics.switches, 'mode switch', 'mode switches')}.${how}` };
    },
  },
  {
    id: 'switch', preset: TOUR_PRESETS.parking, title: 'Watch the switch',
    modes: (current) => (current.includes('lateral') ? null : ['ackermann', 'lateral']),
    rewind: true,
    targets: ({ app }) => (app.ui.tab !== 'plan' ? ['.tabs [data-tab="plan"]'] : app.ui.animate === 'baseline' ? ['#animate-which'] : ['#btn-play', '#scrubber']),
    todo: ({ sw }) => `Press <b>▶</b> (or Space) and watch the robot${sw ? ` up to ${f2(sw.t1)} s` : ''}: where it changes mode it stops,
      turns its wheels, and drives off in the new mode. Dragging the scrubber past the switch counts too.`,
    check({ app, modes, seen, sw }) {
      if (app.ui.tab !== 'plan') return { done: false, hint: 'Open the Plan & animate tab to see the robot.' };
      if (!modes.includes('lateral')) return { done: false, hint: 'Tick lateral again: this step watches its switch.' };
      const plan = freshPlan(app, 'multi');
      if (!plan || !modesOf(plan).includes('lateral')) return { done: false, hint: 'Planning…' };
      if (!sw) return { done: true, result: 'This plan has no mode switch: the robot keeps one mode all the way.' };
      if (app.ui.animate === 'baseline') return { done: false, hint: 'The robot drives the baseline: choose Robot: multi-modal.' };
      // (a hint that stays the same while the time runs: the status is a live region)
      if (!seen.before || app.player.t < sw.t1) return { done: false, hint: `The switch is at ${f2(sw.t0)} s: play, or drag the scrubber, past ${f2(sw.t1)} s.` };
      const a = plan.timeline.sampleAt(sw.t0).wheels, b = plan.timeline.sampleAt(sw.t1).wheels;
      const turn = Math.max(...a.map((w, i) => Math.abs(wrap(b[i].angle - w.angle)))) * 180 / Math.PI;
      const seg = plan.timeline.segments ? plan.timeline.segments[sw.segment] : null;
      const q = robotSymbols(app.state.doc);
      const c = sw.t0 === 0 ? q.cSwitchStart : q.cSwitch;
      return { done: true, result: `At ${f2(sw.t0)} s the robot stopped and stood for ${f2(sw.t1 - sw.t0)} s while its wheels turned by up
        to ${turn.toFixed(1)}°, from ${sw.from} to ${sw.to}${seg && seg.length ? `; then it drove ${f2(seg.length)} m in ${sw.to}` : ''}.
        The cost charges each such stop C_switch = v_ref·t_switch + v_ref²/a_max = ${f2(c)}${sw.t0 === 0 ? ' (at the start, where the robot only speeds up)' : ''}.` };
    },
  },
  {
    id: 'cost', preset: TOUR_PRESETS.parking, title: 'Compare the cost terms',
    modes: (current) => (current.includes('lateral') ? null : ['ackermann', 'lateral']),
    targets: () => ['#btn-why', '#cost-split'],
    mentions: ['#metrics', '#objective-summary', '#why-won'], // the costs it compares, and the sentence on them
    todo: () => `Both planners minimise one cost, g(n): length plus a price for reversing, steering, steer changes, cusps and mode
      switches. The <b>Cost split</b> in the Comparison card shows it per planner; press <b>Why this path won…</b> for the terms side by side.`,
    check({ app, modes, seen }) {
      if (!modes.includes('lateral')) return { done: false, hint: 'Tick lateral again: this step compares its plan with Ackermann alone.' };
      const multi = freshPlan(app, 'multi'), base = freshPlan(app, 'baseline');
      if (!multi || !base || !modesOf(multi).includes('lateral')) return { done: false, hint: 'Planning…' };
      if (!seen.why) return { done: false, hint: 'The dialog has not been opened yet.' };
      if (!multi.result.success || !base.result.success)
        return { done: true, result: multi.result.success ? 'Ackermann alone has no path to compare with: the dialog lists the multi-modal path’s terms.' : 'The multi-modal planner has no path to compare.' };
      return { done: true, result: termComparison(multi.result, base.result).text, note: 'indicator' };
    },
  },
  {
    id: 'spin', preset: TOUR_PRESETS.closet, title: 'Try spin',
    // from Ackermann alone (what the closet is hard for), so that the spin plan is compared with the baseline's own
    modes: (current) => (current.includes('spin') ? ['ackermann'] : null),
    targets: () => ['#mode-spin'],
    todo: ({ before }) => `This is <b>${TOUR_PRESETS.closet}</b>: a closet too small to turn around in by steering.
      ${before ? `Without spin (${before.modes.join() === 'ackermann' ? 'Ackermann alone' : and(before.modes)}) the plan is ${pathWords(before.result)}.` : ''} Tick <b>spin</b> under Motion modes: the robot may turn on the spot,
      its wheels tangent to the circle through all four.`,
    check({ app, modes, before }) {
      if (!modes.includes('spin')) return { done: false, hint: 'Spin is not ticked yet.' };
      const plan = freshPlan(app, 'multi');
      if (!plan || !modesOf(plan).includes('spin')) return { done: false, hint: 'Planning with spin…' };
      const r = plan.result;
      if (!r.success) return { done: false, hint: `No path with spin: ${failureMessage(r, app.state.doc.planner)}` };
      if (!r.segments.some((s) => s.mode === 'spin')) return { done: false, hint: 'The new plan does not turn in place here.' };
      const ref = before && before.result.success ? before.result : null;
      const base = freshPlan(app, 'baseline');
      const turned = `The robot turns ${(spinTurn(r) * 180 / Math.PI).toFixed(1)}° in place`;
      if (ref) return { done: true, result: `${turned}: the plan ${cheaper(r.metrics.cost, ref.metrics.cost)} the one without spin
        (${f2(r.metrics.cost)} against ${f2(ref.metrics.cost)}) and is ${longer(r.metrics.length, ref.metrics.length)} it
        (${f2(r.metrics.length)} m against ${f2(ref.metrics.length)} m), with ${plural(r.metrics.reversals, 'reversal')} instead of ${ref.metrics.reversals}.` };
      if (base && base.result.success) return { done: true, result: `${turned}: the plan ${cheaper(r.metrics.cost, base.result.metrics.cost)} Ackermann alone’s (${f2(r.metrics.cost)} against ${f2(base.result.metrics.cost)}).` };
      return { done: true, result: `${turned}: ${pathWords(r)}.` };
    },
  },
];

/**
 * Scrolls the nearest scrolling column (the sidebar, the results) so that the elements are in it, and the page only
 * when they are still out of the window: never the page for controls their column can show.
 */
function reveal(els) {
  let box = els[0].parentElement;
  while (box && box !== document.body && !(/(auto|scroll)/.test(getComputedStyle(box).overflowY) && box.scrollHeight > box.clientHeight)) box = box.parentElement;
  const span = () => {
    const rs = els.map((el) => el.getBoundingClientRect());
    return { top: Math.min(...rs.map((r) => r.top)), bottom: Math.max(...rs.map((r) => r.bottom)) };
  };
  if (box && box !== document.body) {
    // the part of the column in the window
    const b = box.getBoundingClientRect(), top = Math.max(b.top, 0), bottom = Math.min(b.bottom, window.innerHeight);
    const r = span();
    if (r.bottom > bottom) box.scrollTop += r.bottom - bottom + 8;
    const r2 = span();
    if (r2.top < top) box.scrollTop -= top - r2.top + 8;
  }
  const r = span();
  if (r.bottom > window.innerHeight) window.scrollBy(0, Math.min(r.top - 8, r.bottom - window.innerHeight + 8));
  else if (r.top < 0) window.scrollBy(0, r.top - 8);
}

/**
 * The part of an element that its scrolling (or clipping) ancestors show, in window px: {left, top, right, bottom,
 * width, height} (width or height ≤ 0: none of it shows).
 */
function shownRect(el) {
  let { left, top, right, bottom } = el.getBoundingClientRect();
  for (let box = el.parentElement; box && box !== document.body; box = box.parentElement) {
    const style = getComputedStyle(box);
    // a box that shows all it holds clips nothing, nor does `display: contents` (it has no box of its own)
    if (style.display === 'contents' || (style.overflowX === 'visible' && style.overflowY === 'visible')) continue;
    const b = box.getBoundingClientRect();
    left = Math.max(left, b.left); top = Math.max(top, b.top); right = Math.min(right, b.right); bottom = Math.min(bottom, b.bottom);
  }
  return { left, top, right, bottom, width: right - left, height: bottom - top };
}

export class Tour {
  /** app: window.quadsteerDemo (with app.loadPreset(name) → Promise<bool>); opener: the top bar's Tour button. */
  constructor(app, opener) {
    this.app = app;
    this.opener = opener;
    this.steps = STEPS;
    this.index = 0;
    this.worlds = {}; // preset → its world key as the tour loaded it
    this.status = STEPS.map(() => ({ done: false, result: '' }));
    this.seen = {}; // what the user did during the current step: {before (time before the switch), why (dialog opened)}
    this.before = null; // the closet's plan without spin
    this.entering = 0;
    this.timer = 0;
    this.targets = [];
    this.panel = this.build();
    document.body.append(this.panel);
    opener.setAttribute('aria-expanded', 'false');
    opener.setAttribute('aria-controls', this.panel.id);
    opener.addEventListener('click', () => (this.isOpen ? this.close() : this.open()));
    const why = document.querySelector('#why-dialog');
    if (why) new MutationObserver(() => { if (why.open && this.isOpen && this.step.id === 'cost' && this.onWorld()) this.seen.why = true; this.tick(); })
      .observe(why, { attributes: true, attributeFilter: ['open'] });
    window.addEventListener('resize', () => this.isOpen && this.place());
    // what was loaded last (a preset, or another scenario) and its world: to name what the page shows instead
    this.loaded = { preset: app.currentPreset, world: null };
    app.state.addEventListener('change', (e) => {
      if (e.detail.kind === 'load') this.loaded = { preset: app.currentPreset, world: app.state.worldKey() };
    });
    // Escape with the focus nowhere (on the page's body) closes the tour too; a dialog open keeps it for itself
    document.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.isOpen && !e.defaultPrevented && document.activeElement === document.body && !document.querySelector('dialog[open]')) {
        e.preventDefault();
        this.close();
      }
    });
  }

  get isOpen() { return !this.panel.hidden; }
  get step() { return this.steps[this.index]; }

  build() {
    const panel = document.createElement('section');
    panel.id = 'tour-panel';
    panel.className = 'tour-panel';
    panel.hidden = true;
    panel.setAttribute('role', 'dialog');
    panel.setAttribute('aria-modal', 'false');
    panel.setAttribute('aria-labelledby', 'tour-title');
    panel.innerHTML = `<header class="tour-head"><h2 id="tour-title">Tour <span class="tour-count"></span></h2>
        <button type="button" class="tour-close" aria-label="Close the tour" title="Close the tour (Esc)">×</button></header>
      <h3 class="tour-step-title"></h3>
      <p class="tour-todo"></p>
      <p class="tour-notice" hidden><span></span> <button type="button" class="tour-reload"></button></p>
      <p class="tour-status" role="status" aria-live="polite"></p>
      <p class="tour-note notation" hidden></p>
      <footer class="tour-foot"><button type="button" class="tour-back">‹ Back</button><button type="button" class="tour-next"></button></footer>`;
    const q = (s) => panel.querySelector(s);
    this.el = { count: q('.tour-count'), title: q('.tour-step-title'), todo: q('.tour-todo'), notice: q('.tour-notice'),
      noticeText: q('.tour-notice span'), reload: q('.tour-reload'), status: q('.tour-status'), note: q('.tour-note'), back: q('.tour-back'), next: q('.tour-next') };
    q('.tour-close').addEventListener('click', () => this.close());
    this.el.back.addEventListener('click', () => this.go(this.index - 1));
    this.el.next.addEventListener('click', () => (this.index === this.steps.length - 1 ? this.finish() : this.go(this.index + 1)));
    this.el.reload.addEventListener('click', () => this.enter(true));
    panel.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') { e.preventDefault(); e.stopPropagation(); this.close(); }
    });
    return panel;
  }

  open() {
    if (this.isOpen) return;
    this.panel.hidden = false;
    this.opener.setAttribute('aria-expanded', 'true');
    this.opener.classList.add('active');
    this.go(this.index);
    clearInterval(this.timer);
    this.timer = setInterval(() => this.tick(), 120);
    this.panel.querySelector('.tour-next').focus();
  }

  /** The last step's Finish: closes the tour; opened again, it starts over. */
  finish() {
    this.close();
    this.index = 0;
    this.status = STEPS.map(() => ({ done: false, result: '' }));
  }

  close() {
    if (!this.isOpen) return;
    this.panel.hidden = true;
    clearInterval(this.timer);
    this.highlight([]);
    this.opener.setAttribute('aria-expanded', 'false');
    this.opener.classList.remove('active');
    this.opener.focus();
  }

  /**
   * Goes to step i: sets up its preset and modes, then watches. The page and the results column start each step at
   * their top — the map, the player and the Now card, where the robot drives — and scroll on only to what the step
   * outlines (the cost step's Cost split would otherwise keep the Now card out of view in the spin step after it).
   */
  go(i) {
    this.index = Math.max(0, Math.min(this.steps.length - 1, i));
    const results = document.querySelector('.results');
    if (results) results.scrollTop = 0;
    window.scrollTo(0, 0);
    this.render();
    this.enter(false);
  }

  /** The world shown is the one of the step's preset (as the tour loaded it). */
  onWorld() {
    const key = this.worlds[this.step.preset];
    return key !== undefined && key === this.app.state.worldKey();
  }

  /** Loads the step's preset unless it is shown already (or always: reload), then sets the modes it starts from. */
  async enter(reload) {
    const token = ++this.entering, step = this.step, app = this.app;
    const shown = app.currentPreset === step.preset || this.onWorld();
    if (reload || !shown) {
      this.busy = true;
      await app.ready;
      if (token !== this.entering) return;
      const loaded = await app.loadPreset(step.preset);
      if (token !== this.entering) return;
      this.busy = false;
      if (!loaded) { this.el.status.textContent = `The preset ${step.preset} is not available.`; return; }
    }
    this.busy = false;
    this.worlds[step.preset] = app.state.worldKey();
    const modes = step.modes(app.state.modes);
    if (modes) {
      app.state.edit((d) => {
        d.planner = { ...(d.planner || {}) };
        if (modes.length === DEFAULT_MODES.length && DEFAULT_MODES.every((m) => modes.includes(m))) delete d.planner.modes;
        else d.planner.modes = modes;
      }, 'param');
    }
    if (step.id === 'spin') this.before = null;
    if (step.rewind) app.player.scrub(0);
    this.seen = {}; // from here, on the step's world (no step is checked, nor the dialog seen, before it is shown)
    this.render();
    this.tick();
    this.place();
  }

  context() {
    const app = this.app;
    const plan = freshPlan(app, 'multi');
    return { app, modes: app.state.modes, seen: this.seen, before: this.before, sw: plan && modesOf(plan).includes('lateral') ? firstSwitch(plan) : null };
  }

  /** Looks at the page: is the step done? Called every 120 ms while the tour is open, and on the events it watches. */
  tick() {
    if (!this.isOpen) return;
    this.looks = (this.looks || 0) + 1; // how often it looked (the tests wait for a look, never for a time)
    const step = this.step, st = this.status[this.index], app = this.app;
    const on = this.onWorld();
    if (on && step.id === 'spin') {
      // the closet's plan without spin, to compare the spin plan with
      const p = freshPlan(app, 'multi');
      if (p && !modesOf(p).includes('spin') && p.result.success) this.before = { result: p.result, modes: modesOf(p) };
    }
    const ctx = this.context();
    if (on && step.id === 'switch' && ctx.sw && app.player.t < ctx.sw.t1 && app.ui.animate !== 'baseline') this.seen.before = true;
    let hint = '';
    if (!st.done && on) {
      const c = step.check(ctx);
      if (c.done) { st.done = true; st.result = c.result.replace(/\s+/g, ' ').trim(); st.note = c.note || ''; } else hint = c.hint;
    }
    this.show(on, hint, ctx);
    if (this.panel.offsetHeight !== this.placedHeight) this.place(); // its text grew or shrank: still in the window
    // the map drawn anew (a plan arrived, the view moved): placed again if it now covers a robot or a path
    else if (app.views && app.views.main && app.views.main.drawn !== this.placedDrawn) this.place(true);
  }

  render() {
    const step = this.step;
    this.el.count.textContent = `step ${this.index + 1} of ${this.steps.length}`;
    this.el.title.textContent = step.title;
    this.panel.dataset.step = step.id;
    const lost = document.activeElement === this.el.back && this.index === 0;
    this.el.back.disabled = this.index === 0;
    if (lost) this.el.next.focus(); // a button that goes off keeps no focus: it goes to Next, still in the panel
    this.lastTodo = '';
    this.show(this.onWorld(), '', this.context());
  }

  show(on, hint, ctx) {
    const step = this.step, st = this.status[this.index], app = this.app;
    const todo = step.todo(ctx).replace(/\s+/g, ' ');
    if (todo !== this.lastTodo) { this.el.todo.innerHTML = todo; this.lastTodo = todo; }
    // another preset, or the map, start or goal edited: the step cannot be checked here
    const off = !on && !st.done && this.worlds[step.preset] !== undefined;
    if (off) {
      const { preset, world } = this.loaded, same = world === app.state.worldKey();
      const other = same && preset && preset !== step.preset ? `the preset ${preset}` : same && !preset ? 'another scenario' : 'a changed map, start or goal';
      this.setText(this.el.noticeText, `This step is about ${step.preset}, but the page now shows ${other}.`);
      this.setText(this.el.reload, `Load ${step.preset} again`);
    }
    this.el.notice.hidden = !off;
    this.panel.dataset.state = st.done ? 'done' : off ? 'off' : 'todo';
    this.setText(this.el.status, st.done ? `✓ ${st.result}` : off ? '' : hint);
    const note = st.done && st.note ? st.note : '';
    this.el.note.hidden = !note;
    this.el.note.dataset.symbol = note;
    this.setText(this.el.note, note ? NOTATION[note] : '');
    this.setText(this.el.next, this.index === this.steps.length - 1 ? 'Finish' : st.done ? 'Next ›' : 'Skip ›');
    this.el.next.classList.toggle('primary', st.done);
    this.highlight(st.done ? [] : step.targets(ctx));
  }

  setText(el, text) { if (el.textContent !== text) el.textContent = text; }

  /** Outlines the controls the step asks for (a checkbox: its label), opening the panel that holds them. */
  highlight(selectors) {
    const els = selectors.map((s) => document.querySelector(s)).filter(Boolean)
      .map((el) => (el instanceof HTMLInputElement && el.type === 'checkbox' && el.closest('label')) || el);
    if (els.length === this.targets.length && els.every((el, i) => el === this.targets[i])) return;
    this.targets.forEach((el) => el.classList.remove('tour-target'));
    this.targets = els;
    for (const el of els) {
      el.classList.add('tour-target');
      const details = el.closest('details');
      if (details && !details.open) details.open = true;
    }
    if (els.length) reveal(els);
    this.place();
  }

  /**
   * What the panel must leave clear, in window px (clear-place.js): the outlined controls and the *Now* card
   * (weight HARD), the map's start and goal robots, their labels and the paths with the robot driving them (HARD);
   * and, if it must, rather the rest of the map than its legend, scale bar and axis labels, the first-use hint, the
   * player, the wheel plots or what the step's text is about (its `mentions`).
   */
  keepClear() {
    const out = [];
    // clipped: only the part its scrolled columns show (a soft box; the hard ones are kept clear whole)
    const add = (el, pad, weight, what, clipped = false) => {
      if (!el || !el.checkVisibility()) return;
      const r = clipped ? shownRect(el) : el.getBoundingClientRect();
      if (r.width > 0 && r.height > 0) out.push({ x0: r.left - pad, y0: r.top - pad, x1: r.right + pad, y1: r.bottom + pad, weight, what });
    };
    for (const el of this.targets) add(el, 6, HARD, 'target');
    add(document.querySelector('.now-card'), 4, HARD, 'now');
    add(document.querySelector('#drag-hint'), 4, 30, 'hint');
    add(document.querySelector('.playbar'), 0, 3, 'player');
    add(document.querySelector('#plots'), 4, PLOTS, 'plots', true);
    for (const sel of this.step.mentions || []) add(document.querySelector(sel), 4, MENTIONED, 'mentioned', true);
    const view = this.app.views && this.app.views.main;
    this.placedDrawn = view && view.drawn;
    if (view && view.drawn && view.canvas.checkVisibility()) {
      const c = view.canvas.getBoundingClientRect(), vp = view.vp, robot = robotOf(this.app.state.doc);
      add(view.canvas, 0, 1, 'map');
      const reach = (Math.hypot(robot.length, robot.width) / 2) / vp.px(1);
      for (const b of mapBoxes(view, this.app.state.doc, { gap: 6, reach: reach + 10, pathPad: reach, chrome: 30, robots: HARD, path: HARD })) {
        // the part on the canvas, in window px
        const x0 = Math.max(0, b.x0), y0 = Math.max(0, b.y0), x1 = Math.min(c.width, b.x1), y1 = Math.min(c.height, b.y1);
        if (x1 > x0 && y1 > y0) out.push({ x0: c.left + x0, y0: c.top + y0, x1: c.left + x1, y1: c.top + y1, weight: b.weight, what: b.what });
      }
    }
    return out;
  }

  /**
   * Puts the panel where it covers none of what keepClear names: the first window corner (bottom right, bottom left,
   * top right, top left, below the top bar) that covers none of it, else the clear place nearest the window's edge,
   * else the place that covers least. `keep`: it stays where it is if that covers nothing it must not.
   */
  place(keep = false) {
    if (!this.isOpen) return;
    const p = this.panel, w = p.offsetWidth, h = p.offsetHeight, W = document.documentElement.clientWidth, H = window.innerHeight, m = 12;
    this.placedHeight = h;
    const top = Math.min(H - h - m, (document.querySelector('.topbar')?.getBoundingClientRect().bottom ?? 0) + m);
    const boxes = this.keepClear();
    const x = parseFloat(p.style.left), y = parseFloat(p.style.top);
    if (keep && Number.isFinite(x) && Number.isFinite(y) && coverCost({ x0: x, y0: y, x1: x + w, y1: y + h }, boxes.filter((b) => b.weight >= HARD)) < HARD) return;
    const best = placeBox(w, h, { x0: m, y0: Math.max(0, top), x1: W - m, y1: H - m }, boxes,
      { corners: ['bottom-right', 'bottom-left', 'top-right', 'top-left'], step: 16 });
    p.dataset.place = best.name;
    p.style.left = `${Math.max(0, Math.round(best.x))}px`;
    p.style.top = `${Math.max(0, Math.round(best.y))}px`;
  }
}
