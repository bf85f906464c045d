// TypeScript declarations of the quadsteer package: the loader and the module's JS API (docs/js-api.md) with its
// result objects (docs/result-format.md, format version 2). Units: metres, radians, seconds (ms where a key says
// so); headings counter-clockwise from +x, in (−π, π]. tests/node/types.test.mjs checks these types against what
// the module actually returns, key for key (no key missing, none extra).

// ---- loading ----------------------------------------------------------------------------------------------

/** Options of {@link loadQuadsteer}. Each environment rejects the options that belong to the other one. */
export interface LoadOptions {
  /**
   * Node only: host folder mounted at the same path in the module's file system and made its working directory,
   * so scenario files' `map.image` paths resolve as in the CLI. Default `process.cwd()`; `false` mounts nothing.
   */
  root?: string | false;
  /** The module's `.wasm` bytes, used instead of reading (Node) or fetching (browser) the package's own file. */
  wasmBinary?: ArrayBuffer | Uint8Array;
  /**
   * Browser only: the URL of a file the module needs (`quadsteer.wasm`), given its name and the loader's folder
   * URL. Default: next to the package's script.
   */
  locateFile?: (file: string, prefix: string) => string;
  /** Node only: a folder holding another `quadsteer.js` + `quadsteer.wasm` pair (a development build). */
  dir?: string;
}

/** Loads a new, independent instance of the module. Rejects with a `TypeError` for bad options. */
export function loadQuadsteer(options?: LoadOptions): Promise<Quadsteer>;
export default loadQuadsteer;

// ---- inputs -----------------------------------------------------------------------------------------------

/** A locomotion mode of the four-wheel-steering robot. */
export type Mode = 'ackermann' | 'lateral' | 'parallel' | 'spin';

/** `curve()`'s mode argument: one mode, or `'all'` for the four in the order of {@link Mode}. */
export type CurveMode = Mode | 'all';

/** A pose as an object. */
export interface PoseObject {
  /** Position of the body centre [m]. */
  x: number;
  /** Position of the body centre [m]. */
  y: number;
  /** Heading of the body's longitudinal axis [rad]. */
  theta: number;
}

/** A pose as an argument: `{x, y, theta}` or `[x, y, theta]` [m, m, rad], finite numbers. */
export type Pose = PoseObject | readonly [x: number, y: number, theta: number];

/** `options` of the functions that read a scenario. */
export interface ScenarioOptions {
  /**
   * The scenario's file name: the label in messages, the default scenario name (its stem), and the folder that
   * `map.image` is relative to. A non-empty string; default `"scenario"` (folder: the working directory).
   */
  file?: string;
}

/** `options` of `curve()`. */
export interface CurveOptions {
  /** `'shortest'` (default): each mode's shortest curve; `'cheapest'`: its cheapest under the cost model. */
  choice?: 'shortest' | 'cheapest';
}

/**
 * Planner settings applied on top of the scenario's `"planner"` section: the keys, units and rules of
 * docs/scenario-format.md#planner, every one optional.
 *
 * Deliberately exact (no index signature): at run time an unknown key is only a warning (in the result's
 * `warnings`) and is ignored, so a misspelt key (`time_limit`, `theta_bin`) would silently change nothing; the
 * type turns it into a compile-time error instead. The retired `parallel_heading_tolerance_deg` (accepted with
 * a warning, ignored) is left out for the same reason. Code that forwards user-given keys can cast.
 */
export interface PlannerOverrides {
  /** What the planner minimises: `'cost'` (default, the paper's) or `'time'`, the driving time of the path as
   * planned (`metrics.drive_time`); under `'time'` the first solution's cost, `lower_bound` and `gap` are in seconds. */
  objective?: 'cost' | 'time';
  /** The modes to search with, in order; non-empty, no repeats. Default `['ackermann', 'lateral', 'parallel']`. */
  modes?: readonly Mode[];
  /** Which modes each node expands: `'all'` (default) or `'heuristic'`. */
  mode_selection?: 'all' | 'heuristic';
  /** The heuristic: `'paper'` (default), `'cost'` or `'admissible'`. */
  heuristic?: 'paper' | 'cost' | 'admissible';
  /** Weighted A* weight w in f = g + w·h, 1 … 100 (default 1.5; `'admissible'` uses 1). */
  heuristic_weight?: number;
  /** The weight a search without a path rises to, 1 … 100 (default 3). */
  heuristic_weight_max?: number;
  /** Also search the start mode alone and return its path when cheaper (default true). */
  single_mode_search?: boolean;
  /** C_reverse, per step of Ackermann reverse, 0 … 10⁴ (default 2). */
  reverse_penalty?: number;
  /** C_steer, 0 … 10⁴ (default 1). */
  steer_penalty?: number;
  /** C_steer-change, 0 … 10⁴ (default 1). */
  steer_change_penalty?: number;
  /** C_direction-change, per cusp, 0 … 10⁴ (default 1). */
  direction_change_penalty?: number;
  /** Closed-set cell size [m], 0.005 … 100 and at most the search step v_ref·dt (default 0.1). */
  xy_resolution?: number;
  /** Heading bins, an integer 8 … 3600 (default 72). */
  theta_bins?: number;
  /** Steer angles sampled per mode, an integer 1 … 101 (default 5; even counts leave out 0 and warn). */
  steer_samples?: number;
  /** Travel directions of the parallel mode, an integer 4 … 360 (default 16). */
  parallel_directions?: number;
  /** Spin step [deg], 0.5 … 90 (default 5). */
  spin_step_deg?: number;
  /** Distance to the goal under which analytic expansions are tried [m], 0 … 10⁶ (default 5). */
  analytic_expansion_distance?: number;
  /** Analytic expansion ratio, 0.1 … 10⁶ (default 3.5). */
  analytic_expansion_ratio?: number;
  /** The cheapest Reeds–Shepp words a terminal connection tries per mode, an integer 1 … 4 (default 1). */
  connection_curves?: number;
  /** After its first path at E expansions a search goes on for ratio·E more, 0 … 10⁹ (default 2). */
  improvement_ratio?: number;
  /** … or at least this many expansions, an integer ≥ 0 (default 0). */
  improvement_min_expansions?: number;
  /** Stop once the path is proved within this fraction of the best possible (0 … 1; 0: never). */
  max_gap?: number;
  /** Refine a multi-modal plan's path with the modes' cheapest curves after the search (default true). */
  refine?: boolean;
  /** The most path travel one refining curve replaces [m], 0 … 100 (default 6). */
  refine_reach?: number;
  /** Expansions per search, an integer 1 … 10⁷ (default 200000). */
  max_expansions?: number;
  /** Time limit of the whole plan, set-up included [ms], 1 … 10⁷ (default 5000). */
  time_limit_ms?: number;
  /** Trace nodes recorded by `planWithTrace()`, an integer 0 … 2147483647 (default 20000). */
  trace_limit?: number;
  /** Plan with the footprint grown by this on every side [m], 0 … 1 (default 0): the path keeps that clearance, or
   * `metrics.clearance` is 0 where none does. A robot that drives the plan needs a few centimetres. */
  clearance?: number;
}

