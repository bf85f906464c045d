// What each map canvas shows, from the app's state: the paths to draw (overlaid or side by side) — each plan's
// trajectory as driven (its samples) and, when asked, the planner's raw geometric path beside it — the search
// tree, the legend, a title, and the animated robot at the player's time — of the plans made for the world shown
// (currentPlan), never of another. With Track on, the main map also shows the multi-modal plan's tracked run: its
// path, faint, and its robot, translucent, at the same time t (currentTracking).
import { BASELINE_COLOR, reasonLabel } from './config.js';
import { pointSegments } from './path-cost.js';
import { RAW_PATH_STYLE } from './render.js';
import { TRACKED_PATH_STYLE, TRACK_COLOR } from './tracking.js';
import { trajectoryMarkers } from './trajectory-timeline.js';

/**
 * The plan of a kind if it was planned for the world shown now (state.worldKey(): map, start, goal), else null.
 * Until the re-plan of an edit or a new scenario answers, the old result belongs to another world: drawing its
 * path, trace or robot there (or animating it) would show a path that does not fit the map.
 */
export function currentPlan(app, kind) {
  const p = app.plans[kind];
  return p && p.job && p.job.world === app.state.worldKey() ? p : null;
}

/**
 * The plan of a kind to draw and tabulate: the current one (currentPlan), or else — while the re-plan of the scene
 * shown runs — the newest result made on the same map and robot (only the start, the goal or the planner settings
 * differ, as while dragging), marked `stale`: drawn faded, its numbers greyed, until the new one arrives. A failed
 * plan, an invalid scenario, a cancel or another map or robot shows no old path (docs/web.md, "While re-planning").
 */
export function shownPlan(app, kind) {
  const p = currentPlan(app, kind);
  if (p) return p;
  const last = app.plans[kind];
  // pending: its re-plan runs; done (with a result of another world): an edit's re-plan is about to be sent
  const waiting = ['pending', 'done'].includes(app.rows[kind].state);
  if (!last || !last.result.success || !waiting || last.job.ground !== app.state.groundKey()) return null;
  if (!last.staleView) last.staleView = { ...last, stale: true };
  return last.staleView;
}

/**
 * The tracked run shown: Track on, and the run of the multi-modal plan shown (app.tracking: {state, job, run,
 * timeline}; its job names the plan's generation), else null.
 */
export function currentTracking(app) {
  const t = app.tracking;
  const plan = currentPlan(app, 'multi');
  return app.ui.track && t && t.state === 'done' && plan && t.job.gen === plan.job.gen ? t : null;
}

/** The plan being animated: {kind, result, timeline, stale} or null (stale: shownPlan's). */
export function animationTarget(app) {
  const pick = (kind) => {
    const p = shownPlan(app, kind);
    return p && p.result.success && p.timeline ? { kind, result: p.result, timeline: p.timeline, stale: !!p.stale } : null;
  };
  return app.ui.animate === 'baseline' ? pick('baseline') || pick('multi') : pick('multi') || null;
}

function summary(label, plan) {
  if (!plan) return `${label}: …`;
  if (plan.stale) label += ' (previous plan, re-planning…)';
  const r = plan.result;
  if (!r.success) return `${label}: ${reasonLabel(r.reason)}`;
  const m = r.metrics;
  return `${label} · ${m.length.toFixed(2)} m · cost ${m.cost.toFixed(2)} · ${m.switches} switch${m.switches === 1 ? '' : 'es'}`;
}

function robotAt(plan, t, arrows) {
  if (!plan || !plan.result.success || !plan.timeline) return null;
  const s = plan.timeline.sampleAt(Math.min(t || 0, plan.timeline.duration));
  return { pose: s, wheels: s.wheels, arrows: arrows ? 0.35 : 0, ...(plan.stale ? { alpha: STALE_ALPHA } : {}) };
}

/** How faint a stale plan's path and robot are drawn (shownPlan). */
export const STALE_ALPHA = 0.4;

/**
 * The paths a plan draws: its trajectory as driven (the samples' polyline, with a marker where each segment
 * switches mode or reverses) — or its waypoints when it has no trajectory — and, with `raw`, the planner's
 * waypoints beside it. `style` (colour, dash, width) applies to the main path; `planner` names it for the tests.
 */
