// Wires the page together: the scenario state, the three workers (multi-modal plan, baseline plan, tools), the
// map views and editor, the player and plots, the forms, the teaching tabs and dialogs, files and the URL hash.
import { animationTarget, buildScene, currentPlan, currentTracking, shownPlan } from './scene.js';
import { failureMessage, objectiveOf, reasonLabel } from './config.js';
import { CostBreakdown, termWeights } from './cost-breakdown.js';
import { CurveExplorer } from './curves.js';
import { DragHint } from './drag-hint.js';
import { TOOLS, WorldEditor } from './editor.js';
import { download, pathToCsv, pickFile, trajectoryToCsv } from './files.js';
import { ParamForms } from './forms.js';
import { Intro } from './intro.js';
import { KinematicsPlayground } from './kinematics.js';
import { escapeHtml, renderCostSplit, renderMetrics, renderObjective, renderSearch, renderTrajectory } from './metrics.js';
import { modalOpen } from './modal.js';
import { nowCard, nowLine } from './now-readout.js';
import { HIGHLIGHT_EVENT } from './path-highlight.js';
import { PathProbe } from './path-probe.js';
import { PlanRunner } from './planning.js';
import { WheelPlots } from './plots.js';
import { PrimitivesView } from './primitives.js';
import { SearchSteps } from './search-steps.js';
import { Player, buildTimeline } from './animation.js';
import { gridOf } from './raster.js';
import { rasterImage } from './render.js';
import { robotOf } from './robot-draw.js';
import { ScenarioState, blankScenario } from './state.js';
import { TAB_KEYS, TabBar } from './tabs.js';
import { decodeHash, encodeHash, presetHash } from './url-hash.js';
import { TrackControl } from './track-control.js';
import { Tour } from './tour.js';
import { NOISE_LEVELS, checkSeed, renderTracking } from './tracking.js';
import { WhatIf } from './what-if.js';
import { WheelView } from './wheel-view.js';
import { WorldView } from './world-view.js';
import { PlannerWorker } from './worker-client.js';

const $ = (sel) => document.querySelector(sel);
const DEFAULT_PRESET = 'env1-s1';

// ---- state and workers ------------------------------------------------------------------------------------
const state = new ScenarioState();
const workers = { multi: new PlannerWorker('multi'), baseline: new PlannerWorker('baseline'), tools: new PlannerWorker('tools', { lazy: true }) };
const app = {
  state, workers,
  plans: { multi: null, baseline: null }, // {result, job, ms, world, timeline}; world: the worker 'built' or 'reused' it
  rows: { multi: { state: 'idle' }, baseline: { state: 'idle' } },
  gen: 0,
  planCount: 0,
  ui: { compare: 'overlay', trace: false, footprints: false, arrows: false, raw: false, animate: 'multi', tab: 'plan',
    track: false, noise: 'default', seed: 1 },
  perf: { firstPlanDrawnMs: null, replans: [], planLog: [] }, // planLog: {kind, gen, event: 'start' | 'answer', at}
  presets: [],
  currentPreset: '',
  version: null,
  errors: [],
  // false: a plan that arrives waits at t = 0 instead of playing (a test that must look at the tour's switch step
  // before the robot has driven past the switch; on a loaded machine it can take a second to look)
  autoplay: true,
};
window.quadsteerDemo = app;
// the view options as the page starts: a preset link names only those that differ (url-hash.js presetHash)
const UI_DEFAULTS = { ...app.ui };
const LINK_UI = ['compare', 'trace', 'footprints', 'arrows', 'raw', 'animate', 'track', 'noise', 'seed'];

/** A scenario carrying only the robot and the curve weights: for curve() and wheelStates(), which read no map. */
function robotScenarioText() {
  const d = state.doc, p = d.planner || {};
  const planner = {};
  for (const k of ['reverse_penalty', 'steer_penalty', 'steer_change_penalty', 'direction_change_penalty'])
    if (p[k] !== undefined) planner[k] = p[k];
  return JSON.stringify({ map: { width: 10, height: 10 }, start: { x: 1, y: 1, theta: 0 }, goal: { x: 2, y: 2, theta: 0 }, robot: d.robot || {}, planner });
}

/** The baseline's scenario: the same problem, the paper's Hybrid A* (modes ["ackermann"], as `plan --baseline`). */
function baselineText() {
  const d = state.toDoc();
  d.planner = { ...(d.planner || {}), modes: ['ackermann'] };
  d.start = { ...d.start, mode: 'ackermann' };
  if (d.goal.mode) d.goal = { ...d.goal, mode: 'ackermann' };
  return JSON.stringify(d);
}

const validate = (text) => workers.tools.call('validate', text);

// ---- views ------------------------------------------------------------------------------------------------
let raster = null, rasterKey = '';
function rasterFor() {
  const cells = state.cells;
  if (!cells || !cells.some((v) => v)) return null;
  const g = gridOf(state.doc.map);
  const key = `${state.rasterVersion}:${g.cols}x${g.rows}`;
  if (key !== rasterKey) { raster = rasterImage(cells, g); rasterKey = key; }
  return raster;
}

const mainView = new WorldView($('#map'), () => buildScene(app, 'main', rasterFor()));
const baseView = new WorldView($('#map-base'), () => buildScene(app, 'base', rasterFor()));
mainView.linked = [baseView];
baseView.linked = [mainView];
const editor = new WorldEditor(mainView, state);
mainView.overlays.push((ctx, vp) => editor.drawOverlay(ctx, vp));
const baseEditor = new WorldEditor(baseView, state);
baseView.overlays.push((ctx, vp) => baseEditor.drawOverlay(ctx, vp));
const editors = [editor, baseEditor];
// the path readout under the pointer (and at the robot, from the keyboard), and the path pieces a table row lights
// (path-highlight.js: the 'quadsteer:highlight' event; detail null clears)
app.probes = [new PathProbe(mainView, editor, 'multi'), new PathProbe(baseView, baseEditor, 'baseline')];
document.addEventListener(HIGHLIGHT_EVENT, (e) => { app.highlight = e.detail || null; invalidateViews(); });
const plots = new WheelPlots($('#plots'), (t) => player.seek(t));
const forms = new ParamForms($('#sidebar'), state, validate);
const player = new Player(onFrame);
const wheelView = new WheelView($('#wheel-view'));