// ---- small result types -----------------------------------------------------------------------------------

/** One problem in a scenario or in overrides; the CLI prints `[file, path, message].filter(Boolean).join(': ')`. */
export interface Issue {
  /** The file label: `options.file`, `"scenario"` for text in memory, `"overrides"`, or a map file. */
  file: string;
  /** JSON path of the problem, e.g. `"map.obstacles[2].r"`; `""` for the whole document. */
  path: string;
  /** What is wrong. */
  message: string;
}

/** What `validateScenario()` returns. */
export interface ValidationReport {
  /** No errors (warnings are allowed). */
  ok: boolean;
  /** Problems that make the scenario invalid. */
  errors: Issue[];
  /** Unknown keys, suspicious values: the scenario stays valid. */
  warnings: Issue[];
}

/** +1 forward, −1 reverse along the mode's forward axis (lateral: the body's right side; spin: always +1). */
export type Direction = 1 | -1;

/** One wheel's steering state. */
export interface WheelState {
  /** Steering angle relative to the body's +x axis, in (−π, π] [rad]. */
  angle: number;
  /** Signed rolling speed [m/s]. */
  speed: number;
}

/** The four wheels, always in the order front-left, front-right, rear-left, rear-right. */
export type WheelStates = [fl: WheelState, fr: WheelState, rl: WheelState, rr: WheelState];

/** The module's memory, in bytes. */
export interface MemoryStats {
  /** Size of the WebAssembly memory (`HEAP8.buffer.byteLength`) [bytes]; grows on demand, never shrinks. */
  heapSize: number;
  /** The allocator's total arena [bytes]. */
  mallocArena: number;
  /** Bytes currently allocated [bytes]. */
  mallocInUse: number;
  /** Worlds (grid, distance field, footprint tables) the module's calls have built so far. */
  worldBuilds: number;
  /** Planners of `createPlanner()` alive (not yet disposed). */
  livePlanners: number;
}

// ---- plan results -----------------------------------------------------------------------------------------

/** Why a plan failed (`reason` of a failed plan). */
export type FailureReason =
  /** The start footprint collides. */
  | 'start_in_collision'
  /** The goal footprint collides at every accepted heading. */
  | 'goal_in_collision'
  /** The start lies outside the map. */
  | 'out_of_map'
  /** The search space was exhausted without a path. */
  | 'no_path'
  /** `max_expansions` or `time_limit_ms` ran out before any path (also: the time limit ended the set-up). */
  | 'budget_exhausted'
  /** The planner's own check rejected the path it found (a defect); see `message`. */
  | 'invalid_path'
  /** The request's `cancel` function returned true: the plan stopped early, with no path. */
  | 'cancelled';

/** `reason` of a plan: `'none'` on success. */
export type PlanReason = 'none' | FailureReason;

/** What ended a search. */
export type StopCause =
  /** Nothing: it ended by itself. */
  | 'none'
  /** The improvement budget after its first path. */
  | 'improvement'
  /** Its path was proved within `max_gap` of the best possible. */
  | 'gap'
  /** `max_expansions`. */
  | 'expansions'
  /** `time_limit_ms`. */
  | 'time'
  /** The request's `cancel` function. */
  | 'cancelled';

/** Which search produced the returned path. */
export type PathSource =
  /** The main search over every enabled mode. */
  | 'search'
  /** The start mode's single-mode search, whose path was cheaper. */
  | 'single_mode';

/** The six terms of g(n), each ≥ 0 [m, cost units]; added in this order they give `cost` bit for bit. */
export interface CostTerms {
  /** Σ Δs: the metres travelled. */
  length: number;
  /** C_reverse per Δs driven in Ackermann reverse. */
  reverse: number;
  /** C_steer·|φ| per Δs (ackermann, lateral). */
  steer: number;
  /** C_steer-change·|Δφ| at each change of input, and along a parallel arc for its course turn. */
  steer_change: number;
  /** C_direction-change per cusp. */
  direction_change: number;
  /** C_switch per mode switch. */
  switch: number;
}

/** A search's (or the plan's) first path. */
export interface FirstSolution {
  /** Its cost [cost units]; under the `'time'` objective its driving time [s]. */
  cost: number;
  /** Expansions up to it. */
  expansions: number;
}

/** `metrics` of every plan. On failure the path figures are 0 (except with `invalid_path`: the rejected path's). */
export interface PlanMetricsBase {
  /** Total arc length of the path [m] (spin counts the wheels' arc). */
  length: number;
  /** The path's cost, exactly the sum of `cost_terms` [cost units]. */
  cost: number;
  /** The time to drive the path as planned, stopping at every cusp, switch and change of input, at the trajectory's
   * v_max: the trajectory's `raw_execution_time` [s]. What the `'time'` objective minimises. */
  drive_time: number;
  /** What the plan minimised: `'cost'` or `'time'`. */
  objective: 'cost' | 'time';
  /** `cost` split by term. */
  cost_terms: CostTerms;
  /** Number of mode switches. */
  switches: number;
  /** Changes of driving direction within one mode (cusps). */
  reversals: number;
  /** Nodes expanded by all of the plan's searches. */
  expansions: number;
  /** Wall-clock time of the whole plan, set-up included [ms]. */
  time_ms: number;
  /** What ended the plan: the main search's budget, else the single-mode search's cause. */
  stopped_by: StopCause;
  /** Every search that ran converged: within the discretization no cheaper path was left. */
  converged: boolean;
}

/** `metrics` of a successful plan. */
export interface PlanMetricsSuccess extends PlanMetricsBase {
  /** The clearance the path keeps from every obstacle and the map border by construction: `planner.clearance`, or 0
   * when no path keeps it (or the start or the goal lacks it) and the plan was made with the true footprint [m]. */
  clearance: number;
  /** The plan's first path. */
  first_solution: FirstSolution;
  /** Which search's path was returned. */
  produced_by: PathSource;
  /** No path costs less than this, within the search's discretization (at most `cost`) [cost units]; under the
   * `'time'` objective no path drives faster than this (at most `drive_time`) [s]. */
  lower_bound: number;
  /** (objective − lower_bound) / objective: the path is proved within this fraction of the best possible; 0 once
   * converged. */
  gap: number;
}

/** `metrics` of a failed plan: no `first_solution`, no `produced_by`. */
export type PlanMetricsFailure = PlanMetricsBase;

/** `metrics` of a plan. */
export type PlanMetrics = PlanMetricsSuccess | PlanMetricsFailure;

