// The main search's recorded nodes on the page — result.trace (the expanded nodes) and result.trace_generated
// (every node put on the open list) — as the worker hands them over: the Planner's structures of typed arrays
// (docs/js-api.md, "Typed arrays"), moved to the page rather than copied, with `modes`, the names their `mode`
// indices stand for. Built as objects in the worker and copied, demo-spin's tens of thousands of nodes held the
// page's thread for hundreds of milliseconds as they arrived; moved as columns, a few milliseconds.

/** How many nodes a set holds (0 for none). */
export const nodeCount = (nodes) => (nodes ? nodes.count : 0);

/**
 * Node i as planWithTrace() gives it, its keys in that order: {mode, parent, theta, x, y} of an expanded node,
 * {by, expanded, left, mode, theta, x, y} of a generated one.
 */
export function nodeAt(nodes, i) {
  const p = nodes.pose, mode = nodes.modes[nodes.mode[i]];
  if (nodes.parent) return { mode, parent: nodes.parent[i], theta: p[3 * i + 2], x: p[3 * i], y: p[3 * i + 1] };
  return { by: nodes.by[i], expanded: nodes.expanded[i], left: nodes.left[i], mode, theta: p[3 * i + 2], x: p[3 * i], y: p[3 * i + 1] };
}

/** Every node as an object: planWithTrace()'s array (tests compare with it). */
export const nodeObjects = (nodes) => Array.from({ length: nodeCount(nodes) }, (_, i) => nodeAt(nodes, i));

/** The index of each mode name in the set's `modes`, so that a loop compares numbers. */
export const modeIndex = (nodes, name) => nodes.modes.indexOf(name);
