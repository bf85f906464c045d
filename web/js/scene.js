// What each map canvas shows, from the app's state: the paths to draw (overlaid or side by side), the search
// tree, the legend, a title, and the animated robot at the player's time.
import { BASELINE_COLOR } from './config.js';
import { sampleAt } from './animation.js';

/** The plan being animated: {kind, result, timeline} or null. */
export function animationTarget(app) {
  const pick = (kind) => {
    const p = app.plans[kind];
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
  const s = sampleAt(plan.result.waypoints, plan.timeline, Math.min(t || 0, plan.timeline.duration));
  return { pose: s, wheels: s.wheels, arrows: arrows ? 0.35 : 0 };
}

export function buildScene(app, which, raster) {
  const doc = app.state.doc;
  const multi = app.plans.multi, base = app.plans.baseline;
  const ok = (p) => p && p.result.success;
  const compare = app.ui.compare;
  const footprints = app.ui.footprints ? 1 : 0;
  const scene = { doc, raster, paths: [], legend: app.state.modes, baseline: false };
  if (which === 'base') {
    if (ok(base)) scene.paths.push({ waypoints: base.result.waypoints, footprints });
    scene.legend = ['ackermann'];
    scene.title = summary('Hybrid A* (baseline)', base);
    scene.robot = robotAt(base, app.t, app.ui.arrows);
    return scene;
  }
  if (compare === 'overlay' && ok(base)) {
    scene.paths.push({ waypoints: base.result.waypoints, color: BASELINE_COLOR, dash: [6, 4], width: 2.5, markers: false });
    scene.baseline = true;
  }
  if (ok(multi)) scene.paths.push({ waypoints: multi.result.waypoints, footprints });
  if (app.ui.trace && multi && multi.result.trace) scene.trace = multi.result.trace;
  if (compare === 'side') {
    scene.title = summary('Multi-modal', multi);
    scene.robot = robotAt(multi, app.t, app.ui.arrows);
  } else {
    const target = app.ui.animate === 'baseline' && ok(base) ? base : multi;
    scene.robot = robotAt(target, app.t, app.ui.arrows);
  }
  return scene;
}
