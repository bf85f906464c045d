// The scenario being edited — a document in the scenario file format (docs/scenario-format.md) — with the brush
// raster kept as cells, and an undo/redo history of snapshots. Everything the planner sees comes from toText().
import { decodeRuns, encodeRuns, gridOf, resample } from './raster.js';

const HISTORY_LIMIT = 200;

/** The goal accepts any final heading: goal.theta null or absent (docs/scenario-format.md, goal). */
export function anyHeading(goal) { return !!goal && (goal.theta === null || goal.theta === undefined); }

/** The goal region: {xy [m], theta [rad] (0 with any heading), any}; exact when all are 0/false. */
export function goalRegion(goal) {
  const t = (goal && goal.tolerance) || {};
  const any = anyHeading(goal);
  return { xy: Number(t.xy) || 0, theta: any ? 0 : ((Number(t.theta_deg) || 0) * Math.PI) / 180, any };
}

export function blankScenario() {
  return {
    name: 'untitled',
    map: { width: 12, height: 8, resolution: 0.05, obstacles: [] },
    start: { x: 1.5, y: 1.5, theta: 0, mode: 'ackermann' },
    goal: { x: 10, y: 6, theta: Math.PI / 2 },
    // The time limit is a safety net well beyond what the expansion budget takes, so that the result is the same on
    // every machine (docs/web.md, "Deterministic results").
    planner: { modes: ['ackermann', 'lateral', 'parallel'], time_limit_ms: 20000 },
  };
}

/** Planner keys the module no longer reads (it warns "no longer used"): dropped when a scenario comes in. */
const RETIRED_PLANNER_KEYS = ['parallel_heading_tolerance_deg'];

/** Leaves out empty optional sections, so equal scenarios have equal text. */
function tidy(d) {
  if (d.goal && d.goal.tolerance && typeof d.goal.tolerance === 'object' && !Object.keys(d.goal.tolerance).length) delete d.goal.tolerance;
  if (d.robot && !Object.keys(d.robot).length) delete d.robot;
  if (d.planner && !Object.keys(d.planner).length) delete d.planner;
  if (d.trajectory && typeof d.trajectory === 'object' && !Object.keys(d.trajectory).length) delete d.trajectory;
  if (!d.description) delete d.description;
  return d;
}

export class ScenarioState extends EventTarget {
  constructor() {
    super();
    this.undoStack = [];
    this.redoStack = [];
    this.load(blankScenario(), { keepHistory: false });
  }

  /** Replaces the whole scenario (a preset, an import, the URL). Clears nothing of the history unless asked. */
  load(doc, { keepHistory = true } = {}) {
    if (keepHistory && this.doc) this.pushUndo();
    else if (!keepHistory) { this.undoStack = []; this.redoStack = []; }
    this.setDoc(doc);
    this.changed('load');
  }

  setDoc(doc) {
    const d = structuredClone(doc);
    d.map = d.map || {};
    d.map.obstacles = d.map.obstacles || [];
    d.robot = d.robot || {};
    d.planner = d.planner || {};
    for (const k of RETIRED_PLANNER_KEYS) delete d.planner[k];
    // a goal without theta accepts any heading; the page writes that as "theta": null (one form, one text)
    if (d.goal && typeof d.goal === 'object' && d.goal.theta === undefined) d.goal.theta = null;
    this.cells = null;
    if (d.map.raster) {
      const { cols, rows, runs } = d.map.raster;
      this.cells = decodeRuns(runs, cols, rows);
      delete d.map.raster;
    }
    this.doc = d;
    this.rasterVersion = (this.rasterVersion || 0) + 1;
    this.worldCache = null;
    this.groundCache = null;
  }

  get grid() { return gridOf(this.doc.map); }

  /** The brush raster, created (empty) on first use, matching the map's grid. */
  ensureCells() {
    const g = this.grid;
    if (!this.cells || this.cells.length !== g.cols * g.rows) this.cells = new Uint8Array(g.cols * g.rows);
    return this.cells;
  }

  /** The scenario document, with the raster embedded as runs (only when some cell is set). */
  toDoc() {
    const d = structuredClone(this.doc);
    if (this.cells && this.cells.some((v) => v)) {
      const g = this.grid;
      d.map.raster = { cols: g.cols, rows: g.rows, runs: encodeRuns(this.cells) };
    }
    return tidy(d);
  }

  toText(pretty = false) { return JSON.stringify(this.toDoc(), null, pretty ? 2 : undefined); }

  snapshot() { return this.toText(); }

  pushUndo() {
    this.undoStack.push(this.snapshot());
    if (this.undoStack.length > HISTORY_LIMIT) this.undoStack.shift();
    this.redoStack = [];
  }

  /** One undoable edit: fn(doc, state) mutates the document. */
  edit(fn, kind = 'edit') {
    this.pushUndo();
    fn(this.doc, this);
    this.changed(kind);
  }

  /** Changes the map extent or resolution, carrying the raster over to the new grid. */
  setMapGeometry(patch) {
    const before = this.grid;
    this.edit((d) => {
      Object.assign(d.map, patch);
      if (this.cells) this.cells = resample(this.cells, before, this.grid);
      this.rasterVersion++;
    }, 'map');
  }

  undo() {
    if (!this.undoStack.length) return false;
    this.redoStack.push(this.snapshot());
    this.setDoc(JSON.parse(this.undoStack.pop()));
    this.changed('undo');
    return true;
  }

  redo() {
    if (!this.redoStack.length) return false;
    this.undoStack.push(this.snapshot());
    this.setDoc(JSON.parse(this.redoStack.pop()));
    this.changed('redo');
    return true;
  }

  changed(kind) {
    this.worldCache = null; // every edit (live previews included) goes through here: the world key is computed anew
    this.groundCache = null;
    this.dispatchEvent(new CustomEvent('change', { detail: { kind } }));
  }

  /**
   * What a plan's result belongs to: the map (obstacles and brushed cells), the start and the goal (its region too).
   * A result planned for another key shows a path of another world, so it is never drawn (main.js, scene.js);
   * other settings (robot, weights, planner) change the path but not where it may be drawn. Cached until the next
   * change, as the scene asks for it every frame.
   */
  /**
   * The map and the robot: what a plan must share with the scenario shown for its path to be drawn, faded, while
   * the re-plan of a moved start or goal (or a planner setting) runs (scene.js shownPlan).
   */
  groundKey() {
    if (!this.groundCache) {
      const { map, robot } = this.toDoc();
      this.groundCache = JSON.stringify({ map, robot: robot ?? null });
    }
    return this.groundCache;
  }

  worldKey() {
    if (this.worldCache === null) {
      const { map, start, goal } = this.toDoc();
      this.worldCache = JSON.stringify({ map, start, goal });
    }
    return this.worldCache;
  }

  /** The text with a field replaced, for validating a value before it is accepted. */
  candidateText(mutate) {
    const d = this.toDoc();
    mutate(d);
    return JSON.stringify(tidy(d));
  }

  /** The enabled modes (planner.modes or the default). */
  get modes() { return this.doc.planner.modes || ['ackermann', 'lateral', 'parallel']; }
}