// the search step by step (search-steps.js): follows the multi-modal plan shown while the search tree is on (kept,
// undrawn, while a re-plan of it runs: the panel does not come and go under a drag)
app.searchSteps = new SearchSteps($('#search-steps'), () => {
  const p = shownPlan(app, 'multi');
  return app.ui.trace && p ? p.result : null;
}, () => mainView.invalidateScene());
function invalidateViews() { app.searchSteps.sync(); mainView.invalidateScene(); baseView.invalidateScene(); }

// What the page says about what came in from outside — an imported file, a link — stands at the top of the
// Comparison card, apart from the plan's own message (which each plan rewrites), until the next import or the
// scenario changes. (Made here, not in index.html, which is laid out elsewhere.)
const notice = document.createElement('p');
notice.className = 'message bad';
notice.id = 'notice';
notice.setAttribute('role', 'alert');
const comparisonHeading = $('#metrics').closest('.card')?.querySelector('h2');
if (comparisonHeading) comparisonHeading.after(notice); else $('#message').before(notice);
function showNotice(html) { notice.innerHTML = html; }
function clearNotice() { if (notice.textContent) notice.textContent = ''; }

// ---- planning -----------------------------------------------------------------------------------------------
const runners = {
  multi: new PlanRunner(workers.multi, { onDone: (j, a, o) => planDone('multi', j, a, o), onFail: (j, e) => planFailed('multi', j, e), onBusy: busyChanged,
    onStart: (j) => { logPlan('multi', j, 'start'); multiStarted(j); } }),
  baseline: new PlanRunner(workers.baseline, { onDone: (j, a, o) => planDone('baseline', j, a, o), onFail: (j, e) => planFailed('baseline', j, e), onBusy: busyChanged,
    onStart: (j) => logPlan('baseline', j, 'start') }),
};

// Track: the multi-modal plan shown, driven by the simulated robot in the multi-modal worker once the plan is in
const tracker = new TrackControl(app, workers.multi,
  { toggle: $('#track-toggle'), options: $('#track-options'), noise: $('#track-noise'), seed: $('#track-seed'), message: $('#track-seed-msg') },
  { planShown: () => currentPlan(app, 'multi'), changed: trackingChanged, uiChanged: () => scheduleHash() });

/** What is shown of the tracking changed: the player's end, the error plot, the map, the card. */
function trackingChanged() {
  const tracking = currentTracking(app);
  const target = animationTarget(app);
  plots.setTracking(tracking ? tracking.timeline : null);
  setAnimationSpan(target);
  renderTracking($('#tracking-summary'), tracker.view());
  invalidateViews();
}

/** When each plan started in its worker and answered (for tests and debugging; the newest 40). */
function logPlan(kind, job, event) {
  app.perf.planLog.push({ kind, gen: job.gen, event, at: performance.now() });
  if (app.perf.planLog.length > 40) app.perf.planLog.shift();
}

let replanTimer = 0, pendingEditAt = 0, baselineTimer = 0;
// The baseline starts when the multi-modal plan has answered, or once that plan has run this long in its worker
// (never counting a module load): on two cores the plan the user looks at first has a core to itself.
const BASELINE_AFTER_MS = 300;
function multiStarted(job) {
  if (!app.baselineJob || app.baselineJob.gen !== job.gen) return;
  clearTimeout(baselineTimer);
  baselineTimer = setTimeout(submitBaseline, BASELINE_AFTER_MS);
}
function submitBaseline() {
  clearTimeout(baselineTimer);
  if (app.baselineJob) runners.baseline.submit(app.baselineJob);
  app.baselineJob = null;
}
function scheduleReplan(delay, { unlessSame = false } = {}) {
  if (!pendingEditAt) pendingEditAt = performance.now();
  clearTimeout(replanTimer);
  replanTimer = setTimeout(() => replan({ unlessSame }), delay);
}

/**
 * Plans the scenario shown with both planners. With `unlessSame` (a committed pose: releasing a dragged robot
 * commits the pose its last move already asked for) a request the same as the last one — the text and the trace
 * option — whose answer is in or on its way is not sent again.
 */
function replan({ unlessSame = false } = {}) {
  clearTimeout(replanTimer);
  const text = state.toText();
  const requestKey = JSON.stringify([text, !!app.ui.trace]);
  const answered = ['pending', 'done', 'invalid'];
  if (unlessSame && requestKey === app.lastRequestKey && answered.includes(app.rows.multi.state) && answered.includes(app.rows.baseline.state)) {
    pendingEditAt = 0;
    return;
  }
  app.lastRequestKey = requestKey;
  const gen = ++app.gen;
  const editAt = pendingEditAt || performance.now();
  pendingEditAt = 0;
  const submittedAt = performance.now();
  const world = state.worldKey(); // what the results belong to: they are drawn only while it is the one shown
  const ground = state.groundKey(); // … or, faded, while a newer request of the same map and robot runs
  const scene = sceneKey(), objective = objectiveOf(state.doc.planner); // for the results kept per objective
  app.rows.multi = { state: 'pending' };
  app.rows.baseline = { state: 'pending' };
  $('#btn-replan').hidden = true;
  runners.multi.submit({ gen, world, ground, scene, objective, editAt, submittedAt, op: 'plan', args: [{ text, trace: app.ui.trace }] });
  clearTimeout(baselineTimer);
  app.baselineJob = { gen, world, ground, scene, objective, editAt, submittedAt, op: 'plan', args: [{ text: baselineText() }] };
  setStatus('busy', 'planning…');
  updateMetrics();
}