/** What one search of the plan did: the keys of every search report. */
export interface SearchReportBase {
  /** The modes the search used: the main search every enabled mode, `single_mode` the start mode. */
  modes: Mode[];
  /** Nodes this search expanded. */
  expansions: number;
  /** What ended it. */
  stopped_by: StopCause;
  /** Within the search's discretization nothing cheaper was left. */
  converged: boolean;
  /** No path this search could still have found costs less [cost units]; `null` is +∞. */
  lower_bound: number | null;
}

/** A search that found a path. */
export interface SearchFound extends SearchReportBase {
  /** This search found a path. */
  found: true;
  /** Its first path, with this search's own expansions up to it. */
  first_solution: FirstSolution;
  /** The cost of its cheapest path as the search priced it (g plus the terminal connection) [cost units]. */
  best_cost: number;
}

/** A search that found no path. */
export interface SearchNotFound extends SearchReportBase {
  /** This search found no path. */
  found: false;
}

/** What one search of the plan did. */
export type SearchReport = SearchFound | SearchNotFound;

/** What each search of the plan did. */
export interface Searches {
  /** The search over every enabled mode. */
  main: SearchReport;
  /** The start mode alone; absent when that search did not run (one mode, or `single_mode_search` false). */
  single_mode?: SearchReport;
}

/**
 * What refinement did to the searched path (docs/planner.md, "Refinement"): stretches re-connected by a mode's
 * cheapest curve where that was cheaper and collision-free. Present on a successful multi-modal plan with
 * `planner.refine` (the default); a single-mode plan is never refined.
 */
export interface Refinement {
  /** Rounds over the path (the last found nothing more, unless the limit of 3 ended them). */
  passes: number;
  /** Stretches of the path replaced by one curve; 0: the searched path is returned as it is. */
  replaced: number;
  /** Candidate curves collision-checked. */
  curves_checked: number;
  /** The searched path's cost [cost units]. */
  cost_before: number;
  /** The returned path's cost, never above `cost_before` under the cost objective [cost units]. */
  cost_after: number;
  /** The searched path's driving time (`metrics.drive_time` before refinement) [s]. */
  drive_time_before: number;
  /** The returned path's, never above `drive_time_before` under the time objective [s]. */
  drive_time_after: number;
  switches_before: number;
  switches_after: number;
  reversals_before: number;
  reversals_after: number;
  /** `'time'`: the plan's time limit ended it, and the searched path is returned. */
  stopped_by: 'none' | 'time';
  /** Its wall time [ms]. */
  time_ms: number;
}

/** A maximal stretch of the path in one mode and one direction. */
export interface PathSegment {
  /** The segment's mode. */
  mode: Mode;
  /** Its direction. */
  direction: Direction;
  /** Arc length [m]. */
  length: number;
  /** What it costs, exactly the sum of its `cost_terms` (a switch belongs to the segment it begins). */
  cost: number;
  /** Its cost terms. */
  cost_terms: CostTerms;
}

/** A dense sample of the path (≤ 0.05 m and 0.05 rad apart). */
export interface Waypoint {
  /** Position of the body centre [m]. */
  x: number;
  /** Position of the body centre [m]. */
  y: number;
  /** Heading, in (−π, π] [rad]. */
  theta: number;
  /** The mode of the motion that continues from here. */
  mode: Mode;
  /** Its direction. */
  direction: Direction;
  /** The mode's input φ [rad]: the (virtual) steer angle, the travel direction in parallel, 0 in spin. */
  steer: number;
  /** Arc length from the start [m]; non-decreasing. */
  s: number;
  /** The wheels at v_ref with this input (speed 0 at rest). */
  wheels: WheelStates;
}

/** The limits a trajectory keeps. */
export interface TrajectoryLimits {
  /** Speed limit [m/s]. */
  v_max: number;
  /** Acceleration limit [m/s²]. */
  a_max: number;
  /** Wheel steering rate limit [rad/s]. */
  max_steer_rate: number;
}

/** A trajectory's figures. */
export interface TrajectoryMetrics {
  /** From the start at rest to the end at rest, dwells included [s]. */
  execution_time: number;
  /** The raw path driven within the same limits [s]; never less than `execution_time`. */
  raw_execution_time: number;
  /** The centre's path length as driven [m]. */
  length: number;
  /** Largest speed used [m/s]. */
  max_speed: number;
  /** Largest acceleration used [m/s²]. */
  max_acceleration: number;
  /** Largest steering rate of any wheel [rad/s]. */
  max_wheel_steer_rate: number;
  /** The footprint's least distance to an occupied cell or the map border [m]. */
  min_clearance: number;
  /** When that least clearance occurs [s]. */
  min_clearance_time: number;
  /** How many segments drive a smoothed form. */
  smoothed_segments: number;
  /** What the back-end took [ms]. */
  time_ms: number;
}

/** How a trajectory segment was smoothed (docs/trajectory.md). */
export type SmoothingStatus =
  | 'smoothed'
  | 'partly_smoothed'
  | 'not_needed'
  | 'disabled'
  | 'collision'
  | 'not_closed'
  | 'slower';

/** A drive segment of the trajectory. */
export interface TrajectorySegment {
  /** Its mode. */
  mode: Mode;
  /** Its direction. */
  direction: Direction;
  /** The mode before it (the start mode for the first). */
  mode_before: Mode;
  /** Mode switches in place just before it. */
  switches: number;
  /** A final switch at the goal: a dwell, no motion. */
  in_place: boolean;
  /** How it was smoothed. */
  smoothing: SmoothingStatus;
  /** When its dwell begins [s]. */
  start_time: number;
  /** `depart_time − start_time` [s]. */
  dwell: number;
  /** When it moves off [s]. */
  depart_time: number;
  /** When it comes to rest [s]. */
  end_time: number;
  /** The raw form's driving time, without the dwell [s]. */
  raw_duration: number;
  /** The centre's path length as driven [m] (0 in spin). */
  length: number;
  /** Largest |κ| of the form driven [1/m]. */
  max_curvature: number;
  /** The mode's κ_max [1/m]; `null` in spin (unlimited). */
  curvature_limit: number | null;
  /** The segment's start pose [m, rad]. */
  start: PoseObject;
  /** The segment's end pose [m, rad]. */
  end: PoseObject;
}

/** What the robot does at a trajectory sample. */
export type TrajectoryPhase =
  /** Driving. */
  | 'drive'
  /** At rest, switching mode. */
  | 'switch'
  /** At rest turning the wheels without a switch. */
  | 'steer';

/** One wheel at a trajectory sample. */
export interface TrajectoryWheel {
  /** Physical steering angle [rad], continuous (may stand at the kinematic angle + π rolling backwards). */
  angle: number;
  /** Its derivative [rad/s]. */
  rate: number;
  /** Signed rolling speed [m/s]. */
  speed: number;
}

