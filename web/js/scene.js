// What each map canvas shows, from the app's state: the paths to draw (overlaid or side by side) — each plan's
// trajectory as driven (its samples) and, when asked, the planner's raw geometric path beside it — the search
// tree, the legend, a title, and the animated robot at the player's time — of the plans made for the world shown
// (currentPlan), never of another. With Track on, the main map also shows the multi-modal plan's tracked run: its
// path, faint, and its robot, translucent, at the same time t (currentTracking).
import { BASELINE_COLOR } from './config.js';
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
 * The tracked run shown: Track on, and the run of the multi-modal plan shown (app.tracking: {state, job, run,
 * timeline}; its job names the plan's generation), else null.
 */
export function currentTracking(app) {
  const t = app.tracking;
  const plan = currentPlan(app, 'multi');
  return app.ui.track && t && t.state === 'done' && plan && t.job.gen === plan.job.gen ? t : null;
}

/** The plan being animated: {kind, result, timeline} or null. */
export function animationTarget(app) {
  const pick = (kind) => {
    const p = currentPlan(app, kind);
    return p && p.result.success && p.timeline ? { kind, result: p.result, timeline: p.timeline } : null;
  };
  return app.ui.animate === 'baseline' ? pick('baseline') || pick('multi') : pick('multi') || null;
}

function summary(label, plan) {
  if (!plan) return `${label}: …`;
  const r = plan.result;
  if (!r.success) return `${label}: ${r.reason.replace(/_/g, ' ')}`;
  const m = r.metrics;
  return `${label} · ${m.length.toFixed(2)} m · cost ${m.cost.toFixed(2)} · ${m.switches} switch${m.switches === 1 ? '' : 'es'}`;
}

function robotAt(plan, t, arrows) {
  if (!plan || !plan.result.success || !plan.timeline) return null;
  const s = plan.timeline.sampleAt(Math.min(t || 0, plan.timeline.duration));
  return { pose: s, wheels: s.wheels, arrows: arrows ? 0.35 : 0 };
}

/**
 * The paths a plan draws: its trajectory as driven (the samples' polyline, with a marker where each segment
 * switches mode or reverses) — or its waypoints when it has no trajectory — and, with `raw`, the planner's
 * waypoints beside it. `style` (colour, dash, width) applies to the main path; `planner` names it for the tests.
 */
function planPaths(plan, planner, { raw, footprints, style = {} }, shown) {
  const r = plan.result, tr = r.trajectory, doc = plannedDoc(plan, shown);
  const out = [];
  // result and segmentOf (each point's index into result.segments): for the path readout and the highlight
  if (tr && tr.samples && tr.samples.length > 1) {
    out.push({ points: tr.samples, markers: style.markers === false ? false : trajectoryMarkers(tr), footprints, ...style, planner, source: 'trajectory', role: 'path',
      result: r, doc, segmentOf: pointSegments(r, 'trajectory', doc) });
    if (raw) out.push({ points: r.waypoints, ...RAW_PATH_STYLE, planner, source: 'waypoints', role: 'raw' });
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
  const multi = currentPlan(app, 'multi'), base = currentPlan(app, 'baseline');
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
  if (app.ui.trace && multi && multi.result.trace) scene.trace = multi.result.trace;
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