function planDone(kind, job, { result, ms, world }, { stale } = {}) {
  logPlan(kind, job, 'answer');
  if (!app.perf[`first-answer-${kind}`]) mark(`first-answer-${kind}`);
  if (kind === 'multi' && app.baselineJob && app.baselineJob.gen === job.gen) submitBaseline();
  // planned for a map, start or goal no longer shown (a preset left, an edit since): not this world's result —
  // its row stays pending, as the re-plan of what is shown is on its way (the edit scheduled it). A path found for a
  // pose passed while dragging, on the map and robot shown, is the freshest to show faded meanwhile (shownPlan).
  if (job.world !== state.worldKey()) {
    if (!result.invalid && result.success && job.ground === state.groundKey()) {
      app.plans[kind] = { result, job, ms, world, timeline: buildTimeline(result, state.doc) };
      if (kind === 'multi' || app.ui.animate === 'baseline') followAnimation();
      updateMetrics();
      invalidateViews();
    }
    return;
  }
  if (result.invalid) {
    app.plans[kind] = null;
    app.rows[kind] = { state: 'invalid', error: 'invalid scenario' };
    if (kind === 'multi') showInvalid(result.errors);
  } else {
    const timeline = buildTimeline(result, state.doc);
    app.plans[kind] = { result, job, ms, world, timeline };
    app.rows[kind] = { state: 'done', result };
    if (kind === 'multi') multiArrived(job, stale);
    else if (app.ui.animate === 'baseline' || app.ui.compare === 'side') resetAnimation();
  }
  updateMetrics();
  invalidateViews();
}

function multiArrived(job, stale) {
  app.planCount++;
  $('#message').classList.remove('bad');
  const r = app.plans.multi.result;
  if (r.success) { $('#message').textContent = ''; hideBanner(); }
  else showFailure(r);
  forms.clearMarks();
  followAnimation();
  tracker.planArrived(stale); // after the plan is drawn: its tracked run follows in milliseconds
  requestAnimationFrame(() => {
    const now = performance.now();
    if (app.perf.firstPlanDrawnMs === null && r.success) {
      app.perf.firstPlanDrawnMs = now;
      performance.mark('quadsteer:first-plan-drawn');
      setTimeout(() => workers.tools.ensure(), 0); // the tools worker (forms, teaching tabs) loads after
    }
    app.perf.replans.push({ gen: job.gen, editToDrawMs: now - job.editAt, submitToDrawMs: now - job.submittedAt,
      workerMs: app.plans.multi && app.plans.multi.ms, plannerMs: r.metrics.time_ms,
      world: app.plans.multi && app.plans.multi.world, stale: !!stale });
    if (app.perf.replans.length > 50) app.perf.replans.shift();
  });
}

function planFailed(kind, job, e) {
  logPlan(kind, job, 'answer');
  if (kind === 'multi' && app.baselineJob && app.baselineJob.gen === job.gen) submitBaseline();
  app.plans[kind] = null;
  const cancelled = e.name === 'CancelledError';
  app.rows[kind] = { state: cancelled ? 'cancelled' : 'error', error: cancelled ? 'cancelled' : e.message };
  if (kind === 'multi') {
    // the banner of an earlier failure no longer describes what is shown
    hideBanner();
    $('#message').classList.toggle('bad', !cancelled);
    $('#message').textContent = cancelled ? 'Planning cancelled. Press Re-plan to plan again, or edit the scenario.' : e.message;
    $('#btn-replan').hidden = false;
    resetAnimation();
  }
  updateMetrics();
  invalidateViews();
}

function showInvalid(errors) {
  const rest = forms.showErrors(errors);
  const msg = $('#message');
  msg.classList.add('bad');
  msg.innerHTML = 'The scenario is invalid:<br>' + errors.map((e) => `<code>${escapeHtml(e.path || '(top)')}</code>: ${escapeHtml(e.message)}`).join('<br>');
  msg.dataset.reason = 'invalid';
  showBanner(rest.length ? `Invalid scenario: ${rest[0].path}: ${rest[0].message}` : 'Invalid scenario: see the marked fields.');
  resetAnimation();
}

function showFailure(result) {
  const reason = result.reason;
  const text = failureMessage(result, state.doc.planner);
  const msg = $('#message');
  msg.classList.add('bad');
  msg.textContent = text;
  msg.dataset.reason = reason;
  showBanner(text, reason);
}

function showBanner(text, reason = '') {
  const b = $('#banner');
  b.textContent = text;
  b.dataset.reason = reason;
  b.hidden = false;
}
function hideBanner() { $('#banner').hidden = true; $('#message').dataset.reason = ''; }

function finalStatus() {
  const m = app.plans.multi;
  if (app.rows.multi.state === 'invalid') return setStatus('bad', 'invalid scenario');
  if (app.rows.multi.state === 'cancelled') return setStatus('', 'cancelled');
  if (app.rows.multi.state === 'pending') return setStatus('busy', 'planning…');
  if (app.rows.multi.state === 'error') return setStatus('bad', 'planner error');
  if (!m) return setStatus('', 'idle');
  if (m.result.success) setStatus('ok', `planned · ${m.result.metrics.time_ms.toFixed(0)} ms`);
  else setStatus('bad', reasonLabel(m.result.reason));
}

function setStatus(kind, text) {
  const s = $('#plan-status');
  s.className = 'status ' + kind;
  s.textContent = text;
}