/** A time-stamped state of the trajectory. */
export interface TrajectorySample {
  /** Time since the start [s]. */
  t: number;
  /** Position of the body centre [m]. */
  x: number;
  /** Position of the body centre [m]. */
  y: number;
  /** Heading [rad]. */
  theta: number;
  /** The segment's mode (during a switch dwell: the new mode). */
  mode: Mode;
  /** The segment's direction. */
  direction: Direction;
  /** What the robot does. */
  phase: TrajectoryPhase;
  /** Index into the trajectory's `segments`. */
  segment: number;
  /** Distance the centre has travelled [m]. */
  s: number;
  /** Signed speed along the mode's forward axis [m/s] (0 in spin). */
  v: number;
  /** d|v|/dt [m/s²] (spin: of the wheels' rim). */
  a: number;
  /** Body-frame velocity of the centre [m/s]. */
  vx: number;
  /** Body-frame velocity of the centre [m/s]. */
  vy: number;
  /** Yaw rate [rad/s]. */
  omega: number;
  /** Front-left, front-right, rear-left, rear-right. */
  wheels: [fl: TrajectoryWheel, fr: TrajectoryWheel, rl: TrajectoryWheel, rr: TrajectoryWheel];
}

/** The path as a drivable trajectory (docs/trajectory.md). */
export interface Trajectory {
  /** The limits it keeps. */
  limits: TrajectoryLimits;
  /** Time between samples [s]. */
  sample_period: number;
  /** The scenario's `trajectory.sample_period` [s]. */
  requested_sample_period: number;
  /** Its figures. */
  metrics: TrajectoryMetrics;
  /** The drive segments, in order. */
  segments: TrajectorySegment[];
  /** The samples, `t` increasing from 0 to `metrics.execution_time`. */
  samples: TrajectorySample[];
}

/** The keys every plan result has. */
export interface PlanResultBase {
  /** Version of the result schema. */
  format_version: 2;
  /** The scenario's `name`. */
  scenario: string;
  /** Which planner run this is: always `'multi-modal'` from the module. */
  label: 'multi-modal';
  /** The modes enabled for this run, in the order configured. */
  modes: Mode[];
  /** The path's segments; empty on failure (except with `invalid_path`). */
  segments: PathSegment[];
  /** The path's waypoints; empty on failure (except with `invalid_path`). */
  waypoints: Waypoint[];
  /**
   * The waypoints' poses `[x0, y0, θ0, x1, …]` (stride 3, `3 × waypoints.length` numbers) [m, rad], bit-identical
   * to `waypoints[i].x/.y/.theta`. A copy: keep it or transfer its buffer.
   */
  waypointArray: Float64Array;
  /** The scenario's and the overrides' warnings. */
  warnings: Issue[];
}

/** A plan that found a path that passed the planner's own check. */
export interface PlanSuccess extends PlanResultBase {
  /** A path was found. */
  success: true;
  /** Always `'none'`. */
  reason: 'none';
  /** The path and the plan as a whole. */
  metrics: PlanMetricsSuccess;
  /** What each search did. */
  searches: Searches;
  /** What refinement did; absent for a single-mode plan or with `planner.refine` false. */
  refinement?: Refinement;
  /** The drivable trajectory; absent when the scenario's `trajectory.enabled` is false. */
  trajectory?: Trajectory;
}

/** A plan without a path: a result, not an exception. */
export interface PlanFailure extends PlanResultBase {
  /** No path. */
  success: false;
  /** Why not. */
  reason: FailureReason;
  /** With `invalid_path`: what the check found; with `budget_exhausted` from a set-up time limit: the phase. */
  message?: string;
  /** Expansions, time and stop cause; the path figures are 0 (except with `invalid_path`). */
  metrics: PlanMetricsFailure;
  /**
   * What each search did. Absent when the plan failed before any search (`start_in_collision`,
   * `goal_in_collision`, `out_of_map`).
   */
  searches?: Searches;
}

/** What `plan()` returns: the result JSON of `quadsteer plan --out`, plus `waypointArray` and `warnings`. */
export type PlanResult = PlanSuccess | PlanFailure;

/** An expanded node of the main search. */
export interface TraceNode {
  /** Position [m]. */
  x: number;
  /** Position [m]. */
  y: number;
  /** Heading [rad]. */
  theta: number;
  /** The node's mode. */
  mode: Mode;
  /** Index of its parent within the trace; −1 for the start node (or an unrecorded parent). */
  parent: number;
}

/**
 * A node the main search added to its open list. Step k is the search after k expansions: the closed set is
 * `trace[0 … k−1]`, and this node is open at step k when `by < k` and (`left` is −1 or `left > k`).
 */
export interface TraceGeneratedNode {
  /** Position [m]. */
  x: number;
  /** Position [m]. */
  y: number;
  /** Heading [rad]. */
  theta: number;
  /** The node's mode. */
  mode: Mode;
  /** The trace index of the expansion that generated it; −1 for the start node. */
  by: number;
  /** Its own trace index once expanded; −1 when it never was (within the trace). */
  expanded: number;
  /** The first step at which it is no longer open (expanded, or replaced or dropped unexpanded); −1: open at the end. */
  left: number;
}

/** A terminal connection that gave the main search a new cheapest path. */
export interface TraceConnection {
  /** The trace index of the expansion whose node connected. */
  expansion: number;
  /** The connecting curve's mode (the node's own when it lies in the goal region). */
  mode: Mode;
  /** The curve's word (`"L+S+R-"`, `"S"`, `"spin"`); `""` when the node lies in the goal region. */
  word: string;
  /** The path's search cost: the node's g plus the connection's. */
  cost: number;
  /** The curve sampled along its pieces, from the node; empty when the node lies in the goal region. */
  points: PoseObject[];
}

/** The `trace` keys of `planWithTrace()`'s result. */
export interface TraceKey {
  /**
   * The main search's expanded nodes in expansion order, at most `planner.trace_limit`. Absent when none was
   * recorded (`trace_limit: 0`, or a plan that failed before any search).
   */
  trace?: TraceNode[];
  /** With `trace`: every node the main search added to its open list while the trace recorded, in order. */
  trace_generated?: TraceGeneratedNode[];
  /** With `trace`: the terminal connections that improved the main search's path, in order. */
  trace_connections?: TraceConnection[];
}

/** What `planWithTrace()` returns. */
export type TracedPlanResult = (PlanSuccess & TraceKey) | (PlanFailure & TraceKey);

/** The timings of `benchmarkPlan()`. */
export interface BenchmarkTimes {
  /** The first (untimed) plan's expansions. */
  expansions: number;
  /** Each timed plan's time [ms], `repeat` of them. */
  times_ms: number[];
  /** Their median [ms]. */
  median_ms: number;
}