function planPaths(plan, planner, { raw, footprints, style = {} }, shown) {
  const r = plan.result, tr = r.trajectory, doc = plannedDoc(plan, shown);
  if (plan.stale) style = { ...style, alpha: STALE_ALPHA, stale: true };
  const out = [];
  // result and segmentOf (each point's index into result.segments): for the path readout and the highlight
  if (tr && tr.samples && tr.samples.length > 1) {
    out.push({ points: tr.samples, markers: style.markers === false ? false : trajectoryMarkers(tr), footprints, ...style, planner, source: 'trajectory', role: 'path',
      result: r, doc, segmentOf: pointSegments(r, 'trajectory', doc) });
    if (raw) out.push({ points: r.waypoints, ...RAW_PATH_STYLE, ...(plan.stale ? { alpha: STALE_ALPHA, stale: true } : {}), planner, source: 'waypoints', role: 'raw' });
  } else {
    out.push({ points: r.waypoints, footprints, ...style, planner, source: 'waypoints', role: 'path', result: r, doc, segmentOf: pointSegments(r, 'waypoints', doc) });
  }
  return out;
}

const planned = new WeakMap();
/** The scenario a plan was made for (its request's text: the cost weights its costs are in), else the one shown. */
function plannedDoc(plan, shown) {
  if (planned.has(plan.result)) return planned.get(plan.result);
  let doc = shown;
  try { doc = JSON.parse(plan.job.args[0].text); } catch { /* a plan without its request's text: the scenario shown */ }
  planned.set(plan.result, doc);
  return doc;
}

/** The highlight a map shows (app.highlight, path-highlight.js): only of a plan drawn on it. */
function highlightFor(app, paths) {
  const h = app.highlight;
  return h && paths.some((p) => p.planner === h.kind && p.role === 'path') ? h : null;
}

export function buildScene(app, which, raster) {
  const doc = app.state.doc;
  const multi = shownPlan(app, 'multi'), base = shownPlan(app, 'baseline');
  const ok = (p) => p && p.result.success;
  const compare = app.ui.compare;
  const footprints = app.ui.footprints ? 1 : 0;
  const raw = !!app.ui.raw;
  const scene = { doc, raster, paths: [], legend: app.state.modes, baseline: false, raw: false };
  if (which === 'base') {
    if (ok(base)) scene.paths.push(...planPaths(base, 'baseline', { raw, footprints }, doc));
    scene.legend = ['ackermann'];
    scene.title = summary('Hybrid A* (baseline)', base);
    scene.robot = robotAt(base, app.t, app.ui.arrows);
    scene.raw = scene.paths.some((p) => p.role === 'raw');
    scene.pathHighlight = highlightFor(app, scene.paths);
    return scene;
  }
  if (compare === 'overlay' && ok(base)) {
    scene.paths.push(...planPaths(base, 'baseline', { raw, style: { color: BASELINE_COLOR, dash: [6, 4], width: 2.5, markers: false } }, doc));
    scene.baseline = true;
  }
  if (ok(multi)) scene.paths.push(...planPaths(multi, 'multi', { raw, footprints }, doc));
  const tracking = currentTracking(app);
  if (tracking) {
    scene.paths.push({ points: tracking.timeline.samples, ...TRACKED_PATH_STYLE, planner: 'multi', source: 'tracking', role: 'tracked' });
    const s = tracking.timeline.sampleAt(app.t || 0);
    scene.tracked = { pose: s, wheels: s.wheels, color: TRACK_COLOR };
  }
  // the raw paths on top of every trajectory, so that they show where smoothing moved the path
  scene.paths.sort((a, b) => (a.role === 'raw') - (b.role === 'raw'));
  if (app.ui.trace && multi && !multi.stale && multi.result.trace) scene.trace = multi.result.trace;
  if (scene.trace && app.searchSteps) scene.steps = app.searchSteps.sceneSteps(); // the search step by step
  if (compare === 'side') {
    scene.title = summary('Multi-modal', multi);
    scene.robot = robotAt(multi, app.t, app.ui.arrows);
  } else {
    const target = app.ui.animate === 'baseline' && ok(base) ? base : multi;
    scene.robot = robotAt(target, app.t, app.ui.arrows);
  }
  scene.raw = scene.paths.some((p) => p.role === 'raw');
  scene.pathHighlight = highlightFor(app, scene.paths);
  return scene;
}