let busyTimer = 0;
function busyChanged() {
  const busy = runners.multi.busy || runners.baseline.busy;
  clearTimeout(busyTimer);
  if (busy) busyTimer = setTimeout(() => { if (runners.multi.busy || runners.baseline.busy) $('#btn-cancel').hidden = false; }, 250);
  else { $('#btn-cancel').hidden = true; finalStatus(); }
}

const breakdown = new CostBreakdown($('#why-won'), $('#btn-why'), $('#why-dialog'), $('#why-each'));
// "Why this path won": the what-if sliders (they edit the scenario: the usual re-plan, undo, forms), and the cost
// split's terms light their pieces on the path as the dialog's rows do (cost-breakdown.js lightFrom)
const whatIf = new WhatIf($('#what-if'), state, () => {
  const m = app.plans.multi, b = app.plans.baseline;
  return !!(m && b && m.job.gen === b.job.gen && m.job.args[0].text === state.toText());
});
breakdown.lightFrom($('#cost-split'));

/**
 * The scene a plan is for, all but its objective: the world (map, start, goal), the robot, the planner's other
 * settings (modes, weights, budgets) and the trajectory settings. Results of one scene under both objectives are
 * compared (which path wins under each); another scene's are not.
 */
function sceneKey() {
  const { objective, ...planner } = state.doc.planner || {};
  return JSON.stringify([state.worldKey(), state.doc.robot || {}, planner, state.doc.trajectory ?? null]);
}

/**
 * Per objective, the newest pair of results (both planners, one request) of a scene: {scene, gen, base, multi}.
 * Kept when both planners have answered the same request; what the page shows of them is only ever for the scene
 * shown (runsShown), and another scene's are dropped.
 */
app.objectiveRuns = { cost: null, time: null };
function keepObjectiveRun() {
  const m = app.plans.multi, b = app.plans.baseline, rows = app.rows;
  if (!m || !b || m.job.gen !== b.job.gen || rows.multi.state !== 'done' || rows.baseline.state !== 'done') return;
  if (rows.multi.result !== m.result || rows.baseline.result !== b.result) return;
  const objective = m.job.objective;
  if (m.result.metrics && m.result.metrics.objective && m.result.metrics.objective !== objective) return;
  const kept = app.objectiveRuns[objective];
  if (kept && kept.gen === m.job.gen) return;
  app.objectiveRuns[objective] = { scene: m.job.scene, gen: m.job.gen,
    base: { key: 'baseline', label: 'Hybrid A*', state: 'done', result: b.result }, multi: { key: 'multi', label: 'Multi-modal', state: 'done', result: m.result } };
}

/** The kept runs of the scene shown (others dropped); the objective in force is 'pending' while it plans. */
function runsShown(rows) {
  keepObjectiveRun();
  const scene = sceneKey(), current = objectiveOf(state.doc.planner), out = {};
  for (const o of ['cost', 'time']) {
    const run = app.objectiveRuns[o];
    if (run && run.scene !== scene) app.objectiveRuns[o] = null;
    out[o] = app.objectiveRuns[o] && app.objectiveRuns[o].scene === scene ? app.objectiveRuns[o] : null;
  }
  // the objective in force, still planning (or its answer not yet both planners'): said so, not the old numbers
  const fresh = out[current] && rows.every((r) => r.state === 'done' && r.result && r.result === out[current][r.key === 'multi' ? 'multi' : 'base'].result);
  if (!fresh && rows.some((r) => r.state === 'pending' || r.state === 'idle')) out[current] = 'pending';
  return out;
}

function updateMetrics() {
  const rows = shownRows();  // a result of another world is never shown as this one's, only greyed (docs/web.md)
  $('#metrics').closest('.card')?.classList.toggle('stale', rows.some((r) => r.stale));
  renderMetrics($('#metrics'), rows, `Scenario ${state.doc.name || 'untitled'}`, state.doc.planner);
  renderObjective($('#objective-summary'), rows, state.doc.planner);
  renderCostSplit($('#cost-split'), rows, termWeights(state.doc));
  breakdown.update(rows, state.doc, runsShown(rows));
  whatIf.update(rows);
  renderSearch($('#search-summary'), rows, $('#produced-by'), state.doc.planner);
  renderTrajectory($('#trajectory-summary'), rows);
  renderTracking($('#tracking-summary'), tracker.view());
  // why the baseline failed, unless the multi-modal plan failed the same way (its message stands above)
  const [baseRow, multiRow] = rows;
  const base = baseRow.state === 'done' && baseRow.result, multi = multiRow.state === 'done' && multiRow.result;
  const why = base && !base.success && !(multi && !multi.success && multi.reason === base.reason);
  const el = $('#baseline-message');
  el.textContent = why ? `Hybrid A*: ${failureMessage(base, state.doc.planner)}` : '';
  el.dataset.reason = why ? base.reason : '';
}

/**
 * The planners' rows for the world shown: a result planned for another world (an edit whose re-plan has not
 * answered yet) counts as pending, never as this world's numbers.
 */
function shownRows() {
  return [['baseline', 'Hybrid A*'], ['multi', 'Multi-modal']].map(([key, label]) => {
    const row = app.rows[key];
    if (row.state === 'done' && currentPlan(app, key)) return { key, label, ...row };
    // while the re-plan runs: the path shown faded has its numbers shown greyed (stale), not "planning…"
    const shown = shownPlan(app, key);
    if (shown && shown.stale) return { key, label, state: 'done', result: shown.result, stale: true };
    return { key, label, ...(row.state === 'done' ? { state: 'pending' } : row) };
  });
}


// ---- animation ----------------------------------------------------------------------------------------------
let animated = null; // the result the player and plots show (null: none), and whether it was a stale one
let animatedStale = false;
function resetAnimation({ keepTime = false } = {}) {
  const target = animationTarget(app);
  animated = target ? target.result : null;
  animatedStale = !!(target && target.stale);
  const wasPlaying = player.playing, t = player.t;
  player.pause();
  setAnimationSpan(target);
  plots.setTimeline(target ? target.timeline : null);
  plots.setTracking(currentTracking(app) ? currentTracking(app).timeline : null);
  $('#plots').classList.toggle('stale', animatedStale);
  player.seek(keepTime && target ? Math.min(t, player.duration) : 0);
  if (target && (wasPlaying || app.autoplay)) player.play();
}