/** What `benchmarkPlan()` returns: no path, only what a benchmark reports. */
export type BenchmarkResult = BenchmarkTimes &
  (
    | {
        /** The first (untimed) plan found a path. */
        success: true;
        /** `'none'`. */
        reason: 'none';
      }
    | {
        /** The first (untimed) plan found no path. */
        success: false;
        /** Why not. */
        reason: FailureReason;
      }
  );

// ---- tracking -------------------------------------------------------------------------------------------

/** The disturbance presets of `track()` (`quadsteer track --noise`). */
export type NoiseLevel = 'none' | 'default' | 'high';

/** The tracking controllers' gains (SI units; distances in metres), each optional. */
export interface TrackingGains {
  /** k_x: speed per metre of along-track error [1/s], 0 … 1000 (default 3). */
  along?: number;
  /** k_y: curvature per metre of lateral error (ackermann, lateral) [1/m²], 0 … 1000 (default 25). */
  lateral?: number;
  /** k_θ: curvature per radian of heading error (ackermann, lateral) [1/m], 0 … 1000 (default 10). */
  heading?: number;
  /** Parallel: cross-track speed per metre of error [1/s], 0 … 1000 (default 3). */
  cross?: number;
  /** Parallel and spin: yaw rate per radian of heading error [1/s], 0 … 1000 (default 3). */
  yaw?: number;
  /** Ackermann and lateral: the controller may steer up to (1 + this)·φmax to correct, 0 … 2 (default 0.25). */
  steer_margin?: number;
  /** Each wheel's command adds this × its distance from its target to the lag's lead, 0 … 1000 (default 2). */
  steer_feedback?: number;
  /** Parallel: the reference speed at which the cross-track feedback is whole [m/s], 0.001 … 100 (default 0.2). */
  fade_speed?: number;
  /** Spin: the reference yaw rate at which the position hold is whole [rad/s], 0.001 … 100 (default 0.5). */
  fade_yaw_rate?: number;
  /** How far a wheel may stand from its command when the robot departs [rad], 0.001 … 1 (default 0.05). */
  depart_tolerance?: number;
  /** While driving, the wheel speeds scale down from this misalignment of the worst wheel [rad], 0.001 … 1 (default 0.05). */
  slow_misalignment?: number;
  /** … to 0 at this one [rad], 0.001 … 1 and above `slow_misalignment` (default 0.3). */
  stop_misalignment?: number;
}

/** A push of the tracked robot: at `time` its true pose jumps by the offsets (each optional, default 0). */
export interface TrackingPush {
  /** When [s], 0 … 10⁵. */
  time?: number;
  /** Along the body's +x axis [m], −1 … 1. */
  longitudinal?: number;
  /** To the body's left [m], −1 … 1. */
  lateral?: number;
  /** [rad], −0.5 … 0.5. */
  heading?: number;
}

/**
 * The tracking options (docs/tracking.md), each optional. Exact, as at run time: an unknown key throws
 * (`options.nosie: unknown key …`).
 */
export interface TrackingOptions {
  /** The disturbances' generator: a whole number 0 … 2⁵³ (default 1). The same seed gives the same run. */
  seed?: number;
  /** The disturbances: none, the default preset or three times it (default `'default'`). */
  noise?: NoiseLevel;
  /** Control and integration rate [Hz], 10 … 1000 (default 100). */
  rate?: number;
  /** Recorded samples every this many seconds [s], 0.001 … 10 (default 0.05). */
  sample_period?: number;
  /** The steering actuators' first-order lag [s], 0 … 1 (default 0.05; 0: no lag). */
  steer_time_constant?: number;
  /** Rim speed limit as a multiple of the trajectory's v_max, 1 … 10 (default 2). */
  wheel_speed_factor?: number;
  /** Rim acceleration limit as a multiple of a_max, 1 … 10 (default 2). */
  wheel_acceleration_factor?: number;
  /** How long past the planned end the robot may take to stop [s], 0 … 60 (default 3). */
  settle_time?: number;
  /** Success: the robot stops within this of the goal [m], 0.001 … 100 (default 0.1). */
  goal_tolerance?: number;
  /** "Near a switch": the reference within this of a switch point [m], 0 … 100 (default 0.5). */
  switch_radius?: number;
  /** The controllers' gains. */
  gains?: TrackingGains;
  /** A push during the run; `null` (the default): none. */
  push?: TrackingPush | null;
}

/** `options` of `track()`: the tracking options, `raw` and `file`. */
export interface TrackOptions extends TrackingOptions, ScenarioOptions {
  /** Track the planner's raw path (the trajectory back-end without smoothing, as `quadsteer track --raw`). Default false. */
  raw?: boolean;
}

/** The options a run used, every one given. */
export interface ResolvedTrackingOptions extends Required<Omit<TrackingOptions, 'gains' | 'push'>> {
  /** The gains used. */
  gains: Required<TrackingGains>;
  /** The push, every offset given; `null`: none. */
  push: Required<TrackingPush> | null;
}

/** The standard deviations of the run's disturbances (0: none of that kind). */
export interface TrackingDisturbances {
  /** Each wheel's constant steering offset [rad]. */
  steer_offset: number;
  /** Each wheel's mean slip, a fraction of its rim speed lost. */
  slip_mean: number;
  /** The slip's variation about its mean. */
  slip: number;
  /** The pose estimate's error along x and along y [m]. */
  position_noise: number;
  /** The pose estimate's heading error [rad]. */
  heading_noise: number;
  /** How far each wheel's steering lag may be from the controller's model (a fraction). */
  lag_mismatch: number;
  /** Of the slip and estimate processes [s]. */
  correlation_time: number;
}

/** Means and maxima of the absolute errors over the control steps of a part of the run [m, rad]. */
export interface TrackingErrorStats {
  /** Control steps counted. */
  steps: number;
  mean_lateral: number;
  max_lateral: number;
  mean_longitudinal: number;
  max_longitudinal: number;
  mean_heading: number;
  max_heading: number;
}

/** A tracking run's figures. */
export interface TrackingMetrics {
  /** Over the whole run. */
  overall: TrackingErrorStats;
  /** By the reference's mode: the modes the trajectory drives in only. */
  per_mode: Partial<Record<Mode, TrackingErrorStats>>;
  /** While the reference is within `switch_radius` of a switch point. */
  near_switches: TrackingErrorStats;
  /** Switch points in the trajectory. */
  switches: number;
  /** Where the robot stopped, from the trajectory's end [m]. */
  goal_position_error: number;
  /** [rad] */
  goal_heading_error: number;
  /** The trajectory's execution time [s]. */
  planned_time: number;
  /** When the robot came to rest at the end [s]. */
  completion_time: number;
  /** It came to rest within `settle_time` of the planned end. */
  settled: boolean;
  /** The tracked footprint's least distance to an obstacle or the map border [m]. */
  min_clearance: number;
  /** When [s]. */
  min_clearance_time: number;
  /** The tracked footprint touched an obstacle or the map border. */
  collision: boolean;
  /** When first [s] (0 without a collision). */
  collision_time: number;
  /** No collision, settled, and the goal within `goal_tolerance`. */
  success: boolean;
  /** Wall time of the run [ms] (a measurement, not a result). */
  time_ms: number;
}