/**
 * The animation after a change of what is shown: another result restarts it — but while re-planning (the one
 * before was a stale path, as while dragging) the time runs on, so that the robot does not jump back each time a
 * path arrives; the same result, drawn faded now or not, keeps playing as it is.
 */
function followAnimation() {
  const target = animationTarget(app);
  const result = target ? target.result : null;
  if (result === animated) {
    if (!!(target && target.stale) !== animatedStale) { animatedStale = !!(target && target.stale); $('#plots').classList.toggle('stale', animatedStale); invalidateViews(); }
    return;
  }
  resetAnimation({ keepTime: animatedStale || !!(target && target.stale) });
}

/**
 * The player's end: the scrubber is the time itself, in seconds, to the trajectory's execution time — or, with a
 * tracked run shown, to the later of that and the tracked robot's end (the planned robot waits at its goal).
 */
function setAnimationSpan(target) {
  const tracking = currentTracking(app);
  const duration = target ? Math.max(target.timeline.duration, tracking ? tracking.timeline.duration : 0) : 0;
  player.setDuration(duration);
  $('#scrubber').max = String(duration);
}

function onFrame(t) {
  app.t = t;
  const target = animationTarget(app);
  const btn = $('#btn-play');
  btn.textContent = player.playing ? '❚❚' : '▶';
  btn.setAttribute('aria-label', player.playing ? 'Pause' : 'Play');
  $('#scrubber').value = String(t);
  $('#time').textContent = `${t.toFixed(2)} / ${player.duration.toFixed(2)} s`;
  plots.setTime(t);
  mainView.invalidateOverlay();
  baseView.invalidateOverlay();
  if (!target) { app.sample = null; wheelView.draw(null); $('#now').innerHTML = ''; $('#wheel-readout').innerHTML = '<p class="muted">No path to animate yet.</p>'; return; }
  const s = target.timeline.sampleAt(t);
  app.sample = s;
  wheelView.draw(s, state.doc);
  $('#now').innerHTML = nowLine(s);
  $('#wheel-readout').innerHTML = nowCard(s, target.timeline);
}

// ---- state changes ------------------------------------------------------------------------------------------
let lastMapKey = '';
state.addEventListener('change', (e) => {
  const kind = e.detail.kind;
  (app.changeLog ||= []).push(`${kind}@${Math.round(performance.now())}`); // for tests and debugging
  if (app.changeLog.length > 50) app.changeLog.shift();
  invalidateViews();
  // the plan animated may not be shown any more (another map), or only faded until the re-plan answers
  followAnimation();
  if (kind === 'preview-paint') return;
  updateMetrics(); // the numbers of the world before the edit are not this one's: every table drops them at once
  clearNotice(); // what was said about an import or a link no longer applies to the scenario as it is now
  if (kind === 'load') { app.scenarioLoaded = true; forms.clearAllMarks(); }
  forms.refresh();
  $('#btn-undo').disabled = !state.undoStack.length;
  $('#btn-redo').disabled = !state.redoStack.length;
  updateSwitchCost();
  const m = state.doc.map, mapKey = `${m.width}x${m.height}@${(m.origin || [0, 0]).join(',')}`;
  if (mapKey !== lastMapKey || kind === 'load') { lastMapKey = mapKey; mainView.fitMap(); }
  if (kind !== 'load') { app.currentPreset = ''; $('#preset').value = ''; }
  scheduleHash();
  scheduleReplan(kind === 'load' ? 0 : kind === 'preview' ? 40 : 150, { unlessSame: kind === 'pose' });
  refreshTeachingViews();
});

function updateSwitchCost() {
  const r = robotOf(state.doc);
  const c = r.v_ref * r.t_switch + (r.v_ref * r.v_ref) / r.a_max;
  const c0 = r.v_ref * r.t_switch + (r.v_ref * r.v_ref) / (2 * r.a_max);
  $('#switch-cost').textContent = `Mode switch cost C_switch = v_ref·t_switch + v_ref²/a_max = ${c.toFixed(3)} (from the robot's parameters); ` +
    `${c0.toFixed(3)} for a switch at the start, where the robot only has to speed up.`;
}

// ---- URL hash -----------------------------------------------------------------------------------------------
let hashTimer = 0;
function scheduleHash() {
  clearTimeout(hashTimer);
  hashTimer = setTimeout(async () => {
    // A preset as it was loaded is named; anything else is written whole. Whether it is unchanged is the text's
    // to say, not the undo history's: choosing a preset after other scenarios keeps them undoable.
    const pristine = app.currentPreset && app.presetText === state.toText();
    const hash = pristine ? presetHash(app.currentPreset, Object.fromEntries(LINK_UI.map((k) => [k, app.ui[k]])), UI_DEFAULTS)
      : await encodeHash({ scenario: state.toDoc(), ui: app.ui });
    if (hash !== location.hash) history.replaceState(null, '', hash);
  }, 300);
}

/** The view options of a preset link (text) as values, those the page knows and offers only. */
function linkUi(params = {}) {
  const ui = {}, selects = { compare: '#compare', animate: '#animate-which', noise: '#track-noise' };
  for (const k of LINK_UI) {
    const v = params[k];
    if (v === undefined) continue;
    if (typeof UI_DEFAULTS[k] === 'boolean') ui[k] = v === '1' || v === 'true';
    else if (k === 'seed') ui.seed = v; // checked by applyUi, which shows a refusal at the field
    else if ([...$(selects[k]).options].some((o) => o.value === v)) ui[k] = v;
  }
  return ui;
}

const presetNames = () => app.presets.map((p) => `<code>${escapeHtml(p.name)}</code>`).join(', ');

async function loadFromHash() {
  let decoded, unreadable = '';
  try {
    decoded = await decodeHash(location.hash);
  } catch (e) {
    unreadable = e.message;
  }
  if (decoded && decoded.preset !== undefined) {
    applyUi({ ...Object.fromEntries(LINK_UI.map((k) => [k, UI_DEFAULTS[k]])), ...linkUi(decoded.ui) });
    if (await loadPreset(decoded.preset)) return true;
  }
  if (decoded && decoded.scenario) {
    if (decoded.ui) applyUi(decoded.ui);
    app.currentPreset = ''; // a scenario of its own, not the preset picked before
    $('#preset').value = '';
    state.load(decoded.scenario, { keepHistory: false });
    return true;
  }
  // A link that shows nothing of its own says so where it stays visible (a toast would be gone before it is read):
  // on a fresh page the default preset stands in, later the scenario shown is kept.
  const first = !app.scenarioLoaded;
  if (first) await loadPreset(app.presets.some((p) => p.name === DEFAULT_PRESET) ? DEFAULT_PRESET : (app.presets[0] || {}).name);
  if (first && !app.scenarioLoaded) state.load(blankScenario(), { keepHistory: false }); // no presets at all
  const shown = first ? (app.currentPreset ? `Showing <code>${escapeHtml(app.currentPreset)}</code> instead.` : 'Showing an empty map instead.')
    : 'The scenario shown is unchanged.';
  if (decoded && decoded.preset !== undefined) {
    showNotice(`This link asks for the preset <code>${escapeHtml(decoded.preset)}</code>, which does not exist. ` +
      (app.presets.length ? `The presets are ${presetNames()}. ` : 'No presets are available. ') + shown);
  } else if (unreadable) {
    showNotice(`This link could not be read (${escapeHtml(unreadable)}). ${shown}`);
  }
  return false;
}

function applyUi(ui) {
  // the Track settings of a link: a seed that is no seed stands in its field with the message, never replaced by a
  // default in silence (the seed in force stays); a noise level that is none of the three is not taken
  const { seed, noise, ...rest } = ui;
  const seedCheck = seed === undefined ? null : checkSeed(seed);
  Object.assign(app.ui, rest, seedCheck && seedCheck.ok ? { seed: seedCheck.value } : {},
    NOISE_LEVELS.includes(noise) ? { noise } : {});
  tracker.sync(seedCheck && !seedCheck.ok ? String(seed) : undefined);
  tracker.applied();
  $('#compare').value = app.ui.compare;
  $('#show-trace').checked = !!app.ui.trace;
  $('#show-footprints').checked = !!app.ui.footprints;
  $('#show-arrows').checked = !!app.ui.arrows;
  $('#show-raw').checked = !!app.ui.raw;
  $('#animate-which').value = app.ui.animate;
  layoutCompare();
}

// ---- presets, files -----------------------------------------------------------------------------------------
async function loadPresetIndex() {
  try {
    const res = await fetch('scenarios/index.json');
    if (!res.ok) throw new Error(`HTTP ${res.status}`);
    const index = await res.json();
    app.presets = index.presets;
    const sel = $('#preset');
    for (const p of index.presets) sel.append(new Option(p.name, p.name));
  } catch (e) {
    toast(`No presets (scenarios/index.json: ${e.message}); run npm start to generate them.`);
  }
}

/** Loads a preset by name; false (and nothing changes) when there is none of that name. */
async function loadPreset(name) {
  const p = app.presets.find((q) => q.name === name);
  if (!p) return false;
  const doc = await (await fetch(`scenarios/${p.file}`)).json();
  app.currentPreset = name;
  state.load(doc, { keepHistory: state.undoStack.length > 0 || app.planCount > 0 });
  app.currentPreset = name;
  app.presetText = state.toText(); // the preset as loaded: while the scenario is this text, the link names it
  $('#preset').value = name;
  $('#preset').title = p.description;
  scheduleHash();
  return true;
}

async function importScenario() {
  const text = await pickFile();
  if (text === null) return;
  clearNotice(); // a new file: what was said about the last one no longer applies
  const refuse = (why) => showNotice(`Not imported: ${why}`);
  let doc;
  try { doc = JSON.parse(text); } catch (e) { return refuse(`the file is not JSON (${escapeHtml(e.message)}).`); }
  if (doc && doc.map && doc.map.image !== undefined)
    return refuse('this scenario reads a ROS map image (map.image), which a browser cannot open. Export it with the map embedded (map.raster) first.');
  let report;
  try { report = await validate(text); } catch (e) { return refuse(escapeHtml(e.message)); }
  if (!report.ok)
    return refuse('the scenario is invalid:<br>' + report.errors.map((e) => `<code>${escapeHtml(e.path || '(top)')}</code>: ${escapeHtml(e.message)}`).join('<br>'));
  state.load(doc);
  if (report.warnings.length) toast(report.warnings.map((w) => `${w.path}: ${w.message}`).join(' · '));
}

async function downloadPng() {
  const name = state.doc.name || 'quadsteer';
  if (app.ui.compare !== 'side') return download(`${name}.png`, await mainView.toBlob());
  mainView.draw(); baseView.draw();
  const a = baseView.canvas, b = mainView.canvas;
  const c = document.createElement('canvas');
  c.width = a.width + b.width;
  c.height = Math.max(a.height, b.height);
  const ctx = c.getContext('2d');
  ctx.drawImage(a, 0, 0);
  ctx.drawImage(b, a.width, 0);
  c.toBlob((blob) => download(`${name}.png`, blob), 'image/png');
}