/** A recorded state of the tracked robot. */
export interface TrackingSample {
  /** Time since the start [s]. */
  t: number;
  /** The true pose [m]. */
  x: number;
  /** The true pose [m]. */
  y: number;
  /** The true pose [rad]. */
  theta: number;
  /** The reference's mode (what the controller drives in). */
  mode: Mode;
  /** To the left of the reference (+) [m]. */
  lateral_error: number;
  /** Ahead of the reference (+) or behind (−) [m]. */
  longitudinal_error: number;
  /** θ − θ_ref [rad]. */
  heading_error: number;
  /** The wheel angles commanded, FL, FR, RL, RR [rad]. */
  wheels_commanded: [fl: number, fr: number, rl: number, rr: number];
  /** The wheel angles as they point (actuator plus offset) [rad]. */
  wheels_actual: [fl: number, fr: number, rl: number, rr: number];
}

/** A tracking run: the `tracking` key of `quadsteer track --out` (docs/result-format.md). */
export interface TrackingRun {
  /** The options used. */
  options: ResolvedTrackingOptions;
  /** The disturbances' sizes. */
  disturbances: TrackingDisturbances;
  /** The run's draw of each wheel's steering offset, FL, FR, RL, RR [deg]. */
  steer_offsets_deg: [fl: number, fr: number, rl: number, rr: number];
  /** Each wheel's steering lag in the run: `options.steer_time_constant` × its drawn mismatch [s]. */
  steer_time_constants: [fl: number, fr: number, rl: number, rr: number];
  /** Time between samples [s] (coarser than asked on a very long run). */
  sample_period: number;
  /** Its figures. */
  metrics: TrackingMetrics;
  /** The recorded samples, `t` from 0. */
  samples: TrackingSample[];
}

/** `track()` of a plan that found a path: `plan()`'s result with the trajectory tracked and the run. */
export interface TrackSuccess extends PlanSuccess {
  /** The trajectory tracked (raw: not smoothed). */
  trajectory: Trajectory;
  /** The tracking run. */
  tracking: TrackingRun;
}

/** What `track()` returns: as `quadsteer track --out` writes it, plus `waypointArray` and `warnings`; a failed plan
 *  has no `tracking`. */
export type TrackResult = TrackSuccess | PlanFailure;

// ---- curves -----------------------------------------------------------------------------------------------

/** A motion piece of an analytic curve. */
export interface CurvePiece {
  /** Its direction. */
  direction: Direction;
  /** The mode's input φ [rad]. */
  steer: number;
  /** Its length [m] (spin: the wheels' arc). */
  length: number;
  /** Heading change per metre [rad/m]. */
  yaw_rate: number;
  /** Course (travel direction) change per metre [rad/m]. */
  course_rate: number;
}

/** A sample of an analytic curve: a path waypoint without `mode` (the curve's own). */
export type CurveWaypoint = Omit<Waypoint, 'mode'>;

/** A curve between the two poses, from rest. */
export interface ExistingCurve<M extends Mode = Mode> {
  /** The curve's mode. */
  mode: M;
  /** The mode connects the poses. */
  exists: true;
  /** Σ piece lengths [m]. */
  length: number;
  /** The planner's g(n) increment over the curve, without any switch [cost units]. */
  cost: number;
  /** `"L+S+R-"` for ackermann and lateral, `"S"`/`"CS"` for parallel, `"spin"`. */
  word: string;
  /** The motion pieces. */
  pieces: CurvePiece[];
  /** Samples ≤ 0.05 m and ≤ 0.05 rad apart. */
  waypoints: CurveWaypoint[];
}

/** A mode that cannot connect the poses (parallel: headings differ; spin: positions differ). */
export interface MissingCurve<M extends Mode = Mode> {
  /** The curve's mode. */
  mode: M;
  /** No curve. */
  exists: false;
}

/** One mode's curve, as `quadsteer curve --json --mode MODE` prints it. */
export type Curve<M extends Mode = Mode> = ExistingCurve<M> | MissingCurve<M>;

/** `curve('all', …)`: the four modes' curves in this order. */
export type AllCurves = [Curve<'ackermann'>, Curve<'lateral'>, Curve<'parallel'>, Curve<'spin'>];

// ---- createPlanner() -------------------------------------------------------------------------------------

/** A start as in scenario files (docs/scenario-format.md#start-and-goal). */
export interface StartSection {
  /** Position of the body centre [m]. */
  x: number;
  /** Position of the body centre [m]. */
  y: number;
  /** Heading [rad]. */
  theta: number;
  /** The start mode, enabled in `planner.modes`; default `'ackermann'`. */
  mode?: Mode;
}

/** A goal region's tolerance. */
export interface GoalTolerance {
  /** The path may end within this distance of (x, y) [m], 0 … 10⁶ (default 0). */
  xy?: number;
  /** … and within this many degrees of `theta` [deg], 0 … 180 (default 0). */
  theta_deg?: number;
}

/** A goal as in scenario files (docs/scenario-format.md#goal-regions). */
export interface GoalSection {
  /** Position of the body centre [m]. */
  x: number;
  /** Position of the body centre [m]. */
  y: number;
  /** Heading [rad]; `null` or absent: any heading. */
  theta?: number | null;
  /** The mode to arrive in, enabled in `planner.modes`; default: any. */
  mode?: Mode;
  /** A goal region instead of an exact goal. */
  tolerance?: GoalTolerance;
}

/**
 * What `planner.plan()` plans: each key optional. Exact, as at run time: an unknown key throws. (`trace` and
 * `trajectory` are booleans only: the module throws for `null` there.)
 */
export interface PlanRequest {
  /**
   * Replaces the scenario's start (the whole section: no `mode` starts in ackermann); absent or `null`: the
   * scenario's own. A position outside `planner.map` plans as `out_of_map`.
   */
  start?: StartSection | null;
  /**
   * Replaces the scenario's goal (the whole section: no mode, no tolerance unless given); absent or `null`: the
   * scenario's own. A position outside `planner.map` plans as `out_of_map`.
   */
  goal?: GoalSection | null;
  /** Record the main search's expanded nodes in `trace`, at most `planner.trace_limit` (default false). */
  trace?: boolean;
  /**
   * Also run the trajectory back-end on a successful path, with the scenario's `trajectory` options, even when
   * its `enabled` is false (default false).
   */
  trajectory?: boolean;
  /**
   * Asked about every 16 expansions and between chunks of the other long phases; once it returns true the plan
   * stops and answers `reason: 'cancelled'`. For a worker whose page cannot interrupt it otherwise: poll a flag
   * in a `SharedArrayBuffer` with `Atomics.load` (docs/js-api.md). It must not throw.
   */
  cancel?: () => boolean;
}