function downloadCsv() {
  const target = animationTarget(app);
  if (!target) return toast('No path yet: nothing to download.');
  download(`${state.doc.name || 'path'}-${target.kind}.csv`, pathToCsv(target.result.waypoints), 'text/csv');
}

function downloadTrajectoryCsv() {
  const target = animationTarget(app);
  if (!target) return toast('No path yet: nothing to download.');
  if (!target.result.trajectory) return toast('This plan has no trajectory (Compute trajectory is off under Trajectory).');
  download(`${state.doc.name || 'path'}-${target.kind}-trajectory.csv`, trajectoryToCsv(target.result.trajectory), 'text/csv');
}

let toastTimer = 0;
function toast(text) {
  const t = $('#toast');
  t.textContent = text;
  t.hidden = false;
  clearTimeout(toastTimer);
  toastTimer = setTimeout(() => (t.hidden = true), 4500);
}

// ---- teaching tabs ------------------------------------------------------------------------------------------
const kin = new KinematicsPlayground($('#tab-kinematics'), (mode, v, phi) => workers.tools.call('wheelStates', mode, v, phi, robotScenarioText()), () => state.doc);
const curves = new CurveExplorer($('#tab-curves'), (from, to) => workers.tools.call('curve', 'all', from, to, robotScenarioText()), () => state.doc);
const prims = new PrimitivesView($('#tab-primitives'), () => state.doc);
const intro = new Intro($('#intro-dialog'), $('#btn-intro'), (mode, v, phi) => workers.tools.call('wheelStates', mode, v, phi, robotScenarioText()), () => state.doc);

// ---- guided tour (tour.js): the top bar's Tour button; the tour loads its presets through app.loadPreset
app.loadPreset = loadPreset;
app.tour = new Tour(app, $('#btn-tour'));

function refreshTeachingViews() {
  if (app.ui.tab === 'kinematics') kin.setMode(kin.mode);
  else if (app.ui.tab === 'curves') curves.update();
  else if (app.ui.tab === 'primitives') prims.draw();
}

function showTab(tab) {
  app.ui.tab = tab;
  tabBar.show(tab);
  document.querySelectorAll('.tab-panel').forEach((p) => p.classList.toggle('active', p.id === `tab-${tab}`));
  document.querySelector('.layout').classList.toggle('teaching', tab !== 'plan');
  refreshTeachingViews();
  if (tab === 'plan') invalidateViews();
}

// ---- controls -----------------------------------------------------------------------------------------------
const TOOL_HINTS = {
  move: 'Drag the start or goal robot to move it, its round handle to turn it; drag the map to pan, wheel to zoom.',
  brush: 'Paint obstacle cells. The plan updates when you release.',
  erase: 'Erase obstacle cells; shapes you touch are turned into cells first.',
  rect: 'Drag a rectangle (snapped to the map resolution).',
  polygon: 'Click the vertices; double-click, Enter or a click on the first vertex closes it; Esc cancels.',
  start: 'Click to place the start; drag to set its heading.',
  goal: 'Click to place the goal; drag to set its heading (a goal with “any heading” has none).',
};
function setTool(tool) {
  editors.forEach((ed) => ed.setTool(tool));
  document.querySelectorAll('.tools button').forEach((b) => b.classList.toggle('active', b.dataset.tool === tool));
  $('#tool-hint').textContent = TOOL_HINTS[tool];
  $('.brush-row').style.display = tool === 'brush' || tool === 'erase' ? '' : 'none';
}

function layoutCompare() {
  const side = app.ui.compare === 'side';
  $('#map-base').hidden = !side;
  requestAnimationFrame(() => { mainView.fitMap(); });
  resetAnimation();
  invalidateViews();
}

document.querySelectorAll('.tools button').forEach((b) => b.addEventListener('click', () => setTool(b.dataset.tool)));
$('#brush-size').addEventListener('input', (e) => {
  editors.forEach((ed) => (ed.brushRadius = Number(e.target.value)));
  $('#brush-size-value').textContent = `${Number(e.target.value).toFixed(2)} m`;
});
$('#btn-undo').addEventListener('click', () => state.undo());
$('#btn-redo').addEventListener('click', () => state.redo());
$('#btn-clear').addEventListener('click', () => state.edit((d, st) => { d.map.obstacles = []; st.cells = null; st.rasterVersion++; }, 'clear'));
$('#btn-fit').addEventListener('click', () => mainView.fitMap());
$('#btn-new').addEventListener('click', () => state.load(blankScenario()));
$('#btn-import').addEventListener('click', importScenario);
$('#btn-export').addEventListener('click', () => download(`${state.doc.name || 'scenario'}.json`, state.toText(true) + '\n', 'application/json'));
$('#btn-link').addEventListener('click', async () => {
  clearTimeout(hashTimer);
  const hash = await encodeHash({ scenario: state.toDoc(), ui: app.ui });
  history.replaceState(null, '', hash);
  try { await navigator.clipboard.writeText(location.href); toast('Link copied: it reproduces this scenario and view.'); }
  catch { toast('The link is in the address bar.'); }
});
$('#btn-csv').addEventListener('click', downloadCsv);
$('#btn-trajectory-csv').addEventListener('click', downloadTrajectoryCsv);
$('#btn-png').addEventListener('click', downloadPng);
$('#btn-replan').addEventListener('click', () => replan());
$('#btn-cancel').addEventListener('click', () => {
  if (app.baselineJob) { app.baselineJob = null; app.rows.baseline = { state: 'cancelled', error: 'cancelled' }; }
  clearTimeout(baselineTimer);
  runners.multi.cancel();
  runners.baseline.cancel();
  updateMetrics();
});
$('#preset').addEventListener('change', (e) => e.target.value && loadPreset(e.target.value));
$('#compare').addEventListener('change', (e) => { app.ui.compare = e.target.value; layoutCompare(); scheduleHash(); });
$('#show-trace').addEventListener('change', (e) => { app.ui.trace = e.target.checked; scheduleHash(); replan(); });
$('#show-footprints').addEventListener('change', (e) => { app.ui.footprints = e.target.checked; invalidateViews(); scheduleHash(); });
$('#show-arrows').addEventListener('change', (e) => { app.ui.arrows = e.target.checked; mainView.invalidateOverlay(); scheduleHash(); });
$('#show-raw').addEventListener('change', (e) => { app.ui.raw = e.target.checked; invalidateViews(); scheduleHash(); });
$('#animate-which').addEventListener('change', (e) => { app.ui.animate = e.target.value; resetAnimation(); scheduleHash(); });
$('#btn-play').addEventListener('click', () => player.toggle());
// dragging, a click on the track and the slider's own keys (arrows, PageUp/PageDown, Home/End) all come as input
$('#scrubber').addEventListener('input', (e) => player.scrub(Number(e.target.value)));
$('#speed').addEventListener('change', (e) => (player.speed = Number(e.target.value)));
// the tab bar (tabs.js: clicks, Left/Right/Home/End) and the first-use hint on the map (drag-hint.js)
const tabBar = new TabBar($('.tabs'), showTab);
const dragHint = new DragHint($('#drag-hint'), mainView, state);
window.addEventListener('hashchange', () => loadFromHash());