/**
 * What `planner.track()` plans and tracks: each key optional. Exact, as at run time: an unknown key throws.
 */
export interface TrackRequest {
  /** As in {@link PlanRequest}. */
  start?: StartSection | null;
  /** As in {@link PlanRequest}. */
  goal?: GoalSection | null;
  /** The tracking options, as `track()`'s (default: every default). */
  tracking?: TrackingOptions | null;
  /** Track the raw path (not smoothed), as `track()`'s `raw` (default false). */
  raw?: boolean;
  /** As in {@link PlanRequest}. */
  cancel?: () => boolean;
}

/** The planner's start, as exported: the mode always given. */
export interface PlannerStart {
  /** Position of the body centre [m]. */
  readonly x: number;
  /** Position of the body centre [m]. */
  readonly y: number;
  /** Heading [rad]. */
  readonly theta: number;
  /** The start mode. */
  readonly mode: Mode;
}

/** The planner's goal, as exported. */
export interface PlannerGoal {
  /** Position of the body centre [m]. */
  readonly x: number;
  /** Position of the body centre [m]. */
  readonly y: number;
  /** Heading [rad]; `null`: any heading. */
  readonly theta: number | null;
  /** The mode to arrive in, when one is set. */
  readonly mode?: Mode;
  /** The goal region, when there is one. */
  readonly tolerance?: Readonly<GoalTolerance>;
}

/** The planner's map extent. */
export interface PlannerMap {
  /** World coordinates of the lower-left corner [m]. */
  readonly origin: readonly [x: number, y: number];
  /** Extent along x [m]. */
  readonly width: number;
  /** Extent along y [m]. */
  readonly height: number;
  /** Cell size of the occupancy grid [m]. */
  readonly resolution: number;
}

/** The read-only facts of a Planner (frozen own properties; still readable after `dispose()`). */
export interface PlannerFacts {
  /** The scenario's `name`. */
  readonly scenario: string;
  /** The enabled modes, in order. */
  readonly modes: readonly Mode[];
  /** The map's extent. */
  readonly map: PlannerMap;
  /** The scenario's start (what a request without `start` uses). */
  readonly start: PlannerStart;
  /** The scenario's goal (what a request without `goal` uses). */
  readonly goal: PlannerGoal;
  /** The scenario's and the overrides' warnings (`plan()`'s `warnings`). */
  readonly warnings: readonly Readonly<Issue>[];
}

/**
 * A path's waypoints as columns of typed arrays, each a fresh copy with its own buffer (transferable): `count`
 * waypoints, `pose` stride 3 (x, y, θ), the wheel arrays stride 4 (FL, FR, RL, RR).
 */
export interface WaypointColumns {
  /** Number of waypoints. */
  count: number;
  /** `[x0, y0, θ0, x1, …]` [m, rad]. */
  pose: Float64Array;
  /** Each waypoint's mode as an index into `modeNames`. */
  mode: Uint8Array;
  /** Each waypoint's direction, +1 or −1. */
  direction: Int8Array;
  /** Each waypoint's input φ [rad]. */
  steer: Float64Array;
  /** Arc length from the start [m]. */
  s: Float64Array;
  /** The wheels' angles [rad], stride 4. */
  wheelAngle: Float64Array;
  /** The wheels' signed speeds [m/s], stride 4. */
  wheelSpeed: Float64Array;
}

/** The trace as columns of typed arrays (copies). */
export interface TraceColumns {
  /** Number of nodes. */
  count: number;
  /** `[x0, y0, θ0, x1, …]` [m, rad]. */
  pose: Float64Array;
  /** Each node's mode as an index into `modeNames`. */
  mode: Uint8Array;
  /** Each node's parent index within the trace; −1 for the start node. */
  parent: Int32Array;
}

/** `trace_generated` as columns of typed arrays (copies). */
export interface TraceGeneratedColumns {
  /** Number of nodes. */
  count: number;
  /** `[x0, y0, θ0, x1, …]` [m, rad]. */
  pose: Float64Array;
  /** Each node's mode as an index into `modeNames`. */
  mode: Uint8Array;
  /** The trace index of the expansion that generated each node; −1 for the start node. */
  by: Int32Array;
  /** Each node's own trace index once expanded; −1 when it never was. */
  expanded: Int32Array;
  /** The first step at which each node is no longer open; −1 when it still was at the end. */
  left: Int32Array;
}

/** The trajectory's samples as columns of typed arrays (copies); wheel arrays stride 4 (FL, FR, RL, RR). */
export interface TrajectorySampleColumns {
  /** Number of samples. */
  count: number;
  /** Time since the start [s]. */
  t: Float64Array;
  /** `[x0, y0, θ0, x1, …]` [m, rad]. */
  pose: Float64Array;
  /** Each sample's mode as an index into `modeNames`. */
  mode: Uint8Array;
  /** Each sample's direction, +1 or −1. */
  direction: Int8Array;
  /** Each sample's phase as an index into `phaseNames`. */
  phase: Uint8Array;
  /** Index into the trajectory's `segments`. */
  segment: Int32Array;
  /** Distance the centre has travelled [m]. */
  s: Float64Array;
  /** Signed speed along the mode's forward axis [m/s]. */
  v: Float64Array;
  /** d|v|/dt [m/s²]. */
  a: Float64Array;
  /** Body-frame velocity of the centre [m/s]. */
  vx: Float64Array;
  /** Body-frame velocity of the centre [m/s]. */
  vy: Float64Array;
  /** Yaw rate [rad/s]. */
  omega: Float64Array;
  /** The wheels' angles [rad], stride 4. */
  wheelAngle: Float64Array;
  /** The wheels' steering rates [rad/s], stride 4. */
  wheelRate: Float64Array;
  /** The wheels' signed speeds [m/s], stride 4. */
  wheelSpeed: Float64Array;
}

/** A planner result's trajectory: `plan()`'s, with the samples as columns. */
export interface TrajectoryColumns extends Omit<Trajectory, 'samples'> {
  /** The samples. */
  samples: TrajectorySampleColumns;
}

/** The columnar keys of a planner result. */
export interface PlannerResultColumns {
  /** The path's waypoints; `count` 0 on failure (except with `invalid_path`). */
  waypoints: WaypointColumns;
  /** `planWithTrace()`'s trace as columns: only with `{trace: true}` and at least one recorded node. */
  trace?: TraceColumns;
  /** With `trace`: `planWithTrace()`'s `trace_generated` as columns. */
  trace_generated?: TraceGeneratedColumns;
  /** With `trace`: `planWithTrace()`'s `trace_connections`, as they are (plain objects). */
  trace_connections?: TraceConnection[];
}