const SPEEDS = [0.25, 0.5, 1, 2, 4];
const SLIDER_KEYS = new Set(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown', 'Home', 'End']);

/**
 * Does the focused element use this key itself? Then the page's shortcuts leave it alone: every key of a text
 * field, select or text area; a slider's arrows, PageUp/PageDown and Home/End (the scrubber's move the time);
 * Space on a checkbox; Space and the arrows on a radio button; Left/Right/Home/End on a tab (tabs.js); Space and
 * Enter on a button or a panel's summary; Enter on a link. Other keys (Space on a slider, the tool letters on a
 * button, …) are still shortcuts.
 */
function ownsKey(el, e) {
  if (!(el instanceof HTMLElement)) return false;
  if (el.isContentEditable || el instanceof HTMLSelectElement || el instanceof HTMLTextAreaElement) return true;
  const space = e.key === ' ', enter = e.key === 'Enter';
  if (el instanceof HTMLInputElement) {
    if (el.type === 'range') return SLIDER_KEYS.has(e.key);
    if (el.type === 'checkbox') return space;
    if (el.type === 'radio') return space || e.key.startsWith('Arrow');
    if (['button', 'submit', 'reset', 'file', 'image', 'color'].includes(el.type)) return space || enter;
    return true; // text, number, …
  }
  if (el.getAttribute('role') === 'tab' && TAB_KEYS.has(e.key)) return true;
  if (el instanceof HTMLButtonElement || el.localName === 'summary' || el.getAttribute('role') === 'button') return space || enter;
  if (el instanceof HTMLAnchorElement && el.hasAttribute('href')) return enter;
  return false;
}

document.addEventListener('keydown', (e) => {
  // a dialog has the keys (Escape closes it); nothing behind it plays, seeks or edits
  if (e.defaultPrevented || modalOpen() || ownsKey(e.target, e)) return;
  if (editors.some((ed) => ed.key(e))) { e.preventDefault(); return; }
  const ctrl = e.ctrlKey || e.metaKey;
  if (ctrl && e.key.toLowerCase() === 'z') { e.preventDefault(); if (e.shiftKey) state.redo(); else state.undo(); return; }
  if (ctrl && e.key.toLowerCase() === 'y') { e.preventDefault(); state.redo(); return; }
  if (ctrl || e.altKey) return;
  const step = e.shiftKey ? 1 : 0.1;
  switch (e.key) {
    case ' ': e.preventDefault(); player.toggle(); return;
    case 'ArrowRight': e.preventDefault(); player.scrub(player.t + step); return;
    case 'ArrowLeft': e.preventDefault(); player.scrub(player.t - step); return;
    case 'ArrowUp': case 'ArrowDown': {
      e.preventDefault();
      const i = SPEEDS.indexOf(player.speed);
      player.speed = SPEEDS[Math.max(0, Math.min(SPEEDS.length - 1, (i < 0 ? 2 : i) + (e.key === 'ArrowUp' ? 1 : -1)))];
      $('#speed').value = String(player.speed);
      toast(`Speed ${player.speed}×`);
      return;
    }
    case 'Home': player.scrub(0); return;
    case 'End': player.scrub(player.duration); return;
    case 'f': case 'F': mainView.fitMap(); return;
  }
  const tool = { v: 'move', b: 'brush', e: 'erase', r: 'rect', p: 'polygon', s: 'start', g: 'goal' }[e.key.toLowerCase()];
  if (tool && TOOLS.includes(tool)) setTool(tool);
});

// ---- start --------------------------------------------------------------------------------------------------
function mark(name) {
  performance.mark(`quadsteer:${name}`);
  app.perf[name] = performance.now();
}

async function start() {
  mark('main-start');
  for (const k of ['multi', 'baseline']) workers[k].ready.then(() => mark(`worker-ready-${k}`), () => {});
  setTool('move');
  updateMetrics();
  onFrame(0);
  workers.multi.ready.then((v) => { app.version = v; }, (e) => {
    setStatus('bad', 'planner unavailable');
    showBanner(`${e.message}. Build it with \`npm run build:wasm\` (or \`npm start\`).`);
  });
  await loadPresetIndex();
  mark('presets-indexed');
  await loadFromHash();
  mark('scenario-loaded');
}
app.ready = start();
app.replan = replan;
app.player = player;
app.plots = plots;
app.views = { main: mainView, base: baseView };
app.teaching = { intro, breakdown, whatIf };
app.dragHint = dragHint;