/**
 * `planner.plan()` of a plan that found a path: `plan()`'s keys (`metrics.time_ms`: this plan only), with columns
 * for the long arrays and no `waypointArray` (`waypoints.pose` is it).
 */
export interface PlannerSuccess extends Omit<PlanSuccess, 'waypoints' | 'waypointArray' | 'trajectory'>, PlannerResultColumns {
  /** `plan()`'s trajectory with the samples as columns: only with `{trajectory: true}`. */
  trajectory?: TrajectoryColumns;
}

/** `planner.plan()` of a plan without a path. */
export interface PlannerFailure extends Omit<PlanFailure, 'waypoints' | 'waypointArray'>, PlannerResultColumns {}

/** `planner.track()` of a plan that found a path: its trajectory as columns and the tracking run (`track()`'s). */
export interface PlannerTrackSuccess extends PlannerSuccess {
  /** The trajectory tracked. */
  trajectory: TrajectoryColumns;
  /** The tracking run, exactly `track()`'s. */
  tracking: TrackingRun;
}

/** What `planner.track()` returns. */
export type PlannerTrackResult = PlannerTrackSuccess | PlannerFailure;

/** What `planner.plan()` returns. */
export type PlannerResult = PlannerSuccess | PlannerFailure;

/**
 * A scenario's world (grid, distance field, footprint tables) and planner tables built once, for many plans with
 * other starts and goals. Holds module memory until `dispose()` (a FinalizationRegistry is only a safety net).
 * Belongs to the thread that created it: it cannot be posted to a worker.
 */
export interface Planner extends PlannerFacts {
  /**
   * Plans in the kept world, within `planner.time_limit_ms`. A failed plan is a result; a bad request throws an
   * `Error` (`request: goal.x: …`), and so does a call after `dispose()`.
   */
  plan(this: Planner, request?: PlanRequest | null): PlannerResult;
  /**
   * Plans in the kept world and tracks the trajectory with the simulated robot, as `track()` does. A bad request
   * (`request: tracking.noise: …`) throws, and so does a call after `dispose()`.
   */
  track(this: Planner, request?: TrackRequest | null): PlannerTrackResult;
  /** Frees the world; harmless to call again. */
  dispose(): void;
  /** `dispose()` was called. */
  readonly disposed: boolean;
}

// ---- the module -------------------------------------------------------------------------------------------

/** The part of Emscripten's file system the docs use (browser: write `map.image` files before planning). */
export interface QuadsteerFS {
  /** Creates a folder and its parents. */
  mkdirTree(path: string, mode?: number): void;
  /** Writes a file. */
  writeFile(path: string, data: string | ArrayBufferView, opts?: { flags?: string }): void;
  /** Reads a file as text. */
  readFile(path: string, opts: { encoding: 'utf8' }): string;
  /** Reads a file's bytes. */
  readFile(path: string, opts?: { encoding?: 'binary' }): Uint8Array;
  /** Deletes a file. */
  unlink(path: string): void;
  /** The working directory. */
  cwd(): string;
  /** Changes the working directory. */
  chdir(path: string): void;
}

/**
 * The loaded module. Every function is synchronous and returns plain values; optional arguments may be left out
 * or passed as `undefined`/`null`. Bad input throws an `Error` whose message is what the CLI prints after
 * `error: `; a failed plan is a result (`success: false`), not an exception.
 */
export interface Quadsteer {
  /** The quadsteer version, e.g. `"0.3.0"` (as `quadsteer --version` prints it after `quadsteer `). */
  version(): string;

  /** Checks scenario JSON without planning (the CLI's `check` minus the collision test); never throws on content. */
  validateScenario(jsonText: string, options?: ScenarioOptions | null): ValidationReport;

  /** Plans the scenario (its `planner` settings, then `overrides`). */
  plan(jsonText: string, overrides?: PlannerOverrides | null, options?: ScenarioOptions | null): PlanResult;

  /** As `plan()`, with the main search's expanded nodes in `trace`. */
  planWithTrace(
    jsonText: string,
    overrides?: PlannerOverrides | null,
    options?: ScenarioOptions | null,
  ): TracedPlanResult;

  /**
   * Plans the scenario and drives its trajectory with a simulated 4WIS robot (actuator lags and limits, seeded
   * disturbances) under closed-loop control: `plan()`'s result plus `tracking`, as `quadsteer track --out`.
   */
  track(jsonText: string, overrides?: PlannerOverrides | null, options?: TrackOptions | null): TrackResult;

  /** Times `repeat` plans (a whole number 1 … 100000) after one untimed plan, as `quadsteer bench`. */
  benchmarkPlan(
    jsonText: string,
    repeat: number,
    overrides?: PlannerOverrides | null,
    options?: ScenarioOptions | null,
  ): BenchmarkResult;

  /**
   * The four modes' obstacle-free curves from `from` to `to` [m, rad], from rest. `scenarioJson`: take the robot
   * and cost weights from this scenario (default: Table I).
   */
  curve(mode: 'all', from: Pose, to: Pose, scenarioJson?: string | null, options?: CurveOptions | null): AllCurves;
  /** One mode's obstacle-free curve from `from` to `to` [m, rad], from rest. */
  curve<M extends Mode>(mode: M, from: Pose, to: Pose, scenarioJson?: string | null, options?: CurveOptions | null): Curve<M>;
  /** A mode or `'all'` not known at compile time. */
  curve(mode: CurveMode, from: Pose, to: Pose, scenarioJson?: string | null, options?: CurveOptions | null): Curve | AllCurves;

  /**
   * The four wheels' steering angles and signed speeds (inverse kinematics). `v` [m/s]: the speed along the mode's
   * forward axis (spin: each wheel's rim speed); `phi` [rad]: the (virtual) steer angle or travel direction (spin:
   * ignored). `scenarioJson`: take the robot from this scenario (default: Table I).
   */
  wheelStates(mode: Mode, v: number, phi: number, scenarioJson?: string | null): WheelStates;

  /** The scenario as JSON text with every default filled in (a `map.image` map embedded as `map.raster`). */
  exportScenario(jsonText: string, options?: ScenarioOptions | null): string;

  /** The module's memory, for leak checks. */
  memoryStats(): MemoryStats;

  /**
   * Parses the scenario (its `planner` settings, then `overrides`) and builds its world once, for many plans. Bad
   * input throws as `plan()` does. Not limited by `planner.time_limit_ms`.
   */
  createPlanner(jsonText: string, overrides?: PlannerOverrides | null, options?: ScenarioOptions | null): Planner;

  /** What the planner results' `mode` columns index. */
  readonly modeNames: readonly ['ackermann', 'lateral', 'parallel', 'spin'];

  /** What the planner results' `phase` column indexes. */
  readonly phaseNames: readonly ['drive', 'switch', 'steer'];

  /** The module's virtual file system (Node: the host folder `root` is mounted; browser: in memory). */
  readonly FS: QuadsteerFS;
}
